// The high stand's condition (planner/high_stand.h): a stance that admits it, and each condition
// failing on its own for its own reason.

#include "planner/high_stand.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace lp = liondance::planner;

namespace {

using C = lp::HighStandCondition;

// A lion facing +x on level plates 1.5 m high: the tail dancer's feet at x = 0, 0.5 m apart,
// the head dancer's 0.9 m ahead.
struct Stand {
  lp::Piles piles{
      {0.9, 0.25, 1.5}, {0.9, -0.25, 1.5}, {0.0, 0.25, 1.5}, {0.0, -0.25, 1.5}, {0.0, 0.0, 1.5}};
  lp::Configuration q{{0, 1, 2, 3}};
  lp::Limits limits;
  lp::Troupe troupe;

  lp::HighStandCheck check() const { return lp::check_high_stand(piles, limits, troupe, q); }
  std::set<C> failing() const {
    std::set<C> out;
    for (const auto& v : check().violations)
      out.insert(v.condition);
    return out;
  }
};

}  // namespace

TEST(HighStand, AHorseStanceWithTheHeadDancerCloseAdmitsIt) {
  const Stand s;
  const lp::HighStandCheck c = s.check();
  EXPECT_TRUE(c.admits()) << lp::describe(c.violations);
  const lp::Performer p;
  const double leg_to_knee = (lp::Proportions::kKnee - lp::Proportions::kAnkle) * p.height;
  // Thighs level at knee height: the soles on their tops, above the tail dancer's plates by the
  // shin and the thigh's flesh.
  for (int side = 0; side < 2; ++side) {
    EXPECT_NEAR(c.pose.head_sole[side].z,
                1.5 + p.ankle() + leg_to_knee + lp::HighStandModel::kThighRadius, 1e-9);
    EXPECT_LT(c.pose.head_sole[side].x, 0.0);  // over the tail dancer's feet, behind the line
    EXPECT_LE(c.pose.climb[side], s.limits.max_jump_up);
    EXPECT_GT(c.pose.jump[side], 0.9);
  }
  EXPECT_GT(c.pose.head_sole[0].y, c.pose.head_sole[1].y);
  EXPECT_NEAR(c.pose.tail_hip_height, p.ankle() + leg_to_knee, 1e-9);
  // The head dancer's hips stand about a leg above the tail dancer's.
  EXPECT_NEAR(c.pose.head_hip_height - c.pose.tail_hip_height, p.leg() + p.ankle(), 0.15);
  EXPECT_GT(c.pose.clearance, 0.0);
  EXPECT_GT(c.pose.hold, lp::HighStandModel::kMinHold);
  EXPECT_LT(c.pose.hold, s.troupe.reach);
}

TEST(HighStand, BothTailFeetOnOnePlateAdmitIt) {
  Stand s;
  s.piles[4].radius = 0.19;
  s.q = {{0, 1, 4, 4}};
  const lp::HighStandCheck c = s.check();
  EXPECT_TRUE(c.admits()) << lp::describe(c.violations);
  EXPECT_GT(c.pose.head_sole[0].y - c.pose.head_sole[1].y, 0.12);  // the soles side by side
}

TEST(HighStand, H1StaggeredOrUnevenTailFeetAreNoHorseStance) {
  Stand staggered;
  staggered.piles[2].x = 0.3;
  EXPECT_EQ(staggered.failing(), std::set<C>{C::kHorseStance})
      << lp::describe(staggered.check().violations);
  EXPECT_NE(lp::describe(staggered.check().violations).find("side by side"), std::string::npos);

  Stand uneven;
  uneven.piles[2].height = 1.35;
  EXPECT_EQ(uneven.failing(), std::set<C>{C::kHorseStance});
  EXPECT_NE(lp::describe(uneven.check().violations).find("0.15 m apart in height"),
            std::string::npos)
      << lp::describe(uneven.check().violations);
  uneven.piles[2].height = 1.42;  // within kLevel
  EXPECT_TRUE(uneven.check().admits()) << lp::describe(uneven.check().violations);
}

TEST(HighStand, H2TheHeadDancerMustJumpUpOntoTheThighs) {
  Stand lower;  // the head dancer's plates 0.1 m lower: the thigh tops 0.68 m above them
  lower.piles[0].height = lower.piles[1].height = 1.4;
  EXPECT_EQ(lower.failing(), std::set<C>{C::kJumpUp});
  EXPECT_NE(lp::describe(lower.check().violations).find("max_jump_up 0.6"), std::string::npos)
      << lp::describe(lower.check().violations);

  Stand far;
  far.limits.max_jump = 0.8;
  EXPECT_EQ(far.failing(), std::set<C>{C::kJumpUp});
  EXPECT_NE(lp::describe(far.check().violations).find("max_jump 0.8"), std::string::npos);

  Stand off;
  off.limits.max_jump = 0.0;
  EXPECT_EQ(off.failing(), std::set<C>{C::kJumpUp});

  Stand high;  // from 1.5 m above the thighs
  high.piles[0].height = high.piles[1].height = 3.6;
  EXPECT_EQ(high.failing(), std::set<C>{C::kJumpUp});
  EXPECT_NE(lp::describe(high.check().violations).find("drops"), std::string::npos);
}

TEST(HighStand, H3TheTailDancersHandsMustReachTheThighs) {
  Stand short_arms;
  short_arms.troupe.reach = 0.35;
  EXPECT_EQ(short_arms.failing(), std::set<C>{C::kHold})
      << lp::describe(short_arms.check().violations);
  Stand tall_partner;  // a head dancer 2.4 m tall: its thighs above the tail dancer's shoulders
  tall_partner.troupe.head.height = 2.4;
  EXPECT_TRUE(tall_partner.failing().count(C::kHold))
      << lp::describe(tall_partner.check().violations);
}

TEST(HighStand, H4AWideHorseStanceLeavesTheTailDancersHeadInTheWay) {
  // Feet 0.8 m apart: the thighs run out sideways, the hips come forward under the head dancer.
  Stand wide;
  wide.piles[2].y = 0.4;
  wide.piles[3].y = -0.4;
  EXPECT_EQ(wide.failing(), std::set<C>{C::kClear}) << lp::describe(wide.check().violations);
  EXPECT_LT(wide.check().pose.thighs_back, 0.3);
  // Wider than the thighs reach from the hips: no horse stance at all.
  Stand wider;
  wider.piles[2].y = 0.6;
  wider.piles[3].y = -0.6;
  EXPECT_EQ(wider.failing(), std::set<C>{C::kHorseStance});
  EXPECT_NE(lp::describe(wider.check().violations).find("knee cannot stand"), std::string::npos);
}

TEST(HighStand, FinishNamesReadBack) {
  EXPECT_EQ(lp::finish_from_name("high_stand"), lp::Finish::kHighStand);
  EXPECT_EQ(lp::finish_from_name("none"), lp::Finish::kNone);
  EXPECT_FALSE(lp::finish_from_name("high-stand"));
  EXPECT_STREQ(lp::finish_name(lp::Finish::kHighStand), "high_stand");
}
