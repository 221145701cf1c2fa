// `liondance render-gltf` end to end: a tiny .glb rendered to an EXR that oiiotool reads; bad
// input (missing file, corrupt glTF, missing texture, unknown required extension, a light too
// bright, a non-finite environment rotation) answered with exit code 2 and a message naming it;
// half floats beyond 65504 clamped and counted; a film larger than memory refused (exit 1).

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "render/exr_output.h"
#include "tests/render/gltf_test_scene.h"

namespace liondance::render {
namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// fork + execvp (no shell), stdout and stderr captured through files in `dir`; with
// `address_space` > 0 the child may map no more than that many bytes (RLIMIT_AS).
Result run(const fs::path& dir, const std::vector<std::string>& args, rlim_t address_space = 0) {
  const fs::path out = dir / ".stdout", err = dir / ".stderr";
  pid_t pid = fork();
  if (pid == 0) {
    if (address_space > 0) {
      const rlimit limit{address_space, address_space};
      setrlimit(RLIMIT_AS, &limit);
    }
    int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(o, 1);
    dup2(e, 2);
    std::vector<char*> argv;
    for (const std::string& a : args)
      argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

class RenderGltfCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "render_gltf_cli_XXXXXX").string();
    ASSERT_TRUE(mkdtemp(pattern.data()));
    dir_ = pattern;
    setenv("LIONDANCE_TEXTURE_CACHE", (dir_ / "cache").c_str(), 1);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Result render(const fs::path& scene, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{LIONDANCE_BINARY,
                                  "render-gltf",
                                  scene.string(),
                                  "-o",
                                  (dir_ / "out.exr").string(),
                                  "--width",
                                  "32",
                                  "--height",
                                  "32",
                                  "--spp",
                                  "4",
                                  "--threads",
                                  "2",
                                  "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(dir_, args);
  }

  fs::path dir_;
};

TEST_F(RenderGltfCli, RendersAnExrThatOiiotoolReads) {
  fs::path scene = dir_ / "quad.glb";
  ASSERT_TRUE(testing::write_glb(testing::quad_scene(dir_ / "white.png"), scene));
  Result r = render(
      scene, {"--half", "--compression", "piz", "--preview", (dir_ / "preview.png").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(dir_ / "out.exr"));
  EXPECT_TRUE(fs::exists(dir_ / "preview.png"));

  Result info = run(dir_, {"oiiotool", "--info", "-v", (dir_ / "out.exr").string()});
  ASSERT_EQ(info.code, 0) << info.err;
  for (const char* needle : {"openexr", "albedo.R", "N.X", "P.X", "samples.Y", "variance.R",
                             "chromaticities", "ACEScg", "piz", "worldToCamera", "worldToNDC"})
    EXPECT_NE(info.out.find(needle), std::string::npos) << needle << " in\n" << info.out;

  // The quad in front of the camera is lit: the centre pixel's beauty is red and bright
  ExrImage image = read_exr(dir_ / "out.exr");
  EXPECT_EQ(image.width, 32);
  EXPECT_EQ(image.height, 32);
  const ExrChannel* red = image.channel("R");
  const ExrChannel* blue = image.channel("B");
  ASSERT_TRUE(red && blue);
  EXPECT_EQ(red->type, PixelType::kHalf);
  EXPECT_EQ(image.channel("Z")->type, PixelType::kFloat);
  size_t centre = 16 * 32 + 16;
  EXPECT_GT(red->pixels[centre], 0.05f);
  EXPECT_GT(red->pixels[centre], 2 * blue->pixels[centre]);
  EXPECT_EQ(image.number_attribute("liondance:samplesPerPixel"), 4.0);
}

TEST_F(RenderGltfCli, BadInputExitsTwoNamingTheFile) {
  auto expect_bad = [&](const fs::path& scene, const std::string& named) {
    Result r = render(scene);
    EXPECT_EQ(r.code, 2) << scene << "\n" << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out.exr"));
  };
  expect_bad(dir_ / "absent.glb", (dir_ / "absent.glb").string());

  fs::path corrupt = dir_ / "corrupt.glb";
  testing::write_text(corrupt, "glTF not really");
  expect_bad(corrupt, corrupt.string());

  nlohmann::json j = testing::gltf_json(testing::quad_scene(dir_ / "white.png"));
  j["images"][0] = {{"uri", "missing.png"}};
  fs::path missing = dir_ / "missing_texture.gltf";
  testing::write_text(missing, j.dump());
  expect_bad(missing, (dir_ / "missing.png").string());

  j = testing::gltf_json(testing::quad_scene(dir_ / "white.png"));
  j["extensionsRequired"] = {"EXT_unknown_thing"};
  fs::path extension = dir_ / "extension.gltf";
  testing::write_text(extension, j.dump());
  expect_bad(extension, extension.string());

  // Bad options are bad input too
  fs::path scene = dir_ / "quad.glb";
  ASSERT_TRUE(testing::write_glb(testing::quad_scene(dir_ / "white.png"), scene));
  EXPECT_EQ(render(scene, {"--compression", "lzma"}).code, 2);
  EXPECT_EQ(render(scene, {"--spp", "0"}).code, 2);
  EXPECT_EQ(render(scene, {"--width", "-3"}).code, 2);
  EXPECT_EQ(render(scene, {"--preview", (dir_ / "preview.nosuchformat").string()}).code, 2);
  Result no_dir = run(dir_, {LIONDANCE_BINARY, "render-gltf", scene.string(), "-o",
                             (dir_ / "absent" / "out.exr").string()});
  EXPECT_EQ(no_dir.code, 2);
  EXPECT_NE(no_dir.err.find((dir_ / "absent" / "out.exr").string()), std::string::npos);
  EXPECT_EQ(render(scene, {"--ocio", (dir_ / "nope.ocio").string()}).code, 2);
}

TEST_F(RenderGltfCli, NonFiniteEnvironmentRotationsAreBadInput) {
  fs::path scene = dir_ / "quad.glb";
  ASSERT_TRUE(testing::write_glb(testing::quad_scene(dir_ / "white.png"), scene));
  const fs::path sky = dir_ / "sky.exr";
  const std::vector<float> pixels(8 * 4 * 3, 0.5f);
  const ImageLayer layer{"", {"R", "G", "B"}, PixelType::kFloat, pixels.data(), true};
  write_exr(sky, 8, 4, std::span<const ImageLayer>(&layer, 1), {});
  // These segfaulted in the environment lookup
  for (const char* angle : {"inf", "nan", "-inf"}) {
    Result r = render(
        scene, {"--environment", sky.string(), std::string("--environment-rotation=") + angle});
    EXPECT_EQ(r.code, 2) << angle << "\n" << r.err;
    EXPECT_NE(r.err.find("--environment-rotation"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out.exr"));
  }
  // A finite angle of any size turns modulo 360
  Result r = render(scene, {"--environment", sky.string(), "--environment-rotation", "1e300"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "out.exr"));
}

// AddressSanitizer reserves terabytes of shadow memory: it cannot start under RLIMIT_AS.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

TEST_F(RenderGltfCli, AFilmLargerThanMemorySaysHowMuchItWouldNeed) {
  if (kAddressSanitizer) GTEST_SKIP() << "an address-space limit stops ASan from starting";
  fs::path scene = dir_ / "quad.glb";
  ASSERT_TRUE(testing::write_glb(testing::quad_scene(dir_ / "white.png"), scene));
  // Under a 4 GiB address space, whatever the machine, 77.3 GB cannot fit: a resource failure
  Result r = run(dir_,
                 {LIONDANCE_BINARY, "render-gltf", scene.string(), "-o",
                  (dir_ / "out.exr").string(), "--width", "32768", "--height", "32768", "--quiet"},
                 rlim_t(4) << 30);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("a 32768x32768 film would need 77.3 GB of memory"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("bad_alloc"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out.exr"));
}

TEST_F(RenderGltfCli, LightsTooBrightToRenderAreBadInputNamingTheLight) {
  tinygltf::Model model = testing::quad_scene(dir_ / "white.png");
  model.lights[0].intensity = 1e39;  // rendered an all-black frame with exit 0
  fs::path scene = dir_ / "blinding.glb";
  ASSERT_TRUE(testing::write_glb(model, scene));
  Result r = render(scene);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(scene.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("node 'sun'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out.exr"));
}

TEST_F(RenderGltfCli, HalfFloatsBeyond65504AreClampedAndCounted) {
  tinygltf::Model model = testing::quad_scene(dir_ / "white.png");
  model.lights[0].intensity = 1e6;  // the quad's radiance is far above the largest half
  fs::path scene = dir_ / "bright.glb";
  ASSERT_TRUE(testing::write_glb(model, scene));
  Result r = render(scene, {"--half"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("nan_samples 0, clamped_samples 0, clamped_half_values "), std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("clamped_half_values 0)"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("half-float values above 65504"), std::string::npos) << r.err;
  ExrImage image = read_exr(dir_ / "out.exr");
  const ExrChannel* red = image.channel("R");
  ASSERT_TRUE(red);
  for (const char* name : {"R", "G", "B", "variance.R"})
    for (float v : image.channel(name)->pixels)
      ASSERT_TRUE(std::isfinite(v)) << name;
  EXPECT_EQ(red->pixels[16 * 32 + 16], 65504.0f);
}

}  // namespace
}  // namespace liondance::render
