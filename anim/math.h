#pragma once
// The small vector algebra the animator needs: Vec3, unit quaternions, 4x4 matrices, and
// portable trigonometry. Self-contained (render/ has its own).
//
// Conventions
//   - Right-handed, metres, z up. Quat is (w, x, y, z), unit length for rotations; a rotation q
//     maps v to q v q*. Composition a * b applies b first, then a.
//   - Mat4 is column-major with column vectors: m[c][r] is row r of column c; a point p maps to
//     M (p, 1); the translation is column 3. The same layout as glTF's matrices.
//   - det_sin, det_cos, det_atan2, det_acos use only +, -, *, / and sqrt (IEEE-exact), so
//     everything posed with them is bitwise the same on every machine (the build disables FMA
//     contraction). libm's sin/cos may differ in the last bit between C libraries.

#include <array>
#include <cmath>

#include "core/det_math.h"

namespace liondance::anim {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegree = kPi / 180.0;

// Vec3 ----------------------------------------------------------------------------------------

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;

  friend bool operator==(const Vec3&, const Vec3&) = default;
};

inline Vec3 operator+(Vec3 a, Vec3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vec3 operator-(Vec3 a, Vec3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3 operator-(Vec3 a) {
  return {-a.x, -a.y, -a.z};
}
inline Vec3 operator*(double s, Vec3 a) {
  return {s * a.x, s * a.y, s * a.z};
}
inline Vec3 operator*(Vec3 a, double s) {
  return {s * a.x, s * a.y, s * a.z};
}
inline Vec3& operator+=(Vec3& a, Vec3 b) {
  return a = a + b;
}
inline Vec3& operator-=(Vec3& a, Vec3 b) {
  return a = a - b;
}
inline double dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(Vec3 a) {
  return std::sqrt(dot(a, a));
}
inline double distance(Vec3 a, Vec3 b) {
  return length(a - b);
}
// Unit vector along a; `fallback` when a is (nearly) zero.
inline Vec3 normalize(Vec3 a, Vec3 fallback = {1.0, 0.0, 0.0}) {
  const double l = length(a);
  return l > 1e-12 ? (1.0 / l) * a : fallback;
}
inline Vec3 lerp(Vec3 a, Vec3 b, double t) {
  return a + t * (b - a);
}
// a with its component along unit n removed.
inline Vec3 reject(Vec3 a, Vec3 n) {
  return a - dot(a, n) * n;
}
inline double horizontal_distance(Vec3 a, Vec3 b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y));
}

// Portable trigonometry ----------------------------------------------------------------------

using liondance::det_cos;  // core/det_math.h
using liondance::det_sin;
// atan for any x: two half-angle reductions atan(x) = 2 atan(x / (1 + sqrt(1 + x^2))) bring
// |x| <= 1 below tan(pi/16) ~ 0.2, then the odd Taylor series to x^25 (error < 1e-17).
inline double det_atan(double x) {
  const bool invert = std::fabs(x) > 1.0;
  double y = invert ? 1.0 / x : x;
  y = y / (1.0 + std::sqrt(1.0 + y * y));
  y = y / (1.0 + std::sqrt(1.0 + y * y));
  const double y2 = y * y;
  double p = 0.0;
  for (int k = 12; k >= 0; --k)
    p = p * y2 + ((k % 2 == 0) ? 1.0 : -1.0) / double(2 * k + 1);
  double a = 4.0 * y * p;
  if (invert) a = (x > 0.0 ? 0.5 * kPi : -0.5 * kPi) - a;
  return a;
}
inline double det_atan2(double y, double x) {
  if (x > 0.0) return det_atan(y / x);
  if (x < 0.0) return det_atan(y / x) + (y >= 0.0 ? kPi : -kPi);
  if (y > 0.0) return 0.5 * kPi;
  if (y < 0.0) return -0.5 * kPi;
  return 0.0;
}
inline double det_acos(double c) {
  c = c < -1.0 ? -1.0 : (c > 1.0 ? 1.0 : c);
  return det_atan2(std::sqrt((1.0 - c) * (1.0 + c)), c);
}
inline double det_asin(double s) {
  s = s < -1.0 ? -1.0 : (s > 1.0 ? 1.0 : s);
  return det_atan2(s, std::sqrt((1.0 - s) * (1.0 + s)));
}

// Quat ----------------------------------------------------------------------------------------

struct Quat {
  double w = 1.0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;

  friend bool operator==(const Quat&, const Quat&) = default;
};

