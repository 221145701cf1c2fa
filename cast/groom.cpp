#include "cast/groom.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace liondance::cast {

using anim::cross;
using anim::dot;
using anim::kPi;
using anim::length;
using anim::normalize;
using anim::reject;
using anim::Vec3;

namespace {

constexpr int kP = Groom::kPointsPerStrand;

// A number in [0, 1) from (stream, index, salt) (splitmix64): the same on every machine.
double hash01(std::uint64_t stream, std::uint64_t index, std::uint64_t salt) {
  std::uint64_t z =
      stream * 0xD1B54A32D192ED03ull + index * 0x9E3779B97F4A7C15ull + salt * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return double(z >> 11) * (1.0 / 9007199254740992.0);
}

// A root's frame from its triangle (float, so the bind pose and every frame compute it the same
// way): the point, the interpolated normal n, t along the first edge (made normal to n), b.
struct RootFrame {
  float p[3], t[3], b[3], n[3];
};
RootFrame root_frame(const float* pos, const float* nrm, const std::uint32_t* tri, float b1,
                     float b2) {
  const float b0 = 1.0f - b1 - b2;
  const float *p0 = pos + 3 * tri[0], *p1 = pos + 3 * tri[1], *p2 = pos + 3 * tri[2];
  const float *n0 = nrm + 3 * tri[0], *n1 = nrm + 3 * tri[1], *n2 = nrm + 3 * tri[2];
  RootFrame f;
  float e[3];
  for (int i = 0; i < 3; ++i) {
    f.p[i] = b0 * p0[i] + b1 * p1[i] + b2 * p2[i];
    f.n[i] = b0 * n0[i] + b1 * n1[i] + b2 * n2[i];
    e[i] = p1[i] - p0[i];
  }
  auto normalise = [](float* v) {
    const float l2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    const float inv = l2 > 0 ? 1.0f / std::sqrt(l2) : 0.0f;
    for (int i = 0; i < 3; ++i)
      v[i] *= inv;
  };
  normalise(f.n);
  const float en = e[0] * f.n[0] + e[1] * f.n[1] + e[2] * f.n[2];
  for (int i = 0; i < 3; ++i)
    f.t[i] = e[i] - en * f.n[i];
  normalise(f.t);
  f.b[0] = f.n[1] * f.t[2] - f.n[2] * f.t[1];
  f.b[1] = f.n[2] * f.t[0] - f.n[0] * f.t[2];
  f.b[2] = f.n[0] * f.t[1] - f.n[1] * f.t[0];
  return f;
}

// Rotation and translation of an asset joint's inverse bind matrix (world -> joint, bind pose).
struct JointFrame {
  Mat4f to_local = identity4f();
  Vec3 local(Vec3 p) const {
    const Mat4f& m = to_local;
    return {m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12],
            m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
            m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14]};
  }
  Vec3 world_direction(Vec3 d) const {  // the transpose of the rotation
    const Mat4f& m = to_local;
    return {m[0] * d.x + m[1] * d.y + m[2] * d.z, m[4] * d.x + m[5] * d.y + m[6] * d.z,
            m[8] * d.x + m[9] * d.y + m[10] * d.z};
  }
};

Vec3 at(const std::vector<float>& a, std::uint32_t i) {
  return {a[3 * i], a[3 * i + 1], a[3 * i + 2]};
}

void check(const GroomRegion& r) {
  auto bad = [&](const char* field, const char* why) {
    throw std::invalid_argument("groom region \"" + r.name + "\": " + field + " " + why);
  };
  if (!(r.density >= 0 && r.density < 1e9)) bad("density", "must be in [0, 1e9) per m^2");
  if (!(r.guides_per_child > 0 && r.guides_per_child <= 1)) bad("guides_per_child", "in (0, 1]");
  if (!(r.length > 0 && r.length < 10)) bad("length", "must be in (0, 10) m");
  if (!(r.length_variation >= 0 && r.length_variation < 1)) bad("length_variation", "in [0, 1)");
  if (!(r.clump >= 0 && r.clump <= 1)) bad("clump", "must be in [0, 1]");
  if (!(r.comb_weight >= 0 && r.comb_weight <= 1)) bad("comb_weight", "must be in [0, 1]");
  if (!(r.radius_root > 0 && r.radius_tip > 0)) bad("radius_root/radius_tip", "must be > 0");
  if (!(r.curl_radius >= 0 && std::isfinite(r.curl_turns))) bad("curl", "radius >= 0, finite");
  if (!(r.colour_variation >= 0 && r.colour_variation <= 1)) bad("colour_variation", "in [0, 1]");
}

