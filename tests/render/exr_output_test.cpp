// EXR output read back through an independent reader (OpenImageIO's ImageInput) and through
// read_exr: channel names and types, compression per part, chromaticities, colour-space name,
// camera matrices and the other header attributes, and the atomic write.

#include "render/exr_output.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace liondance::render {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "exr_output_test_XXXXXX").string();
    if (!mkdtemp(pattern.data())) ADD_FAILURE() << "mkdtemp failed";
    path_ = pattern;
  }
  ~TempDir() { fs::remove_all(path_); }
  fs::path operator/(const std::string& name) const { return path_ / name; }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path_))
      names.push_back(e.path().filename().string());
    return names;
  }

 private:
  fs::path path_;
};

constexpr int kWidth = 8, kHeight = 4;

// A frame's worth of distinct values per channel, so a swapped channel shows.
struct Frame {
  std::vector<float> beauty, albedo, normal, depth, samples;
  Frame() {
    for (int i = 0; i < kWidth * kHeight; ++i) {
      float v = float(i) / 8.0f;
      beauty.insert(beauty.end(), {v, v + 0.25f, v + 0.5f, 1.0f});
      albedo.insert(albedo.end(), {0.25f, 0.5f, 0.75f});
      normal.insert(normal.end(), {0.0f, 1.0f, -0.5f});
      depth.push_back(10.0f + float(i));
      samples.push_back(4.0f);
    }
  }
  std::vector<ImageLayer> layers() const {
    return {
        {"", {"R", "G", "B", "A"}, PixelType::kFloat, beauty.data(), true},
        {"albedo", {"R", "G", "B"}, PixelType::kHalf, albedo.data(), true},
        {"N", {"X", "Y", "Z"}, PixelType::kHalf, normal.data(), false},
        {"Z", {"Z"}, PixelType::kFloat, depth.data(), false},
        {"samples", {"Y"}, PixelType::kFloat, samples.data(), false},
    };
  }
};

ExrMetadata metadata() {
  ExrMetadata m;
  m.chromaticities = {{0.713f, 0.293f}, {0.165f, 0.830f}, {0.128f, 0.044f}, {0.32168f, 0.33767f}};
  m.colour_space = "ACEScg";
  m.camera = exr_camera({0, 0, 5}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}, float(M_PI / 2), 2.0f);
  m.samples_per_pixel = 4;
  m.render_seconds = 1.5;
  m.frame = 12;
  m.strings = {{"liondance:sceneHash", "abc123"}};
  return m;
}

std::array<float, 2> to_ndc(const Matrix44& m, std::array<float, 3> p) {
  float out[4];
  for (int j = 0; j < 4; ++j)
    out[j] = p[0] * m[0][j] + p[1] * m[1][j] + p[2] * m[2][j] + m[3][j];
  return {out[0] / out[3], out[1] / out[3]};
}

TEST(ExrCamera, MapsKnownWorldPointsToCameraAndNdc) {
  // Camera at z = 5 looking down -z, 90 degree vertical field of view, twice as wide as high
  ExrCamera c = exr_camera({0, 0, 5}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}, float(M_PI / 2), 2.0f);
  // Camera space is left-handed with +z forward: the point (1, 2, 0) is 5 in front
  const Matrix44& w = c.world_to_camera;
  std::array<float, 3> p{1, 2, 0};
  for (int j = 0; j < 3; ++j) {
    float v = p[0] * w[0][j] + p[1] * w[1][j] + p[2] * w[2][j] + w[3][j];
    EXPECT_NEAR(v, (std::array<float, 3>{1, 2, 5})[j], 1e-6f);
  }
  auto centre = to_ndc(c.world_to_ndc, {0, 0, 0});
  EXPECT_NEAR(centre[0], 0.5f, 1e-6f);
  EXPECT_NEAR(centre[1], 0.5f, 1e-6f);
  auto top_right = to_ndc(c.world_to_ndc, {10, 5, 0});  // half-width 5 * tan 45 * 2
  EXPECT_NEAR(top_right[0], 1.0f, 1e-6f);
  EXPECT_NEAR(top_right[1], 0.0f, 1e-6f);
  auto lower_left = to_ndc(c.world_to_ndc, {-5, -2.5f, 0});
  EXPECT_NEAR(lower_left[0], 0.25f, 1e-6f);
  EXPECT_NEAR(lower_left[1], 0.75f, 1e-6f);
}

