// libFuzzer target: any bytes as a rendered frame on disk. The frame check (what --resume and
// the farm's verification trust) must answer "not complete" with a reason, never crash, and
// never allocate for a size the header merely claims.

#include <cstddef>
#include <cstdint>

#include "pipeline/frame_check.h"
#include "tests/fuzz/fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = liondance::fuzz::write_input(data, size, ".exr");
  const liondance::pipeline::FrameCheck check =
      liondance::pipeline::check_frame(path, 8, 8, {"R", "G", "B", "A"});
  if (!check.ok && check.problem.empty()) __builtin_trap();
  return 0;
}