// An emitter's triangles, picked in proportion to their masked area.
struct Emitter {
  const SkinPrimitive* primitive = nullptr;
  std::uint32_t mesh = 0;
  std::vector<double> cdf;  // cumulative masked area per triangle
  double area = 0;

  // A point of it from three uniform numbers: triangle and barycentrics (b1, b2).
  void sample(double a, double b, double c, std::uint32_t& triangle, float& b1, float& b2) const {
    const double target = a * area;
    const auto it = std::upper_bound(cdf.begin(), cdf.end(), target);
    triangle = std::uint32_t(std::min<std::ptrdiff_t>(it - cdf.begin(), cdf.size() - 1));
    const double r = std::sqrt(b);  // uniform on the triangle
    b1 = float(r * (1 - c));
    b2 = float(r * c);
  }
};

// The shape of a strand in the bind pose: kP points from the root, the growth direction bent
// towards the ground by droop, of length L.
void grow(const GroomRegion& r, Vec3 root, Vec3 direction, double L, Vec3 down,
          std::array<Vec3, kP>& out) {
  out[0] = root;
  const double step = L / (kP - 1);
  for (int k = 1; k < kP; ++k) {
    const double s = (k - 0.5) / (kP - 1);
    out[k] = out[k - 1] + step * normalize(direction + (2.0 * r.droop * s) * down, direction);
  }
}

}  // namespace

