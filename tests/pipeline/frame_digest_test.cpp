#include "pipeline/frame_digest.h"

#include <gtest/gtest.h>

#include <fstream>

#include "pipeline/plan_cache.h"
#include "tests/temp_dir.h"

namespace liondance::pipeline {
namespace {

namespace fs = std::filesystem;

using test_support::TempDir;

void write(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

shot::Shot a_shot(const TempDir& dir) {
  shot::Shot s;
  s.file = (dir.path / "s.json").string();
  s.planner.piles = {{0.0, 0.0, 1.2, 0.15}, {0.8, 0.0, 1.5, 0.15}};
  return s;
}

std::string reason(const shot::Shot& then, const shot::Shot& now, int frame = 7,
                   const std::string& build_then = "b1", const std::string& build_now = "b1") {
  const FrameDigest recorded = ShotDigest(then, build_then).frame(frame);
  return stale_reason(ShotDigest(now, build_now).frame(frame), recorded.text());
}

TEST(FrameDigest, TheSameShotAndBuildMatch) {
  TempDir dir;
  const shot::Shot s = a_shot(dir);
  EXPECT_EQ(reason(s, s), "");
  EXPECT_EQ(ShotDigest(s, "b1").frame(7).value(), ShotDigest(s, "b1").frame(7).value());
  EXPECT_NE(ShotDigest(s, "b1").frame(7).value(), ShotDigest(s, "b1").frame(8).value());
  EXPECT_EQ(reason(s, s, 7, "b1", "b2"), "rendered with other build of liondance");
  EXPECT_EQ(reason(s, s, 7, "b1", ""), "") << "an unknown build is not compared";
}

TEST(FrameDigest, EachPartThatDecidesPixelsIsNamed) {
  TempDir dir;
  const shot::Shot base = a_shot(dir);
  shot::Shot s = base;
  s.render.spp = 4;
  EXPECT_EQ(reason(base, s), "rendered with other render settings");
  s = base;
  s.render.aovs = {"albedo"};
  EXPECT_EQ(reason(base, s), "rendered with other render settings");
  s = base;
  s.render.compression = "piz";
  EXPECT_EQ(reason(base, s), "rendered with other render settings");
  s = base;
  s.render.fur = false;  // render --no-fur
  EXPECT_EQ(reason(base, s), "rendered with other render settings");
  s = base;
  s.lighting.sun.colour[2] = 0.9;
  EXPECT_EQ(reason(base, s), "rendered with other lighting");
  s = base;
  s.camera.focal_length_mm = 50;
  s.animation.rhythm.bpm = 90;
  EXPECT_EQ(reason(base, s), "rendered with other camera, animation");
  s = base;
  s.planner.piles[1].height = 1.6;
  EXPECT_EQ(reason(base, s), "rendered with other plan");
  s = base;
  s.output.start_frame = 0;
  EXPECT_EQ(reason(base, s), "rendered with other animation");
}

TEST(FrameDigest, WhatDoesNotDecidePixelsIsLeftOut) {
  TempDir dir;
  const shot::Shot base = a_shot(dir);
  shot::Shot s = base;
  s.render.threads = 3;
  s.output.pattern = "elsewhere/<shot>.##.exr";
  s.output.frames = "1-3";
  s.output.view = "Raw";
  EXPECT_EQ(reason(base, s), "");
}

// An asset's bytes count, and a .gltf's buffers beside it.
TEST(FrameDigest, AssetFilesAreReadWithTheirBuffers) {
  TempDir dir;
  shot::Shot s = a_shot(dir);
  write(dir.path / "costume.gltf", R"({"buffers": [{"uri": "costume.bin"},
    {"uri": "data:application/octet-stream;base64,AAAA"}], "images": [{"uri": "cloth.png"}]})");
  write(dir.path / "costume.bin", "mesh v1");
  write(dir.path / "cloth.png", "png v1");
  s.animation.characters["costume"] = shot::CharacterInput{"costume.gltf", {}, "", 0};
  const FrameDigest before = ShotDigest(s, "b1").frame(1);
  write(dir.path / "costume.bin", "mesh v2");
  EXPECT_EQ(stale_reason(ShotDigest(s, "b1").frame(1), before.text()),
            "rendered with other asset files");
  const FrameDigest bin2 = ShotDigest(s, "b1").frame(1);
  write(dir.path / "cloth.png", "png v2");
  EXPECT_EQ(stale_reason(ShotDigest(s, "b1").frame(1), bin2.text()),
            "rendered with other asset files");
}

TEST(FrameDigest, AFrameWithoutARecordIsStale) {
  TempDir dir;
  const FrameDigest d = ShotDigest(a_shot(dir), "b1").frame(1);
  EXPECT_NE(stale_reason(d, "").find("no record"), std::string::npos);
  EXPECT_EQ(stale_reason(d, d.text()), "");
  // Parts a later version adds are ignored; a part this one has and the frame lacks is not.
  EXPECT_EQ(stale_reason(d, d.text() + ";future=00"), "");
  std::string without_frame = d.text().substr(0, d.text().rfind(";frame="));
  EXPECT_EQ(stale_reason(d, without_frame), "rendered with other frame number");
}

TEST(FrameDigest, FileDigestHasTheExecutableDigestsForm) {
  EXPECT_EQ(file_digest("/proc/self/exe"), executable_digest());
  EXPECT_EQ(file_digest("/no/such/file"), "");
}

}  // namespace
}  // namespace liondance::pipeline
