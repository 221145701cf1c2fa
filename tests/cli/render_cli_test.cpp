// liondance render: a tiny shot through the real binary: frames, log, previews, determinism of
// a frame alone vs in a range, resume after a kill, and shot-file errors.

#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfStringAttribute.h>

#include "pipeline/frame_check.h"
#include "pipeline/frame_digest.h"
#include "render/embree_scene.h"
#include "tests/cli/cli_runner.h"

namespace liondance::cli_test {
namespace {

// About 0.1-0.3 s a frame on two cores.
const char* kTinyShot = R"({
  "layout": {"kind": "quincunx", "seed": 2},
  "fps": 12,
  "render": {"width": 96, "height": 54, "spp": 4, "bounces": 3},
  "output": {"pattern": "out/<shot>.####.exr"}
}
)";

std::uint64_t pixels_of(const fs::path& exr) {
  const pipeline::FrameCheck c = pipeline::check_frame(exr, 96, 54);
  EXPECT_TRUE(c.ok) << exr << ": " << c.problem;
  return c.pixel_hash;
}

std::vector<nlohmann::json> log_lines(const fs::path& log) {
  std::vector<nlohmann::json> out;
  std::istringstream in(read_file(log));
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  return out;
}

TEST(RenderCli, RendersFramesWithLogMovieAndSheet) {
  TempDir dir;
  write_file(dir / "tiny.json", kTinyShot);
  const Result r = run(dir.path(), {"render", "tiny.json", "--frames", "1-3", "--threads", "2"});
  ASSERT_EQ(r.code, 0) << describe(r);
  for (const char* f : {"out/tiny.0001.exr", "out/tiny.0002.exr", "out/tiny.0003.exr"})
    EXPECT_TRUE(pipeline::check_frame(dir / f, 96, 54, {"R", "G", "B", "A", "Z", "N.X"}).ok) << f;
  EXPECT_FALSE(fs::exists(dir / "out/tiny.0004.exr"));
  const auto lines = log_lines(dir / "out/tiny.render.jsonl");
  ASSERT_EQ(lines.size(), 3u);
  for (const auto& j : lines) {
    EXPECT_EQ(j["status"], "rendered");
    EXPECT_EQ(j["spp"], 4);
    EXPECT_GT(j["seconds"].get<double>(), 0.0);
    EXPECT_GT(j["rays_per_second"].get<double>(), 1000.0);
    EXPECT_GT(j["peak_memory_mb"].get<double>(), 1.0);
    EXPECT_GT(j["triangles"].get<std::uint64_t>(), 1000u) << "the lions, piles and ground";
    EXPECT_GT(j["curves"].get<std::uint64_t>(), 300000u) << "the fur (docs/cast.md)";
  }
  EXPECT_EQ(lines[2]["frame"], 3);
  EXPECT_GT(fs::file_size(dir / "out/tiny.mp4"), 1000u) << describe(r);
  EXPECT_GT(fs::file_size(dir / "out/tiny.contact.png"), 1000u);
  EXPECT_TRUE(fs::exists(dir / "out/preview/tiny.0002.png"));
  EXPECT_TRUE(contains(r.err, "frame 2")) << "progress names the frame";
  // Each frame names the Embree kernels it was traced with (pinned: render/embree_scene.h).
  Imf::InputFile exr((dir / "out/tiny.0001.exr").c_str());
  const auto* kernels = exr.header().findTypedAttribute<Imf::StringAttribute>("liondance:embree");
  ASSERT_TRUE(kernels);
  EXPECT_EQ(kernels->value(), render::default_embree_config());
}

