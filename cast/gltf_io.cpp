#include "cast/gltf_io.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "cast/gltf_builder.h"
#include "core/atomic_file.h"

namespace liondance::cast {

namespace {

using detail::GltfBuilder;

std::vector<float> vectors_to_gltf(const std::vector<float>& v) {
  std::vector<float> out(v.size());
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
    std::array<float, 3> c = detail::to_gltf(v[i], v[i + 1], v[i + 2]);
    out[i] = c[0], out[i + 1] = c[1], out[i + 2] = c[2];
  }
  return out;
}

}  // namespace

std::string character_glb_bytes(const CharacterAsset& asset) {
  GltfBuilder b("liondance asset generator");
  tinygltf::Model& m = b.model();

  // Joint nodes, in the skin's order, with their rest transforms as TRS.
  const int joint_count = static_cast<int>(asset.joints.size());
  std::vector<int> roots;
  for (int j = 0; j < joint_count; ++j) {
    const SkinJoint& joint = asset.joints[j];
    tinygltf::Node node;
    node.name = joint.name;
    std::array<float, 3> t;
    std::array<float, 4> q;
    detail::decompose_rigid(detail::matrix_to_gltf(joint.rest_local), t, q);
    node.translation = {t[0], t[1], t[2]};
    if (!(q[0] == 0 && q[1] == 0 && q[2] == 0)) node.rotation = {q[0], q[1], q[2], q[3]};
    m.nodes.push_back(node);
    if (joint.parent < 0) roots.push_back(j);
  }
  for (int j = 0; j < joint_count; ++j)
    if (asset.joints[j].parent >= 0) m.nodes[asset.joints[j].parent].children.push_back(j);

  tinygltf::Skin skin;
  skin.name = asset.name + "_skin";
  for (int j = 0; j < joint_count; ++j)
    skin.joints.push_back(j);
  if (roots.size() == 1) skin.skeleton = roots[0];
  std::vector<Mat4f> ibm;
  for (const SkinJoint& joint : asset.joints)
    ibm.push_back(detail::matrix_to_gltf(joint.inverse_bind));
  skin.inverseBindMatrices = b.add_matrices(ibm);
  m.skins.push_back(skin);

  for (const Material& material : asset.materials)
    b.add_material(material);

  tinygltf::Mesh mesh;
  mesh.name = asset.name;
  for (const SkinPrimitive& p : asset.primitives) {
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.material = p.material;
    prim.attributes["POSITION"] =
        b.add_floats(vectors_to_gltf(p.positions), 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
    prim.attributes["NORMAL"] =
        b.add_floats(vectors_to_gltf(p.normals), 3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    prim.attributes["TEXCOORD_0"] = b.add_floats(p.uvs, 2, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    prim.attributes["JOINTS_0"] = b.add_joints(p.joints);
    prim.attributes["WEIGHTS_0"] = b.add_floats(p.weights, 4, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    prim.indices = b.add_indices(p.indices);
    // glTF primitives have no names; keep ours in extras so a round trip restores them.
    prim.extras = tinygltf::Value(tinygltf::Value::Object{{"name", tinygltf::Value(p.name)}});
    mesh.primitives.push_back(prim);
  }
  m.meshes.push_back(mesh);

  tinygltf::Node mesh_node;
  mesh_node.name = asset.name;
  mesh_node.mesh = 0;
  mesh_node.skin = 0;
  m.nodes.push_back(mesh_node);

  tinygltf::Scene scene;
  scene.name = asset.name;
  scene.nodes = roots;
  scene.nodes.push_back(joint_count);
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  return b.glb_bytes();
}

void write_character_glb(const CharacterAsset& asset, const std::filesystem::path& path) {
  write_file_atomically(path, character_glb_bytes(asset));
}

}  // namespace liondance::cast
