#include "cast/skinning.h"

#include <cmath>
#include <stdexcept>

namespace liondance::cast {

namespace {

// A unit dual quaternion: real part r (rotation) and dual part d = 0.5 t r.
struct DualQuat {
  float r[4];  // w, x, y, z
  float d[4];
};

DualQuat to_dual(const Affine3f& a) {
  // Rotation from the 3x3 part (Shepperd), translation from column 3.
  const float* m = a.m;
  const float m00 = m[0], m11 = m[4], m22 = m[8];
  const float tr = m00 + m11 + m22;
  float w, x, y, z;
  if (tr > 0) {
    const float s = 2.0f * std::sqrt(1.0f + tr);
    w = 0.25f * s, x = (m[5] - m[7]) / s, y = (m[6] - m[2]) / s, z = (m[1] - m[3]) / s;
  } else if (m00 > m11 && m00 > m22) {
    const float s = 2.0f * std::sqrt(1.0f + m00 - m11 - m22);
    w = (m[5] - m[7]) / s, x = 0.25f * s, y = (m[3] + m[1]) / s, z = (m[6] + m[2]) / s;
  } else if (m11 > m22) {
    const float s = 2.0f * std::sqrt(1.0f + m11 - m00 - m22);
    w = (m[6] - m[2]) / s, x = (m[3] + m[1]) / s, y = 0.25f * s, z = (m[7] + m[5]) / s;
  } else {
    const float s = 2.0f * std::sqrt(1.0f + m22 - m00 - m11);
    w = (m[1] - m[3]) / s, x = (m[6] + m[2]) / s, y = (m[7] + m[5]) / s, z = 0.25f * s;
  }
  const float tx = m[9], ty = m[10], tz = m[11];
  DualQuat q{{w, x, y, z}, {}};
  // d = 0.5 (0, t) * r
  q.d[0] = -0.5f * (tx * x + ty * y + tz * z);
  q.d[1] = 0.5f * (tx * w + ty * z - tz * y);
  q.d[2] = 0.5f * (-tx * z + ty * w + tz * x);
  q.d[3] = 0.5f * (tx * y - ty * x + tz * w);
  return q;
}

// The blended dual quaternion as an affine matrix.
Affine3f from_dual(const DualQuat& q) {
  float n = std::sqrt(q.r[0] * q.r[0] + q.r[1] * q.r[1] + q.r[2] * q.r[2] + q.r[3] * q.r[3]);
  if (n == 0) n = 1;
  const float w = q.r[0] / n, x = q.r[1] / n, y = q.r[2] / n, z = q.r[3] / n;
  const float dw = q.d[0] / n, dx = q.d[1] / n, dy = q.d[2] / n, dz = q.d[3] / n;
  Affine3f a;
  a.m[0] = 1 - 2 * (y * y + z * z);
  a.m[1] = 2 * (x * y + z * w);
  a.m[2] = 2 * (x * z - y * w);
  a.m[3] = 2 * (x * y - z * w);
  a.m[4] = 1 - 2 * (x * x + z * z);
  a.m[5] = 2 * (y * z + x * w);
  a.m[6] = 2 * (x * z + y * w);
  a.m[7] = 2 * (y * z - x * w);
  a.m[8] = 1 - 2 * (x * x + y * y);
  // t = 2 d r*
  a.m[9] = 2 * (-dw * x + dx * w - dy * z + dz * y);
  a.m[10] = 2 * (-dw * y + dx * z + dy * w - dz * x);
  a.m[11] = 2 * (-dw * z - dx * y + dy * x + dz * w);
  return a;
}

}  // namespace

void skin_into(const Character& character, const LionRig& posed, SkinMethod method,
               const std::string& prefix, std::vector<SkinnedMesh>& out) {
  thread_local std::vector<Affine3f> matrices;
  thread_local std::vector<DualQuat> duals;
  character.skin_matrices(posed, matrices);
  if (method == SkinMethod::kDualQuaternion) {
    duals.resize(matrices.size());
    for (std::size_t j = 0; j < matrices.size(); ++j)
      duals[j] = to_dual(matrices[j]);
  }
  const CharacterAsset& asset = character.asset();
  const std::string& who = prefix.empty() ? asset.name : prefix;
  out.resize(asset.primitives.size());
  for (std::size_t k = 0; k < asset.primitives.size(); ++k) {
    const SkinPrimitive& p = asset.primitives[k];
    SkinnedMesh& m = out[k];
    if (m.name.empty()) {
      m.name = who + "/" + p.name;
      m.material = asset.materials.at(p.material).name;
      m.uvs = p.uvs;
      m.indices = p.indices;
    }
    const std::size_t n = p.vertex_count();
    m.positions.resize(3 * n);
    m.normals.resize(3 * n);
    const float* pos = p.positions.data();
    const float* nrm = p.normals.data();
    const std::uint16_t* jnt = p.joints.data();
    const float* wgt = p.weights.data();
    float* op = m.positions.data();
    float* on = m.normals.data();
    for (std::size_t v = 0; v < n; ++v) {
      // The vertex's blended matrix.
      float a[12];
      if (method == SkinMethod::kLinear) {
        const float* s0 = matrices[jnt[4 * v]].m;
        const float w0 = wgt[4 * v];
        for (int i = 0; i < 12; ++i)
          a[i] = w0 * s0[i];
        for (int s = 1; s < 4; ++s) {
          const float w = wgt[4 * v + s];
          if (w == 0.0f) continue;
          const float* sm = matrices[jnt[4 * v + s]].m;
          for (int i = 0; i < 12; ++i)
            a[i] += w * sm[i];
        }
      } else {
        const DualQuat& q0 = duals[jnt[4 * v]];
        DualQuat b{};
        for (int s = 0; s < 4; ++s) {
          float w = wgt[4 * v + s];
          if (w == 0.0f) continue;
          const DualQuat& q = duals[jnt[4 * v + s]];
          // Blend in q0's hemisphere so opposite signs do not cancel.
          if (q.r[0] * q0.r[0] + q.r[1] * q0.r[1] + q.r[2] * q0.r[2] + q.r[3] * q0.r[3] < 0) w = -w;
          for (int i = 0; i < 4; ++i) {
            b.r[i] += w * q.r[i];
            b.d[i] += w * q.d[i];
          }
        }
        const Affine3f blended = from_dual(b);
        for (int i = 0; i < 12; ++i)
          a[i] = blended.m[i];
      }
      const float x = pos[3 * v], y = pos[3 * v + 1], z = pos[3 * v + 2];
      op[3 * v] = a[0] * x + a[3] * y + a[6] * z + a[9];
      op[3 * v + 1] = a[1] * x + a[4] * y + a[7] * z + a[10];
      op[3 * v + 2] = a[2] * x + a[5] * y + a[8] * z + a[11];
      // Normals by the same 3x3 (rotations and near-rotations: no inverse transpose needed),
      // renormalised.
      const float nx = nrm[3 * v], ny = nrm[3 * v + 1], nz = nrm[3 * v + 2];
      float rx = a[0] * nx + a[3] * ny + a[6] * nz;
      float ry = a[1] * nx + a[4] * ny + a[7] * nz;
      float rz = a[2] * nx + a[5] * ny + a[8] * nz;
      const float len2 = rx * rx + ry * ry + rz * rz;
      const float inv = len2 > 0 ? 1.0f / std::sqrt(len2) : 0.0f;
      on[3 * v] = rx * inv;
      on[3 * v + 1] = ry * inv;
      on[3 * v + 2] = rz * inv;
    }
  }
}

std::vector<SkinnedMesh> skin(const Character& character, const LionRig& posed, SkinMethod method,
                              const std::string& prefix) {
  std::vector<SkinnedMesh> out;
  skin_into(character, posed, method, prefix, out);
  return out;
}

FrameMeshes skin_frame(const std::vector<CastMember>& cast,
                       const std::function<LionRig(double)>& rig_at, double t_open, double t_close,
                       int steps, SkinMethod method) {
  if (steps < 1) throw std::invalid_argument("skin_frame: steps must be at least 1");
  FrameMeshes frame;
  for (int k = 0; k < steps; ++k) {
    const double t = steps == 1 ? t_open : t_open + (t_close - t_open) * k / (steps - 1);
    const LionRig rig = rig_at(t);
    std::vector<SkinnedMesh> meshes;
    for (const CastMember& member : cast) {
      std::vector<SkinnedMesh> part = skin(*member.character, rig, method, member.prefix);
      for (SkinnedMesh& m : part)
        meshes.push_back(std::move(m));
    }
    frame.times.push_back(t);
    frame.steps.push_back(std::move(meshes));
  }
  return frame;
}

}  // namespace liondance::cast
