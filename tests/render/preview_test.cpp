// Preview images: scene-linear pixels through the display/view transform into 8-bit files that
// OpenImageIO reads back with the expected code values.

#include "render/preview.h"
#include "tests/render/temp_dir.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace liondance::render {
namespace {

namespace fs = std::filesystem;

const fs::path kConfig = fs::path(LIONDANCE_SOURCE_DIR) / "render" / "ocio" / "config.ocio";

std::vector<unsigned char> read_rgb8(const fs::path& file, int& width, int& height) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) {
    ADD_FAILURE() << OIIO::geterror();
    return {};
  }
  width = in->spec().width;
  height = in->spec().height;
  EXPECT_EQ(in->spec().nchannels, 3);
  std::vector<unsigned char> pixels(size_t(width * height * 3));
  EXPECT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, pixels.data()));
  return pixels;
}

TEST(Preview, DefaultsToSrgbAcesSdrVideo) {
  ColourConfig config = ColourConfig::load(kConfig);
  PreviewView v = resolve_preview_view(config);
  EXPECT_EQ(v.display, "sRGB");
  EXPECT_EQ(v.view, "ACES 1.0 - SDR Video");
}

TEST(Preview, GreyCardCodeValuesThroughEachView) {
  ColourConfig config = ColourConfig::load(kConfig);
  TempDir dir;
  // 4 x 2 RGBA of ACEScg 0.18 grey; alpha is dropped
  std::vector<float> pixels;
  for (int i = 0; i < 8; ++i)
    pixels.insert(pixels.end(), {0.18f, 0.18f, 0.18f, 0.5f});
  struct Case {
    std::string view;
    int code;  // round(255 * display value)
  } cases[] = {{"ACES 1.0 - SDR Video", int(std::lround(255 * 0.35595))},
               {"Un-tone-mapped", int(std::lround(255 * 0.46136))}};
  for (const Case& c : cases) {
    fs::path file = dir.path / "grey.png";
    write_preview(file, 4, 2, 4, pixels.data(), config, "ACEScg", {"sRGB", c.view});
    int width = 0, height = 0;
    std::vector<unsigned char> rgb = read_rgb8(file, width, height);
    EXPECT_EQ(width, 4);
    EXPECT_EQ(height, 2);
    for (unsigned char v : rgb)
      EXPECT_EQ(int(v), c.code) << c.view;
  }
  // Only the preview is left: the temporary was renamed
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()), 1);
}

TEST(Preview, WritesJpegByExtension) {
  ColourConfig config = ColourConfig::load(kConfig);
  TempDir dir;
  std::vector<float> pixels(16 * 16 * 3, 1.0f);
  write_preview(dir.path / "white.jpg", 16, 16, 3, pixels.data(), config, "ACEScg");
  auto in = OIIO::ImageInput::open((dir.path / "white.jpg").string());
  ASSERT_TRUE(in);
  EXPECT_STREQ(in->format_name(), "jpeg");
}

TEST(Preview, UnknownExtensionOrViewIsBadInput) {
  ColourConfig config = ColourConfig::load(kConfig);
  TempDir dir;
  std::vector<float> pixels(4 * 3, 0.5f);
  EXPECT_THROW(write_preview(dir.path / "x.nosuchformat", 2, 2, 3, pixels.data(), config, "ACEScg"),
               std::invalid_argument);
  EXPECT_THROW(write_preview(dir.path / "x.png", 2, 2, 3, pixels.data(), config, "ACEScg",
                             {"sRGB", "No Such View"}),
               std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir.path / "x.png"));
}

}  // namespace
}  // namespace liondance::render
