#pragma once
// The whole animated shot as one glTF 2.0 binary: the piles (cylinders), the ground, both
// dancers' skeletons and skinned meshes, the lion costume skinned to both, the animation as
// channels on the joint and anchor nodes, and a camera.
//
// Conventions: glTF is y up; liondance's (x, y, z) z up is written as (x, z, -y), a -90 degree
// turn about x (Blender's importer turns it back). Node names: "head_dancer.<joint>",
// "tail_dancer.<joint>", the anchors "lion_head", "lion_tail", "head.shoulders", "tail.back"
// (world TRS) and the head's parts "lion_jaw", "lion_eyelid_l/r", "lion_ear_l/r", "lion_brow"
// (children of lion_head, acting as default_head_acting says),
// "pile.<i>", meshes "head_dancer",
// "tail_dancer", "costume". Joint rotations (and the pelvis' and anchors' translations) are
// sampled at fps from t = 0 to the shot's end.

#include <filesystem>
#include <string>

#include "anim/performance.h"
#include "cast/cast.h"

namespace liondance::cast {

enum class Interpolation { kLinear, kCubicSpline };

struct ExportOptions {
  double fps = 24.0;
  Interpolation interpolation = Interpolation::kLinear;
};

std::string shot_glb_bytes(const anim::Performance& performance, const Cast& cast,
                           const ExportOptions& options = {});
void export_shot_glb(const anim::Performance& performance, const Cast& cast,
                     const std::filesystem::path& path, const ExportOptions& options = {});

}  // namespace liondance::cast
