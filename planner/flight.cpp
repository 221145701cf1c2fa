#include "planner/flight.h"

#include <algorithm>
#include <cmath>

namespace liondance::planner {

double jump_airtime(double distance, double rise) {
  // A standing long jump leaves at about 45 degrees (vertical speed = horizontal speed); a
  // climb needs a little more than the vertical jump to the plate.
  return std::max({kMinAirtime, std::sqrt(2.0 * std::max(distance - rise, 0.0) / kGravity),
                   1.2 * std::sqrt(2.0 * std::max(rise, 0.0) / kGravity)});
}

double flight_bump(double airtime, double u) {
  return 0.5 * kGravity * airtime * airtime * u * (1.0 - u);
}

double LionFlight::head_phase(double s) const {
  return std::clamp(s, 0.0, 1.0);
}
double LionFlight::tail_phase(double s) const {
  return std::clamp(s - lag, 0.0, 1.0);
}

LionFlight lion_flight(const Piles& piles, const Configuration& from, const Configuration& to,
                       double lag) {
  LionFlight f;
  f.lag = std::clamp(lag, 0.0, 1.0);
  f.airtime = 0.0;
  for (int d = 0; d < 2; ++d) {
    auto mid = [&](const Configuration& q) {
      const Pile& a = piles[q[2 * d]];
      const Pile& b = piles[q[2 * d + 1]];
      return std::array<double, 3>{0.5 * (a.x + b.x), 0.5 * (a.y + b.y),
                                   0.5 * (a.height + b.height)};
    };
    const auto a = mid(from), b = mid(to);
    f.airtime =
        std::max(f.airtime, jump_airtime(std::hypot(b[0] - a[0], b[1] - a[1]), b[2] - a[2]));
  }
  return f;
}

FlightMoments flight_moments(const LionFlight& flight) {
  // Together, the dancers keep their relative motion in a straight line: mid-flight stands for
  // the flight. A lag bends it where the tail dancer leaves and where the head dancer lands.
  FlightMoments s;
  s.at[s.count++] = 0.5 * flight.span();
  if (flight.lag > 0.0) {
    for (int i = 1; i <= kFlightSamples; ++i)
      if (2 * i != kFlightSamples + 1) s.at[s.count++] = flight.span() * i / (kFlightSamples + 1);
    s.at[s.count++] = flight.lag;  // the tail dancer leaves
    s.at[s.count++] = 1.0;         // the head dancer lands
  }
  return s;
}

}  // namespace liondance::planner
