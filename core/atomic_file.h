#pragma once
// Writing outputs so that a reader never sees a half-written file: write a temporary file
// beside the target, flush it, then rename it over the target. The temporary is hidden,
// `.<name>.tmp.XXXXXX` (no extension of its own, so no tool that lists `*.exr` or `*.png`
// takes it for an output), and locked (flock) while it is written, so that a later run can
// tell a leftover of a killed writer from a file that another writer is still writing.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace liondance {

// Throws std::runtime_error naming the path when any step fails; the target is untouched then.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

// A new empty temporary for `target` in its folder, created and locked (flock, exclusive):
// the lock lasts as long as `fd` stays open. Throws std::runtime_error naming the target.
struct LockedTemporary {
  int fd = -1;
  std::filesystem::path path;
};
LockedTemporary create_locked_temporary(const std::filesystem::path& target);

// True for names our temporaries have: ".<name>.tmp.XXXXXX", and ".<name>.tmp.XXXXXX.exr" as
// EXR frames' temporaries were once named.
bool is_temporary_name(const std::string& file_name);

// Removes the leftovers of killed writers from `dir` (not its subfolders): our temporaries
// last modified before `before` that no one holds locked. Returns the files removed.
std::vector<std::filesystem::path> remove_stale_temporaries(const std::filesystem::path& dir,
                                                            std::filesystem::file_time_type before);

// Why files cannot be created in the existing folder `dir` (strerror's words, e.g.
// "Permission denied", "Read-only file system"), or "" when they can: tried with a temporary.
std::string unwritable_folder_problem(const std::filesystem::path& dir);

// Creates the output folder `dir` when missing and checks files can be written there: "" when
// so, else the sentence a user reads, ending in `remedy` when the folder exists but is not
// writable (e.g. "choose another with --output").
std::string output_folder_problem(const std::filesystem::path& dir, const std::string& remedy);

}  // namespace liondance
