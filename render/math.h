#pragma once
// Small value types of the renderer: Vec2, Vec3, RGB, Mat4 and an orthonormal Frame.
//
// Conventions (docs/render.md, "Conventions"):
// - World space is right-handed and Y-up, as in glTF; lengths in metres.
// - Mat4 is stored row-major, m[row][col], and acts on column vectors: p' = M * p, so the
//   translation lives in m[0][3], m[1][3], m[2][3]. (OpenEXR's worldToCamera uses row vectors:
//   write the transpose there.)
// - RGB holds linear values in whatever working space the scene's colours are in; the renderer
//   does no colour management.

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace liondance::render {

inline constexpr float kPi = 3.14159265358979323846f;
inline constexpr float kInvPi = 1.0f / kPi;

struct Vec2 {
  float x = 0, y = 0;
};

struct Vec3 {
  float x = 0, y = 0, z = 0;
  float operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  float& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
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
inline Vec3 operator*(Vec3 a, float s) {
  return {a.x * s, a.y * s, a.z * s};
}
inline Vec3 operator*(float s, Vec3 a) {
  return a * s;
}
inline Vec3 operator/(Vec3 a, float s) {
  return a * (1.0f / s);
}
inline Vec3& operator+=(Vec3& a, Vec3 b) {
  return a = a + b;
}
inline float dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline float length(Vec3 a) {
  return std::sqrt(dot(a, a));
}
inline Vec3 normalize(Vec3 a) {
  return a / length(a);
}
inline Vec3 lerp(Vec3 a, Vec3 b, float t) {
  return a * (1 - t) + b * t;
}
inline Vec3 min(Vec3 a, Vec3 b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
inline Vec3 max(Vec3 a, Vec3 b) {
  return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}
inline bool isfinite(Vec3 a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

struct RGB {
  float r = 0, g = 0, b = 0;
  constexpr RGB() = default;
  constexpr RGB(float r_, float g_, float b_) : r(r_), g(g_), b(b_) {}
  constexpr explicit RGB(float v) : r(v), g(v), b(v) {}
  float max_component() const { return std::max(r, std::max(g, b)); }
  float max_abs_component() const {
    return std::max(std::abs(r), std::max(std::abs(g), std::abs(b)));
  }
  // The channel mean: used for light power and lobe selection (no colour space is assumed).
  float average() const { return (r + g + b) * (1.0f / 3.0f); }
  bool is_black() const { return r == 0 && g == 0 && b == 0; }
  bool is_finite() const { return std::isfinite(r) && std::isfinite(g) && std::isfinite(b); }
};

inline RGB operator+(RGB a, RGB b) {
  return {a.r + b.r, a.g + b.g, a.b + b.b};
}
inline RGB operator-(RGB a, RGB b) {
  return {a.r - b.r, a.g - b.g, a.b - b.b};
}
inline RGB operator*(RGB a, RGB b) {
  return {a.r * b.r, a.g * b.g, a.b * b.b};
}
inline RGB operator*(RGB a, float s) {
  return {a.r * s, a.g * s, a.b * s};
}
inline RGB operator*(float s, RGB a) {
  return a * s;
}
inline RGB operator/(RGB a, float s) {
  return a * (1.0f / s);
}
inline RGB& operator+=(RGB& a, RGB b) {
  return a = a + b;
}
inline RGB& operator*=(RGB& a, RGB b) {
  return a = a * b;
}
inline RGB& operator*=(RGB& a, float s) {
  return a = a * s;
}
inline RGB lerp(RGB a, RGB b, float t) {
  return a * (1 - t) + b * t;
}

// A 4x4 affine or projective transform, row-major, acting on column vectors (see above).
struct Mat4 {
  float m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};

  static Mat4 identity() { return {}; }
  static Mat4 translate(Vec3 t) {
    Mat4 r;
    r.m[0][3] = t.x, r.m[1][3] = t.y, r.m[2][3] = t.z;
    return r;
  }
  static Mat4 scale(Vec3 s) {
    Mat4 r;
    r.m[0][0] = s.x, r.m[1][1] = s.y, r.m[2][2] = s.z;
    return r;
  }
  // Right-handed rotation by `radians` about the unit `axis`.
  static Mat4 rotate(Vec3 axis, float radians);
  // A camera-to-world transform at `eye` looking at `target` (camera looks down its -Z, +Y up),
  // the image's up as close to `up` as the view allows. Looking along `up` (straight down or
  // straight up) the image's up is world -Z instead (glTF's forward; the shot's +y, so a camera
  // straight above the lion shows the shot's x to the right and y up), or +Y when `up` is
  // itself along Z. eye == target or a non-finite input gives a non-finite matrix, which
  // CameraModel refuses.
  static Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up);

  Vec3 point(Vec3 p) const {
    return {m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3],
            m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3],
            m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3]};
  }
  Vec3 vector(Vec3 v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
  // Transforms a normal: multiplies by the inverse transpose of the upper 3x3 (not normalised).
  Vec3 normal(Vec3 n) const;
  Mat4 inverse() const;  // identity when singular
  Mat4 transpose() const;
};

Mat4 operator*(const Mat4& a, const Mat4& b);

// An orthonormal basis around a unit normal n (Duff et al. 2017, "Building an Orthonormal
// Basis, Revisited"); local coordinates have z along n.
struct Frame {
  Vec3 s, t, n;
  Frame() : s{1, 0, 0}, t{0, 1, 0}, n{0, 0, 1} {}
  explicit Frame(Vec3 normal) : n(normal) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float b = n.x * n.y * a;
    s = {1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x};
    t = {b, sign + n.y * n.y * a, -n.y};
  }
  // A frame with n along `normal` and s along the part of `tangent` orthogonal to it.
  Frame(Vec3 normal, Vec3 tangent) : n(normal) {
    Vec3 ortho = tangent - n * dot(n, tangent);
    const float len = length(ortho);
    if (!(len > 1e-6f)) {
      *this = Frame(normal);
      return;
    }
    s = ortho / len;
    t = cross(n, s);
  }
  Vec3 to_local(Vec3 v) const { return {dot(v, s), dot(v, t), dot(v, n)}; }
  Vec3 to_world(Vec3 v) const { return s * v.x + t * v.y + n * v.z; }
};

}  // namespace liondance::render
