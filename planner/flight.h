#pragma once
// The lion's jump in the air, as the planner checks it and the animator flies it: both dancers
// leave on parabolas under gravity of one airtime, the tail dancer Limits::lion_jump_lag of it
// behind the head dancer. The planner judges the grip (L7) and the separation (L5) along these
// flights; the animator's flights (anim/flight.h) take their airtime and their lag from here.
// docs/planner.md, "The lion's jump in the air".

#include <array>
#include <cstddef>

#include "planner/configuration.h"
#include "planner/pile.h"

namespace liondance::planner {

inline constexpr double kGravity = 9.81;     // m/s^2
inline constexpr double kMinAirtime = 0.25;  // seconds: a hop is still a jump

// A standing long jump over `distance` (horizontal) rising `rise` (negative: falling): a
// 45-degree launch for the distance, a little more than the vertical jump for a climb, and at
// least kMinAirtime.
double jump_airtime(double distance, double rise);

// How high a body on a parabola of `airtime` is above the straight line from take-off to
// landing at phase u (0 take-off, 1 landing): g T^2 u (1 - u) / 2.
double flight_bump(double airtime, double u);

// The lion's jump from -> to: the common airtime (the longer dancer's, between its feet
// midpoints) and the tail dancer's lag, a share of it.
struct LionFlight {
  double airtime = kMinAirtime;
  double lag = 0.0;
  // The span checked, in airtimes from the head dancer's take-off: [0, 1 + lag].
  double span() const { return 1.0 + lag; }
  // Each dancer's phase at time s (airtimes from the head dancer's take-off).
  double head_phase(double s) const;
  double tail_phase(double s) const;
};
LionFlight lion_flight(const Piles& piles, const Configuration& from, const Configuration& to,
                       double lag);

// The moments the planner checks the flight at, in airtimes from the head dancer's take-off:
// mid-flight; with a lag also evenly over the span and where the relative motion bends (the
// tail dancer leaves, the head dancer lands). Without one the dancers' relative motion is a
// straight line (the same parabola under both) and mid-flight is the paper-like check
// (docs/planner.md says what it misses).
inline constexpr int kFlightSamples = 7;  // odd: the middle one is mid-flight
// At most mid-flight, the other evenly spaced ones, the tail dancer's take-off and the head
// dancer's landing; held in place (the search checks a flight per jump it generates).
struct FlightMoments {
  std::array<double, kFlightSamples + 2> at{};
  std::size_t count = 0;
  const double* begin() const { return at.data(); }
  const double* end() const { return at.data() + count; }
  std::size_t size() const { return count; }
  double operator[](std::size_t i) const { return at[i]; }
};
FlightMoments flight_moments(const LionFlight& flight);

}  // namespace liondance::planner
