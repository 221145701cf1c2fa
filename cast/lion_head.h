#pragma once
// The lion head: a head that acts. A large shell with a big mouth whose lower jaw hinges open,
// eyes with upper eyelids that close over them, ears that swing, brows that rise and knit, a
// horn and a round mirror on the forehead. The moving parts are anchors of the rig
// (lion_rig.h: lion_jaw, lion_eyelid_l/r, lion_ear_l/r, lion_brow) hung from the head prop,
// posed from the HeadActing channels; everything else is rigid on lion_head.
//
// Head frame: the prop's (origin at its centre, x forward, y to the lion's left, z up), metres.

#include <vector>

#include "anim/math.h"
#include "anim/performance.h"
#include "cast/character_asset.h"
#include "cast/lion_rig.h"

namespace liondance::cast {

// A head part's pivot in the head frame at rest (HeadActing{}): its translation is the hinge,
// its rotation the part's own axes (x along the hinge's turn for the jaw, eyelids and brow; z
// up the ear for the ears).
anim::Transform head_part_rest(int anchor);
// The part's frame in the head frame, posed by the channels.
anim::Transform head_part_local(int anchor, const HeadActing& acting);

// The head's acting at time t when nothing drives it: a blink every few seconds (sometimes
// twice), ears that flick now and then, the jaw breathing a little and opening wide with the
// brows raised through each of the head dancer's jumps. A pure function of the performance and
// t (any frame alone gives the same channels).
HeadActing default_head_acting(const anim::Performance& performance, double t);

// The joints the head's primitives are skinned to (indices into the asset's joints).
struct HeadJoints {
  int head = 0;
  int jaw = 0;
  int eyelid_l = 0, eyelid_r = 0;
  int ear_l = 0, ear_r = 0;
  int brow = 0;
};

// Appends the head's materials and primitives (lion_head, lion_jaw, lion_mouth, lion_tongue,
// lion_teeth, lion_nose, lion_eyes, lion_pupils, lion_eyelids, lion_brows, lion_ears,
// lion_horn, lion_mirror, lion_mirror_rim), modelled at `head` (the prop's bind transform).
// `fur` is the material of the shell, jaw and ears.
void add_lion_head(CharacterAsset& asset, const anim::Transform& head, const HeadJoints& joints,
                   int fur);

// Where the head's surfaces lie, in the head frame, for the groom: the shell (a superellipsoid
// of these radii and exponent about its centre) and the jaw's underside.
struct HeadShape {
  anim::Vec3 shell_centre{0.0, 0.0, 0.04};
  anim::Vec3 shell_radii{0.30, 0.26, 0.20};
  double shell_exponent = 2.6;
  anim::Vec3 jaw_centre{0.11, 0.0, -0.16};
  anim::Vec3 jaw_radii{0.21, 0.19, 0.055};
  double jaw_exponent = 3.0;
};
inline constexpr HeadShape kHeadShape{};

}  // namespace liondance::cast