inline Quat operator*(Quat a, Quat b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline Quat conjugate(Quat q) {
  return {q.w, -q.x, -q.y, -q.z};
}
inline double dot(Quat a, Quat b) {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Quat normalize(Quat q) {
  const double l = std::sqrt(dot(q, q));
  return l > 0.0 ? Quat{q.w / l, q.x / l, q.y / l, q.z / l} : Quat{};
}
inline Vec3 rotate(Quat q, Vec3 v) {
  // v' = v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = 2.0 * cross(u, v);
  return v + q.w * t + cross(u, t);
}
// Rotation by `angle` radians about unit `axis` (right-handed).
inline Quat axis_angle(Vec3 axis, double angle) {
  const double s = det_sin(0.5 * angle);
  return {det_cos(0.5 * angle), s * axis.x, s * axis.y, s * axis.z};
}
inline Quat rot_x(double a) {
  return axis_angle({1, 0, 0}, a);
}
inline Quat rot_y(double a) {
  return axis_angle({0, 1, 0}, a);
}
inline Quat rot_z(double a) {
  return axis_angle({0, 0, 1}, a);
}
// The rotation whose matrix has columns x, y, z (an orthonormal right-handed frame).
inline Quat from_frame(Vec3 x, Vec3 y, Vec3 z) {
  // Shepperd's method: pick the largest of w, x, y, z to divide by.
  const double m00 = x.x, m11 = y.y, m22 = z.z;
  const double tr = m00 + m11 + m22;
  Quat q;
  if (tr > 0.0) {
    const double s = 2.0 * std::sqrt(1.0 + tr);
    q = {0.25 * s, (y.z - z.y) / s, (z.x - x.z) / s, (x.y - y.x) / s};
  } else if (m00 > m11 && m00 > m22) {
    const double s = 2.0 * std::sqrt(1.0 + m00 - m11 - m22);
    q = {(y.z - z.y) / s, 0.25 * s, (y.x + x.y) / s, (z.x + x.z) / s};
  } else if (m11 > m22) {
    const double s = 2.0 * std::sqrt(1.0 + m11 - m00 - m22);
    q = {(z.x - x.z) / s, (y.x + x.y) / s, 0.25 * s, (z.y + y.z) / s};
  } else {
    const double s = 2.0 * std::sqrt(1.0 + m22 - m00 - m11);
    q = {(x.y - y.x) / s, (z.x + x.z) / s, (z.y + y.z) / s, 0.25 * s};
  }
  if (q.w < 0.0) q = {-q.w, -q.x, -q.y, -q.z};
  return normalize(q);
}
// Angle of the rotation q, in [0, pi].
inline double rotation_angle(Quat q) {
  const double v = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  return 2.0 * det_atan2(v, std::fabs(q.w));
}
// Spherical linear interpolation along the shorter arc; t in [0, 1].
inline Quat slerp(Quat a, Quat b, double t) {
  double c = dot(a, b);
  if (c < 0.0) {
    b = {-b.w, -b.x, -b.y, -b.z};
    c = -c;
  }
  if (c > 0.9995) {
    return normalize({a.w + t * (b.w - a.w), a.x + t * (b.x - a.x), a.y + t * (b.y - a.y),
                      a.z + t * (b.z - a.z)});
  }
  const double theta = det_acos(c);
  const double s = det_sin(theta);
  const double wa = det_sin((1.0 - t) * theta) / s;
  const double wb = det_sin(t * theta) / s;
  return {wa * a.w + wb * b.w, wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z};
}

// Rigid transforms and Mat4 -----------------------------------------------------------------

// A rigid transform: p' = rotation p + translation.
struct Transform {
  Vec3 translation;
  Quat rotation;

  Vec3 apply(Vec3 p) const { return rotate(rotation, p) + translation; }
  friend bool operator==(const Transform&, const Transform&) = default;
};
inline Transform operator*(const Transform& a, const Transform& b) {
  return {a.apply(b.translation), a.rotation * b.rotation};
}
inline Transform inverse(const Transform& t) {
  const Quat r = conjugate(t.rotation);
  return {-rotate(r, t.translation), r};
}

struct Mat4 {
  std::array<std::array<double, 4>, 4> m{};  // m[column][row]

  static Mat4 identity() {
    Mat4 a;
    for (int i = 0; i < 4; ++i)
      a.m[i][i] = 1.0;
    return a;
  }
  Vec3 transform_point(Vec3 p) const {
    return {m[0][0] * p.x + m[1][0] * p.y + m[2][0] * p.z + m[3][0],
            m[0][1] * p.x + m[1][1] * p.y + m[2][1] * p.z + m[3][1],
            m[0][2] * p.x + m[1][2] * p.y + m[2][2] * p.z + m[3][2]};
  }
};
inline Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 c;
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) {
      double s = 0.0;
      for (int k = 0; k < 4; ++k)
        s += a.m[k][row] * b.m[col][k];
      c.m[col][row] = s;
    }
  return c;
}
inline Mat4 to_mat4(const Transform& t) {
  const Vec3 cx = rotate(t.rotation, {1, 0, 0});
  const Vec3 cy = rotate(t.rotation, {0, 1, 0});
  const Vec3 cz = rotate(t.rotation, {0, 0, 1});
  Mat4 a;
  a.m[0] = {cx.x, cx.y, cx.z, 0.0};
  a.m[1] = {cy.x, cy.y, cy.z, 0.0};
  a.m[2] = {cz.x, cz.y, cz.z, 0.0};
  a.m[3] = {t.translation.x, t.translation.y, t.translation.z, 1.0};
  return a;
}

// Smooth steps --------------------------------------------------------------------------------

inline double clamp01(double u) {
  return u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
}
// Quintic smoothstep 6u^5 - 15u^4 + 10u^3 on clamp01(u): value 0 -> 1 with zero first and
// second derivatives at both ends (C2 when pieced together).
inline double smooth5(double u) {
  u = clamp01(u);
  return u * u * u * (u * (u * 6.0 - 15.0) + 10.0);
}
// Bump 64 u^3 (1 - u)^3 on [0, 1] (0 outside): peak 1 at u = 1/2, zero first and second
// derivatives at both ends.
inline double bump3(double u) {
  if (u <= 0.0 || u >= 1.0) return 0.0;
  const double v = u * (1.0 - u);
  return 64.0 * v * v * v;
}

}  // namespace liondance::anim
