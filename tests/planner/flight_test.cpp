// The lion's jump in the air as both stages fly it (planner/flight.h).
#include "planner/flight.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/legality.h"

namespace lp = liondance::planner;

TEST(Flight, AirtimeIsAStandingLongJumpOrAClimb) {
  // Level: a 45-degree launch covers d in sqrt(2 d / g).
  EXPECT_NEAR(lp::jump_airtime(1.3, 0.0), std::sqrt(2.0 * 1.3 / 9.81), 1e-12);
  // Falling lengthens the flight, climbing needs the vertical jump's time and a little more.
  EXPECT_GT(lp::jump_airtime(1.3, -0.5), lp::jump_airtime(1.3, 0.0));
  EXPECT_NEAR(lp::jump_airtime(0.1, 0.5), 1.2 * std::sqrt(2.0 * 0.5 / 9.81), 1e-12);
  EXPECT_EQ(lp::jump_airtime(0.0, 0.0), lp::kMinAirtime);
}

TEST(Flight, TheBumpIsTheParabolaAboveTheChord) {
  const double T = 0.5;
  EXPECT_EQ(lp::flight_bump(T, 0.0), 0.0);
  EXPECT_EQ(lp::flight_bump(T, 1.0), 0.0);
  EXPECT_NEAR(lp::flight_bump(T, 0.5), 9.81 * T * T / 8.0, 1e-12);
  // Falling under gravity: the second difference is -g dt^2.
  const double dt = 0.01, u = 0.3;
  const double second =
      lp::flight_bump(T, u + dt / T) - 2.0 * lp::flight_bump(T, u) + lp::flight_bump(T, u - dt / T);
  EXPECT_NEAR(second, -9.81 * dt * dt, 1e-12);
}

TEST(Flight, BothDancersFlyTheLongerAirtimeTheTailDancerBehind) {
  lp::Piles piles{{0.0, 0.0, 1.5, 0.19}, {1.3, 0.0, 1.5, 0.19}, {2.6, 0.0, 1.0, 0.19}};
  const lp::Configuration from{{1, 1, 0, 0}}, to{{2, 2, 1, 1}};
  const lp::LionFlight f = lp::lion_flight(piles, from, to, 0.2);
  // The head dancer drops 0.5 m: its flight is the longer one.
  EXPECT_EQ(f.airtime, lp::jump_airtime(1.3, -0.5));
  EXPECT_GT(f.airtime, lp::jump_airtime(1.3, 0.0));
  EXPECT_EQ(f.head_phase(0.1), 0.1);
  EXPECT_EQ(f.tail_phase(0.1), 0.0);
  EXPECT_NEAR(f.tail_phase(1.1), 0.9, 1e-12);
  EXPECT_EQ(f.span(), 1.2);
  bool leaves = false, lands = false, middle = false;
  for (double s : lp::flight_moments(f)) {
    EXPECT_GT(s, 0.0);
    EXPECT_LT(s, f.span());
    leaves |= s == 0.2, lands |= s == 1.0, middle |= s == 0.6;
  }
  EXPECT_TRUE(leaves && lands && middle);
  // Without a lag, mid-flight alone.
  const lp::FlightMoments together = lp::flight_moments(lp::lion_flight(piles, from, to, 0.0));
  ASSERT_EQ(together.size(), 1u);
  EXPECT_EQ(together[0], 0.5);
}

TEST(Flight, ALaggingTailDancerSeesTheHeadDancerHigh) {
  // Level plates 1.3 m apart: with no lag both rise together and the grip sees level plates
  // throughout; with a lag the head dancer is up on its parabola while the tail dancer is still
  // on its plate, as if it stood that much higher, and a grip that holds level fails.
  lp::Limits limits;
  limits.grip = lp::GripReach(lp::Troupe{});
  lp::Piles piles;
  for (double x : {0.0, 1.3, 2.6})
    piles.push_back({x, 0.0, 1.5, 0.19});
  const lp::Configuration from{{1, 1, 0, 0}}, to{{2, 2, 1, 1}};
  EXPECT_TRUE(lp::flight_is_legal(piles, limits, from, to));
  const double airtime = lp::lion_flight(piles, from, to, 0.0).airtime;
  const double lag = 0.3;
  const double high = lp::flight_bump(airtime, lag);  // the head dancer as the tail leaves
  ASSERT_GT(high, 0.15);
  limits.lion_jump_lag = lag;
  const bool holds = limits.grip.holds(1.3 + lag * 1.3, high);
  EXPECT_EQ(lp::flight_is_legal(piles, limits, from, to), holds && limits.grip.holds(1.3, 0.0));
}