TEST(RenderCli, AFrameAloneEqualsTheSameFrameInARangeWithAnyThreadCount) {
  TempDir dir;
  write_file(dir / "tiny.json", kTinyShot);
  Result r = run(dir.path(),
                 {"render", "tiny.json", "--frames", "4-8x2", "--threads", "2", "--no-preview"});
  ASSERT_EQ(r.code, 0) << describe(r);
  r = run(dir.path(), {"render", "tiny.json", "--frames", "6", "--threads", "1", "--output",
                       "alone/<shot>.####.exr"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_EQ(pixels_of(dir / "alone/tiny.0006.exr"), pixels_of(dir / "out/tiny.0006.exr"));
  EXPECT_NE(pixels_of(dir / "out/tiny.0004.exr"), pixels_of(dir / "out/tiny.0006.exr"));
  EXPECT_FALSE(fs::exists(dir / "alone/tiny.mp4")) << "no movie for a single frame";
}

// Killed mid-range: every final file that exists is complete; --resume skips those and renders
// the rest, bit-identical to an uninterrupted render.
TEST(RenderCli, ResumeAfterAKillCompletesTheRange) {
  TempDir dir;
  write_file(dir / "tiny.json", R"({
    "layout": {"kind": "quincunx", "seed": 2}, "fps": 12,
    "render": {"width": 96, "height": 54, "spp": 64, "bounces": 3},
    "output": {"pattern": "out/<shot>.####.exr"}})");
  const pid_t pid = start(dir.path(), {"render", "tiny.json", "--frames", "1-6", "--no-preview"});
  ASSERT_GT(pid, 0);
  // Kill it while it renders frame 3 (frames 1 and 2 done).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(dir / "out/tiny.0002.exr") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  while (!contains(read_file(dir / ".stderr"), "frame 3 (3/6") &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "killed before it finished";
  int finished = 0;
  for (int f = 1; f <= 6; ++f) {
    const fs::path p = dir / ("out/tiny.000" + std::to_string(f) + ".exr");
    if (!fs::exists(p)) continue;
    ++finished;
    EXPECT_TRUE(pipeline::check_frame(p, 96, 54).ok) << p << " exists, so it is whole";
  }
  EXPECT_GE(finished, 2);
  EXPECT_LT(finished, 6);
  // A broken file under a final name (another tool's crash) is rendered again, not trusted.
  fs::resize_file(dir / "out/tiny.0001.exr", 300);

  const Result r =
      run(dir.path(), {"render", "tiny.json", "--frames", "1-6", "--resume", "--no-preview"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.err, "frame 1: out/tiny.0001.exr (unreadable")) << r.err;
  EXPECT_TRUE(contains(r.out, std::to_string(6 - finished + 1) + " frames rendered, " +
                                  std::to_string(finished - 1) + " already complete"))
      << r.out;
  const Result whole = run(dir.path(), {"render", "tiny.json", "--frames", "1-6", "--output",
                                        "whole/<shot>.####.exr", "--no-preview"});
  ASSERT_EQ(whole.code, 0) << describe(whole);
  for (int f = 1; f <= 6; ++f) {
    const std::string name = "tiny.000" + std::to_string(f) + ".exr";
    EXPECT_EQ(pixels_of(dir / "out" / name), pixels_of(dir / "whole" / name)) << name;
  }
}

// Rendering and resuming EXR frames never load OpenImageIO (core/image_io.h: a farm task's
// start-up): with the plugin unavailable they still work; previews need it and say so.
TEST(RenderCli, FramesAndResumeWorkWithoutTheImagePlugin) {
  TempDir dir;
  write_file(dir / "tiny.json", kTinyShot);
  const std::string missing = (dir / "no-such-dir/liondance-oiio.so").string();
  ASSERT_EQ(setenv("LIONDANCE_OIIO_PLUGIN", missing.c_str(), 1), 0);
  Result r = run(dir.path(), {"render", "tiny.json", "--frames", "1-2", "--no-preview"});
  ASSERT_EQ(r.code, 0) << describe(r);
  r = run(dir.path(), {"render", "tiny.json", "--frames", "1-3", "--resume", "--no-preview"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "1 frames rendered, 2 already complete")) << r.out;
  for (int f = 1; f <= 3; ++f)
    EXPECT_TRUE(pipeline::check_frame(dir / ("out/tiny.000" + std::to_string(f) + ".exr"), 96, 54,
                                      {"R", "G", "B", "A"})
                    .ok);
  r = run(dir.path(), {"render", "tiny.json", "--frames", "4", "--preview"});
  unsetenv("LIONDANCE_OIIO_PLUGIN");
  EXPECT_EQ(r.code, 1) << describe(r);
  EXPECT_FALSE(fs::exists(dir / "out/tiny.0004.exr")) << "it fails before rendering";
  EXPECT_TRUE(contains(r.err, "cannot load the OpenImageIO plugin")) << r.err;
  EXPECT_TRUE(contains(r.err, missing)) << r.err;
}

// The plan and performance caches are keyed by the executable's bytes: a copy of the same
// build made at another time (another farm node's) reads what the first wrote; a build with
// other bytes (here one more byte at the end, which the loader ignores) plans again.
TEST(RenderCli, CopiesOfTheSameBuildShareTheCachesOtherBuildsDoNot) {
  TempDir dir;
  write_file(dir / "tiny.json", kTinyShot);
  const fs::path a = dir / "node-a/liondance", b = dir / "node-b/liondance",
                 other = dir / "other/liondance";
  for (const fs::path& copy : {a, b, other}) {
    fs::create_directories(copy.parent_path());
    fs::copy_file(LIONDANCE_BINARY, copy);
  }
  fs::last_write_time(b, fs::last_write_time(a) - std::chrono::hours(24));
  {
    std::ofstream grown(other, std::ios::binary | std::ios::app);
    grown.put('\0');
  }
  auto render = [&](const fs::path& program, const char* frame) {
    const Result r = run(dir.path(), {"render", "tiny.json", "--frames", frame, "--no-preview"},
                         program.string());
    EXPECT_EQ(r.code, 0) << describe(r);
    return r.err;
  };
  EXPECT_TRUE(contains(render(a, "1"), "plan computed, animation computed"));
  const std::string copy = render(b, "2");
  EXPECT_TRUE(contains(copy, "plan cached, animation cached")) << copy;
  const std::string rebuilt = render(other, "3");
  EXPECT_TRUE(contains(rebuilt, "plan computed, animation computed")) << rebuilt;
  for (const char* f : {"out/tiny.0001.exr", "out/tiny.0002.exr", "out/tiny.0003.exr"})
    pixels_of(dir / f);  // each a whole frame
}

// --resume keeps only frames rendered with the same settings: after spp 16 -> 4 each frame is
// rendered again and says why; the same settings skip; a change of the sun's colour in the
// shot file re-renders too.
TEST(RenderCli, ResumeRendersStaleFramesAgain) {
  TempDir dir;
  const std::string shot = R"({
    "layout": {"kind": "quincunx", "seed": 2}, "fps": 12,
    "render": {"width": 48, "height": 27, "spp": 16, "bounces": 2},
    "lighting": {"sun": {"colour": [1.0, 0.8, 0.58]}},
    "output": {"pattern": "out/<shot>.####.exr"}})";
  write_file(dir / "tiny.json", shot);
  Result r = run(dir.path(), {"render", "tiny.json", "--frames", "1-2", "--no-preview"});
  ASSERT_EQ(r.code, 0) << describe(r);
  auto spp_of = [&](const char* file) {
    Imf::InputFile exr((dir / file).c_str());
    const auto* a = exr.header().findTypedAttribute<Imf::IntAttribute>("liondance:samplesPerPixel");
    return a ? a->value() : -1;
  };
  EXPECT_EQ(spp_of("out/tiny.0001.exr"), 16);
  {
    Imf::InputFile exr((dir / "out/tiny.0001.exr").c_str());
    const auto* d =
        exr.header().findTypedAttribute<Imf::StringAttribute>(pipeline::kFrameDigestAttribute);
    ASSERT_TRUE(d) << "each frame records its digest";
    EXPECT_EQ(d->value().size(), 16u);
  }

  r = run(dir.path(),
          {"render", "tiny.json", "--frames", "1-2", "--spp", "4", "--resume", "--no-preview"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "2 frames rendered, 0 already complete")) << describe(r);
  EXPECT_TRUE(contains(r.err,
                       "frame 1: out/tiny.0001.exr is stale (rendered with other render "
                       "settings; spp 16, now 4), rendering again"))
      << r.err;
  EXPECT_EQ(spp_of("out/tiny.0001.exr"), 4);
  EXPECT_EQ(spp_of("out/tiny.0002.exr"), 4);

  r = run(dir.path(), {"render", "tiny.json", "--frames", "1-2", "--spp", "4", "--resume",
                       "--no-preview", "--threads", "1"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "0 frames rendered, 2 already complete")) << describe(r);

  std::string bluer = shot;
  bluer.replace(bluer.find("0.58]"), 5, "0.90]");
  write_file(dir / "tiny.json", bluer);
  r = run(dir.path(),
          {"render", "tiny.json", "--frames", "1-2", "--spp", "4", "--resume", "--no-preview"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "2 frames rendered, 0 already complete")) << describe(r);
  EXPECT_TRUE(contains(r.err,
                       "frame 2: out/tiny.0002.exr is stale (rendered with other "
                       "lighting), rendering again"))
      << r.err;
}

