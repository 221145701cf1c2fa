// liondance render with the set, the Preetham sky and a keyed camera: a shot with them renders,
// and bad values exit 2 naming the file, line and JSON pointer.

#include <gtest/gtest.h>

#include "pipeline/frame_check.h"
#include "tests/cli/cli_runner.h"

namespace liondance::cli_test {
namespace {

TEST(SetSkyCli, AShotWithThePreethamSkyTheSetAndAKeyedCameraRenders) {
  TempDir dir;
  write_file(dir / "sky.json", R"({
  "layout": {"kind": "quincunx", "seed": 2},
  "fps": 12,
  "camera": {"keys": [{"time": 0, "position": [-3, -7, 3], "look_at": [1, 0, 1.5]},
                      {"time": 4, "position": [2, -7, 2.5], "look_at": [2, 0, 1.5]}],
             "focus": "lion_head", "f_stop": 4},
  "lighting": {"sky": {"type": "preetham", "turbidity": 3}},
  "set": {"floor": {"type": "wood"}, "backdrop": {"type": "cyclorama", "height": 3}},
  "render": {"width": 48, "height": 27, "spp": 2, "bounces": 2},
  "output": {"pattern": "out/<shot>.####.exr"}
})");
  const Result r = run(dir.path(), {"render", "sky.json", "--frames", "3", "--no-preview", "-q"});
  ASSERT_EQ(r.code, 0) << describe(r);
  const pipeline::FrameCheck c = pipeline::check_frame(dir / "out/sky.0003.exr", 48, 27);
  EXPECT_TRUE(c.ok) << c.problem;
}

TEST(SetSkyCli, BadTurbidityKeysAndSetExit2NamingThePointer) {
  TempDir dir;
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {R"({"layout": {"kind": "grid"},
  "lighting": {"sky": {"type": "preetham", "turbidity": 11}}})",
       "bad.json:2: /lighting/sky/turbidity: expected a number in [1.7, 10], got 11"},
      {R"({"layout": {"kind": "grid"},
  "camera": {"keys": [{"time": 2, "position": [0, -8, 3], "look_at": [0, 0, 2]},
    {"time": 1, "position": [4, -8, 3], "look_at": [4, 0, 2]}]}})",
       "bad.json:3: /camera/keys/1/time: camera keys must be sorted by time"},
      {R"({"layout": {"kind": "grid"},
  "set": {"floor": {"type": "carpet"}}})",
       "bad.json:2: /set/floor/type: unknown floor \"carpet\""},
  };
  for (const Case& c : cases) {
    write_file(dir / "bad.json", c.text);
    const Result r = run(dir.path(), {"render", "bad.json"});
    EXPECT_EQ(r.code, 2) << c.text << "\n" << describe(r);
    EXPECT_TRUE(contains(r.err, c.message)) << "want: " << c.message << "\n" << describe(r);
  }
}

}  // namespace
}  // namespace liondance::cli_test
