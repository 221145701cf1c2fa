#include "cast/character_asset.h"

#include <stdexcept>

namespace liondance::cast {

Mat4f identity4f() {
  return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
}

Mat4f multiply(const Mat4f& a, const Mat4f& b) {
  Mat4f out{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      float s = 0.0f;
      for (int k = 0; k < 4; ++k)
        s += a[4 * k + r] * b[4 * c + k];
      out[4 * c + r] = s;
    }
  return out;
}

Mat4f inverse_affine(const Mat4f& m) {
  // Inverse of the 3x3 part by cofactors, then -A^-1 t for the translation.
  const float a = m[0], b = m[4], c = m[8];
  const float d = m[1], e = m[5], f = m[9];
  const float g = m[2], h = m[6], i = m[10];
  const float A = e * i - f * h, B = -(d * i - f * g), C = d * h - e * g;
  const float det = a * A + b * B + c * C;
  if (det == 0.0f) throw std::invalid_argument("inverse_affine: singular matrix");
  const float s = 1.0f / det;
  Mat4f out{};
  out[0] = A * s;
  out[1] = B * s;
  out[2] = C * s;
  out[4] = -(b * i - c * h) * s;
  out[5] = (a * i - c * g) * s;
  out[6] = -(a * h - b * g) * s;
  out[8] = (b * f - c * e) * s;
  out[9] = -(a * f - c * d) * s;
  out[10] = (a * e - b * d) * s;
  for (int r = 0; r < 3; ++r)
    out[12 + r] = -(out[r] * m[12] + out[4 + r] * m[13] + out[8 + r] * m[14]);
  out[15] = 1.0f;
  return out;
}

Mat4f translation4f(float x, float y, float z) {
  Mat4f m = identity4f();
  m[12] = x;
  m[13] = y;
  m[14] = z;
  return m;
}

int CharacterAsset::joint_index(const std::string& joint_name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == joint_name) return static_cast<int>(i);
  return -1;
}

std::vector<Mat4f> CharacterAsset::bind_world() const {
  // Joints may come in any order (glTF does not sort them): each chain of parents is walked up
  // to a resolved joint, then resolved downwards, without recursion (an asset may be deep).
  const std::size_t n = joints.size();
  std::vector<Mat4f> world(n);
  std::vector<int> state(n, 0);  // 0 todo, 1 on the chain being walked, 2 done
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<std::size_t> chain;
    for (int at = int(j); at >= 0 && state[std::size_t(at)] != 2;
         at = joints[std::size_t(at)].parent) {
      if (std::size_t(at) >= n)
        throw std::invalid_argument(name + ": joint \"" + joints[chain.back()].name +
                                    "\" has a parent out of range");
      if (state[std::size_t(at)] == 1)
        throw std::invalid_argument(name + ": skin joints form a cycle at " +
                                    joints[std::size_t(at)].name);
      state[std::size_t(at)] = 1;
      chain.push_back(std::size_t(at));
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const int p = joints[*it].parent;
      world[*it] =
          p >= 0 ? multiply(world[std::size_t(p)], joints[*it].rest_local) : joints[*it].rest_local;
      state[*it] = 2;
    }
  }
  return world;
}

}  // namespace liondance::cast
