#pragma once
// Writing outputs so that a reader never sees a half-written file: write a temporary file
// beside the target, flush it, then rename it over the target.

#include <filesystem>
#include <string_view>

namespace liondance {

// Throws std::runtime_error naming the path when any step fails; the target is untouched then.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace liondance
