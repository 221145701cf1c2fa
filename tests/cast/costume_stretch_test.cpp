// Costume stretch: exact at the bind pose, detects a stretched span, and stays within the
// documented bar (docs/cast.md) on the generated layouts.

#include "cast/costume_stretch.h"

#include <gtest/gtest.h>

#include "cast/asset_generator.h"
#include "cast/lion_rig.h"
#include "tests/anim/anim_cases.h"

namespace liondance::cast {

using anim::Performance;
using anim::Rhythm;
using anim::Transform;
namespace {

Character costume() {
  return Character(default_costume_asset(), RigTarget::kHeadDancer, {}, default_costume_bind_rig());
}
const std::vector<std::string> kCloth = {std::begin(kClothPrimitives), std::end(kClothPrimitives)};

TEST(CostumeStretch, OneAtTheBindPose) {
  const Character c = costume();
  const StretchMeter meter(c, kCloth);
  EXPECT_GT(meter.edge_count(), 1000u);
  const StretchStats s = meter.measure(skin(c, default_costume_bind_rig()));
  EXPECT_NEAR(s.max_ratio, 1.0, 1e-4);
  EXPECT_NEAR(s.min_ratio, 1.0, 1e-4);
  EXPECT_NEAR(s.mean_ratio, 1.0, 1e-5);
}

TEST(CostumeStretch, PullingTheDancersApartStretchesTheCloth) {
  const Character c = costume();
  const StretchMeter meter(c, kCloth);
  LionRig rig = default_costume_bind_rig();
  // The tail dancer and everything on him 0.4 m further back.
  for (Transform& t : rig.tail)
    t.translation.x -= 0.4;
  for (int a : {kAnchorTailBack, kAnchorLionTail})
    rig.anchors[a].translation.x -= 0.4;
  const StretchStats s = meter.measure(skin(c, rig));
  EXPECT_GT(s.max_ratio, 1.3);
  EXPECT_GT(s.mean_ratio, 1.02);
  EXPECT_NEAR(s.min_ratio, 1.0, 0.05);  // the rigid head and the tail end do not change
}

// The bar: on every generated layout kind (seeds 1-6), the worst frame's longest cloth edge
// stays under 2.5x its rest length, the mean edge under 1.1x, and no edge shrinks below 0.25x.
// The shortest is 0.285x (competition seed 5 at 14.4 s: the tail dancer's back 0.43 m above the
// head dancer's shoulders, a side flap's diagonal edges squeezed by the blend between the two;
// 0.32x with the grips on the flanks, docs/cast.md, "Costume stretch").
TEST(CostumeStretch, WithinTheBarOnGeneratedLayouts) {
  for (const anim::testing::PlanCase& pc : anim::testing::all_cases()) {
    SCOPED_TRACE(pc.name);
    ASSERT_EQ(pc.plan.status, planner::PlanStatus::kFound);
    const Performance perf(pc.layout.piles, pc.plan.configurations);
    const Cast cast = make_cast(perf);
    const ShotStretch s = measure_costume_stretch(perf, cast, 12.0);
    EXPECT_GT(s.frames, 0);
    EXPECT_LT(s.max_ratio, 2.5) << "frame " << s.worst_frame;
    EXPECT_LT(s.mean_ratio, 1.1);
    EXPECT_GT(s.min_ratio, 0.25);
  }
}

// A hold of 10^6 beats: its standing repeats every beat, and is measured for its first beats
// (check_span), the same moments as a hold of Performance::kHeldBeatsChecked; the frames are the
// whole shot's.
TEST(CostumeStretch, ALongHoldIsMeasuredForItsFirstBeats) {
  const anim::testing::PlanCase pc = anim::testing::plan_case(planner::LayoutKind::kGrid, 1);
  Rhythm held;
  held.hold_beats = Performance::kHeldBeatsChecked;
  const Performance brief(pc.layout.piles, pc.plan.configurations, held);
  Rhythm longer = held;
  longer.hold_beats = 1e6;
  const Performance perf(pc.layout.piles, pc.plan.configurations, longer, brief.search());
  const Cast cast = make_cast(perf);
  const ShotStretch a = measure_costume_stretch(brief, cast, 12.0);
  const ShotStretch b = measure_costume_stretch(perf, cast, 12.0);
  EXPECT_EQ(a.samples, a.frames);
  EXPECT_EQ(b.frames, perf.frame_count(12.0));
  EXPECT_NEAR(b.samples, a.samples, 1);
  EXPECT_EQ(b.max_ratio, a.max_ratio);
  EXPECT_EQ(b.worst_frame, a.worst_frame);
}

}  // namespace
}  // namespace liondance::cast
