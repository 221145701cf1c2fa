#pragma once
// How much the costume cloth stretches: the ratio of every cloth edge's posed length to its
// rest (bind) length, summarised per frame.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "anim/performance.h"
#include "cast/cast.h"
#include "cast/character.h"
#include "cast/skinning.h"

namespace liondance::cast {

struct StretchStats {
  double max_ratio = 1.0;   // longest edge relative to its rest length (> 1: stretched)
  double min_ratio = 1.0;   // shortest (< 1: compressed)
  double mean_ratio = 1.0;  // mean over edges
  std::size_t edges = 0;
};

class StretchMeter {
 public:
  // The edges of the character's primitives named in `primitives` (generated costume: the
  // cloth and the tail), with rest lengths from the bind mesh.
  StretchMeter(const Character& costume, const std::vector<std::string>& primitives);

  // `meshes`: the character's skinned meshes, in its primitive order (skin()'s output).
  StretchStats measure(const std::vector<SkinnedMesh>& meshes) const;

  std::size_t edge_count() const;

 private:
  struct Edges {
    std::size_t primitive;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    std::vector<float> rest;
  };
  std::vector<Edges> edges_;
};

// Stretch over a whole shot, frame by frame at fps (over the performance's check_span, at its
// check_rate: the standing that repeats is measured once, and below 60 bpm a beat as at 60): the
// worst frame's maximum, the mean of the per-frame means, and the smallest ratio seen.
struct ShotStretch {
  double max_ratio = 1.0;
  double mean_ratio = 1.0;
  double min_ratio = 1.0;
  int worst_frame = 0;  // the frame nearest the worst moment
  double worst_time = 0.0;
  int frames = 0;   // the shot's
  int samples = 0;  // moments measured: the frames in the check span, or fewer below 60 bpm
  std::size_t edges = 0;
};
ShotStretch measure_costume_stretch(const anim::Performance& performance, const Cast& cast,
                                    double fps);

}  // namespace liondance::cast
