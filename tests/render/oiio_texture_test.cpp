// OpenImageIO textures: colour textures arrive in the working space (sRGB-encoded 8-bit ->
// ACEScg), data textures unchanged, filtering by footprint, wrapping, and missing files.

#include "render/oiio_texture.h"
#include "tests/render/temp_dir.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

namespace liondance::render {
namespace {

namespace fs = std::filesystem;

const fs::path kConfig = fs::path(LIONDANCE_SOURCE_DIR) / "render" / "ocio" / "config.ocio";

// Writes an 8-bit RGB PNG whose pixel (x, y) is colour(x, y).
template <class F>
void write_png(const fs::path& file, int width, int height, F colour) {
  std::vector<unsigned char> pixels;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::array<unsigned char, 3> c = colour(x, y);
      for (unsigned char v : c)
        pixels.push_back(v);
    }
  auto out = OIIO::ImageOutput::create(file.string());
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->open(file.string(), OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::UINT8)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
  ASSERT_TRUE(out->close());
}

TextureOptions colour_options() {
  return {};
}
TextureOptions data_options() {
  TextureOptions o;
  o.role = TextureRole::kData;
  return o;
}

TextureLookup point(float u, float v) {
  return {{u, v}, {0, 0}, {0, 0}};
}

TEST(OiioTexture, ColourTexturesAreConvertedIntoTheWorkingSpace) {
  TempDir dir;
  OiioTextures textures(ColourConfig::load(kConfig), dir.path / "cache");
  // Left half sRGB red (255, 0, 0), right half sRGB grey 128
  write_png(dir.path / "rg.png", 8, 8, [](int x, int) {
    return x < 4 ? std::array<unsigned char, 3>{255, 0, 0}
                 : std::array<unsigned char, 3>{128, 128, 128};
  });
  auto colour = textures.load_file(dir.path / "rg.png", colour_options());
  // Rec.709 red in ACEScg is the first column of the Rec.709 -> AP1 (Bradford) matrix
  RGB red = colour->colour(point(0.25f, 0.5f));
  EXPECT_NEAR(red.r, 0.6131f, 2e-3f);
  EXPECT_NEAR(red.g, 0.0702f, 1e-3f);
  EXPECT_NEAR(red.b, 0.0206f, 1e-3f);
  // Grey stays grey, decoded by the sRGB curve: ((128/255 + 0.055) / 1.055)^2.4 = 0.21586
  RGB grey = colour->colour(point(0.75f, 0.5f));
  for (float c : {grey.r, grey.g, grey.b})
    EXPECT_NEAR(c, 0.21586f, 5e-4f);

  // The same file as data is not converted
  auto data = textures.load_file(dir.path / "rg.png", data_options());
  RGB raw = data->colour(point(0.75f, 0.5f));
  EXPECT_NEAR(raw.g, 128.0f / 255.0f, 5e-4f);
  EXPECT_NEAR(data->colour(point(0.25f, 0.5f)).r, 1.0f, 1e-3f);
}

TEST(OiioTexture, FootprintSelectsMipLevels) {
  TempDir dir;
  OiioTextures textures(ColourConfig::load(kConfig), dir.path / "cache");
  write_png(dir.path / "checker.png", 64, 64, [](int x, int y) {
    unsigned char v = ((x + y) % 2) ? 255 : 0;
    return std::array<unsigned char, 3>{v, v, v};
  });
  auto checker = textures.load_file(dir.path / "checker.png", data_options());
  // A point sample at a texel centre sees that texel
  float black = checker->colour(point(0.5f / 64, 0.5f / 64)).r;
  float white = checker->colour(point(1.5f / 64, 0.5f / 64)).r;
  EXPECT_NEAR(black, 0.0f, 1e-3f);
  EXPECT_NEAR(white, 1.0f, 1e-3f);
  // A footprint as wide as the texture averages it
  TextureLookup wide{{0.5f, 0.5f}, {0.5f, 0}, {0, 0.5f}};
  EXPECT_NEAR(checker->colour(wide).r, 0.5f, 0.02f);
}

TEST(OiioTexture, WrapModes) {
  TempDir dir;
  OiioTextures textures(ColourConfig::load(kConfig), dir.path / "cache");
  write_png(dir.path / "ramp.png", 4, 1, [](int x, int) {
    unsigned char v = static_cast<unsigned char>(x * 80);
    return std::array<unsigned char, 3>{v, v, v};
  });
  auto repeat = textures.load_file(dir.path / "ramp.png", data_options());
  EXPECT_NEAR(repeat->colour(point(1.125f, 0.5f)).r, repeat->colour(point(0.125f, 0.5f)).r, 1e-4f);
  TextureOptions clamp = data_options();
  clamp.wrap_s = clamp.wrap_t = TextureWrap::kClamp;
  auto clamped = textures.load_file(dir.path / "ramp.png", clamp);
  EXPECT_NEAR(clamped->colour(point(1.5f, 0.5f)).r, 240.0f / 255.0f, 1e-3f);
}

TEST(OiioTexture, MemoryImagesAndConcurrentLookups) {
  TempDir dir;
  OiioTextures textures(ColourConfig::load(kConfig), dir.path / "cache");
  write_png(dir.path / "g.png", 16, 16, [](int x, int y) {
    return std::array<unsigned char, 3>{static_cast<unsigned char>(x * 16),
                                        static_cast<unsigned char>(y * 16), 7};
  });
  std::ifstream in(dir.path / "g.png", std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  auto from_memory = textures.load_memory("scene.glb#image0.png", bytes, colour_options());
  auto from_file = textures.load_file(dir.path / "g.png", colour_options());
  std::vector<RGB> expected;
  for (int i = 0; i < 64; ++i)
    expected.push_back(from_file->colour(point(float(i % 8) / 8, float(i / 8) / 8)));
  // Four threads look up the same points and see the same values
  std::vector<int> mismatches(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int round = 0; round < 50; ++round)
        for (int i = 0; i < 64; ++i) {
          RGB c = from_memory->colour(point(float(i % 8) / 8, float(i / 8) / 8));
          if (c.r != expected[size_t(i)].r || c.g != expected[size_t(i)].g) ++mismatches[size_t(t)];
        }
    });
  for (auto& th : threads)
    th.join();
  for (int m : mismatches)
    EXPECT_EQ(m, 0);
}

TEST(OiioTexture, MissingAndCorruptFilesNameTheFile) {
  TempDir dir;
  OiioTextures textures(ColourConfig::load(kConfig), dir.path / "cache");
  fs::path missing = dir.path / "nowhere.png";
  try {
    textures.load_file(missing, colour_options());
    ADD_FAILURE() << "a missing texture must throw";
  } catch (const TextureError& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  fs::path corrupt = dir.path / "corrupt.png";
  std::ofstream(corrupt) << "not a png";
  try {
    textures.load_file(corrupt, colour_options());
    ADD_FAILURE() << "a corrupt texture must throw";
  } catch (const TextureError& e) {
    EXPECT_NE(std::string(e.what()).find(corrupt.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace liondance::render