// The shot picks the costume's colour scheme: another scheme, other pixels.
TEST(RenderCli, TheShotPicksTheCostumeScheme) {
  TempDir dir;
  std::string black = kTinyShot;
  black.replace(black.find("\"fps\": 12,"), 10,
                "\"fps\": 12, \"lion\": {\"scheme\": \"zhang_fei\"},");
  write_file(dir / "tiny.json", kTinyShot);
  write_file(dir / "black.json", black);
  for (const char* shot : {"tiny.json", "black.json"}) {
    const Result r = run(dir.path(), {"render", shot, "--frames", "1", "--no-fur", "--no-preview"});
    ASSERT_EQ(r.code, 0) << describe(r);
  }
  EXPECT_NE(pixels_of(dir / "out/tiny.0001.exr"), pixels_of(dir / "out/black.0001.exr"));
}

// --no-fur renders the frame without curves, and a frame rendered so is stale for the shot's
// own setting (the fur is on by default).
TEST(RenderCli, NoFurRendersWithoutCurvesAndTheDigestKnows) {
  TempDir dir;
  write_file(dir / "tiny.json", kTinyShot);
  Result r = run(dir.path(), {"render", "tiny.json", "--frames", "1", "--no-fur", "--no-preview"});
  ASSERT_EQ(r.code, 0) << describe(r);
  auto lines = log_lines(dir / "out/tiny.render.jsonl");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0]["curves"].get<std::uint64_t>(), 0u);
  EXPECT_GT(lines[0]["triangles"].get<std::uint64_t>(), 1000u);
  r = run(dir.path(), {"render", "tiny.json", "--frames", "1", "--resume", "--no-preview"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.err, "is stale (rendered with other render settings")) << r.err;
  lines = log_lines(dir / "out/tiny.render.jsonl");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_GT(lines[1]["curves"].get<std::uint64_t>(), 300000u);
}

