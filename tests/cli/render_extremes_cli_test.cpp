// liondance render at the edges of what a shot file allows, through the real binary: the
// brightest documented sun in half floats, and a fixed camera looking straight down.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include <OpenEXR/ImfArray.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>

#include "tests/cli/cli_runner.h"

namespace liondance::cli_test {
namespace {

// Every channel of every pixel, read as float (halves widen exactly).
std::vector<float> all_values(const fs::path& exr, int& channels) {
  Imf::InputFile in(exr.c_str());
  const Imath::Box2i dw = in.header().dataWindow();
  const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
  std::vector<std::string> names;
  for (auto c = in.header().channels().begin(); c != in.header().channels().end(); ++c)
    names.push_back(c.name());
  channels = int(names.size());
  std::vector<float> v(std::size_t(w) * std::size_t(h) * names.size());
  Imf::FrameBuffer fb;
  const std::size_t xs = names.size() * sizeof(float), ys = xs * std::size_t(w);
  for (std::size_t c = 0; c < names.size(); ++c)
    fb.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(v.data() + c), xs, ys));
  in.setFrameBuffer(fb);
  in.readPixels(dw.min.y, dw.max.y);
  return v;
}

nlohmann::json last_log_line(const fs::path& log) {
  std::istringstream in(read_file(log));
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return nlohmann::json::parse(last);
}

TEST(RenderExtremes, TheBrightestSunInHalfFloatsWritesNoInfAndCountsWhatWasClamped) {
  TempDir dir;
  write_file(dir / "sun.json", R"({
  "layout": {"kind": "quincunx", "seed": 2},
  "lighting": {"sun": {"irradiance": 1e6, "colour": [1, 1, 1]}},
  "render": {"width": 32, "height": 18, "spp": 2, "bounces": 2, "half": true,
             "aovs": ["variance"]},
  "output": {"pattern": "out/<shot>.####.exr"}
})");
  const Result r = run(dir.path(), {"render", "sun.json", "--frames", "1", "--no-preview"});
  ASSERT_EQ(r.code, 0) << describe(r);
  int channels = 0;
  const std::vector<float> v = all_values(dir / "out/sun.0001.exr", channels);
  ASSERT_GT(channels, 4);
  std::size_t at_max = 0;
  for (float x : v) {
    ASSERT_TRUE(std::isfinite(x)) << "an Inf or NaN reached the EXR";
    if (std::abs(x) == 65504.0f) ++at_max;
  }
  const nlohmann::json line = last_log_line(dir / "out/sun.render.jsonl");
  ASSERT_TRUE(line.contains("clamped_half_values")) << line.dump();
  EXPECT_GT(line["clamped_half_values"].get<std::uint64_t>(), 0u) << line.dump();
  EXPECT_EQ(line["clamped_half_values"].get<std::uint64_t>(), at_max)
      << "the log counts exactly the values written as the largest half";
  EXPECT_TRUE(contains(r.err, "65504")) << "the terminal hears of it too: " << r.err;
}

TEST(RenderExtremes, AFixedCameraLookingStraightDownRendersThePoles) {
  TempDir dir;
  write_file(dir / "down.json", R"({
  "layout": {"kind": "quincunx", "seed": 2},
  "camera": {"mode": "fixed", "position": [2, 0, 10], "look_at": [2, 0, 0]},
  "render": {"width": 32, "height": 18, "spp": 2, "bounces": 2, "aovs": ["Z"]},
  "output": {"pattern": "out/<shot>.####.exr"}
})");
  const Result r = run(dir.path(), {"render", "down.json", "--frames", "1", "--no-preview"});
  ASSERT_EQ(r.code, 0) << describe(r);
  int channels = 0;
  const std::vector<float> v = all_values(dir / "out/down.0001.exr", channels);
  double sum = 0;
  for (float x : v) {
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
  }
  EXPECT_GT(sum, 0.0) << "the frame sees the set";
}

TEST(RenderExtremes, AHoldOfAMillionBeatsIsRefusedInSecondsNamingTheRhythm) {
  TempDir dir;
  // 1e6 beats at 90 bpm are 7.7 days: 16 million frames at 24 fps.
  write_file(dir / "hold.json", R"({
  "layout": {"kind": "quincunx", "seed": 2},
  "lion": {"rhythm": {"hold_beats": 1e6}},
  "render": {"width": 32, "height": 18, "spp": 1, "bounces": 1},
  "output": {"pattern": "out/<shot>.####.exr"}
})");
  const Result r = run(dir.path(), {"render", "hold.json", "--frames", "1", "--no-preview"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "hold.json: /lion/rhythm:")) << r.err;
  EXPECT_TRUE(contains(r.err, "hold_beats")) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out/hold.0001.exr"));
}

}  // namespace
}  // namespace liondance::cli_test
