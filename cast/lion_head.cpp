#include "cast/lion_head.h"

#include <algorithm>
#include <cstdint>

#include "cast/mesh_builder.h"

namespace liondance::cast {

using anim::clamp01;
using anim::det_atan2;
using anim::Flight;
using anim::kHeadDancer;
using anim::kPi;
using anim::normalize;
using anim::Performance;
using anim::Quat;
using anim::rot_x;
using anim::rot_y;
using anim::rotate;
using anim::smooth5;
using anim::Transform;
using anim::Vec3;
using detail::add_material;
using detail::PartBuilder;

namespace {

// Pivots, head frame.
constexpr Vec3 kJawHinge{-0.06, 0.0, -0.11};  // behind the mouth, under the eyes
constexpr double kEyeX = 0.255, kEyeY = 0.125, kEyeZ = 0.06;
constexpr double kEyeRadius = 0.055;
constexpr double kLidRadius = 0.066;  // clear of the pupil's front (eye centre + 0.061)
constexpr double kLidTilt = 0.45;     // the open lid's pole leans back so the eye looks out
constexpr Vec3 kEarBase{-0.05, 0.19, 0.19};
constexpr double kEarSplay = 0.55;  // radians each ear leans out at rest
constexpr Vec3 kBrowPivot{0.08, 0.0, 0.15};
constexpr double kBrowTurn = 0.18;   // radians at brow = 1
constexpr double kBrowLift = 0.012;  // metres at brow = 1

// A number in [0, 1) from an integer and a salt (splitmix64): the acting's timing, the same on
// every machine.
double hash01(std::int64_t k, std::uint64_t salt) {
  std::uint64_t z =
      static_cast<std::uint64_t>(k) * 0x9E3779B97F4A7C15ull + salt * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return double(z >> 11) * (1.0 / 9007199254740992.0);
}

// A blink dt seconds after it starts: shut in 70 ms, held 30 ms, open in 140 ms.
double blink_shape(double dt) {
  if (dt < 0.0 || dt > 0.24) return 0.0;
  if (dt < 0.07) return smooth5(dt / 0.07);
  if (dt < 0.10) return 1.0;
  return 1.0 - smooth5((dt - 0.10) / 0.14);
}

// How far into the head dancer's jump the lion is: rising through the push, 1 in the air,
// falling through the absorption.
double jump_amount(const Performance& performance, double t) {
  double amount = 0.0;
  for (const Flight& f : performance.flights()) {
    if (f.dancer != kHeadDancer || t < f.t_crouch || t > f.t_absorbed) continue;
    double a = 1.0;
    if (t < f.t_off) a = smooth5((t - f.t_crouch) / std::max(f.t_off - f.t_crouch, 1e-6));
    if (t > f.t_land) a = 1.0 - smooth5((t - f.t_land) / std::max(f.t_absorbed - f.t_land, 1e-6));
    amount = std::max(amount, a);
  }
  return amount;
}

void append(SkinPrimitive& into, const SkinPrimitive& part) {
  const auto base = static_cast<std::uint32_t>(into.vertex_count());
  into.positions.insert(into.positions.end(), part.positions.begin(), part.positions.end());
  into.normals.insert(into.normals.end(), part.normals.begin(), part.normals.end());
  into.uvs.insert(into.uvs.end(), part.uvs.begin(), part.uvs.end());
  into.joints.insert(into.joints.end(), part.joints.begin(), part.joints.end());
  into.weights.insert(into.weights.end(), part.weights.begin(), part.weights.end());
  for (std::uint32_t i : part.indices)
    into.indices.push_back(base + i);
}

}  // namespace

Transform head_part_rest(int anchor) {
  switch (anchor) {
    case kAnchorJaw:
      return {kJawHinge, {}};
    case kAnchorEyelidL:
      return {{kEyeX, kEyeY, kEyeZ}, rot_y(-kLidTilt)};
    case kAnchorEyelidR:
      return {{kEyeX, -kEyeY, kEyeZ}, rot_y(-kLidTilt)};
    case kAnchorEarL:
      return {kEarBase, rot_x(-kEarSplay)};
    case kAnchorEarR:
      return {{kEarBase.x, -kEarBase.y, kEarBase.z}, rot_x(kEarSplay)};
    case kAnchorBrow:
      return {kBrowPivot, {}};
    default:
      return {};
  }
}

Transform head_part_local(int anchor, const HeadActing& a) {
  const Transform rest = head_part_rest(anchor);
  // Positive rot_y turns a part's front down (x towards -z).
  switch (anchor) {
    case kAnchorJaw:
      return rest * Transform{{}, rot_y(std::clamp(a.jaw_open, 0.0, kMaxJawOpen))};
    case kAnchorEyelidL:
      return rest * Transform{{}, rot_y(clamp01(a.blink_l) * (0.5 * kPi + kLidTilt))};
    case kAnchorEyelidR:
      return rest * Transform{{}, rot_y(clamp01(a.blink_r) * (0.5 * kPi + kLidTilt))};
    case kAnchorEarL:
      return rest * Transform{{}, rot_x(-a.ear_l)};
    case kAnchorEarR:
      return rest * Transform{{}, rot_x(a.ear_r)};
    case kAnchorBrow: {
      const double b = std::clamp(a.brow, -1.0, 1.0);
      return rest * Transform{{0, 0, kBrowLift * b}, rot_y(-kBrowTurn * b)};
    }
    default:
      return rest;
  }
}

HeadActing default_head_acting(const Performance& performance, double t) {
  HeadActing a;
  // Blinks: one in each 3.4 s slot at a hashed moment, a quarter of them doubled.
  constexpr double kBlinkSlot = 3.4;
  const auto slot = static_cast<std::int64_t>(std::floor(t / kBlinkSlot));
  double blink = 0.0;
  for (std::int64_t k = slot - 1; k <= slot; ++k) {
    const double at = k * kBlinkSlot + 0.4 + 2.4 * hash01(k, 1);
    blink = std::max(blink, blink_shape(t - at));
    if (hash01(k, 2) < 0.25) blink = std::max(blink, blink_shape(t - at - 0.32));
  }
  a.blink_l = a.blink_r = blink;

  // Ear flicks: one in each 2.3 s slot, the left, the right or both ears.
  constexpr double kEarSlot = 2.3, kFlick = 0.35;
  const auto ear_slot = static_cast<std::int64_t>(std::floor(t / kEarSlot));
  for (std::int64_t k = ear_slot - 1; k <= ear_slot; ++k) {
    const double at = k * kEarSlot + 0.3 + 1.6 * hash01(k, 3);
    const double flick = (0.25 + 0.2 * hash01(k, 5)) * anim::bump3((t - at) / kFlick);
    const double which = hash01(k, 4);
    if (which < 0.7) a.ear_l += flick;
    if (which >= 0.4) a.ear_r += flick;
  }

  // The jaw breathes and opens in jumps; the brows rise with it and dip in a blink; the ears
  // prick up in the air.
  const double jump = jump_amount(performance, t);
  a.jaw_open =
      std::min(kMaxJawOpen, 0.04 + 0.03 * (0.5 - 0.5 * det_cos(2 * kPi * t / 2.9)) + 0.38 * jump);
  a.brow = std::clamp(0.7 * jump + 0.1 * det_sin(2 * kPi * t / 4.1) - 0.25 * blink, -1.0, 1.0);
  a.ear_l -= 0.25 * jump;
  a.ear_r -= 0.25 * jump;
  return a;
}

void add_lion_head(CharacterAsset& asset, const Transform& head, const HeadJoints& j, int fur) {
  // In the order the primitives first use them (as a reader of the file meets them).
  const int mouth = add_material(asset, "lion_mouth", {0.35f, 0.02f, 0.04f, 1.0f}, 0.6f);
  const int tongue = add_material(asset, "lion_tongue", {0.70f, 0.16f, 0.20f, 1.0f}, 0.45f);
  const int teeth = add_material(asset, "lion_teeth", {0.90f, 0.88f, 0.80f, 1.0f}, 0.35f);
  const int nose = add_material(asset, "lion_nose", {0.85f, 0.35f, 0.28f, 1.0f}, 0.5f);
  const int eye = add_material(asset, "lion_eye", {0.92f, 0.92f, 0.88f, 1.0f}, 0.3f);
  const int pupil = add_material(asset, "lion_pupil", {0.02f, 0.02f, 0.02f, 1.0f}, 0.2f);
  const int trim = add_material(asset, "lion_trim", {0.90f, 0.68f, 0.18f, 1.0f}, 0.45f, 0.3f);
  const int brow = add_material(asset, "lion_brow", {0.90f, 0.88f, 0.80f, 1.0f}, 0.9f);
  const int horn = add_material(asset, "lion_horn", {0.85f, 0.65f, 0.15f, 1.0f}, 0.35f, 0.6f);
  // A round mirror to scare spirits: a near-perfect reflector.
  const int mirror = add_material(asset, "lion_mirror", {0.95f, 0.95f, 0.95f, 1.0f}, 0.04f, 1.0f);

  auto at = [&](Vec3 local, Quat r = {}) { return head * Transform{local, r}; };
  auto part = [&](PartBuilder& b, const char* name, int material, int joint) {
    SkinPrimitive p = b.finish(name, material);
    detail::skin_rigid(p, joint);
    return p;
  };
  auto emit = [&](PartBuilder& b, const char* name, int material, int joint) {
    asset.primitives.push_back(part(b, name, material, joint));
  };
  const HeadShape& shape = kHeadShape;

  // The shell: the cranium and the muzzle over the mouth.
  {
    PartBuilder b;
    b.add_superellipsoid(at(shape.shell_centre), shape.shell_radii, shape.shell_exponent, 20, 40);
    b.add_ellipsoid(at({0.25, 0.0, -0.045}), {0.09, 0.18, 0.065}, 10, 28);
    emit(b, "lion_head", fur, j.head);
  }
  // The lower jaw and what rides on it.
  {
    PartBuilder b;
    b.add_superellipsoid(at(shape.jaw_centre), shape.jaw_radii, shape.jaw_exponent, 12, 32);
    emit(b, "lion_jaw", fur, j.jaw);
  }
  {
    PartBuilder b;
    b.add_ellipsoid(at({0.15, 0.0, -0.125}), {0.15, 0.175, 0.055}, 10, 24);
    emit(b, "lion_mouth", mouth, j.head);
  }
  {
    PartBuilder b;
    b.add_ellipsoid(at({0.15, 0.0, -0.112}), {0.11, 0.09, 0.02}, 6, 16);
    emit(b, "lion_tongue", tongue, j.jaw);
  }
  {
    const Vec3 down = rotate(head.rotation, {0, 0, -1});
    PartBuilder upper, lower;
    for (double y : {0.10, -0.10})
      upper.add_cone(head.apply({0.29, y, -0.085}), down, 0.035, 0.012, 8);
    for (double y : {0.12, -0.12})
      lower.add_cone(head.apply({0.28, y, -0.125}), -down, 0.03, 0.011, 8);
    SkinPrimitive p = part(upper, "lion_teeth", teeth, j.head);
    append(p, part(lower, "lion_teeth", teeth, j.jaw));
    asset.primitives.push_back(p);
  }
  {
    PartBuilder b;
    b.add_ellipsoid(at({0.33, 0.0, 0.005}), {0.04, 0.055, 0.035}, 8, 16);
    emit(b, "lion_nose", nose, j.head);
  }
  // Eyes, and the upper lids: hemispherical shells round each eye, the pole leaning back when
  // open, turned forward over the eye to close.
  {
    PartBuilder eyes, pupils;
    for (double y : {kEyeY, -kEyeY}) {
      eyes.add_ellipsoid(at({kEyeX, y, kEyeZ}), {kEyeRadius, kEyeRadius, kEyeRadius}, 12, 24);
      pupils.add_ellipsoid(at({kEyeX + 0.045, y, kEyeZ}), {0.016, 0.026, 0.026}, 6, 12);
    }
    emit(eyes, "lion_eyes", eye, j.head);
    emit(pupils, "lion_pupils", pupil, j.head);
  }
  {
    SkinPrimitive lids;
    for (int side = 0; side < 2; ++side) {
      const Transform lid = head * head_part_rest(side == 0 ? kAnchorEyelidL : kAnchorEyelidR);
      PartBuilder b;
      b.add_sheet(
          [&](double u, double v) {
            const double phi = 2 * kPi * u, theta = 0.51 * kPi * v;
            return lid.apply(kLidRadius * Vec3{det_sin(theta) * det_cos(phi),
                                               det_sin(theta) * det_sin(phi), det_cos(theta)});
          },
          24, 8);
      SkinPrimitive p = part(b, "lion_eyelids", trim, side == 0 ? j.eyelid_l : j.eyelid_r);
      if (side == 0)
        lids = p;
      else
        append(lids, p);
    }
    asset.primitives.push_back(lids);
  }
  // Brows: white tufts over the eyes, their outer ends lower.
  {
    PartBuilder b;
    for (double y : {0.135, -0.135})
      b.add_ellipsoid(at({0.245, y, 0.15}, rot_x(y > 0 ? 0.25 : -0.25)), {0.05, 0.065, 0.03}, 6,
                      14);
    emit(b, "lion_brows", brow, j.brow);
  }
  // Ears: flat leaves splayed out from their bases, lined in gold.
  {
    SkinPrimitive ears, linings;
    for (int side = 0; side < 2; ++side) {
      const Transform base = head * head_part_rest(side == 0 ? kAnchorEarL : kAnchorEarR);
      const int joint = side == 0 ? j.ear_l : j.ear_r;
      PartBuilder outer, inner;
      outer.add_ellipsoid(base * Transform{{0, 0, 0.075}, {}}, {0.018, 0.055, 0.085}, 8, 16);
      inner.add_ellipsoid(base * Transform{{0.009, 0, 0.08}, {}}, {0.012, 0.038, 0.06}, 6, 12);
      SkinPrimitive o = part(outer, "lion_ears", fur, joint);
      SkinPrimitive i = part(inner, "lion_ear_linings", trim, joint);
      if (side == 0) {
        ears = o, linings = i;
      } else {
        append(ears, o), append(linings, i);
      }
    }
    asset.primitives.push_back(ears);
    asset.primitives.push_back(linings);
  }
  // The horn on the forehead, and the mirror below it in a gold rim.
  {
    PartBuilder b;
    b.add_cone(head.apply({0.12, 0.0, 0.22}), rotate(head.rotation, normalize(Vec3{0.5, 0, 1})),
               0.15, 0.035, 16);
    emit(b, "lion_horn", horn, j.head);
  }
  {
    const Quat facing = rot_y(det_atan2(0.78, 0.62));  // the frame's z along the forehead's normal
    const Vec3 n = rotate(facing, {0, 0, 1});
    const Vec3 centre{0.262, 0.0, 0.17};
    PartBuilder glass, rim;
    glass.add_ellipsoid(at(centre + 0.004 * n, facing), {0.055, 0.055, 0.006}, 8, 32);
    rim.add_ellipsoid(at(centre - 0.002 * n, facing), {0.068, 0.068, 0.009}, 8, 32);
    emit(glass, "lion_mirror", mirror, j.head);
    emit(rim, "lion_mirror_rim", horn, j.head);
  }
}

}  // namespace liondance::cast
