#include "cast/mesh_builder.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace liondance::cast::detail {

using anim::clamp01;
using anim::cross;
using anim::distance;
using anim::dot;
using anim::kPi;
using anim::normalize;
using anim::reject;
using anim::Transform;
using anim::Vec3;

namespace {

// Rows of vertices from one end of a closed surface to the other: a row of one vertex is a
// pole, a row of segments + 1 vertices a ring (its last vertex repeats the first's position,
// with u = 1, so the UV seam has its own vertices).
void connect_rows(PartBuilder& part, const std::vector<std::vector<std::uint32_t>>& rows) {
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    const std::vector<std::uint32_t>& a = rows[i];
    const std::vector<std::uint32_t>& b = rows[i + 1];
    if (a.size() == 1 && b.size() == 1) continue;
    if (a.size() == 1) {
      for (std::size_t j = 0; j + 1 < b.size(); ++j)
        part.indices.insert(part.indices.end(), {a[0], b[j + 1], b[j]});
    } else if (b.size() == 1) {
      for (std::size_t j = 0; j + 1 < a.size(); ++j)
        part.indices.insert(part.indices.end(), {a[j], a[j + 1], b[0]});
    } else {
      for (std::size_t j = 0; j + 1 < a.size(); ++j) {
        part.indices.insert(part.indices.end(), {a[j], a[j + 1], b[j]});
        part.indices.insert(part.indices.end(), {a[j + 1], b[j + 1], b[j]});
      }
    }
  }
}

double signed_pow(double x, double p) {
  return (x < 0 ? -1.0 : 1.0) * std::pow(std::fabs(x), p);
}

}  // namespace

std::uint32_t PartBuilder::add_vertex(Vec3 p, double u, double v) {
  positions.push_back(p);
  uvs.push_back(float(u));
  uvs.push_back(float(v));
  return static_cast<std::uint32_t>(positions.size() - 1);
}

void PartBuilder::add_sweep(const std::vector<Ring>& rings, Vec3 side, int segments, bool cap_start,
                            bool cap_end) {
  const std::size_t n = rings.size();
  if (n < 2) return;
  std::vector<Vec3> tangent(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 d = rings[std::min(i + 1, n - 1)].centre - rings[i == 0 ? 0 : i - 1].centre;
    tangent[i] = normalize(d, {0, 0, 1});
  }
  // Cross-sections with their frames; caps add shrinking rings and a pole at each end.
  struct Section {
    Vec3 centre, a, b;
    double ra, rb;
    bool pole;
  };
  auto frame = [&](std::size_t i, Section& s) {
    s.a = normalize(reject(side, tangent[i]), {1, 0, 0});
    s.b = cross(tangent[i], s.a);
  };
  constexpr int kCapRings = 4;
  std::vector<Section> sections;
  auto add_cap = [&](std::size_t i, double direction, bool reverse) {
    const Ring& r = rings[i];
    const double depth = 0.8 * std::min(r.ra, r.rb);
    std::vector<Section> cap;
    for (int k = kCapRings; k >= 1; --k) {  // from the pole towards the ring
      const double phi = 0.5 * kPi * k / (kCapRings + 1);
      Section s;
      frame(i, s);
      s.centre = r.centre + (direction * depth * det_sin(phi)) * tangent[i];
      s.ra = r.ra * det_cos(phi);
      s.rb = r.rb * det_cos(phi);
      s.pole = false;
      cap.push_back(s);
    }
    Section pole;
    frame(i, pole);
    pole.centre = r.centre + (direction * depth) * tangent[i];
    pole.ra = pole.rb = 0;
    pole.pole = true;
    cap.insert(cap.begin(), pole);
    if (reverse) std::reverse(cap.begin(), cap.end());
    sections.insert(sections.end(), cap.begin(), cap.end());
  };
  if (cap_start) add_cap(0, -1.0, false);
  for (std::size_t i = 0; i < n; ++i) {
    Section s;
    frame(i, s);
    s.centre = rings[i].centre;
    s.ra = rings[i].ra;
    s.rb = rings[i].rb;
    s.pole = false;
    sections.push_back(s);
  }
  if (cap_end) add_cap(n - 1, 1.0, true);

  // v runs with the arc length of the centres.
  std::vector<double> along(sections.size(), 0.0);
  for (std::size_t i = 1; i < sections.size(); ++i)
    along[i] = along[i - 1] + distance(sections[i].centre, sections[i - 1].centre) + 1e-9;
  std::vector<std::vector<std::uint32_t>> rows;
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const Section& s = sections[i];
    const double v = along[i] / along.back();
    std::vector<std::uint32_t> row;
    if (s.pole) {
      row.push_back(add_vertex(s.centre, 0.5, v));
    } else {
      for (int j = 0; j <= segments; ++j) {
        const double theta = 2.0 * kPi * (j == segments ? 0 : j) / segments;
        Vec3 p = s.centre + (s.ra * det_cos(theta)) * s.a + (s.rb * det_sin(theta)) * s.b;
        row.push_back(add_vertex(p, double(j) / segments, v));
      }
    }
    rows.push_back(std::move(row));
  }
  connect_rows(*this, rows);
}

