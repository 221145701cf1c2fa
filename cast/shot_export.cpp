#include "cast/shot_export.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include "cast/gltf_builder.h"
#include "cast/lion_head.h"
#include "cast/lion_rig.h"
#include "core/atomic_file.h"

namespace liondance::cast {

using anim::cross;
using anim::DancerPoses;
using anim::from_frame;
using anim::inverse;
using anim::joint_name;
using anim::joint_parent;
using anim::kDegree;
using anim::kJointCount;
using anim::kPelvis;
using anim::kPi;
using anim::normalize;
using anim::Performance;
using anim::Quat;
using anim::Skeleton;
using anim::Vec3;

namespace {

using detail::GltfBuilder;

std::array<float, 3> g(Vec3 v) {
  return detail::to_gltf(float(v.x), float(v.y), float(v.z));
}
std::array<float, 4> g(Quat q) {
  return detail::quat_to_gltf({float(q.x), float(q.y), float(q.z), float(q.w)});
}

std::vector<double> dvec(const std::array<float, 3>& a) {
  return {a[0], a[1], a[2]};
}
std::vector<double> dvec(const std::array<float, 4>& a) {
  return {a[0], a[1], a[2], a[3]};
}

struct MeshData {
  std::vector<float> positions, normals;
  std::vector<std::uint32_t> indices;
};

// A unit cylinder (radius 1, z from 0 to 1; written in glTF's frame) with its top disc.
MeshData cylinder(int segments) {
  MeshData m;
  auto vertex = [&](Vec3 p, Vec3 n) {
    std::array<float, 3> gp = g(p), gn = g(n);
    m.positions.insert(m.positions.end(), gp.begin(), gp.end());
    m.normals.insert(m.normals.end(), gn.begin(), gn.end());
    return static_cast<std::uint32_t>(m.positions.size() / 3 - 1);
  };
  for (int j = 0; j < segments; ++j) {
    const double a0 = 2 * kPi * j / segments, a1 = 2 * kPi * (j + 1) / segments;
    const Vec3 n0{det_cos(a0), det_sin(a0), 0}, n1{det_cos(a1), det_sin(a1), 0};
    const std::uint32_t b0 = vertex(n0, n0), b1 = vertex(n1, n1),
                        t0 = vertex(n0 + Vec3{0, 0, 1}, n0), t1 = vertex(n1 + Vec3{0, 0, 1}, n1);
    m.indices.insert(m.indices.end(), {b0, b1, t1, b0, t1, t0});
  }
  const std::uint32_t centre = vertex({0, 0, 1}, {0, 0, 1});
  std::vector<std::uint32_t> rim;
  for (int j = 0; j < segments; ++j) {
    const double a = 2 * kPi * j / segments;
    rim.push_back(vertex({det_cos(a), det_sin(a), 1}, {0, 0, 1}));
  }
  for (int j = 0; j < segments; ++j)
    m.indices.insert(m.indices.end(), {centre, rim[j], rim[(j + 1) % segments]});
  return m;
}

// Quaternion samples made sign-continuous (q and -q are the same turn; interpolation must not
// take the long way).
void make_continuous(std::vector<std::array<float, 4>>& qs) {
  for (std::size_t i = 1; i < qs.size(); ++i) {
    const auto& a = qs[i - 1];
    auto& b = qs[i];
    if (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0)
      for (float& x : b)
        x = -x;
  }
}

// Keys for a sampler: LINEAR as is; CUBICSPLINE as (in-tangent, value, out-tangent) triples
// with Catmull-Rom tangents (units per second, as glTF wants).
template <std::size_t N>
std::vector<float> sampler_output(const std::vector<std::array<float, N>>& keys, double dt,
                                  Interpolation interpolation) {
  std::vector<float> out;
  if (interpolation == Interpolation::kLinear) {
    for (const auto& k : keys)
      out.insert(out.end(), k.begin(), k.end());
    return out;
  }
  const std::size_t n = keys.size();
  for (std::size_t i = 0; i < n; ++i) {
    std::array<float, N> tangent{};
    if (n > 1) {
      const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 < n ? i + 1 : n - 1;
      const double span = double(b - a) * dt;
      for (std::size_t c = 0; c < N; ++c)
        tangent[c] = float((keys[b][c] - keys[a][c]) / span);
    }
    out.insert(out.end(), tangent.begin(), tangent.end());
    out.insert(out.end(), keys[i].begin(), keys[i].end());
    out.insert(out.end(), tangent.begin(), tangent.end());
  }
  return out;
}

// An anchor's transform relative to its node's parent: the world for the costume's carriers,
// the head for its moving parts (so the bones hang from lion_head in the file).
anim::Transform anchor_local(const LionRig& rig, int anchor) {
  const int parent = anchor_parent(anchor);
  return parent < 0 ? rig.anchors[anchor] : inverse(rig.anchors[parent]) * rig.anchors[anchor];
}

}  // namespace

std::string shot_glb_bytes(const Performance& performance, const Cast& cast,
                           const ExportOptions& options) {
  if (!(options.fps > 0)) throw std::invalid_argument("export: fps must be positive");
  GltfBuilder b("liondance animate");
  tinygltf::Model& m = b.model();

  // Root node: everything hangs under it so all skins share one root.
  tinygltf::Node root;
  root.name = "lion_dance";
  m.nodes.push_back(root);
  auto add_node = [&](tinygltf::Node node, int parent) {
    m.nodes.push_back(std::move(node));
    const int index = static_cast<int>(m.nodes.size()) - 1;
    m.nodes[parent].children.push_back(index);
    return index;
  };

  // Rig nodes: both skeletons (local TRS from the pose) and the costume anchors (world).
  const DancerPoses pose0 = performance.pose_at(0.0);
  std::array<std::array<int, kJointCount>, 2> joint_node{};
  const char* prefixes[2] = {"head_dancer", "tail_dancer"};
  for (int d = 0; d < 2; ++d) {
    const Skeleton& s = performance.skeleton(d);
    for (int j = 0; j < kJointCount; ++j) {
      tinygltf::Node node;
      node.name = std::string(prefixes[d]) + "." + joint_name(j);
      const Vec3 t = j == kPelvis ? pose0.pose[d].root : s.offsets[j];
      node.translation = dvec(g(t));
      node.rotation = dvec(g(pose0.pose[d].rotation[j]));
      const int parent = joint_parent(j) < 0 ? 0 : joint_node[d][joint_parent(j)];
      joint_node[d][j] = add_node(node, parent);
    }
  }
  const LionRig rig0 = lion_rig_at(performance, 0.0);
  std::array<int, kAnchorCount> anchor_node{};
  for (int a = 0; a < kAnchorCount; ++a) {
    tinygltf::Node node;
    node.name = anchor_name(a);
    const anim::Transform local = anchor_local(rig0, a);
    node.translation = dvec(g(local.translation));
    node.rotation = dvec(g(local.rotation));
    const int parent = anchor_parent(a);  // parents come first in the Anchor order
    anchor_node[a] = add_node(node, parent < 0 ? 0 : anchor_node[parent]);
  }
  auto node_of = [&](const RigTarget& t) {
    switch (t.part) {
      case RigTarget::kHeadDancer:
        return joint_node[0][t.index];
      case RigTarget::kTailDancer:
        return joint_node[1][t.index];
      case RigTarget::kAnchor:
        break;
    }
    return anchor_node[t.index];
  };

  // Materials, shared by name across characters.
  std::map<std::string, int> material_index;
  auto material = [&](const Material& mat) {
    auto it = material_index.find(mat.name);
    if (it != material_index.end()) return it->second;
    const int i = b.add_material(mat);
    material_index[mat.name] = i;
    return i;
  };

  // Characters: one skin each over the rig nodes their joints follow. S_j = W_j IBM_j with
  // IBM_j = Rot(R_j)^-1 T(-b_j) (character.h), constant, so the file skins exactly as we do.
  // A node is a joint with one IBM across the whole file: a second IBM on a rig node, from the
  // same skin or another, gets a helper child node (identity local transform). Importers that
  // build one armature with one rest pose per node (Blender) then skin every mesh exactly; with
  // a rig node bound twice, Blender put the tail dancer's mesh 11.7 mm off.
  std::map<int, std::vector<std::pair<Mat4f, int>>> bound;  // rig node -> (IBM, joint node)
  for (const CastMember& member : cast.members()) {
    const Character& c = *member.character;
    const CharacterAsset& asset = c.asset();
    // IBM_j = S_j at a rig where every target is the identity.
    LionRig identity;
    std::vector<Affine3f> s_rest;
    c.skin_matrices(identity, s_rest);
    std::vector<int> skin_joints;
    std::vector<Mat4f> ibms;  // liondance frame
    std::map<int, int> slot_of_joint;
    std::vector<int> joint_slot(asset.joints.size());
    for (std::size_t j = 0; j < asset.joints.size(); ++j) {
      Mat4f ibm = identity4f();
      for (int col = 0; col < 4; ++col)
        for (int r = 0; r < 3; ++r)
          ibm[4 * col + r] = s_rest[j].m[3 * col + r];
      const int node = node_of(c.targets()[j]);
      int joint = -1;
      for (const auto& [other, helper_or_node] : bound[node])
        if (other == ibm) joint = helper_or_node;
      if (joint < 0) {
        joint = node;
        if (!bound[node].empty()) {
          tinygltf::Node helper;
          helper.name = m.nodes[node].name + "." + member.prefix + "." + asset.joints[j].name;
          joint = add_node(helper, node);
        }
        bound[node].emplace_back(ibm, joint);
      }
      auto [it, added] = slot_of_joint.emplace(joint, static_cast<int>(skin_joints.size()));
      if (added) {
        skin_joints.push_back(joint);
        ibms.push_back(ibm);
      }
      joint_slot[j] = it->second;
    }
    for (Mat4f& ibm : ibms)
      ibm = detail::matrix_to_gltf(ibm);
    tinygltf::Skin skin;
    skin.name = member.prefix;
    skin.joints = skin_joints;
    skin.skeleton = 0;
    skin.inverseBindMatrices = b.add_matrices(ibms);
    m.skins.push_back(skin);

    tinygltf::Mesh mesh;
    mesh.name = member.prefix;
    for (const SkinPrimitive& p : asset.primitives) {
      // Joint slots remapped; two slots landing on one skin joint merge their weights.
      std::vector<std::uint16_t> joints(p.joints.size(), 0);
      std::vector<float> weights(p.weights.size(), 0.0f);
      for (std::size_t v = 0; v < p.vertex_count(); ++v) {
        int used = 0;
        for (int s = 0; s < 4; ++s) {
          const float w = p.weights[4 * v + s];
          if (w == 0.0f) continue;
          const auto slot = static_cast<std::uint16_t>(joint_slot[p.joints[4 * v + s]]);
          int k = 0;
          while (k < used && joints[4 * v + k] != slot)
            ++k;
          if (k == used) joints[4 * v + used++] = slot;
          weights[4 * v + k] += w;
        }
      }
      std::vector<float> pos(p.positions.size()), nrm(p.normals.size());
      for (std::size_t i = 0; i + 2 < p.positions.size(); i += 3) {
        auto a = detail::to_gltf(p.positions[i], p.positions[i + 1], p.positions[i + 2]);
        auto n = detail::to_gltf(p.normals[i], p.normals[i + 1], p.normals[i + 2]);
        std::copy(a.begin(), a.end(), pos.begin() + i);
        std::copy(n.begin(), n.end(), nrm.begin() + i);
      }
      tinygltf::Primitive prim;
      prim.mode = TINYGLTF_MODE_TRIANGLES;
      prim.material = material(asset.materials.at(p.material));
      prim.attributes["POSITION"] = b.add_floats(pos, 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
      prim.attributes["NORMAL"] = b.add_floats(nrm, 3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
      prim.attributes["TEXCOORD_0"] = b.add_floats(p.uvs, 2, TINYGLTF_TARGET_ARRAY_BUFFER, false);
      prim.attributes["JOINTS_0"] = b.add_joints(joints);
      prim.attributes["WEIGHTS_0"] = b.add_floats(weights, 4, TINYGLTF_TARGET_ARRAY_BUFFER, false);
      prim.indices = b.add_indices(p.indices);
      prim.extras = tinygltf::Value(tinygltf::Value::Object{{"name", tinygltf::Value(p.name)}});
      mesh.primitives.push_back(prim);
    }
    m.meshes.push_back(mesh);
    tinygltf::Node mesh_node;
    mesh_node.name = member.prefix + ".mesh";
    mesh_node.mesh = static_cast<int>(m.meshes.size()) - 1;
    mesh_node.skin = static_cast<int>(m.skins.size()) - 1;
    m.nodes.push_back(mesh_node);  // skinned meshes at the scene root (their transform is unused)
  }
  std::vector<int> scene_roots = {0};
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].skin >= 0) scene_roots.push_back(static_cast<int>(i));

  // Piles: one unit cylinder, scaled per pile; and a ground square around the field.
  {
    const MeshData cyl = cylinder(24);
    Material wood;
    wood.name = "pile";
    wood.base_color = {0.45f, 0.12f, 0.08f, 1.0f};
    wood.roughness = 0.6f;
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.material = material(wood);
    prim.attributes["POSITION"] =
        b.add_floats(cyl.positions, 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
    prim.attributes["NORMAL"] = b.add_floats(cyl.normals, 3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    prim.indices = b.add_indices(cyl.indices);
    tinygltf::Mesh mesh;
    mesh.name = "pile";
    mesh.primitives.push_back(prim);
    m.meshes.push_back(mesh);
    const int pile_mesh = static_cast<int>(m.meshes.size()) - 1;
    double x0 = 1e30, x1 = -1e30, y0 = 1e30, y1 = -1e30;
    const planner::Piles& piles = performance.piles();
    for (std::size_t i = 0; i < piles.size(); ++i) {
      const planner::Pile& p = piles[i];
      tinygltf::Node node;
      node.name = "pile." + std::to_string(i);
      node.mesh = pile_mesh;
      node.translation = dvec(g(Vec3{p.x, p.y, 0}));
      node.scale = {p.radius, std::max(p.height, 1e-3), p.radius};  // glTF axes: y is height
      add_node(node, 0);
      x0 = std::min(x0, p.x - 1.5), x1 = std::max(x1, p.x + 1.5);
      y0 = std::min(y0, p.y - 1.5), y1 = std::max(y1, p.y + 1.5);
    }
    MeshData ground;
    const Vec3 corners[4] = {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}};
    for (const Vec3& c : corners) {
      auto gp = g(c), gn = g(Vec3{0, 0, 1});
      ground.positions.insert(ground.positions.end(), gp.begin(), gp.end());
      ground.normals.insert(ground.normals.end(), gn.begin(), gn.end());
    }
    ground.indices = {0, 1, 2, 0, 2, 3};
    Material floor;
    floor.name = "ground";
    floor.base_color = {0.35f, 0.33f, 0.30f, 1.0f};
    floor.roughness = 0.9f;
    tinygltf::Primitive gprim;
    gprim.mode = TINYGLTF_MODE_TRIANGLES;
    gprim.material = material(floor);
    gprim.attributes["POSITION"] =
        b.add_floats(ground.positions, 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
    gprim.attributes["NORMAL"] =
        b.add_floats(ground.normals, 3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    gprim.indices = b.add_indices(ground.indices);
    tinygltf::Mesh gmesh;
    gmesh.name = "ground";
    gmesh.primitives.push_back(gprim);
    m.meshes.push_back(gmesh);
    tinygltf::Node gnode;
    gnode.name = "ground";
    gnode.mesh = static_cast<int>(m.meshes.size()) - 1;
    add_node(gnode, 0);

    // Camera: from the lion's left side (+y), looking at the field's middle, slightly down.
    const Vec3 target{0.5 * (x0 + x1), 0.5 * (y0 + y1), 1.2};
    const double span = std::max(x1 - x0, y1 - y0);
    const Vec3 eye = target + Vec3{0.0, 1.1 * span, 0.6};
    const Vec3 forward = normalize(target - eye);
    const Vec3 right = normalize(cross(forward, {0, 0, 1}));
    const Vec3 up = cross(right, forward);
    // glTF cameras look down their local -z with +y up: the frame is built from the glTF
    // directions themselves (a camera's local axes are not liondance axes to convert).
    auto gv = [](Vec3 v) {
      const std::array<float, 3> c = g(v);
      return Vec3{c[0], c[1], c[2]};
    };
    const Quat q = from_frame(gv(right), gv(up), gv(-forward));
    tinygltf::Camera camera;
    camera.type = "perspective";
    camera.name = "side";
    camera.perspective.yfov = 40.0 * kDegree;
    camera.perspective.znear = 0.1;
    camera.perspective.zfar = 200.0;
    camera.perspective.aspectRatio = 16.0 / 9.0;
    m.cameras.push_back(camera);
    tinygltf::Node cnode;
    cnode.name = "camera";
    cnode.camera = 0;
    cnode.translation = dvec(g(eye));
    cnode.rotation = {q.x, q.y, q.z, q.w};
    add_node(cnode, 0);
  }

  // The animation: every joint's local rotation, the pelvis' and anchors' translations.
  const int frames = performance.frame_count(options.fps);
  const double dt = 1.0 / options.fps;
  {
    // Refused before sampling when it cannot fit: the times, and per channel its values (with
    // in and out tangents for CUBICSPLINE).
    const double values = 2.0 * (kJointCount * 4 + 3) + kAnchorCount * (3 + 4);
    const double copies = options.interpolation == Interpolation::kLinear ? 1.0 : 3.0;
    b.require_room(4.0 * double(frames) * (1.0 + copies * values));
  }
  std::vector<float> times;
  std::array<std::array<std::vector<std::array<float, 4>>, kJointCount>, 2> rot;
  std::array<std::vector<std::array<float, 3>>, 2> root_t;
  std::array<std::vector<std::array<float, 3>>, kAnchorCount> anchor_t;
  std::array<std::vector<std::array<float, 4>>, kAnchorCount> anchor_r;
  for (int f = 0; f < frames; ++f) {
    const double t = std::min(f * dt, performance.duration());
    const DancerPoses p = performance.pose_at(t);
    times.push_back(float(f * dt));
    for (int d = 0; d < 2; ++d) {
      for (int j = 0; j < kJointCount; ++j)
        rot[d][j].push_back(g(p.pose[d].rotation[j]));
      root_t[d].push_back(g(p.pose[d].root));
    }
    const LionRig rig = lion_rig(p, default_head_acting(performance, t));
    for (int a = 0; a < kAnchorCount; ++a) {
      const anim::Transform local = anchor_local(rig, a);
      anchor_t[a].push_back(g(local.translation));
      anchor_r[a].push_back(g(local.rotation));
    }
  }
  tinygltf::Animation anim;
  anim.name = "performance";
  const int input = b.add_floats(times, 1, 0, true);
  const char* interpolation =
      options.interpolation == Interpolation::kLinear ? "LINEAR" : "CUBICSPLINE";
  auto channel = [&](int node, const char* path, const std::vector<float>& output, int components) {
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.output = b.add_floats(output, components, 0, false);
    sampler.interpolation = interpolation;
    anim.samplers.push_back(sampler);
    tinygltf::AnimationChannel ch;
    ch.sampler = static_cast<int>(anim.samplers.size()) - 1;
    ch.target_node = node;
    ch.target_path = path;
    anim.channels.push_back(ch);
  };
  for (int d = 0; d < 2; ++d) {
    for (int j = 0; j < kJointCount; ++j) {
      make_continuous(rot[d][j]);
      channel(joint_node[d][j], "rotation", sampler_output(rot[d][j], dt, options.interpolation),
              4);
    }
    channel(joint_node[d][kPelvis], "translation",
            sampler_output(root_t[d], dt, options.interpolation), 3);
  }
  for (int a = 0; a < kAnchorCount; ++a) {
    make_continuous(anchor_r[a]);
    channel(anchor_node[a], "translation", sampler_output(anchor_t[a], dt, options.interpolation),
            3);
    channel(anchor_node[a], "rotation", sampler_output(anchor_r[a], dt, options.interpolation), 4);
  }
  m.animations.push_back(anim);

  tinygltf::Scene scene;
  scene.name = "shot";
  scene.nodes = scene_roots;
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  return b.glb_bytes();
}

void export_shot_glb(const Performance& performance, const Cast& cast,
                     const std::filesystem::path& path, const ExportOptions& options) {
  write_file_atomically(path, shot_glb_bytes(performance, cast, options));
}

}  // namespace liondance::cast
