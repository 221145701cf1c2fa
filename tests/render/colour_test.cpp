// The project's OCIO config and ColourConfig: the published check values of the ACES CG
// config, chromaticities derived from the config, and how a config is chosen.

#include "render/colour.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace liondance::render {
namespace {

const std::filesystem::path kConfig =
    std::filesystem::path(LIONDANCE_SOURCE_DIR) / "render" / "ocio" / "config.ocio";

ColourConfig project_config() {
  return ColourConfig::load(kConfig);
}

TEST(ColourConfig, WorkingSpaceIsTheSceneLinearRole) {
  ColourConfig config = project_config();
  EXPECT_EQ(config.working_space(), "ACEScg");
  EXPECT_EQ(config.role("aces_interchange"), "ACES2065-1");
  EXPECT_EQ(config.role("texture_paint"), "sRGB - Texture");
  EXPECT_EQ(config.role("data"), "Raw");
  EXPECT_EQ(config.role("no_such_role"), "");
  EXPECT_TRUE(config.is_data("Raw"));
  EXPECT_FALSE(config.is_data("ACEScg"));
  EXPECT_EQ(config.colour_space("lin_rec709"), "Linear Rec.709 (sRGB)");
}

TEST(ColourConfig, DisplaysAndViews) {
  ColourConfig config = project_config();
  EXPECT_EQ(config.displays(), std::vector<std::string>{"sRGB"});
  EXPECT_EQ(config.views("sRGB"),
            (std::vector<std::string>{"ACES 1.0 - SDR Video", "Un-tone-mapped", "Raw"}));
  EXPECT_TRUE(config.views("No Such Display").empty());
  EXPECT_EQ(config.default_display(), "sRGB");
  EXPECT_EQ(config.default_view("sRGB"), "ACES 1.0 - SDR Video");
}

TEST(ColourConfig, GreyThroughUnToneMappedIsTheSrgbEncoding) {
  float grey[3] = {0.18f, 0.18f, 0.18f};
  project_config().apply_display_view(grey, 1, 3, "ACEScg", "sRGB", "Un-tone-mapped");
  for (float v : grey)
    EXPECT_NEAR(v, 0.46136f, 2e-5f);
}

TEST(ColourConfig, GreyThroughAcesSdrVideo) {
  float grey[4] = {0.18f, 0.18f, 0.18f, 0.5f};
  project_config().apply_display_view(grey, 1, 4, "ACEScg", "sRGB", "ACES 1.0 - SDR Video");
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(grey[c], 0.35595f, 2e-5f);
  EXPECT_EQ(grey[3], 0.5f);  // alpha untouched
}

TEST(ColourConfig, AcesCgRedInLinearRec709) {
  std::array<float, 3> red =
      project_config().convert({1.0f, 0.0f, 0.0f}, "ACEScg", "Linear Rec.709 (sRGB)");
  EXPECT_NEAR(red[0], 1.70505f, 2e-5f);
  EXPECT_NEAR(red[1], -0.13026f, 2e-5f);
  EXPECT_NEAR(red[2], -0.02400f, 2e-5f);
}

TEST(ColourConfig, BufferConversionRoundTrips) {
  ColourConfig config = project_config();
  float pixels[2][3] = {{0.5f, 0.25f, 0.125f}, {0.01f, 2.0f, 0.3f}};
  config.convert(&pixels[0][0], 2, 3, "sRGB - Texture", "ACEScg");
  EXPECT_GT(std::abs(pixels[0][0] - 0.5f), 0.1f);  // it did convert
  config.convert(&pixels[0][0], 2, 3, "ACEScg", "sRGB - Texture");
  EXPECT_NEAR(pixels[0][0], 0.5f, 1e-4f);
  EXPECT_NEAR(pixels[0][1], 0.25f, 1e-4f);
  EXPECT_NEAR(pixels[1][1], 2.0f, 1e-3f);
  EXPECT_NEAR(pixels[1][2], 0.3f, 1e-4f);
}

void expect_xy(const std::array<float, 2>& got, float x, float y, const char* what) {
  EXPECT_NEAR(got[0], x, 1e-4f) << what;
  EXPECT_NEAR(got[1], y, 1e-4f) << what;
}

TEST(ColourConfig, ChromaticitiesAreDerivedFromTheConfig) {
  ColourConfig config = project_config();
  Chromaticities cg = config.chromaticities("ACEScg");
  expect_xy(cg.red, 0.713f, 0.293f, "ACEScg red");
  expect_xy(cg.green, 0.165f, 0.830f, "ACEScg green");
  expect_xy(cg.blue, 0.128f, 0.044f, "ACEScg blue");
  expect_xy(cg.white, 0.32168f, 0.33767f, "ACEScg white");

  // Rec.709 is Bradford-adapted to ACES white in the config; it still reads as Rec.709 + D65
  for (const char* name : {"Linear Rec.709 (sRGB)", "sRGB - Texture"}) {
    Chromaticities rec709 = config.chromaticities(name);
    expect_xy(rec709.red, 0.64f, 0.33f, name);
    expect_xy(rec709.green, 0.30f, 0.60f, name);
    expect_xy(rec709.blue, 0.15f, 0.06f, name);
    expect_xy(rec709.white, 0.3127f, 0.3290f, name);
  }
  EXPECT_THROW(config.chromaticities("Raw"), std::invalid_argument);
  EXPECT_THROW(config.chromaticities("no such space"), std::invalid_argument);
}

TEST(ColourConfig, UnknownGamutsComeStraightFromTheConfig) {
  // A hand-made config whose working space is not a published gamut: the derived values must
  // be the matrix's own primaries (AP0 scaled per channel keeps AP0's primaries, moves white).
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "liondance_colour_test";
  std::filesystem::create_directories(dir);
  std::filesystem::path file = dir / "scaled.ocio";
  std::ofstream(file) << R"(ocio_profile_version: 2.1
roles:
  aces_interchange: ACES2065-1
  scene_linear: scaled
  default: ACES2065-1
displays:
  d:
    - !<View> {name: Raw, colorspace: ACES2065-1}
colorspaces:
  - !<ColorSpace>
    name: ACES2065-1
  - !<ColorSpace>
    name: scaled
    to_scene_reference: !<MatrixTransform> {matrix: [2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}
)";
  ColourConfig config = ColourConfig::load(file);
  EXPECT_EQ(config.working_space(), "scaled");
  Chromaticities c = config.chromaticities("scaled");
  expect_xy(c.red, 0.7347f, 0.2653f, "AP0 red");
  expect_xy(c.green, 0.0f, 1.0f, "AP0 green");
  // White = 2 R + G + B in AP0: redder than ACES white
  EXPECT_GT(c.white[0], 0.36f);
  std::filesystem::remove_all(dir);
}

TEST(ColourConfig, ConfigsWithoutInterchangeRolesUseWellKnownNames) {
  // Blender-like: scene_linear = "Linear" (Rec.709), no aces_interchange / XYZ role
  std::filesystem::path file = std::filesystem::temp_directory_path() / "liondance_v1.ocio";
  std::ofstream(file) << R"(ocio_profile_version: 2.1
roles:
  scene_linear: Linear
  default: Linear
  data: Non-Color
displays:
  sRGB:
    - !<View> {name: Standard, colorspace: sRGB}
colorspaces:
  - !<ColorSpace>
    name: Linear
  - !<ColorSpace>
    name: Non-Color
    isdata: true
  - !<ColorSpace>
    name: Odd
  - !<ColorSpace>
    name: sRGB
    from_scene_reference: !<ExponentWithLinearTransform> {gamma: 2.4, offset: 0.055, direction: inverse}
)";
  ColourConfig config = ColourConfig::load(file);
  EXPECT_EQ(config.working_space(), "Linear");
  Chromaticities c = config.chromaticities("Linear");
  expect_xy(c.red, 0.64f, 0.33f, "Linear red");
  expect_xy(c.white, 0.3127f, 0.3290f, "Linear white");
  EXPECT_EQ(config.linear_rec709(), "Linear");
  EXPECT_THROW(config.chromaticities("Odd"), std::invalid_argument);
  std::filesystem::remove(file);
}

TEST(ColourConfig, LoadChoosesPathThenEnvironmentThenDefault) {
  const char* old = std::getenv("OCIO");
  std::string saved = old ? old : "";
  ::unsetenv("OCIO");
  EXPECT_FALSE(ColourConfig::default_config_path().empty());
  EXPECT_EQ(ColourConfig::load().source(), ColourConfig::default_config_path().string());

  ::setenv("OCIO", "/nonexistent/env-config.ocio", 1);
  try {
    ColourConfig::load();
    ADD_FAILURE() << "a missing $OCIO config must throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/env-config.ocio"), std::string::npos);
  }
  // An explicit path wins over the environment
  EXPECT_EQ(ColourConfig::load(kConfig).source(), kConfig.string());
  if (old)
    ::setenv("OCIO", saved.c_str(), 1);
  else
    ::unsetenv("OCIO");
}

TEST(ColourConfig, CorruptConfigIsABadInputNamingTheFile) {
  std::filesystem::path file = std::filesystem::temp_directory_path() / "liondance_bad.ocio";
  std::ofstream(file) << "ocio_profile_version: 2.1\nroles: [this is not a map\n";
  try {
    ColourConfig::load(file);
    ADD_FAILURE() << "a corrupt config must throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace liondance::render