// A log that cannot be written is an error naming it, not a quietly short log.
TEST(RenderCli, ALogWriteFailureIsAnError) {
  TempDir dir;
  write_file(dir / "tiny.json", kTinyShot);
  const Result r =
      run(dir.path(), {"render", "tiny.json", "--frames", "1", "--log", "/dev/full", "-q"});
  EXPECT_EQ(r.code, 1) << describe(r);
  EXPECT_TRUE(contains(r.err, "cannot write to the log /dev/full: No space left on device"))
      << describe(r);
}

// A half line left by a crashed run is ended: every later line is whole JSON.
TEST(RenderCli, ALogsHalfLineIsNotAppendedOnto) {
  TempDir dir;
  write_file(dir / "tiny.json", kTinyShot);
  fs::create_directories(dir / "out");
  write_file(dir / "out/tiny.render.jsonl", R"({"frame": 1, "file": "out/tiny.00)");
  const Result r = run(dir.path(), {"render", "tiny.json", "--frames", "2", "-q"});
  ASSERT_EQ(r.code, 0) << describe(r);
  std::istringstream in(read_file(dir / "out/tiny.render.jsonl"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  ASSERT_EQ(lines.size(), 2u) << read_file(dir / "out/tiny.render.jsonl");
  EXPECT_EQ(lines[0], R"({"frame": 1, "file": "out/tiny.00)");
  EXPECT_EQ(nlohmann::json::parse(lines[1])["frame"], 2);
}

// Leftovers of a render killed at the rename (today's name and the old one ending in .exr)
// are removed by the next run in the folder; a folder compare never takes a temporary for a
// frame.
TEST(RenderCli, LeftoverTemporariesAreRemovedAndNotCompared) {
  TempDir dir;
  write_file(dir / "tiny.json", kTinyShot);
  fs::create_directories(dir / "out");
  const fs::path old_name = dir / "out/.tiny.0009.exr.tmp.Ab12Cd.exr";
  const fs::path new_name = dir / "out/.tiny.0002.exr.tmp.Zz99Yy";
  for (const fs::path& p : {old_name, new_name}) {
    write_file(p, "half a frame");
    fs::last_write_time(p, fs::file_time_type::clock::now() - std::chrono::minutes(5));
  }
  Result r = run(dir.path(), {"render", "tiny.json", "--frames", "1", "--no-preview"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_FALSE(fs::exists(old_name));
  EXPECT_FALSE(fs::exists(new_name));
  EXPECT_TRUE(contains(r.err, "removed the temporary files of an earlier run")) << r.err;
  EXPECT_TRUE(contains(r.err, ".tiny.0009.exr.tmp.Ab12Cd.exr")) << r.err;

  r = run(dir.path(), {"render", "tiny.json", "--frames", "1", "--no-preview", "--output",
                       "ref/<shot>.####.exr"});
  ASSERT_EQ(r.code, 0) << describe(r);
  write_file(dir / "out/.tiny.0001.exr.tmp.Qq11Ww", "a frame being written");
  r = run(dir.path(), {"compare", "out", "ref"});
  EXPECT_EQ(r.code, 0) << describe(r);
  EXPECT_FALSE(contains(r.out + r.err, "missing")) << describe(r);
}

TEST(RenderCli, FramesOutsideThePerformanceOrBeyondTheLimitAreBadInput) {
  TempDir dir;
  write_file(dir / "tiny.json", kTinyShot);
  Result r = run(dir.path(), {"render", "tiny.json", "--frames", "9999"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "--frames: frame 9999 is outside the performance's frames 1-"))
      << describe(r);
  EXPECT_FALSE(fs::exists(dir / "out/tiny.9999.exr"));
  write_file(dir / "shot-frames.json", R"({
    "layout": {"kind": "quincunx", "seed": 2}, "fps": 12,
    "render": {"width": 96, "height": 54, "spp": 4, "bounces": 3},
    "output": {"pattern": "out/<shot>.####.exr", "frames": "0-2"}})");
  r = run(dir.path(), {"render", "shot-frames.json"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err,
                       "shot-frames.json:4: /output/frames: frame 0 is outside the "
                       "performance's frames 1-"))
      << describe(r);
  r = run(dir.path(), {"render", "tiny.json", "--frames", "3000000000"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "frame numbers must be at most 999999999")) << describe(r);
}

// An output folder the user cannot write into is a sentence, before any planning. Tests run as
// root here, whom permissions do not stop: the command then runs as nobody.
TEST(RenderCli, AnUnwritableOutputFolderIsASentenceBeforePlanning) {
  TempDir dir;
  fs::permissions(dir.path(), fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                  fs::perms::others_read | fs::perms::others_exec);
  write_file(dir / "tiny.json", R"({
    "layout": {"kind": "quincunx", "seed": 2}, "fps": 12,
    "render": {"width": 96, "height": 54, "spp": 4, "bounces": 3},
    "output": {"pattern": "ro/<shot>.####.exr"}})");
  fs::create_directories(dir / "ro");
  fs::permissions(dir / "ro", fs::perms::owner_read | fs::perms::owner_exec |
                                  fs::perms::group_read | fs::perms::group_exec |
                                  fs::perms::others_read | fs::perms::others_exec);
  Result r = run(dir.path(), {"render", "tiny.json"}, LIONDANCE_BINARY, kUnprivileged);
  if (r.code == kCannotDropPrivileges) GTEST_SKIP() << "cannot run as nobody here";
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err,
                       "liondance render: cannot write into the output folder ro "
                       "(Permission denied): make it writable, or choose another with "
                       "--output"))
      << describe(r);
  EXPECT_FALSE(contains(r.err, "filesystem error")) << describe(r);
  EXPECT_FALSE(contains(r.err, "steps")) << "nothing planned: " << describe(r);

  // Folders no one may write into, root included.
  r = run(dir.path(), {"render", "tiny.json", "--output", "/proc/<shot>.####.exr"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "liondance render: cannot write into the output folder /proc ("))
      << describe(r);
  write_file(dir / "file", "not a folder");
  r = run(dir.path(), {"render", "tiny.json", "--output", "file/out/<shot>.####.exr"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "cannot create the output folder file/out (Not a directory)"))
      << describe(r);
}

