#pragma once
// A pole of the set: where it stands, how tall it is, how big its top plate is.

#include <cmath>
#include <vector>

namespace liondance::planner {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) {
  return {a.x + b.x, a.y + b.y};
}
inline Vec2 operator-(Vec2 a, Vec2 b) {
  return {a.x - b.x, a.y - b.y};
}
inline Vec2 operator*(double s, Vec2 a) {
  return {s * a.x, s * a.y};
}
inline double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
// z of the 3D cross product: > 0 when b is counter-clockwise (to the left) of a.
inline double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
inline double length(Vec2 a) {
  return std::hypot(a.x, a.y);
}

// Metres, z up; the pile stands on the ground plane and its plate top is at z = height.
struct Pile {
  double x = 0.0;
  double y = 0.0;
  double height = 0.0;
  double radius = 0.19;  // a 38 cm plate, the usual competition size

  Vec2 ground() const { return {x, y}; }
};

using Piles = std::vector<Pile>;

}  // namespace liondance::planner