TEST(ExrOutput, SinglePartReadBackByOpenImageIO) {
  TempDir dir;
  Frame frame;
  auto layers = frame.layers();
  fs::path file = dir / "frame.exr";
  write_exr(file, kWidth, kHeight, layers, metadata(), Compression::kPiz);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"frame.exr"});  // no temporary left

  auto in = OIIO::ImageInput::open(file.string());
  ASSERT_TRUE(in) << OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.width, kWidth);
  EXPECT_EQ(spec.height, kHeight);
  EXPECT_EQ(spec.get_string_attribute("compression"), "piz");
  // OpenEXR sorts channels by name; OpenImageIO puts R, G, B, A first
  std::vector<std::string> expected{"R",   "G", "B",        "A",        "N.X",      "N.Y",
                                    "N.Z", "Z", "albedo.B", "albedo.G", "albedo.R", "samples.Y"};
  std::vector<std::string> names(spec.channelnames.begin(), spec.channelnames.end());
  std::sort(names.begin(), names.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(names, expected);
  for (int c = 0; c < spec.nchannels; ++c) {
    const std::string& name = spec.channelnames[size_t(c)];
    bool half = name.starts_with("albedo.") || name.starts_with("N.");
    EXPECT_EQ(spec.channelformat(c), half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT) << name;
  }

  // Chromaticities: 8 floats, red green blue white
  const OIIO::ParamValue* chroma = spec.find_attribute("chromaticities");
  ASSERT_TRUE(chroma);
  ASSERT_EQ(chroma->type(), OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8));
  const float* xy = static_cast<const float*>(chroma->data());
  const float want[8] = {0.713f, 0.293f, 0.165f, 0.830f, 0.128f, 0.044f, 0.32168f, 0.33767f};
  for (int i = 0; i < 8; ++i)
    EXPECT_FLOAT_EQ(xy[i], want[i]);

  EXPECT_EQ(spec.get_string_attribute("colorSpace"), "ACEScg");
  EXPECT_EQ(spec.get_int_attribute("liondance:samplesPerPixel"), 4);
  EXPECT_EQ(spec.get_int_attribute("liondance:frame"), 12);
  EXPECT_FLOAT_EQ(spec.get_float_attribute("liondance:renderSeconds"), 1.5f);
  EXPECT_EQ(spec.get_string_attribute("liondance:sceneHash"), "abc123");
  EXPECT_TRUE(std::string(spec.get_string_attribute("software")).starts_with("liondance "));

  // The camera matrices, read by OpenImageIO, map a world point to the expected NDC
  const OIIO::ParamValue* ndc = spec.find_attribute("worldtoNDC");
  if (!ndc) ndc = spec.find_attribute("worldToNDC");
  ASSERT_TRUE(ndc);
  ASSERT_EQ(ndc->type(), OIIO::TypeMatrix44);
  Matrix44 m{};
  std::memcpy(&m, ndc->data(), sizeof(m));
  auto p = to_ndc(m, {-5, -2.5f, 0});
  EXPECT_NEAR(p[0], 0.25f, 1e-6f);
  EXPECT_NEAR(p[1], 0.75f, 1e-6f);
  EXPECT_TRUE(spec.find_attribute("worldtocamera") || spec.find_attribute("worldToCamera"));

  // Pixels: the last pixel of the beauty, the depth and a half normal
  std::vector<float> pixels(size_t(kWidth * kHeight * spec.nchannels));
  ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()));
  int last = kWidth * kHeight - 1;
  int r = spec.channelindex("R"), z = spec.channelindex("Z"), ny = spec.channelindex("N.Z");
  EXPECT_FLOAT_EQ(pixels[size_t(last * spec.nchannels + r)], frame.beauty[size_t(last * 4)]);
  EXPECT_FLOAT_EQ(pixels[size_t(last * spec.nchannels + z)], 10.0f + float(last));
  EXPECT_FLOAT_EQ(pixels[size_t(last * spec.nchannels + ny)], -0.5f);
}

