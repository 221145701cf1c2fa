// Fur: strand counts follow density, roots stay on the skinned surface as the costume deforms,
// grooming is deterministic, and the length, curl and clump controls do what they say.

#include "cast/groom.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <set>

#include "cast/asset_generator.h"
#include "cast/cast.h"
#include "cast/lion_rig.h"
#include "cast/skinning.h"
#include "tests/anim/anim_cases.h"

namespace liondance::cast {

using anim::cross;
using anim::distance;
using anim::dot;
using anim::length;
using anim::normalize;
using anim::Performance;
using anim::Vec3;
namespace {

struct Shot {
  std::unique_ptr<Performance> performance;
  std::unique_ptr<Cast> cast;
};
const Shot& shot() {
  static const Shot s = [] {
    const anim::testing::PlanCase c = anim::testing::plan_case(planner::LayoutKind::kGrid, 1);
    Shot out;
    out.performance = std::make_unique<Performance>(c.layout.piles, c.plan.configurations);
    out.cast = std::make_unique<Cast>(make_cast(*out.performance));
    return out;
  }();
  return s;
}

FrameMeshes frame_at(double t, int steps = 1) {
  const Performance& perf = *shot().performance;
  return skin_frame(
      shot().cast->members(), [&](double ti) { return lion_rig_at(perf, ti); }, t, t + 0.02, steps);
}

// The costume in its bind pose (the dancers' meshes are not where they would be).
FrameMeshes bind_frame() {
  return skin_frame(
      shot().cast->members(), [](double) { return default_costume_bind_rig(); }, 0, 0, 1);
}

GroomRegion region(const std::string& name) {
  for (const GroomRegion& r : default_groom_regions())
    if (r.name == name) return r;
  ADD_FAILURE() << name;
  return {};
}

Vec3 point(const Strands& s, std::size_t strand, int k, std::size_t step = 0) {
  const float* p = &s.xyzr_per_step[step][4 * (strand * s.points_per_strand + k)];
  return {p[0], p[1], p[2]};
}

// Distance from p to triangle abc.
double to_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 n = normalize(cross(b - a, c - a));
  const double plane = std::abs(dot(p - a, n));
  // Inside test by signed areas (the root is inside by construction; allow float slack).
  const Vec3 q = p - dot(p - a, n) * n;
  const double s1 = dot(cross(b - a, q - a), n), s2 = dot(cross(c - b, q - b), n),
               s3 = dot(cross(a - c, q - c), n);
  const double slack = -1e-4 * length(cross(b - a, c - a));
  return (s1 >= slack && s2 >= slack && s3 >= slack) ? plane : 1e9;
}

TEST(Groom, TheDefaultGroomGrowsOver300000StrandsOnEveryRegion) {
  const Groom groom(*shot().cast);
  EXPECT_GE(groom.strand_count(), 300000u);
  EXPECT_GT(groom.guide_count(), 1000u);
  const Strands s = groom.strands(frame_at(1.0));
  ASSERT_EQ(s.strand_count(), groom.strand_count());
  std::vector<std::size_t> per_region(s.region_names.size());
  for (std::uint16_t r : s.region)
    ++per_region[r];
  for (std::size_t r = 0; r < per_region.size(); ++r) {
    EXPECT_GT(per_region[r], 2000u) << s.region_names[r];
    std::cout << "-- " << s.region_names[r] << ": " << per_region[r] << " strands\n";
  }
  for (float c : s.colour) {
    ASSERT_GT(c, 0.0f);
    ASSERT_LE(c, 1.0f);
  }
}

TEST(Groom, StrandCountFollowsDensity) {
  GroomRegion mane = region("mane");
  const Groom one(*shot().cast, {mane});
  mane.density *= 2;
  const Groom two(*shot().cast, {mane});
  EXPECT_GT(one.strand_count(), 10000u);
  EXPECT_NEAR(double(two.strand_count()) / double(one.strand_count()), 2.0, 0.001);
  mane.density = 0;
  EXPECT_EQ(Groom(*shot().cast, {mane}).strand_count(), 0u);
}

TEST(Groom, RootsStayOnTheSkinnedSurfaceAsTheCostumeDeforms) {
  const Groom groom(*shot().cast);
  const Performance& perf = *shot().performance;
  const FrameMeshes bind = frame_at(0.0);
  for (double t : {perf.duration() * 0.37, perf.duration() * 0.81}) {
    const FrameMeshes frame = frame_at(t, 2);
    const Strands s = groom.strands(frame);
    ASSERT_EQ(s.xyzr_per_step.size(), 2u);
    double worst = 0, moved = 0;
    for (std::size_t step = 0; step < 2; ++step)
      for (std::size_t i = 0; i < s.strand_count(); i += 7) {
        const Groom::Root& r = groom.roots()[i];
        const SkinnedMesh& m = frame.steps[step][r.mesh];
        auto v = [&](int k) {
          const std::uint32_t j = m.indices[3 * r.triangle + k];
          return Vec3{m.positions[3 * j], m.positions[3 * j + 1], m.positions[3 * j + 2]};
        };
        worst = std::max(worst, to_triangle(point(s, i, 0, step), v(0), v(1), v(2)));
        const SkinnedMesh& b = bind.steps[0][r.mesh];
        const std::uint32_t j = b.indices[3 * r.triangle];
        moved = std::max(moved, distance(v(0), {b.positions[3 * j], b.positions[3 * j + 1],
                                                b.positions[3 * j + 2]}));
      }
    EXPECT_LT(worst, 1e-5) << "t " << t;
    EXPECT_GT(moved, 0.5) << "the costume moved";
  }
}

TEST(Groom, StrandsKeepTheirLengthsAndRidePosedRootFrames) {
  const Groom groom(*shot().cast);
  const Strands a = groom.strands(frame_at(0.0));
  const Strands b = groom.strands(frame_at(shot().performance->duration() * 0.5));
  double worst = 0;
  for (std::size_t i = 0; i < a.strand_count(); i += 11)
    for (int k = 1; k < a.points_per_strand; ++k) {
      const double la = distance(point(a, i, k), point(a, i, k - 1));
      const double lb = distance(point(b, i, k), point(b, i, k - 1));
      worst = std::max(worst, std::abs(la - lb));
    }
  EXPECT_LT(worst, 1e-4);  // rigid in the root frame: only float rounding
}

TEST(Groom, GroomingIsDeterministic) {
  const FrameMeshes f = frame_at(2.0);
  const Strands a = Groom(*shot().cast).strands(f);
  const Strands b = Groom(*shot().cast).strands(f);
  EXPECT_EQ(a.xyzr_per_step, b.xyzr_per_step);
  EXPECT_EQ(a.colour, b.colour);
  EXPECT_EQ(a.region, b.region);
}

// Mean root-to-tip distance and mean strand path length of a groom.
struct Spans {
  double chord = 0, path = 0;
};
Spans spans(const GroomRegion& r) {
  const Strands s = Groom(*shot().cast, {r}).strands(bind_frame());
  Spans out;
  for (std::size_t i = 0; i < s.strand_count(); ++i) {
    out.chord += distance(point(s, i, 0), point(s, i, s.points_per_strand - 1));
    for (int k = 1; k < s.points_per_strand; ++k)
      out.path += distance(point(s, i, k), point(s, i, k - 1));
  }
  out.chord /= double(s.strand_count());
  out.path /= double(s.strand_count());
  return out;
}

TEST(Groom, LengthCurlAndClumpDoWhatTheySay) {
  GroomRegion r = region("fringe");
  r.density = 20000;
  r.curl_radius = 0;
  r.clump = 0;
  r.length_variation = 0;
  const Spans straight = spans(r);
  EXPECT_NEAR(straight.path, r.length, 0.05 * r.length);
  r.length *= 2;
  const Spans longer = spans(r);
  EXPECT_NEAR(longer.path / straight.path, 2.0, 0.02);
  r.length /= 2;
  r.curl_radius = 0.01;
  r.curl_turns = 2;
  const Spans curly = spans(r);
  EXPECT_LT(curly.chord, straight.chord - 0.002);                // curls shorten the reach...
  EXPECT_NEAR(curly.path, straight.path, 1e-3 * straight.path);  // ...not the hair

  // Clumping pulls children to their guide: at 1 the tips meet the guides' tips.
  auto distinct_tips = [&](double clump) {
    GroomRegion c = region("tail");
    c.clump = clump;
    c.curl_radius = 0;
    const Groom g(*shot().cast, {c});
    const Strands s = g.strands(bind_frame());
    std::set<std::array<long, 3>> tips;
    for (std::size_t i = 0; i < s.strand_count(); ++i) {
      const Vec3 q = point(s, i, s.points_per_strand - 1);
      tips.insert({std::lround(q.x * 1e4), std::lround(q.y * 1e4), std::lround(q.z * 1e4)});
    }
    return std::pair{tips.size(), g.guide_count()};
  };
  const auto loose = distinct_tips(0.0), tight = distinct_tips(1.0);
  EXPECT_GT(loose.first, 10 * loose.second);
  EXPECT_LT(tight.first, 3 * tight.second);  // rounding can split a meeting point in a few
}

TEST(Groom, BadControlsNameTheRegion) {
  GroomRegion r = region("mane");
  r.clump = 2;
  try {
    Groom g(*shot().cast, {r});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"mane\": clump"), std::string::npos) << e.what();
  }
}

// Not a check: how long grooming and a frame's binding take (run with
// --gtest_also_run_disabled_tests).
TEST(Groom, DISABLED_Timing) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const Groom groom(*shot().cast);
  const auto t1 = Clock::now();
  const FrameMeshes f = frame_at(3.0, 2);
  const auto t2 = Clock::now();
  Strands s;
  groom.strands_into(f, s);
  const auto t3 = Clock::now();
  groom.strands_into(f, s);
  const auto t4 = Clock::now();
  auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  std::cout << "-- " << groom.strand_count() << " strands, " << groom.guide_count()
            << " guides: groom " << ms(t0, t1) << " ms, skin 2 steps " << ms(t1, t2)
            << " ms, strands 2 steps " << ms(t2, t3) << " ms (again, buffers reused " << ms(t3, t4)
            << " ms)\n";
}

}  // namespace
}  // namespace liondance::cast
