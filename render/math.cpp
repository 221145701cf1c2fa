#include "render/math.h"

namespace liondance::render {

Mat4 Mat4::rotate(Vec3 axis, float radians) {
  const Vec3 a = normalize(axis);
  const float c = std::cos(radians), s = std::sin(radians), t = 1 - c;
  Mat4 r;
  r.m[0][0] = t * a.x * a.x + c;
  r.m[0][1] = t * a.x * a.y - s * a.z;
  r.m[0][2] = t * a.x * a.z + s * a.y;
  r.m[1][0] = t * a.x * a.y + s * a.z;
  r.m[1][1] = t * a.y * a.y + c;
  r.m[1][2] = t * a.y * a.z - s * a.x;
  r.m[2][0] = t * a.x * a.z - s * a.y;
  r.m[2][1] = t * a.y * a.z + s * a.x;
  r.m[2][2] = t * a.z * a.z + c;
  return r;
}

Mat4 Mat4::look_at(Vec3 eye, Vec3 target, Vec3 up) {
  const Vec3 back = normalize(eye - target);  // camera +Z
  // Below this sine of the angle between the view and `up` their cross product is mostly
  // rounding (float): the fallback up takes over.
  constexpr float kParallel = 1e-5f;
  Vec3 side = cross(up, back);
  if (!(length(side) > kParallel * length(up)) && isfinite(back)) {
    side = cross({0, 0, -1}, back);
    if (!(length(side) > kParallel)) side = cross({0, 1, 0}, back);
  }
  const Vec3 right = normalize(side);
  const Vec3 true_up = cross(back, right);
  Mat4 r;
  for (int i = 0; i < 3; ++i) {
    r.m[i][0] = right[i];
    r.m[i][1] = true_up[i];
    r.m[i][2] = back[i];
    r.m[i][3] = eye[i];
  }
  return r;
}

Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      float s = 0;
      for (int k = 0; k < 4; ++k)
        s += a.m[i][k] * b.m[k][j];
      r.m[i][j] = s;
    }
  return r;
}

Mat4 Mat4::transpose() const {
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      r.m[i][j] = m[j][i];
  return r;
}

Mat4 Mat4::inverse() const {
  // Gauss-Jordan elimination with partial pivoting, in double.
  double a[4][8];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      a[i][j] = m[i][j];
      a[i][j + 4] = i == j ? 1.0 : 0.0;
    }
  for (int c = 0; c < 4; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::abs(a[r][c]) > std::abs(a[pivot][c])) pivot = r;
    if (a[pivot][c] == 0) return Mat4{};  // singular: documented as identity
    if (pivot != c)
      for (int j = 0; j < 8; ++j)
        std::swap(a[c][j], a[pivot][j]);
    const double inv = 1.0 / a[c][c];
    for (int j = 0; j < 8; ++j)
      a[c][j] *= inv;
    for (int r = 0; r < 4; ++r) {
      if (r == c) continue;
      const double f = a[r][c];
      for (int j = 0; j < 8; ++j)
        a[r][j] -= f * a[c][j];
    }
  }
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      r.m[i][j] = float(a[i][j + 4]);
  return r;
}

Vec3 Mat4::normal(Vec3 n) const {
  const Mat4 inv = inverse();
  return {inv.m[0][0] * n.x + inv.m[1][0] * n.y + inv.m[2][0] * n.z,
          inv.m[0][1] * n.x + inv.m[1][1] * n.y + inv.m[2][1] * n.z,
          inv.m[0][2] * n.x + inv.m[1][2] * n.y + inv.m[2][2] * n.z};
}

}  // namespace liondance::render
