#include "anim/gltf_io.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "anim/gltf_builder.h"
#include "core/atomic_file.h"

namespace liondance::anim {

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

std::vector<float> vectors_from_gltf(const std::vector<float>& v) {
  std::vector<float> out(v.size());
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
    std::array<float, 3> c = detail::from_gltf(v[i], v[i + 1], v[i + 2]);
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

namespace {

CharacterAsset from_model(const tinygltf::Model& model, const std::string& name) {
  auto fail = [&](const std::string& problem) -> std::runtime_error {
    return std::runtime_error(name + ": " + problem);
  };
  if (model.skins.empty()) throw fail("no skin (a character must be rigged)");
  const tinygltf::Skin& skin = model.skins[0];
  if (skin.joints.empty()) throw fail("skin 0 has no joints");

  // Global transforms of every node (glTF frame), parents first.
  const std::size_t n = model.nodes.size();
  std::vector<int> parent(n, -1);
  for (std::size_t i = 0; i < n; ++i)
    for (int c : model.nodes[i].children) {
      if (c < 0 || std::size_t(c) >= n) throw fail("node " + std::to_string(i) + ": bad child");
      parent[c] = static_cast<int>(i);
    }
  std::vector<Mat4f> local(n), global(n);
  for (std::size_t i = 0; i < n; ++i) {
    const tinygltf::Node& node = model.nodes[i];
    if (node.matrix.size() == 16) {
      for (int k = 0; k < 16; ++k)
        local[i][k] = float(node.matrix[k]);
    } else {
      local[i] = detail::compose_trs(node.translation, node.rotation, node.scale);
    }
  }
  std::vector<int> done(n, 0);
  auto resolve = [&](auto&& self, std::size_t i, std::size_t depth) -> void {
    if (done[i]) return;
    if (depth > n) throw fail("node hierarchy has a cycle");
    if (parent[i] >= 0) {
      self(self, parent[i], depth + 1);
      global[i] = multiply(global[parent[i]], local[i]);
    } else {
      global[i] = local[i];
    }
    done[i] = 1;
  };
  for (std::size_t i = 0; i < n; ++i)
    resolve(resolve, i, 0);

  CharacterAsset asset;
  asset.name = name;
  std::map<int, int> joint_of_node;
  for (std::size_t j = 0; j < skin.joints.size(); ++j) {
    int node = skin.joints[j];
    if (node < 0 || std::size_t(node) >= n)
      throw fail("skin joint " + std::to_string(j) + ": bad node");
    joint_of_node[node] = static_cast<int>(j);
  }
  std::vector<Mat4f> ibm(skin.joints.size(), identity4f());
  if (skin.inverseBindMatrices >= 0) {
    std::vector<float> f = detail::read_floats(model, skin.inverseBindMatrices, 16);
    if (f.size() != 16 * skin.joints.size())
      throw fail("inverseBindMatrices count differs from the joint count");
    for (std::size_t j = 0; j < skin.joints.size(); ++j)
      for (int k = 0; k < 16; ++k)
        ibm[j][k] = f[16 * j + k];
  }
  for (std::size_t j = 0; j < skin.joints.size(); ++j) {
    const int node = skin.joints[j];
    SkinJoint joint;
    joint.name =
        model.nodes[node].name.empty() ? "joint_" + std::to_string(j) : model.nodes[node].name;
    int p = parent[node];
    while (p >= 0 && !joint_of_node.count(p))
      p = parent[p];
    Mat4f rest = global[node];
    if (p >= 0) {
      joint.parent = joint_of_node[p];
      rest = multiply(inverse_affine(global[p]), global[node]);
    }
    joint.rest_local = detail::matrix_from_gltf(rest);
    joint.inverse_bind = detail::matrix_from_gltf(ibm[j]);
    if (asset.joint_index(joint.name) >= 0) throw fail("two joints named \"" + joint.name + "\"");
    asset.joints.push_back(joint);
  }

  // Primitives of the meshes that use skin 0.
  std::map<int, int> material_of;  // glTF material -> ours
  auto material_index = [&](int gltf_material) {
    auto it = material_of.find(gltf_material);
    if (it != material_of.end()) return it->second;
    Material mat;
    if (gltf_material >= 0 && std::size_t(gltf_material) < model.materials.size()) {
      const tinygltf::Material& g = model.materials[gltf_material];
      mat.name = g.name.empty() ? "material_" + std::to_string(gltf_material) : g.name;
      const std::vector<double>& c = g.pbrMetallicRoughness.baseColorFactor;
      if (c.size() == 4) mat.base_color = {float(c[0]), float(c[1]), float(c[2]), float(c[3])};
      mat.metallic = float(g.pbrMetallicRoughness.metallicFactor);
      mat.roughness = float(g.pbrMetallicRoughness.roughnessFactor);
    } else {
      mat.name = "default";
    }
    asset.materials.push_back(mat);
    int ours = static_cast<int>(asset.materials.size()) - 1;
    material_of[gltf_material] = ours;
    return ours;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const tinygltf::Node& node = model.nodes[i];
    if (node.mesh < 0 || node.skin != 0) continue;
    if (std::size_t(node.mesh) >= model.meshes.size()) throw fail("node mesh out of range");
    const tinygltf::Mesh& mesh = model.meshes[node.mesh];
    for (std::size_t k = 0; k < mesh.primitives.size(); ++k) {
      const tinygltf::Primitive& prim = mesh.primitives[k];
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) continue;  // points, lines
      const std::string where = "mesh \"" + mesh.name + "\" primitive " + std::to_string(k);
      auto attribute = [&](const char* key) {
        auto it = prim.attributes.find(key);
        return it == prim.attributes.end() ? -1 : it->second;
      };
      if (attribute("POSITION") < 0) throw fail(where + ": no POSITION");
      if (attribute("JOINTS_0") < 0 || attribute("WEIGHTS_0") < 0)
        throw fail(where + ": no JOINTS_0/WEIGHTS_0 (not skinned)");
      SkinPrimitive p;
      p.name = mesh.name.empty() ? "primitive_" + std::to_string(k) : mesh.name;
      if (mesh.primitives.size() > 1) p.name += "_" + std::to_string(k);
      if (prim.extras.IsObject() && prim.extras.Has("name") && prim.extras.Get("name").IsString())
        p.name = prim.extras.Get("name").Get<std::string>();
      p.material = material_index(prim.material);
      p.positions = vectors_from_gltf(detail::read_floats(model, attribute("POSITION"), 3));
      const std::size_t count = p.vertex_count();
      if (attribute("NORMAL") >= 0)
        p.normals = vectors_from_gltf(detail::read_floats(model, attribute("NORMAL"), 3));
      if (attribute("TEXCOORD_0") >= 0)
        p.uvs = detail::read_floats(model, attribute("TEXCOORD_0"), 2);
      else
        p.uvs.assign(2 * count, 0.0f);
      std::vector<std::uint32_t> joints = detail::read_uints(model, attribute("JOINTS_0"), 4);
      p.weights = detail::read_floats(model, attribute("WEIGHTS_0"), 4);
      if (joints.size() != 4 * count || p.weights.size() != 4 * count ||
          p.uvs.size() != 2 * count || (!p.normals.empty() && p.normals.size() != 3 * count))
        throw fail(where + ": attribute counts differ");
      p.joints.resize(joints.size());
      for (std::size_t v = 0; v < count; ++v) {
        float sum = 0;
        for (int s = 0; s < 4; ++s) {
          if (joints[4 * v + s] >= skin.joints.size())
            throw fail(where + ": joint index " + std::to_string(joints[4 * v + s]) +
                       " out of range");
          p.joints[4 * v + s] = std::uint16_t(joints[4 * v + s]);
          sum += p.weights[4 * v + s];
        }
        if (!(sum > 0)) throw fail(where + ": vertex " + std::to_string(v) + " has no weight");
        for (int s = 0; s < 4; ++s)
          p.weights[4 * v + s] /= sum;
      }
      if (prim.indices >= 0) {
        p.indices = detail::read_uints(model, prim.indices, 1);
      } else {
        for (std::size_t v = 0; v < count; ++v)
          p.indices.push_back(std::uint32_t(v));
      }
      if (p.indices.size() % 3) throw fail(where + ": index count not a multiple of 3");
      for (std::uint32_t idx : p.indices)
        if (idx >= count) throw fail(where + ": index out of range");
      if (p.normals.empty()) {
        // Area-weighted vertex normals.
        p.normals.assign(3 * count, 0.0f);
        for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
          const float* a = &p.positions[3 * p.indices[t]];
          const float* b = &p.positions[3 * p.indices[t + 1]];
          const float* c = &p.positions[3 * p.indices[t + 2]];
          float e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
          float e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
          float nn[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                         e1[0] * e2[1] - e1[1] * e2[0]};
          for (int s = 0; s < 3; ++s)
            for (int d = 0; d < 3; ++d)
              p.normals[3 * p.indices[t + s] + d] += nn[d];
        }
        for (std::size_t v = 0; v < count; ++v) {
          float* nv = &p.normals[3 * v];
          float len = std::sqrt(nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2]);
          if (len > 0)
            nv[0] /= len, nv[1] /= len, nv[2] /= len;
          else
            nv[2] = 1.0f;
        }
      }
      asset.primitives.push_back(std::move(p));
    }
  }
  if (asset.primitives.empty()) throw fail("no triangle mesh uses skin 0");
  return asset;
}

}  // namespace

CharacterAsset read_character(const std::filesystem::path& path) {
  return from_model(detail::load_model(path), path.string());
}

CharacterAsset read_character_glb_bytes(const std::string& bytes, const std::string& name) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  if (!loader.LoadBinaryFromMemory(&model, &err, &warn,
                                   reinterpret_cast<const unsigned char*>(bytes.data()),
                                   static_cast<unsigned int>(bytes.size())))
    throw std::runtime_error(name + ": not a readable glTF asset: " + err);
  CharacterAsset asset = from_model(model, name);
  return asset;
}

}  // namespace liondance::anim
