// The OpenImageIO plugin behind core/image_io.h: loaded on first use, and each of its
// operations on real files and bytes.

#include "core/image_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "tests/temp_dir.h"

namespace liondance::image_io {
namespace {

Raster constant(int width, int height, float r, float g, float b) {
  Raster image;
  image.width = width;
  image.height = height;
  image.channels = {"R", "G", "B"};
  for (int i = 0; i < width * height; ++i)
    image.pixels.insert(image.pixels.end(), {r, g, b});
  return image;
}

// First, in a process of its own (CTest runs each test alone): nothing has loaded it yet.
TEST(ImageIo, LoadsThePluginOnlyWhenFirstUsed) {
  EXPECT_FALSE(loaded());
  const std::string version = codec().version();
  EXPECT_TRUE(loaded());
  EXPECT_EQ(version.substr(0, 2), "2.") << version;
}

TEST(ImageIo, PngRoundTripIsEightBitAndDisplayReferred) {
  Raster image = constant(5, 3, 0.0f, 0.5f, 1.0f);
  image.pixels[0] = 2.0f;  // clamped to 1
  const std::vector<unsigned char> png = codec().encode("x.png", image, Depth::kUInt8, {});
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png[1], 'P');
  EXPECT_EQ(png[2], 'N');
  const Raster back = codec().decode("x.png", png, -1);
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.height, 3);
  ASSERT_EQ(back.channel_count(), 3u);
  EXPECT_FALSE(back.floating);
  EXPECT_FLOAT_EQ(back.pixels[0], 1.0f);
  EXPECT_NEAR(back.pixels[1], 128.0f / 255.0f, 1e-6);  // 0.5 rounds to 128
  EXPECT_FLOAT_EQ(back.pixels[5], 1.0f);
  EXPECT_TRUE(codec().can_write("x.jpg"));
  EXPECT_FALSE(codec().can_write("x.not-an-image-format"));
}

TEST(ImageIo, ReadsTheFirstChannelsOfAFileAndNamesProblems) {
  test_support::TempDir dir;
  Raster image = constant(4, 2, 0.25f, 0.5f, 0.75f);
  const std::vector<unsigned char> exr = codec().encode("x.exr", image, Depth::kFloat, {});
  const auto path = dir / "x.exr";
  FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_TRUE(f);
  std::fwrite(exr.data(), 1, exr.size(), f);
  std::fclose(f);
  const Raster two = codec().read(path, 2);
  EXPECT_EQ(two.channel_count(), 2u);
  EXPECT_EQ(two.file_channels, 3);
  EXPECT_TRUE(two.floating);
  EXPECT_FLOAT_EQ(two.pixels[0], 0.25f);
  EXPECT_FLOAT_EQ(two.pixels[1], 0.5f);
  EXPECT_THROW(codec().read(dir / "missing.exr", -1), std::runtime_error);
  Raster bad = image;
  bad.pixels.pop_back();
  EXPECT_THROW(codec().encode("x.png", bad, Depth::kUInt8, {}), std::runtime_error);
}

TEST(ImageIo, ResizeKeepsAConstantAndTextDrawsPixels) {
  const Raster small = codec().resize(constant(8, 4, 0.2f, 0.4f, 0.6f), 4, 2);
  ASSERT_EQ(small.pixels.size(), 4u * 2u * 3u);
  for (std::size_t i = 0; i < small.pixels.size(); i += 3) {
    EXPECT_NEAR(small.pixels[i], 0.2f, 1e-5);
    EXPECT_NEAR(small.pixels[i + 2], 0.6f, 1e-5);
  }
  Raster canvas = constant(80, 30, 0.0f, 0.0f, 0.0f);
  const float white[3] = {1.0f, 1.0f, 1.0f};
  ASSERT_TRUE(codec().draw_text(canvas, 4, 22, "frame 12", 16, "DejaVuSans", white))
      << "scripts/install-deps installs fonts-dejavu-core";
  EXPECT_GT(*std::max_element(canvas.pixels.begin(), canvas.pixels.end()), 0.5f);
}

TEST(ImageIo, MipMappedTextureIsLookedUpThroughTheCache) {
  test_support::TempDir dir;
  const auto file = dir / "t.exr";
  codec().write_texture(constant(16, 16, 0.25f, 0.5f, 1.0f), file, "");
  auto cache = codec().texture_cache(64.0f);
  std::string error;
  void* handle = cache->open(file, error);
  ASSERT_TRUE(handle) << error;
  float rgb[3];
  cache->lookup(handle, Wrap::kRepeat, Wrap::kClamp, 0.3f, 0.7f, 0.01f, 0.0f, 0.0f, 0.01f, rgb);
  EXPECT_NEAR(rgb[0], 0.25f, 1e-3);
  EXPECT_NEAR(rgb[1], 0.5f, 1e-3);
  EXPECT_NEAR(rgb[2], 1.0f, 1e-3);
  EXPECT_FALSE(cache->open(dir / "none.exr", error));
  EXPECT_FALSE(error.empty());
}

// The texture cache writes through a temporary without the .exr extension
// (core/atomic_file.h): the format is given, not guessed from the name.
TEST(ImageIo, ATextureIsWrittenAsEXRWhateverTheFilesName) {
  test_support::TempDir dir;
  const auto file = dir / ".t.exr.tmp.Ab12Cd";
  codec().write_texture(constant(16, 16, 0.25f, 0.5f, 1.0f), file, "");
  auto cache = codec().texture_cache(64.0f);
  std::string error;
  void* handle = cache->open(file, error);
  ASSERT_TRUE(handle) << error;
  float rgb[3];
  cache->lookup(handle, Wrap::kRepeat, Wrap::kClamp, 0.3f, 0.7f, 0.01f, 0.0f, 0.0f, 0.01f, rgb);
  EXPECT_NEAR(rgb[1], 0.5f, 1e-3);
  std::ifstream in(file, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic, 4), std::string("\x76\x2f\x31\x01", 4)) << "an OpenEXR file";
}

}  // namespace
}  // namespace liondance::image_io