TEST(ExrOutput, DwaaKeepsDataLayersLosslessInTheirOwnPart) {
  TempDir dir;
  Frame frame;
  auto layers = frame.layers();
  fs::path file = dir / "dwaa.exr";
  write_exr(file, kWidth, kHeight, layers, metadata(), Compression::kDwaa);

  auto in = OIIO::ImageInput::open(file.string());
  ASSERT_TRUE(in) << OIIO::geterror();
  EXPECT_EQ(in->spec().get_string_attribute("compression").substr(0, 4), "dwaa");
  EXPECT_EQ(in->spec().nchannels, 7);  // R G B A + albedo.RGB
  ASSERT_TRUE(in->seek_subimage(1, 0));
  EXPECT_EQ(in->spec().get_string_attribute("compression"), "zip");
  EXPECT_EQ(in->spec().nchannels, 5);  // N.XYZ, Z, samples.Y
  EXPECT_EQ(in->spec().get_string_attribute("colorSpace"), "ACEScg");

  ExrImage image = read_exr(file);
  ASSERT_EQ(image.part_compression.size(), 2u);
  EXPECT_EQ(image.part_compression[0], Compression::kDwaa);
  EXPECT_EQ(image.part_compression[1], Compression::kZip);
  const ExrChannel* normal_y = image.channel("N.Y");
  ASSERT_TRUE(normal_y);
  EXPECT_EQ(normal_y->part, 1);
  EXPECT_EQ(normal_y->type, PixelType::kHalf);
  for (float v : normal_y->pixels)
    EXPECT_EQ(v, 1.0f);  // bit exact
}

TEST(ExrOutput, ReadExrReturnsWhatWasWritten) {
  TempDir dir;
  Frame frame;
  auto layers = frame.layers();
  fs::path file = dir / "round.exr";
  write_exr(file, kWidth, kHeight, layers, metadata(), Compression::kZip);
  ExrImage image = read_exr(file);
  EXPECT_EQ(image.width, kWidth);
  EXPECT_EQ(image.height, kHeight);
  ASSERT_TRUE(image.chromaticities);
  EXPECT_FLOAT_EQ(image.chromaticities->white[0], 0.32168f);
  ASSERT_TRUE(image.camera);
  EXPECT_EQ(image.camera->world_to_ndc, metadata().camera->world_to_ndc);
  EXPECT_EQ(image.string_attribute("oiio:ColorSpace"), "ACEScg");
  EXPECT_EQ(image.number_attribute("liondance:frame"), 12.0);
  const ExrChannel* a = image.channel("albedo.B");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->type, PixelType::kHalf);
  EXPECT_EQ(a->pixels[3], 0.75f);
}

TEST(ExrOutput, RejectsDuplicateChannelsAndEmptyLayers) {
  TempDir dir;
  Frame frame;
  std::vector<ImageLayer> twice{{"", {"R"}, PixelType::kFloat, frame.depth.data(), true},
                                {"", {"R"}, PixelType::kFloat, frame.depth.data(), true}};
  EXPECT_THROW(write_exr(dir / "x.exr", kWidth, kHeight, twice, metadata()), std::invalid_argument);
  std::vector<ImageLayer> empty{{"N", {}, PixelType::kFloat, frame.depth.data(), false}};
  EXPECT_THROW(write_exr(dir / "x.exr", kWidth, kHeight, empty, metadata()), std::invalid_argument);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(ExrOutput, FailedWriteNamesTheFileAndLeavesTheOldOne) {
  TempDir dir;
  Frame frame;
  auto layers = frame.layers();
  fs::path missing_dir = dir / "no" / "such" / "frame.exr";
  try {
    write_exr(missing_dir, kWidth, kHeight, layers, metadata());
    ADD_FAILURE() << "writing into a missing directory must throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing_dir.string()), std::string::npos) << e.what();
  }
  // Overwriting replaces the file whole
  fs::path file = dir / "frame.exr";
  std::ofstream(file) << "old";
  write_exr(file, kWidth, kHeight, layers, metadata());
  EXPECT_EQ(read_exr(file).width, kWidth);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"frame.exr"});
}

TEST(ExrOutput, ParsesCompressionNames) {
  EXPECT_EQ(parse_compression("zip"), Compression::kZip);
  EXPECT_EQ(parse_compression("piz"), Compression::kPiz);
  EXPECT_EQ(parse_compression("dwaa"), Compression::kDwaa);
  EXPECT_EQ(parse_compression("none"), Compression::kNone);
  EXPECT_FALSE(parse_compression("rle").has_value());
  EXPECT_STREQ(compression_name(Compression::kPiz), "piz");
}

}  // namespace
}  // namespace liondance::render
