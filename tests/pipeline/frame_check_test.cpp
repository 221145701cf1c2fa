#include "pipeline/frame_check.h"

#include <gtest/gtest.h>

#include <stdlib.h>
#include "tests/temp_dir.h"

#include "render/exr_output.h"
#include "render/film.h"
#include "render/film_output.h"

namespace liondance::pipeline {
namespace {

namespace fs = std::filesystem;

using test_support::TempDir;

fs::path write_frame(const fs::path& path, int w, int h, float value,
                     const FrameDigest* digest = nullptr) {
  render::Film film = render::Film::make(w, h);
  for (float& x : film.layer("beauty").pixels)
    x = value;
  render::ExrMetadata meta;
  meta.samples_per_pixel = 16;
  if (digest)
    meta.strings = {{kFrameDigestAttribute, digest->value()},
                    {kFrameDigestPartsAttribute, digest->text()}};
  render::write_exr(path, w, h, render::exr_layers(film, false), meta);
  return path;
}

TEST(FrameCheck, ACompleteFrameIsOkAndHashesItsPixels) {
  TempDir dir;
  const fs::path a = write_frame(dir.path / "a.exr", 16, 8, 0.5f);
  const FrameCheck c = check_frame(a, 16, 8, {"R", "G", "B", "A", "N.X", "Z"});
  EXPECT_TRUE(c.ok) << c.problem;
  const fs::path b = write_frame(dir.path / "b.exr", 16, 8, 0.5f);
  EXPECT_EQ(check_frame(b, 16, 8).pixel_hash, c.pixel_hash);
  const fs::path d = write_frame(dir.path / "d.exr", 16, 8, 0.25f);
  EXPECT_NE(check_frame(d, 16, 8).pixel_hash, c.pixel_hash);
}

TEST(FrameCheck, MissingTruncatedWrongSizeOrChannelsAreNotComplete) {
  TempDir dir;
  EXPECT_EQ(check_frame(dir.path / "none.exr", 16, 8).problem, "missing");
  const fs::path a = write_frame(dir.path / "a.exr", 16, 8, 0.5f);
  EXPECT_FALSE(check_frame(a, 32, 8).ok);
  EXPECT_FALSE(check_frame(a, 16, 8, {"R", "crypto00.R"}).ok);
  // Cut the file short, as a render killed mid-write by another tool would leave it.
  const auto size = fs::file_size(a);
  for (auto keep : {size / 2, size - 20, std::uintmax_t(100)}) {
    const fs::path t = dir.path / ("t" + std::to_string(keep) + ".exr");
    fs::copy_file(a, t);
    fs::resize_file(t, keep);
    const FrameCheck c = check_frame(t, 16, 8);
    EXPECT_FALSE(c.ok) << "kept " << keep << " of " << size << " bytes";
  }
}

// A whole frame that records other settings than expected is stale, and says which.
TEST(FrameCheck, AFrameWithAnotherDigestIsStale) {
  TempDir dir;
  shot::Shot s;
  s.file = (dir.path / "s.json").string();
  const FrameDigest then = ShotDigest(s, "b1").frame(3);
  const fs::path a = write_frame(dir.path / "a.exr", 16, 8, 0.5f, &then);
  FrameCheck c = check_frame(a, 16, 8, {"R"}, &then);
  EXPECT_TRUE(c.ok) << c.problem;
  EXPECT_FALSE(c.stale);
  EXPECT_EQ(c.digest_parts, then.text());
  EXPECT_EQ(c.samples_per_pixel, 16);
  EXPECT_TRUE(check_frame(a, 16, 8).ok) << "not compared without an expected digest";
  s.lighting.sky.intensity = 2;
  const FrameDigest now = ShotDigest(s, "b1").frame(3);
  c = check_frame(a, 16, 8, {"R"}, &now);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(c.stale);
  EXPECT_EQ(c.problem, "stale: rendered with other lighting");
  EXPECT_NE(c.pixel_hash, 0u) << "it was read whole";
  // A frame written before frames were digested.
  const fs::path old = write_frame(dir.path / "old.exr", 16, 8, 0.5f);
  c = check_frame(old, 16, 8, {}, &now);
  EXPECT_TRUE(c.stale);
  EXPECT_NE(c.problem.find("no record"), std::string::npos) << c.problem;
  // A broken frame is broken, not stale.
  fs::resize_file(a, 200);
  c = check_frame(a, 16, 8, {}, &now);
  EXPECT_FALSE(c.stale);
  EXPECT_FALSE(c.ok);
}

}  // namespace
}  // namespace liondance::pipeline
