#pragma once
// Writing a file that a library (OpenEXR, OpenImageIO) opens by name, so that a reader never
// sees it half written: the library writes a hidden, locked temporary beside the target
// (core/atomic_file.h: `.<name>.tmp.XXXXXX`, without the target's extension, so a writer that
// picks the format by name must be told the format), then commit() renames it over the
// target. The temporary is removed when the writer is destroyed without a commit.

#include <filesystem>

namespace liondance::render {

class TemporaryOutput {
 public:
  // Creates and locks the temporary in the target's directory. Throws std::runtime_error
  // naming the target when that fails.
  explicit TemporaryOutput(std::filesystem::path target);
  TemporaryOutput(const TemporaryOutput&) = delete;
  TemporaryOutput& operator=(const TemporaryOutput&) = delete;
  ~TemporaryOutput();

  // The path to write to.
  const std::filesystem::path& path() const { return temporary_; }

  // Gives the file ordinary permissions (0666 less the umask) and renames it over the target.
  void commit();

 private:
  std::filesystem::path target_, temporary_;
  int lock_fd_ = -1;  // holds the temporary's lock until the rename
  bool committed_ = false;
};

}  // namespace liondance::render