Groom::Groom(const Cast& cast, std::vector<GroomRegion> regions) : regions_(std::move(regions)) {
  if (regions_.size() > 65535) throw std::invalid_argument("groom: more than 65535 regions");
  // Mesh indices as skin_frame lays them out: members in order, their primitives in order.
  struct Member {
    std::string prefix;
    const Character* character;
    std::uint32_t first_mesh;
  };
  std::vector<Member> members;
  std::uint32_t mesh_count = 0;
  for (const CastMember& m : cast.members()) {
    members.push_back({m.prefix, m.character, mesh_count});
    mesh_count += std::uint32_t(m.character->asset().primitives.size());
  }

  radius_.assign(regions_.size() * kP, 0.0f);
  for (std::size_t ri = 0; ri < regions_.size(); ++ri) {
    const GroomRegion& r = regions_[ri];
    check(r);
    for (int k = 0; k < kP; ++k) {
      const double s = double(k) / (kP - 1);
      radius_[ri * kP + k] = float(r.radius_root + (r.radius_tip - r.radius_root) * s);
    }
    // The emitter and the frame its mask and comb are in.
    Emitter e;
    JointFrame frame;
    for (const Member& m : members) {
      if (m.prefix != r.member) continue;
      const CharacterAsset& asset = m.character->asset();
      for (std::size_t k = 0; k < asset.primitives.size(); ++k)
        if (asset.primitives[k].name == r.primitive) {
          e.primitive = &asset.primitives[k];
          e.mesh = m.first_mesh + std::uint32_t(k);
        }
      if (!r.frame_joint.empty()) {
        const int j = asset.joint_index(r.frame_joint);
        if (j >= 0)
          frame.to_local = asset.joints[j].inverse_bind;
        else
          e.primitive = nullptr;
      }
    }
    if (!e.primitive || r.density == 0) continue;
    const SkinPrimitive& p = *e.primitive;
    const std::size_t triangles = p.indices.size() / 3;
    auto point = [&](std::uint32_t tri, float b1, float b2) {
      const std::uint32_t* i = &p.indices[3 * tri];
      const float b0 = 1.0f - b1 - b2;
      EmitterPoint q;
      q.position =
          b0 * at(p.positions, i[0]) + b1 * at(p.positions, i[1]) + b2 * at(p.positions, i[2]);
      q.normal =
          normalize(b0 * at(p.normals, i[0]) + b1 * at(p.normals, i[1]) + b2 * at(p.normals, i[2]),
                    {0, 0, 1});
      auto uv = [&](int c) {
        return b0 * p.uvs[2 * i[0] + c] + b1 * p.uvs[2 * i[1] + c] + b2 * p.uvs[2 * i[2] + c];
      };
      q.u = uv(0), q.v = uv(1);
      q.local = r.frame_joint.empty() ? q.position : frame.local(q.position);
      return q;
    };
    e.cdf.resize(triangles);
    for (std::size_t t = 0; t < triangles; ++t) {
      const std::uint32_t* i = &p.indices[3 * t];
      const double a = 0.5 * length(cross(at(p.positions, i[1]) - at(p.positions, i[0]),
                                          at(p.positions, i[2]) - at(p.positions, i[0])));
      const double w =
          r.mask ? std::clamp(r.mask(point(std::uint32_t(t), 1.0f / 3, 1.0f / 3)), 0.0, 1.0) : 1.0;
      e.area += a * w;
      e.cdf[t] = e.area;
    }
    const auto children = static_cast<std::size_t>(std::llround(r.density * e.area));
    if (children == 0) continue;
    const std::size_t guides =
        std::max<std::size_t>(1, std::size_t(std::llround(double(children) * r.guides_per_child)));
    guides_ += guides;

    const Vec3 comb = normalize(r.frame_joint.empty() ? r.comb : frame.world_direction(r.comb));
    const Vec3 down{0, 0, -1};
    // Guides: scattered, combed and drooped in the bind pose.
    std::vector<std::array<Vec3, kP>> guide(guides);
    for (std::size_t g = 0; g < guides; ++g) {
      std::uint32_t tri;
      float b1, b2;
      e.sample(hash01(ri, g, 1), hash01(ri, g, 2), hash01(ri, g, 3), tri, b1, b2);
      const EmitterPoint q = point(tri, b1, b2);
      const Vec3 dir = normalize((1 - r.comb_weight) * q.normal + r.comb_weight * comb, q.normal);
      const double L = r.length * (1 + r.length_variation * (2 * hash01(ri, g, 4) - 1));
      grow(r, q.position, dir, L, down, guide[g]);
    }
    // A grid over the guides' roots for the nearest-guide look-up.
    const double cell = 2.0 * std::sqrt(e.area / double(guides));
    auto key = [&](Vec3 q) {
      const auto c = [&](double x) { return std::int64_t(std::floor(x / cell)) & 0x1FFFFF; };
      return std::uint64_t(c(q.x)) | (std::uint64_t(c(q.y)) << 21) | (std::uint64_t(c(q.z)) << 42);
    };
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> grid;
    for (std::size_t g = 0; g < guides; ++g)
      grid[key(guide[g][0])].push_back(std::uint32_t(g));
    auto nearest = [&](Vec3 q) {
      std::size_t best = 0;
      double best_d = 1e300;
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const auto it = grid.find(key(q + cell * Vec3{double(dx), double(dy), double(dz)}));
            if (it == grid.end()) continue;
            for (std::uint32_t g : it->second) {
              const Vec3 d = guide[g][0] - q;
              const double d2 = dot(d, d);
              if (d2 < best_d || (d2 == best_d && g < best)) best_d = d2, best = g;
            }
          }
      if (best_d == 1e300)  // nothing near (a sparse corner): every guide
        for (std::size_t g = 0; g < guides; ++g) {
          const Vec3 d = guide[g][0] - q;
          if (dot(d, d) < best_d) best_d = dot(d, d), best = g;
        }
      return best;
    };

    // Children: their own roots, the nearest guide's shape, clumped towards it, curled.
    const std::size_t first = roots_.size();
    roots_.resize(first + children);
    region_of_.resize(first + children, std::uint16_t(ri));
    colour_.resize(3 * (first + children));
    shape_.resize(3 * (kP - 1) * (first + children));
    for (std::size_t c = 0; c < children; ++c) {
      const std::uint64_t id = guides + c;
      Root& root = roots_[first + c];
      root.mesh = e.mesh;
      e.sample(hash01(ri, id, 1), hash01(ri, id, 2), hash01(ri, id, 3), root.triangle, root.b1,
               root.b2);
      const RootFrame f = root_frame(p.positions.data(), p.normals.data(),
                                     &p.indices[3 * root.triangle], root.b1, root.b2);
      const Vec3 origin{f.p[0], f.p[1], f.p[2]};
      const std::size_t g = nearest(origin);
      const std::array<Vec3, kP>& gs = guide[g];
      const double scale = 1 + 0.5 * r.length_variation * (2 * hash01(ri, id, 4) - 1);
      const Vec3 axis = normalize(gs[kP - 1] - gs[0], {f.n[0], f.n[1], f.n[2]});
      const Vec3 e1 = normalize(reject(Vec3{f.t[0], f.t[1], f.t[2]}, axis),
                                normalize(reject(Vec3{0, 0, 1}, axis))),
                 e2 = cross(axis, e1);
      const double phase = 2 * kPi * hash01(ri, id, 5);
      // Clumped points, then curled about the strand's axis; the curled strand is walked again
      // with the clumped segment lengths, so a curl shortens the reach, not the hair.
      std::array<Vec3, kP> clumped, curled;
      clumped[0] = curled[0] = origin;
      for (int k = 1; k < kP; ++k) {
        const double s = double(k) / (kP - 1);
        const Vec3 q = origin + scale * (gs[k] - gs[0]);
        clumped[k] = q + (r.clump * std::pow(s, r.clump_shape)) * (gs[k] - q);
        const double a = phase + 2 * kPi * r.curl_turns * s;
        curled[k] = clumped[k] + (r.curl_radius * s) * (det_cos(a) * e1 + det_sin(a) * e2);
      }
      float* out = &shape_[3 * (kP - 1) * (first + c)];
      Vec3 q = origin;
      for (int k = 1; k < kP; ++k) {
        const Vec3 step = clumped[k] - clumped[k - 1];
        q = q + length(step) * normalize(curled[k] - curled[k - 1], normalize(step));
        const Vec3 d = q - origin;
        out[3 * (k - 1) + 0] = float(d.x * f.t[0] + d.y * f.t[1] + d.z * f.t[2]);
        out[3 * (k - 1) + 1] = float(d.x * f.b[0] + d.y * f.b[1] + d.z * f.b[2]);
        out[3 * (k - 1) + 2] = float(d.x * f.n[0] + d.y * f.n[1] + d.z * f.n[2]);
      }
      // Brightness varies per strand, half of it shared by the clump.
      const double shade =
          1 + r.colour_variation * (hash01(ri, g, 6) - 0.5 + hash01(ri, id, 6) - 0.5);
      for (int i = 0; i < 3; ++i)
        colour_[3 * (first + c) + i] = float(std::clamp(r.colour[i] * shade, 0.02, 1.0));
    }
  }
}

