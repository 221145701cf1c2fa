#include "cast/asset_generator.h"

#include <algorithm>
#include <cmath>

#include "cast/costume_pattern.h"
#include "cast/lion_head.h"
#include "cast/mesh_builder.h"

namespace liondance::cast {

using anim::clamp01;
using anim::distance;
using anim::inverse;
using anim::joint_name;
using anim::joint_parent;
using anim::kChest;
using anim::kHead;
using anim::kJointCount;
using anim::kLHip;
using anim::kLShoulder;
using anim::kPelvis;
using anim::kPi;
using anim::kRHip;
using anim::kRShoulder;
using anim::lerp;
using anim::make_skeleton;
using anim::Mat4;
using anim::normalize;
using anim::rotate;
using anim::Skeleton;
using anim::smooth5;
using anim::to_mat4;
using anim::Transform;
using anim::Vec3;

namespace {

using detail::add_material;
using detail::Bone;
using detail::PartBuilder;
using detail::Ring;

// Appends `part` to `into` (same material).
void append(SkinPrimitive& into, const SkinPrimitive& part) {
  const std::uint32_t base = static_cast<std::uint32_t>(into.vertex_count());
  into.positions.insert(into.positions.end(), part.positions.begin(), part.positions.end());
  into.normals.insert(into.normals.end(), part.normals.begin(), part.normals.end());
  into.uvs.insert(into.uvs.end(), part.uvs.begin(), part.uvs.end());
  into.joints.insert(into.joints.end(), part.joints.begin(), part.joints.end());
  into.weights.insert(into.weights.end(), part.weights.begin(), part.weights.end());
  for (std::uint32_t i : part.indices)
    into.indices.push_back(base + i);
}

Mat4f to_mat4f(const Transform& t) {
  const Mat4 m = to_mat4(t);
  Mat4f out;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      out[4 * c + r] = float(m.m[c][r]);
  return out;
}

// Skin joints from rig transforms: rest_local relative to the parent, inverse bind from the
// world transform.
void add_joint(CharacterAsset& asset, const std::string& name, int parent,
               const std::vector<Transform>& world, const Transform& t) {
  SkinJoint j;
  j.name = name;
  j.parent = parent;
  j.rest_local = to_mat4f(parent >= 0 ? inverse(world[parent]) * t : t);
  j.inverse_bind = to_mat4f(inverse(t));
  asset.joints.push_back(j);
}

constexpr int kSegments = 16;

}  // namespace

CharacterAsset generate_dancer(const Skeleton& skeleton) {
  CharacterAsset asset;
  asset.name = "dancer";
  const LionRig rig = dancer_rest_rig(skeleton);
  const auto& w = rig.head;
  std::vector<Transform> world(w.begin(), w.end());
  for (int j = 0; j < kJointCount; ++j)
    add_joint(asset, joint_name(j), joint_parent(j), world, w[j]);

  const double s = skeleton.scale();
  auto P = [&](int j) { return w[j].translation; };
  const Vec3 up{0, 0, 1}, fwd{1, 0, 0};
  const Vec3 toe_dir{skeleton.foot_length() * 0.7, 0, -skeleton.ankle_height()};

  // The bones weights are measured against.
  const Bone pelvis_bone{kPelvis, P(kPelvis) - Vec3{0, 0, 0.05 * s}, P(kChest)};
  const Bone chest_bone{kChest, P(kChest), P(kHead)};
  const Bone head_bone{kHead, P(kHead), P(kHead) + Vec3{0, 0, 0.22 * s}};
  auto arm = [&](int shoulder) {
    return std::vector<Bone>{
        {shoulder, P(shoulder), P(shoulder + 1)},
        {shoulder + 1, P(shoulder + 1), P(shoulder + 2)},
        {shoulder + 2, P(shoulder + 2), P(shoulder + 2) - Vec3{0, 0, 0.16 * s}}};
  };
  auto leg = [&](int hip) {
    return std::vector<Bone>{{hip, P(hip), P(hip + 1)},
                             {hip + 1, P(hip + 1), P(hip + 2)},
                             {hip + 2, P(hip + 2), P(hip + 2) + toe_dir}};
  };
  auto join = [](std::vector<Bone> a, const std::vector<Bone>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  constexpr double kPower = 4.0;

  const int shirt = add_material(asset, "dancer_shirt", {0.75f, 0.62f, 0.12f, 1.0f}, 0.7f);
  const int skin = add_material(asset, "dancer_skin", {0.62f, 0.42f, 0.30f, 1.0f}, 0.55f);
  const int trousers = add_material(asset, "dancer_trousers", {0.70f, 0.06f, 0.05f, 1.0f}, 0.9f);
  const int shoes = add_material(asset, "dancer_shoes", {0.05f, 0.05f, 0.05f, 1.0f}, 0.5f);

  // Body: torso from the belt to the neck, and sleeves to the wrists.
  SkinPrimitive body;
  body.name = "body";
  body.material = shirt;
  {
    PartBuilder torso;
    const double neck = P(kHead).z;
    torso.add_sweep({{P(kPelvis) + Vec3{0, 0, 0.02 * s}, 0.11 * s, 0.16 * s},
                     {P(kChest), 0.115 * s, 0.165 * s},
                     {Vec3{0, 0, P(kLShoulder).z - 0.03 * s}, 0.11 * s, 0.19 * s},
                     {Vec3{0, 0, neck - 0.015 * s}, 0.065 * s, 0.075 * s}},
                    fwd, 2 * kSegments, true, true);
    SkinPrimitive p = torso.finish("torso", shirt);
    detail::skin_to_bones(p, {pelvis_bone, chest_bone, head_bone}, kPower);
    append(body, p);
    for (int shoulder : {kLShoulder, kRShoulder}) {
      PartBuilder sleeve;
      sleeve.add_sweep({{P(shoulder) + Vec3{0, 0, 0.01 * s}, 0.055 * s, 0.055 * s},
                        {P(shoulder + 1), 0.045 * s, 0.045 * s},
                        {P(shoulder + 2) + Vec3{0, 0, 0.02 * s}, 0.038 * s, 0.036 * s}},
                       fwd, kSegments, true, true);
      p = sleeve.finish("sleeve", shirt);
      detail::skin_to_bones(p, join({chest_bone}, arm(shoulder)), kPower);
      append(body, p);
    }
  }
  asset.primitives.push_back(body);

  // Skin: neck, head, hands.
  SkinPrimitive bare;
  bare.name = "skin";
  bare.material = skin;
  {
    PartBuilder head;
    head.add_sweep({{P(kHead) - Vec3{0, 0, 0.03 * s}, 0.05 * s, 0.05 * s},
                    {P(kHead) + Vec3{0, 0, 0.07 * s}, 0.048 * s, 0.048 * s}},
                   fwd, kSegments, false, false);
    head.add_ellipsoid({P(kHead) + Vec3{0.015 * s, 0, 0.14 * s}, {}}, Vec3{0.1, 0.08, 0.12} * s, 12,
                       2 * kSegments);
    SkinPrimitive p = head.finish("head", skin);
    detail::skin_to_bones(p, {chest_bone, head_bone}, kPower);
    append(bare, p);
    for (int shoulder : {kLShoulder, kRShoulder}) {
      PartBuilder hand;
      hand.add_ellipsoid({P(shoulder + 2) - Vec3{0, 0, 0.075 * s}, {}},
                         Vec3{0.045, 0.022, 0.075} * s, 8, kSegments);
      p = hand.finish("hand", skin);
      detail::skin_to_bones(p, arm(shoulder), kPower);
      append(bare, p);
    }
  }
  asset.primitives.push_back(bare);

  // Trousers: seat and legs to just above the ankles.
  SkinPrimitive pants;
  pants.name = "trousers";
  pants.material = trousers;
  {
    PartBuilder seat;
    seat.add_sweep({{P(kPelvis) + Vec3{0, 0, 0.07 * s}, 0.115 * s, 0.165 * s},
                    {P(kPelvis) - Vec3{0, 0, 0.04 * s}, 0.12 * s, 0.17 * s},
                    {P(kPelvis) - Vec3{0, 0, 0.12 * s}, 0.10 * s, 0.15 * s}},
                   fwd, 2 * kSegments, true, true);
    SkinPrimitive p = seat.finish("seat", trousers);
    detail::skin_to_bones(p, join(join({pelvis_bone}, leg(kLHip)), leg(kRHip)), kPower);
    append(pants, p);
    for (int hip : {kLHip, kRHip}) {
      PartBuilder leg_part;
      const Vec3 side{0, hip == kLHip ? 0.02 * s : -0.02 * s, 0};
      leg_part.add_sweep({{P(hip) + side + Vec3{0, 0, -0.02 * s}, 0.085 * s, 0.085 * s},
                          {lerp(P(hip), P(hip + 1), 0.5) + 0.5 * side, 0.075 * s, 0.075 * s},
                          {P(hip + 1), 0.062 * s, 0.062 * s},
                          {lerp(P(hip + 1), P(hip + 2), 0.5), 0.058 * s, 0.058 * s},
                          {P(hip + 2) + Vec3{0, 0, 0.05 * s}, 0.05 * s, 0.05 * s}},
                         fwd, kSegments, true, true);
      p = leg_part.finish("leg", trousers);
      detail::skin_to_bones(p, join({pelvis_bone}, leg(hip)), kPower);
      append(pants, p);
    }
  }
  asset.primitives.push_back(pants);

  // Shoes: rounded boxes on the soles, rigid on the ankles.
  SkinPrimitive feet;
  feet.name = "shoes";
  feet.material = shoes;
  for (int hip : {kLHip, kRHip}) {
    PartBuilder shoe;
    const double fl = skeleton.foot_length(), fw = skeleton.foot_width(),
                 ah = skeleton.ankle_height();
    shoe.add_superellipsoid({P(hip + 2) + Vec3{0.22 * fl, 0, -0.35 * ah}, {}},
                            Vec3{0.56 * fl, 0.6 * fw, 0.65 * ah}, 3.0, 8, 2 * kSegments);
    shoe.add_sweep({{P(hip + 2) - Vec3{0, 0, 0.02 * s}, 0.045 * s, 0.042 * s},
                    {P(hip + 2) + Vec3{0, 0, 0.07 * s}, 0.047 * s, 0.047 * s}},
                   fwd, kSegments, false, false);
    SkinPrimitive p = shoe.finish("shoe", shoes);
    detail::skin_to_bones(p, {{hip + 2, P(hip + 2), P(hip + 2) + toe_dir}}, kPower);
    append(feet, p);
  }
  asset.primitives.push_back(feet);
  (void)up;
  return asset;
}

CharacterAsset generate_lion_costume(const LionRig& bind) {
  return generate_lion_costume(bind, default_costume_scheme());
}

CharacterAsset generate_lion_costume(const LionRig& bind, const CostumeScheme& scheme) {
  CharacterAsset asset;
  asset.name = "lion_costume";

  // Skin joints, one hierarchy rooted at the head dancer's pelvis (only the bind transforms
  // matter: at run time each joint follows its rig target); the head's moving parts hang from
  // lion_head.
  const RigTarget targets[] = {
      {RigTarget::kHeadDancer, kPelvis},     {RigTarget::kAnchor, kAnchorHeadShoulders},
      {RigTarget::kAnchor, kAnchorLionHead}, {RigTarget::kTailDancer, kPelvis},
      {RigTarget::kAnchor, kAnchorTailBack}, {RigTarget::kAnchor, kAnchorLionTail},
      {RigTarget::kAnchor, kAnchorJaw},      {RigTarget::kAnchor, kAnchorEyelidL},
      {RigTarget::kAnchor, kAnchorEyelidR},  {RigTarget::kAnchor, kAnchorEarL},
      {RigTarget::kAnchor, kAnchorEarR},     {RigTarget::kAnchor, kAnchorBrow},
  };
  const int parents[] = {-1, 0, 1, 0, 3, 3, 2, 2, 2, 2, 2, 2};
  enum { kJHeadPelvis, kJHeadShoulders, kJLionHead, kJTailPelvis, kJTailBack, kJLionTail };
  std::vector<Transform> world;
  for (const RigTarget& t : targets)
    world.push_back(rig_transform(bind, t));
  for (std::size_t i = 0; i < std::size(targets); ++i)
    add_joint(asset, rig_target_name(targets[i]), parents[i], world, world[i]);

  const int fur = add_material(asset, "lion_fur",
                               {scheme.head[0], scheme.head[1], scheme.head[2], 1.0f}, 0.85f);
  // The head (lion_head.h), modelled at its bind place.
  const Transform& head = bind.anchors[kAnchorLionHead];
  add_lion_head(asset, head, {kJLionHead, 6, 7, 8, 9, 10, 11}, fur);
  // The cloth: its scheme's pattern as a texture (the factor white), with a satin sheen.
  const int cloth = add_material(asset, "lion_cloth", {1.0f, 1.0f, 1.0f, 1.0f}, 0.9f);
  asset.materials[cloth].base_color_texture =
      std::make_shared<const TextureImage>(cloth_texture(scheme));
  asset.materials[cloth].sheen_color = {0.6f, 0.5f, 0.3f};
  asset.materials[cloth].sheen_roughness = 0.4f;

  // The body cloth: a sheet draped along a spine curve from the head's back rim, over the
  // head dancer's back and the tail dancer, to the tail end. u runs along, v across.
  // Knots of the spine (the cloth's top line), clear of both dancers' crowns and backs.
  const Vec3 rim = head.apply({-0.28, 0, 0.0});
  const Vec3 shoulders = bind.anchors[kAnchorHeadShoulders].translation;
  const Vec3 back = bind.anchors[kAnchorTailBack].translation;
  const Vec3 crown_h = bind.head[kHead].apply({0.02, 0, 0.26});
  const Vec3 crown_t = bind.tail[kHead].apply({0.02, 0, 0.26});
  const Vec3 tail_end = bind.anchors[kAnchorLionTail].translation;
  const Vec3 tail_pelvis = bind.tail[kPelvis].translation;
  const double y = 0.5 * (shoulders.y + back.y);
  const Vec3 knots[] = {
      rim,
      {shoulders.x - 0.05, y, std::max(crown_h.z, shoulders.z) + 0.10},
      {0.5 * (shoulders.x + back.x), y,
       std::max({crown_t.z, back.z, bind.head[kPelvis].translation.z + 0.35}) + 0.12},
      {back.x, y, std::max(back.z, crown_t.z) + 0.14},
      {tail_pelvis.x - 0.22, y, tail_pelvis.z + 0.22},
      tail_end,
  };
  constexpr int kKnots = static_cast<int>(std::size(knots));
  // Centripetal-free uniform Catmull-Rom through the knots.
  auto spine = [&](double u) {
    const double x = u * (kKnots - 1);
    const int i = std::min(static_cast<int>(x), kKnots - 2);
    const double t = x - i;
    const Vec3 p0 = knots[std::max(i - 1, 0)], p1 = knots[i], p2 = knots[i + 1],
               p3 = knots[std::min(i + 2, kKnots - 1)];
    const double t2 = t * t, t3 = t2 * t;
    return 0.5 * ((2.0 * p1) + (p2 - p0) * t + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t2 +
                  (3.0 * p1 - p0 - 3.0 * p2 + p3) * t3);
  };
  // Half width and drop of the cross-section along u.
  auto half_width = [](double u) {
    return 0.22 + 0.14 * smooth5(u / 0.2) - 0.20 * smooth5((u - 0.7) / 0.3);
  };
  auto drop = [](double u) {
    return 0.25 + 0.30 * smooth5(u / 0.2) - 0.40 * smooth5((u - 0.7) / 0.3);
  };
  // u is the arc-length fraction along the spine (the spline's own parameter s slows down at
  // its ends, which made the last rows of quads millimetres long): a table of s against length.
  constexpr int kArc = 2000;
  std::vector<double> arc(kArc + 1, 0.0);
  for (int i = 1; i <= kArc; ++i)
    arc[i] = arc[i - 1] + distance(spine(double(i) / kArc), spine(double(i - 1) / kArc));
  auto s_of_u = [&](double u) {
    const double target = u * arc[kArc];
    const int i = int(std::lower_bound(arc.begin(), arc.end(), target) - arc.begin());
    if (i <= 0) return 0.0;
    if (i > kArc) return 1.0;
    const double f = (target - arc[i - 1]) / std::max(arc[i] - arc[i - 1], 1e-12);
    return (i - 1 + f) / kArc;
  };
  auto u_of_s = [&](double s) { return arc[std::lround(s * kArc)] / arc[kArc]; };
  auto surface = [&](double u, double v) {
    const double beta = (v - 0.5) * 2.0 * 0.55 * kPi;  // a little past vertical at the hems
    const double sp = s_of_u(u);
    const Vec3 c = spine(sp);
    return Vec3{c.x, c.y + half_width(sp) * det_sin(beta), c.z - drop(sp) * (1.0 - det_cos(beta))};
  };
  // Weights along u: each carrier holds the cloth at its own u and hands it over linearly to
  // the next (a partition of unity with the smallest steepest slope, so the cloth between two
  // carriers stretches evenly instead of tearing where the weights switch).
  struct Carrier {
    int joint;
    double u;
  };
  // All but the rigid head turn with their dancer's heading only (lion_rig.h): mixing a full
  // trunk rotation into the hand-over tears the hem when the hips roll.
  // Each at its knot of the spine (knot k at s = k / 5), in arc-length u.
  const Carrier carriers[] = {{kJLionHead, 0.0},
                              {kJHeadShoulders, u_of_s(0.2)},
                              {kJTailBack, u_of_s(0.6)},
                              {kJLionTail, 1.0}};
  auto along = [&](double u) {
    detail::WeightCandidates c;
    for (std::size_t k = 0; k + 1 < std::size(carriers); ++k) {
      const Carrier &a = carriers[k], &b = carriers[k + 1];
      if (u < a.u || u > b.u) continue;
      const double f = (u - a.u) / (b.u - a.u);
      c.push_back({a.joint, 1.0 - f});
      c.push_back({b.joint, f});
      break;
    }
    return c;
  };
  {
    PartBuilder b;
    constexpr int kNu = 48, kNv = 24;
    b.add_sheet(surface, kNu, kNv);
    SkinPrimitive p = b.finish("lion_cloth", cloth);
    // The sheet's texture u is its parameter along the spine.
    detail::skin_with(p, [&](std::size_t v, Vec3) { return along(p.uvs[2 * v]); });
    asset.primitives.push_back(p);
  }
  {
    // The tail: a tapering tube from the cloth's end, hanging down and out.
    PartBuilder b;
    const Vec3 dir = normalize(Vec3{-1.0, 0, -0.6});
    std::vector<Ring> rings;
    for (int k = 0; k <= 6; ++k) {
      const double f = k / 6.0;
      rings.push_back({tail_end + Vec3{0, 0, -0.05} + (0.45 * f) * dir, 0.09 * (1 - 0.7 * f),
                       0.09 * (1 - 0.7 * f)});
    }
    b.add_sweep(rings, Vec3{0, 0, 1}, 12, true, true);
    SkinPrimitive p = b.finish("lion_tail", fur);
    detail::skin_with(p, [&](std::size_t, Vec3 q) {
      const double f = clamp01(distance(q, tail_end) / 0.45);
      return detail::WeightCandidates{{kJLionTail, 1.0}, {kJTailBack, 0.3 * (1 - f) * (1 - f)}};
    });
    asset.primitives.push_back(p);
  }
  return asset;
}

CharacterAsset default_dancer_asset() {
  return generate_dancer(make_skeleton());
}

LionRig default_costume_bind_rig() {
  return costume_bind_rig(make_skeleton(), make_skeleton());
}

CharacterAsset default_costume_asset() {
  return generate_lion_costume(default_costume_bind_rig());
}

}  // namespace liondance::cast