void PartBuilder::add_superellipsoid(const Transform& frame, Vec3 radii, double exponent, int rings,
                                     int segments) {
  const double p = 2.0 / exponent;
  std::vector<std::vector<std::uint32_t>> rows;
  for (int i = 0; i <= rings; ++i) {
    const double phi = -0.5 * kPi + kPi * i / rings;  // south to north pole
    const double v = 1.0 - double(i) / rings;
    if (i == 0 || i == rings) {
      rows.push_back({add_vertex(frame.apply({0, 0, (i == 0 ? -1 : 1) * radii.z}), 0.5, v)});
      continue;
    }
    const double cp = signed_pow(det_cos(phi), p), sp = signed_pow(det_sin(phi), p);
    std::vector<std::uint32_t> row;
    for (int j = 0; j <= segments; ++j) {
      const double theta = 2.0 * kPi * (j == segments ? 0 : j) / segments;
      Vec3 local{radii.x * cp * signed_pow(det_cos(theta), p),
                 radii.y * cp * signed_pow(det_sin(theta), p), radii.z * sp};
      row.push_back(add_vertex(frame.apply(local), double(j) / segments, v));
    }
    rows.push_back(std::move(row));
  }
  connect_rows(*this, rows);
}

void PartBuilder::add_ellipsoid(const Transform& frame, Vec3 radii, int rings, int segments) {
  add_superellipsoid(frame, radii, 2.0, rings, segments);
}

void PartBuilder::add_cone(Vec3 base, Vec3 axis, double height, double radius, int segments) {
  Vec3 a = normalize(reject(Vec3{0, 0, 1}, axis), normalize(reject(Vec3{1, 0, 0}, axis)));
  Vec3 b = cross(axis, a);
  std::vector<std::vector<std::uint32_t>> rows;
  rows.push_back({add_vertex(base, 0.5, 1.0)});
  for (double v : {1.0, 0.999}) {  // the rim twice: the base disc and the side get own normals
    std::vector<std::uint32_t> row;
    for (int j = 0; j <= segments; ++j) {
      const double theta = 2.0 * kPi * (j == segments ? 0 : j) / segments;
      Vec3 p = base + (radius * det_cos(theta)) * a + (radius * det_sin(theta)) * b;
      row.push_back(add_vertex(p, double(j) / segments, v));
    }
    rows.push_back(std::move(row));
  }
  rows.push_back({add_vertex(base + height * axis, 0.5, 0.0)});
  // Base disc (pole -> rim), then side (second rim -> tip); skip the zero-height band.
  connect_rows(*this, {rows[0], rows[1]});
  connect_rows(*this, {rows[2], rows[3]});
}

