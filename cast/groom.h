#pragma once
// Fur: strands grown per region on the cast's skinned surfaces (the lion's mane, beard and
// eyebrows, the cloth's edge fringe, the tail tuft, the dancers' trouser fur).
//
// Grooming, once per cast: guide strands are scattered over each region's emitter (a primitive
// of a character, masked by region) and shaped (combed, drooping, curled); children are
// scattered densely and take the shape of their nearest guide, pulled towards it (clumping),
// with their own length, curl phase and colour. Every root is bound to a triangle of its
// emitter (triangle + barycentrics) and its shape kept in the root's frame (the interpolated
// normal and the triangle's first edge) at the bind pose.
// Per frame: the skinned meshes give each root its place and frame at every motion step, and
// the strand's shape is carried along: fur follows the skinning (rigid parts of the head ride
// their bones through their rigidly skinned triangles).
// Deterministic: the same cast and regions give bitwise the same strands.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "anim/math.h"
#include "cast/cast.h"
#include "cast/skinning.h"

namespace liondance::cast {

// A point of an emitter at the bind pose: what a region's mask reads.
struct EmitterPoint {
  anim::Vec3 position;  // world, z up (the character's bind pose)
  anim::Vec3 normal;
  double u = 0, v = 0;  // the primitive's texture coordinates
  anim::Vec3 local;     // in the frame of the region's `frame_joint` (position when none)
};

struct GroomRegion {
  std::string name;         // "mane", "beard", ...
  std::string material;     // the hair material its strands are shaded with ("fur_mane", ...)
  std::string member;       // the cast member: "costume", "head_dancer", "tail_dancer"
  std::string primitive;    // its emitter primitive ("lion_head", "trousers", ...)
  std::string frame_joint;  // asset joint whose bind frame `local` and `comb` are in; "" world
  // Density multiplier in [0, 1] where strands grow; empty: everywhere on the emitter.
  std::function<double(const EmitterPoint&)> mask;

  double density = 20000.0;        // children per square metre of (masked) emitter
  double guides_per_child = 0.02;  // guides per child
  double length = 0.1;             // metres
  double length_variation = 0.3;   // +-fraction, per strand
  anim::Vec3 comb{0, 0, -1};       // direction strands are combed towards (frame_joint's frame)
  double comb_weight = 0.5;        // 0: straight out along the normal, 1: along comb
  double droop = 0.3;              // the tip's sag towards the ground, as a fraction of length
  double clump = 0.5;              // 0: children keep their own place; 1: tips meet the guide's
  double clump_shape = 1.0;        // the pull grows as s^clump_shape along the strand
  double curl_radius = 0.0;        // metres (grows from 0 at the root)
  double curl_turns = 0.0;         // turns from root to tip
  double radius_root = 0.0006;     // metres
  double radius_tip = 0.0001;
  std::array<float, 3> colour{0.9f, 0.9f, 0.9f};  // linear RGB
  double colour_variation = 0.1;  // +-fraction per strand (half of it shared by its clump)
};

struct CostumeScheme;

// The default groom of the generated cast, in the scheme's fur colours (regions for primitives a
// shot's own characters lack grow nothing).
std::vector<GroomRegion> default_groom_regions();
std::vector<GroomRegion> default_groom_regions(const CostumeScheme& scheme);

// A frame's fur: every strand's points at every motion step.
struct Strands {
  int points_per_strand = 0;
  // [step][4 * (strand * points_per_strand + k)]: x, y, z (world, z up) and radius, root first.
  std::vector<std::vector<float>> xyzr_per_step;
  std::vector<std::uint16_t> region;  // per strand: index into regions / materials
  std::vector<float> colour;          // 3 per strand, linear RGB in (0, 1]
  std::vector<std::string> region_names, region_materials;

  std::size_t strand_count() const { return region.size(); }
};

class Groom {
 public:
  static constexpr int kPointsPerStrand = 6;

  // Grooms `regions` on `cast`'s bind meshes. Throws std::invalid_argument naming the region
  // for a control out of range.
  explicit Groom(const Cast& cast, std::vector<GroomRegion> regions = default_groom_regions());

  // The strands on a frame's skinned meshes (skin_frame of cast.members(), same order).
  Strands strands(const FrameMeshes& frame) const;
  // Reuses `out`'s buffers.
  void strands_into(const FrameMeshes& frame, Strands& out) const;

  const std::vector<GroomRegion>& regions() const { return regions_; }
  std::size_t strand_count() const { return roots_.size(); }
  std::size_t guide_count() const { return guides_; }

  // Where a strand is bound: a triangle of a frame mesh and barycentrics of its 2nd and 3rd
  // vertices.
  struct Root {
    std::uint32_t mesh = 0;      // index into a FrameMeshes step's meshes
    std::uint32_t triangle = 0;  // index of its first index / 3
    float b1 = 0, b2 = 0;
  };
  const std::vector<Root>& roots() const { return roots_; }

 private:
  std::vector<GroomRegion> regions_;
  std::vector<Root> roots_;
  std::vector<std::uint16_t> region_of_;
  std::vector<float> colour_;
  std::vector<float> shape_;   // per strand, points 1.. in its root frame: 3 * (P - 1) floats
  std::vector<float> radius_;  // per region, per point
  std::size_t guides_ = 0;
};

}  // namespace liondance::cast