void Groom::strands_into(const FrameMeshes& frame, Strands& out) const {
  const std::size_t n = roots_.size();
  out.points_per_strand = kP;
  out.region = region_of_;
  out.colour = colour_;
  out.region_names.clear();
  out.region_materials.clear();
  for (const GroomRegion& r : regions_) {
    out.region_names.push_back(r.name);
    out.region_materials.push_back(r.material);
  }
  out.xyzr_per_step.resize(frame.steps.size());
  for (std::size_t k = 0; k < frame.steps.size(); ++k) {
    const std::vector<SkinnedMesh>& meshes = frame.steps[k];
    std::vector<float>& xyzr = out.xyzr_per_step[k];
    xyzr.resize(4 * kP * n);
    for (std::size_t s = 0; s < n; ++s) {
      const Root& root = roots_[s];
      if (root.mesh >= meshes.size())
        throw std::invalid_argument("groom: the frame has fewer meshes than the cast it grew on");
      const SkinnedMesh& m = meshes[root.mesh];
      const RootFrame f = root_frame(m.positions.data(), m.normals.data(),
                                     &m.indices[3 * root.triangle], root.b1, root.b2);
      const float* shape = &shape_[3 * (kP - 1) * s];
      const float* radius = &radius_[std::size_t(region_of_[s]) * kP];
      float* o = &xyzr[4 * kP * s];
      o[0] = f.p[0], o[1] = f.p[1], o[2] = f.p[2], o[3] = radius[0];
      for (int j = 1; j < kP; ++j) {
        const float* l = shape + 3 * (j - 1);
        float* q = o + 4 * j;
        for (int i = 0; i < 3; ++i)
          q[i] = f.p[i] + l[0] * f.t[i] + l[1] * f.b[i] + l[2] * f.n[i];
        q[3] = radius[j];
      }
    }
  }
}

Strands Groom::strands(const FrameMeshes& frame) const {
  Strands out;
  strands_into(frame, out);
  return out;
}

}  // namespace liondance::cast
