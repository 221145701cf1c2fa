// HDR lat-long environment maps: read through OpenImageIO, converted into the working space,
// and what a camera ray that escapes sees.

#include "render/environment_map.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/limits.h"
#include "render/renderer.h"
#include "tests/render/temp_dir.h"

namespace liondance::render {
namespace {

namespace fs = std::filesystem;

const fs::path kConfig = fs::path(LIONDANCE_SOURCE_DIR) / "render" / "ocio" / "config.ocio";

// A width x height float EXR filled with one RGB value, tagged with `space` when not empty.
fs::path write_map(const fs::path& file, int width, int height, std::array<float, 3> rgb,
                   const std::string& space = "") {
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::FLOAT);
  if (!space.empty()) spec.attribute("oiio:ColorSpace", space);
  std::vector<float> pixels;
  for (int i = 0; i < width * height; ++i)
    pixels.insert(pixels.end(), rgb.begin(), rgb.end());
  auto out = OIIO::ImageOutput::create(file.string());
  EXPECT_TRUE(out && out->open(file.string(), spec));
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
  out->close();
  return file;
}

RenderSettings testing_settings() {
  RenderSettings settings;
  settings.width = 8;
  settings.height = 4;
  settings.spp = 4;
  settings.threads = 1;
  return settings;
}

TEST(EnvironmentMap, UntaggedMapsAreLinearRec709ConvertedIntoACEScg) {
  TempDir dir;
  const ColourConfig colour = ColourConfig::load(kConfig);
  const Environment env =
      load_environment_map(write_map(dir.path / "red.exr", 16, 8, {1, 0, 0}), colour);
  ASSERT_EQ(env.type, Environment::Type::kImage);
  ASSERT_EQ(env.image_width, 16);
  ASSERT_EQ(env.image_height, 8);
  ASSERT_EQ(env.image_rgb.size(), 16u * 8u * 3u);
  // Rec.709 red in ACEScg (Bradford D65 -> ACES white).
  EXPECT_NEAR(env.image_rgb[0], 0.6131, 1e-3);
  EXPECT_NEAR(env.image_rgb[1], 0.0702, 1e-3);
  EXPECT_NEAR(env.image_rgb[2], 0.0206, 1e-3);
}

TEST(EnvironmentMap, AnExplicitSpaceWinsAndTheWorkingSpaceIsLeftAlone) {
  TempDir dir;
  const ColourConfig colour = ColourConfig::load(kConfig);
  EnvironmentMapOptions options;
  options.colour_space = colour.working_space();
  options.intensity = 2.5f;
  const Environment env = load_environment_map(
      write_map(dir.path / "grey.exr", 8, 4, {0.25f, 0.5f, 0.75f}), colour, options);
  EXPECT_FLOAT_EQ(env.image_rgb[0], 0.25f);
  EXPECT_FLOAT_EQ(env.image_rgb[1], 0.5f);
  EXPECT_FLOAT_EQ(env.image_rgb[2], 0.75f);
  EXPECT_FLOAT_EQ(env.intensity, 2.5f);
}

TEST(EnvironmentMap, EscapingCameraRaysSeeTheMapTimesItsIntensity) {
  TempDir dir;
  const ColourConfig colour = ColourConfig::load(kConfig);
  EnvironmentMapOptions options;
  options.colour_space = colour.working_space();
  options.intensity = 2.0f;
  Scene scene;
  scene.environment = load_environment_map(
      write_map(dir.path / "sky.exr", 32, 16, {0.2f, 0.3f, 0.4f}), colour, options);
  RenderSettings settings;
  settings.width = 8;
  settings.height = 8;
  settings.spp = 2;
  settings.threads = 1;
  const RenderResult result = render(scene, settings);
  const FilmLayer& beauty = result.film.layer("beauty");
  for (int i = 0; i < 64; ++i) {
    EXPECT_NEAR(beauty.pixels[size_t(i) * 4 + 0], 0.4f, 1e-5f);
    EXPECT_NEAR(beauty.pixels[size_t(i) * 4 + 1], 0.6f, 1e-5f);
    EXPECT_NEAR(beauty.pixels[size_t(i) * 4 + 2], 0.8f, 1e-5f);
  }
}

TEST(EnvironmentMap, BadFilesNameTheFile) {
  TempDir dir;
  const ColourConfig colour = ColourConfig::load(kConfig);
  try {
    load_environment_map(dir.path / "missing.exr", colour);
    FAIL() << "a missing map must throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("missing.exr"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_environment_map(write_map(dir.path / "tall.exr", 4, 8, {1, 1, 1}), colour),
               std::invalid_argument);
  EXPECT_THROW(load_environment_map(write_map(dir.path / "nan.exr", 8, 4, {NAN, 0, 0}), colour),
               std::invalid_argument);
  EnvironmentMapOptions options;
  options.colour_space = "No Such Space";
  EXPECT_THROW(
      load_environment_map(write_map(dir.path / "ok.exr", 8, 4, {1, 1, 1}), colour, options),
      std::invalid_argument);
}

TEST(EnvironmentMap, NegativeAndHugeChannelsAreClampedWithWarningsNamingTheFile) {
  TempDir dir;
  const ColourConfig colour = ColourConfig::load(kConfig);
  EnvironmentMapOptions options;
  options.colour_space = colour.working_space();
  std::vector<std::string> warnings;
  const fs::path file = write_map(dir.path / "wild.exr", 8, 4, {-0.5f, 1e30f, 0.25f});
  const Environment env = load_environment_map(file, colour, options, &warnings);
  for (std::size_t i = 0; i < env.image_rgb.size(); i += 3) {
    ASSERT_EQ(env.image_rgb[i], 0.0f);
    ASSERT_EQ(env.image_rgb[i + 1], kMaxRadiance);
    ASSERT_EQ(env.image_rgb[i + 2], 0.25f);
  }
  ASSERT_EQ(warnings.size(), 2u);
  for (const std::string& w : warnings) {
    EXPECT_NE(w.find(file.string()), std::string::npos) << w;
    EXPECT_NE(w.find("32 channel values"), std::string::npos) << w;
  }
  // Such a sky renders finite pixels (1e30 used to give Inf variance, and Inf in half floats)
  Scene scene;
  scene.environment = env;
  const RenderResult result = render(scene, testing_settings());
  for (const char* layer : {"beauty", "variance"})
    for (float v : result.film.layer(layer).pixels)
      ASSERT_TRUE(std::isfinite(v)) << layer;
}

TEST(EnvironmentMap, RotationsAreTurnedModulo360AndNonFiniteOnesRefused) {
  TempDir dir;
  const ColourConfig colour = ColourConfig::load(kConfig);
  const fs::path file = write_map(dir.path / "sky.exr", 8, 4, {1, 1, 1});
  EnvironmentMapOptions options;
  options.rotation_degrees = 1e300;  // a float would make it Inf, and the rotation NaN
  const Environment huge = load_environment_map(file, colour, options);
  options.rotation_degrees = std::fmod(1e300, 360.0);
  const Environment reduced = load_environment_map(file, colour, options);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      ASSERT_TRUE(std::isfinite(huge.rotation.m[r][c]));
      EXPECT_EQ(huge.rotation.m[r][c], reduced.rotation.m[r][c]);
    }
  for (double bad : {double(INFINITY), -double(INFINITY), double(NAN)}) {
    options.rotation_degrees = bad;
    try {
      load_environment_map(file, colour, options);
      ADD_FAILURE() << "rotation " << bad << " must throw";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("rotation"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace liondance::render