void PartBuilder::add_sheet(const std::function<Vec3(double, double)>& surface, int nu, int nv) {
  const std::uint32_t first = static_cast<std::uint32_t>(positions.size());
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      const double u = double(i) / nu, v = double(j) / nv;
      add_vertex(surface(u, v), u, v);
    }
  auto at = [&](int i, int j) { return first + std::uint32_t(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      indices.insert(indices.end(), {at(i, j), at(i + 1, j), at(i, j + 1)});
      indices.insert(indices.end(), {at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
    }
}

SkinPrimitive PartBuilder::finish(const std::string& name, int material) {
  SkinPrimitive out;
  out.name = name;
  out.material = material;
  const std::size_t n = positions.size();
  std::vector<Vec3> normal(n);
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const Vec3 a = positions[indices[t]], b = positions[indices[t + 1]],
               c = positions[indices[t + 2]];
    const Vec3 face = cross(b - a, c - a);  // length = twice the area: area weighting
    for (int k = 0; k < 3; ++k)
      normal[indices[t + k]] += face;
  }
  // Weld by position (0.1 mm grid) so seams and poles get one smooth normal.
  std::map<std::tuple<long, long, long>, Vec3> welded;
  auto key = [](Vec3 p) {
    return std::make_tuple(std::lround(p.x * 1e4), std::lround(p.y * 1e4), std::lround(p.z * 1e4));
  };
  for (std::size_t i = 0; i < n; ++i)
    welded[key(positions[i])] += normal[i];
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 p = positions[i];
    const Vec3 nn = normalize(welded[key(p)], {0, 0, 1});
    out.positions.insert(out.positions.end(), {float(p.x), float(p.y), float(p.z)});
    // Renormalise in float so the file's normals are unit length to float precision.
    const float fx = float(nn.x), fy = float(nn.y), fz = float(nn.z);
    const float l = std::sqrt(fx * fx + fy * fy + fz * fz);
    out.normals.insert(out.normals.end(), {fx / l, fy / l, fz / l});
  }
  out.uvs = uvs;
  out.indices = indices;
  out.joints.assign(4 * n, 0);
  out.weights.assign(4 * n, 0.0f);
  return out;
}

void skin_with(SkinPrimitive& primitive,
               const std::function<WeightCandidates(std::size_t, Vec3)>& candidates) {
  const std::size_t n = primitive.vertex_count();
  primitive.joints.assign(4 * n, 0);
  primitive.weights.assign(4 * n, 0.0f);
  for (std::size_t v = 0; v < n; ++v) {
    const Vec3 p{primitive.positions[3 * v], primitive.positions[3 * v + 1],
                 primitive.positions[3 * v + 2]};
    WeightCandidates c = candidates(v, p);
    // Merge candidates naming the same joint.
    std::sort(c.begin(), c.end());
    std::vector<std::pair<int, double>> merged;
    for (const auto& jw : c) {
      if (!merged.empty() && merged.back().first == jw.first)
        merged.back().second += jw.second;
      else
        merged.push_back(jw);
    }
    // Largest first (ties by joint index, for determinism); keep 4; drop those under 1%.
    std::sort(merged.begin(), merged.end(), [](const auto& a, const auto& b) {
      return a.second != b.second ? a.second > b.second : a.first < b.first;
    });
    if (merged.size() > 4) merged.resize(4);
    double total = 0;
    for (const auto& jw : merged)
      total += jw.second;
    std::size_t keep = 0;
    double kept = 0;
    for (const auto& jw : merged)
      if (jw.second >= 0.01 * total) ++keep, kept += jw.second;
    if (keep == 0) {  // no candidate: should not happen; pin to the first joint
      primitive.weights[4 * v] = 1.0f;
      continue;
    }
    float sum = 0.0f;
    for (std::size_t s = 0; s < keep; ++s) {
      primitive.joints[4 * v + s] = static_cast<std::uint16_t>(merged[s].first);
      const float w = s + 1 < keep ? float(merged[s].second / kept) : 1.0f - sum;
      primitive.weights[4 * v + s] = w;
      sum += w;
    }
  }
}

void skin_to_bones(SkinPrimitive& primitive, const std::vector<Bone>& bones, double power) {
  skin_with(primitive, [&](std::size_t, Vec3 p) {
    WeightCandidates c;
    for (const Bone& b : bones) {
      const Vec3 ab = b.b - b.a;
      const double len2 = dot(ab, ab);
      const double t = len2 > 0 ? clamp01(dot(p - b.a, ab) / len2) : 0.0;
      const double d = distance(p, b.a + t * ab);
      c.push_back({b.joint, 1.0 / std::pow(d + 0.01, power)});
    }
    return c;
  });
}

void skin_rigid(SkinPrimitive& primitive, int joint) {
  skin_with(primitive, [joint](std::size_t, Vec3) { return WeightCandidates{{joint, 1.0}}; });
}

int add_material(CharacterAsset& asset, const std::string& name, std::array<float, 4> colour,
                 float roughness, float metallic) {
  Material m;
  m.name = name;
  m.base_color = colour;
  m.metallic = metallic;
  m.roughness = roughness;
  asset.materials.push_back(m);
  return static_cast<int>(asset.materials.size()) - 1;
}

}  // namespace liondance::cast::detail
