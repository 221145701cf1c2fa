#include "cast/character.h"

#include <stdexcept>

#include "cast/gltf_io.h"

namespace liondance::cast {

using anim::conjugate;
using anim::Quat;
using anim::rotate;
using anim::Transform;
using anim::Vec3;

Character::Character(CharacterAsset asset, RigTarget::Part own, const JointMap& map,
                     const LionRig& rest)
    : asset_(std::move(asset)), own_(own) {
  const std::size_t n = asset_.joints.size();
  std::vector<int> direct(n, 0);
  std::vector<RigTarget> found(n);
  for (const auto& [joint, target] : map) {
    const int j = asset_.joint_index(joint);
    if (j < 0)
      throw std::invalid_argument(asset_.name + ": joint map names \"" + joint +
                                  "\", which the asset does not have");
    std::optional<RigTarget> t = parse_rig_target(target, own);
    if (!t)
      throw std::invalid_argument(asset_.name + ": joint map sends \"" + joint +
                                  "\" to unknown target \"" + target + "\"");
    found[j] = *t;
    direct[j] = 1;
  }
  for (std::size_t j = 0; j < n; ++j) {
    if (direct[j]) continue;
    if (std::optional<RigTarget> t = parse_rig_target(asset_.joints[j].name, own)) {
      found[j] = *t;
      direct[j] = 1;
    }
  }
  // Unmapped joints inherit from the nearest mapped ancestor.
  targets_.resize(n);
  mapped_.assign(n, false);
  bool any = false;
  for (std::size_t j = 0; j < n; ++j) {
    int a = static_cast<int>(j);
    std::size_t guard = 0;
    while (a >= 0 && !direct[a] && guard++ <= n)
      a = asset_.joints[a].parent;
    if (a < 0 || guard > n)
      throw std::invalid_argument(asset_.name + ": joint \"" + asset_.joints[j].name +
                                  "\" is not in the joint map and has no mapped ancestor");
    targets_[j] = found[a];
    mapped_[j] = direct[j] != 0;
    any = any || mapped_[j];
  }
  if (!any) throw std::invalid_argument(asset_.name + ": no joint could be bound");

  // R_j and b_j.
  for (std::size_t j = 0; j < n; ++j) {
    rest_.push_back(rig_transform(rest, targets_[j]));
    const Mat4f bind = inverse_affine(asset_.joints[j].inverse_bind);
    bind_.push_back({bind[12], bind[13], bind[14]});
  }
  // An unmapped joint moves with its ancestor's target as one rigid piece: bind it where the
  // ancestor is, so it keeps its offset.
  for (std::size_t j = 0; j < n; ++j) {
    if (mapped_[j]) continue;
    int a = asset_.joints[j].parent;
    while (!mapped_[a])
      a = asset_.joints[a].parent;
    bind_[j] = bind_[a];
  }
}

void Character::skin_matrices(const LionRig& posed, std::vector<Affine3f>& out) const {
  out.resize(targets_.size());
  for (std::size_t j = 0; j < targets_.size(); ++j) {
    const Transform& w = rig_transform(posed, targets_[j]);
    // S = T(w) * Rot(W R^-1) * T(-b)
    const Quat q = w.rotation * conjugate(rest_[j].rotation);
    const Vec3 cx = rotate(q, {1, 0, 0}), cy = rotate(q, {0, 1, 0}), cz = rotate(q, {0, 0, 1});
    const Vec3 t = w.translation - rotate(q, bind_[j]);
    out[j] = {{float(cx.x), float(cx.y), float(cx.z), float(cy.x), float(cy.y), float(cy.z),
               float(cz.x), float(cz.y), float(cz.z), float(t.x), float(t.y), float(t.z)}};
  }
}

Character load_character(const std::filesystem::path& path, RigTarget::Part own,
                         const JointMap& map, const LionRig& rest) {
  return Character(read_character(path), own, map, rest);
}

}  // namespace liondance::cast
