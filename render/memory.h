#pragma once
// How much memory this process may use, so that a film too large for the machine is refused
// with a sentence (how much it would need) before anything is allocated.

#include <cstdint>
#include <stdexcept>
#include <string>

namespace liondance::render {

// A frame needs more memory than this process may have. The same frame renders on a machine
// with more memory: the CLI answers it with exit code 1 (a resource failure), not 2.
class OutOfMemoryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The least of the machine's physical memory, this process's address-space and data limits
// (RLIMIT_AS, RLIMIT_DATA) and its cgroup's memory.max; UINT64_MAX when none is known.
std::uint64_t memory_limit_bytes();

// "745.1 GB" (10^9 bytes), "12.0 MB" below a gigabyte.
std::string format_bytes(std::uint64_t bytes);

}  // namespace liondance::render