TEST(RenderCli, BadShotFieldsAndFrameListsExit2NamingTheField) {
  TempDir dir;
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {R"({"layout": {"kind": "grid"},
  "render": {"spp": "many"}})",
       "bad.json:2: /render/spp: expected a number, got a string"},
      {R"({"layout": {"kind": "grid"},
  "camera": {"mode": "follow", "zoom": 2}})",
       "bad.json:2: /camera/zoom: unknown field \"zoom\""},
      {R"({"layout": {"kind": "grid"}, "output": "renders/x.exr"})",
       "bad.json:1: /output: the output pattern needs ####"},
      {R"({"layout": {"kind": "spiral"}})", "bad.json:1: /layout/kind: unknown layout \"spiral\""},
      {R"({"layout": {"kind": "grid"},
  "lighting": {"sun": {"elevation_degrees": 120}}})",
       "bad.json:2: /lighting/sun/elevation_degrees: expected a number in [-90, 90], got 120"},
      {R"({"layout": {"kind": "grid"},
  "render": {"aovs": ["albedo", "crypto"]}})",
       "bad.json:2: /render/aovs/1: unknown AOV \"crypto\""},
      {R"({"layout": {"kind": "grid"},
  "lion": {"characters": {"costume": "missing.glb"}}})",
       "bad.json:2: /lion/characters/costume: character asset not found"},
      {R"({"layout": {"kind": "grid"},
  "lion": {"characters": {"costume": "junk.glb"}}})",
       "bad.json:2: /lion/characters/costume: "},
      {R"({"layout": {"kind": "grid"},
  "lion": {"scheme": "tartan"}})",
       "bad.json:2: /lion/scheme: unknown costume scheme \"tartan\" (use red_gold, guan_yu"},
      {R"({"layout": {"kind": "grid"}, "frames": "1-3,2"})",
       "bad.json:1: /frames: frame list \"1-3,2\": item \"2\": frame 2 is already"},
  };
  write_file(dir / "junk.glb", "not a glTF file");
  for (const Case& c : cases) {
    write_file(dir / "bad.json", c.text);
    const Result r = run(dir.path(), {"render", "bad.json"});
    EXPECT_EQ(r.code, 2) << c.text << "\n" << describe(r);
    EXPECT_TRUE(contains(r.err, c.message)) << "want: " << c.message << "\n" << describe(r);
  }
  write_file(dir / "ok.json", kTinyShot);
  const Result r = run(dir.path(), {"render", "ok.json", "--frames", "5-1x0"});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "--frames: frame list \"5-1x0\"")) << describe(r);
  EXPECT_FALSE(fs::exists(dir / "out")) << "nothing written for a bad command line";
}

}  // namespace
}  // namespace liondance::cli_test
