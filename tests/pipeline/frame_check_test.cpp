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

fs::path write_frame(const fs::path& path, int w, int h, float value) {
  render::Film film = render::Film::make(w, h);
  for (float& x : film.layer("beauty").pixels)
    x = value;
  render::ExrMetadata meta;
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

}  // namespace
}  // namespace liondance::pipeline
