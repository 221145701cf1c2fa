// libFuzzer target: any bytes as a shot file. The reader either gives a shot or throws a
// ShotError naming the file; any other exception, a crash or a hang is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "shot/shot.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const liondance::shot::Shot shot = liondance::shot::parse_shot(text, "fuzz.json");
    // What the plan cache writes of an accepted shot must be writable.
    (void)liondance::shot::planner_input_json(shot.planner);
  } catch (const liondance::shot::ShotError&) {
  }
  return 0;
}
