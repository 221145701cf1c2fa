#pragma once
// The render log: one JSON object a line, appended (docs/cli.md). Each line goes out in one
// write() to a file opened O_APPEND, so lines from several writers never interleave; a line
// left half written by a crashed run is ended before the first new one, so no line is ever
// appended onto it; and a write that fails is an error, not a log quietly cut short.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace liondance::pipeline {

// The log cannot be opened or written: what() names the file and the reason.
class RenderLogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RenderLog {
 public:
  // Opens (creates) `path` for appending. Throws RenderLogError.
  explicit RenderLog(const std::filesystem::path& path);
  ~RenderLog();
  RenderLog(const RenderLog&) = delete;
  RenderLog& operator=(const RenderLog&) = delete;

  // Appends `line` and a newline. Throws RenderLogError (a full disk, a lost file system).
  void write_line(const std::string& line);

  const std::filesystem::path& path() const { return path_; }

 private:
  void write_all(const std::string& text);
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace liondance::pipeline
