#include "cast/costume_stretch.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cast/asset_generator.h"
#include "cast/lion_rig.h"

namespace liondance::cast {

using anim::CheckSpan;
using anim::frame_count;
using anim::Performance;

namespace {

float edge_length(const std::vector<float>& p, std::uint32_t a, std::uint32_t b) {
  const float dx = p[3 * a] - p[3 * b], dy = p[3 * a + 1] - p[3 * b + 1],
              dz = p[3 * a + 2] - p[3 * b + 2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace

StretchMeter::StretchMeter(const Character& costume, const std::vector<std::string>& primitives) {
  const CharacterAsset& asset = costume.asset();
  for (std::size_t k = 0; k < asset.primitives.size(); ++k) {
    const SkinPrimitive& p = asset.primitives[k];
    if (std::find(primitives.begin(), primitives.end(), p.name) == primitives.end()) continue;
    Edges e;
    e.primitive = k;
    for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3)
      for (int s = 0; s < 3; ++s) {
        std::uint32_t a = p.indices[t + s], b = p.indices[t + (s + 1) % 3];
        e.pairs.push_back({std::min(a, b), std::max(a, b)});
      }
    std::sort(e.pairs.begin(), e.pairs.end());
    e.pairs.erase(std::unique(e.pairs.begin(), e.pairs.end()), e.pairs.end());
    // Edges of zero rest length (welded seams) have no ratio.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> kept;
    for (const auto& [a, b] : e.pairs) {
      const float len = edge_length(p.positions, a, b);
      if (len > 1e-6f) {
        kept.push_back({a, b});
        e.rest.push_back(len);
      }
    }
    e.pairs = std::move(kept);
    edges_.push_back(std::move(e));
  }
  if (edges_.empty())
    throw std::invalid_argument(asset.name + ": none of the cloth primitives to measure");
}

std::size_t StretchMeter::edge_count() const {
  std::size_t n = 0;
  for (const Edges& e : edges_)
    n += e.pairs.size();
  return n;
}

StretchStats StretchMeter::measure(const std::vector<SkinnedMesh>& meshes) const {
  StretchStats s;
  s.max_ratio = 0.0;
  s.min_ratio = 1e30;
  double sum = 0.0;
  for (const Edges& e : edges_) {
    if (e.primitive >= meshes.size())
      throw std::invalid_argument("StretchMeter::measure: fewer meshes than primitives");
    const std::vector<float>& p = meshes[e.primitive].positions;
    for (std::size_t i = 0; i < e.pairs.size(); ++i) {
      const double r = edge_length(p, e.pairs[i].first, e.pairs[i].second) / e.rest[i];
      s.max_ratio = std::max(s.max_ratio, r);
      s.min_ratio = std::min(s.min_ratio, r);
      sum += r;
      ++s.edges;
    }
  }
  s.mean_ratio = s.edges ? sum / double(s.edges) : 1.0;
  return s;
}

ShotStretch measure_costume_stretch(const Performance& performance, const Cast& cast, double fps) {
  const StretchMeter meter(cast.costume,
                           {std::begin(kClothPrimitives), std::end(kClothPrimitives)});
  ShotStretch out;
  out.max_ratio = 0.0;
  out.min_ratio = 1e30;
  out.edges = meter.edge_count();
  double sum = 0.0;
  std::vector<SkinnedMesh> meshes;
  const CheckSpan span = performance.check_span();
  const double rate = performance.check_rate(fps);
  const int samples = frame_count(span.seconds, rate);
  for (int i = 0; i < samples; ++i) {
    const double t = std::min(span.begin + i / rate, performance.duration());
    skin_into(cast.costume, lion_rig(performance.pose_at(t)), SkinMethod::kLinear, "costume",
              meshes);
    const StretchStats s = meter.measure(meshes);
    if (s.max_ratio > out.max_ratio) {
      out.max_ratio = s.max_ratio;
      out.worst_frame = int(std::lround(t * fps));
      out.worst_time = t;
    }
    out.min_ratio = std::min(out.min_ratio, s.min_ratio);
    sum += s.mean_ratio;
  }
  out.frames = performance.frame_count(fps);
  out.samples = samples;
  out.mean_ratio = samples ? sum / samples : 1.0;
  if (samples == 0) out.max_ratio = out.min_ratio = 1.0;
  return out;
}

}  // namespace liondance::cast
