#include "cast/asset_io.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "cast/asset_io_json.h"
#include "cast/gltf_builder.h"

namespace liondance::cast {

AssetError::AssetError(std::string file, std::string pointer, const std::string& problem)
    : std::runtime_error(file + ": " + (pointer.empty() ? "" : pointer + ": ") + problem),
      file_(std::move(file)),
      pointer_(std::move(pointer)),
      problem_(problem) {}

namespace {

using detail::kMaxAssetBytes;
using detail::kMaxAssetMetres;
using detail::number_text;
using detail::pointer_child;

// Images are decoded where they can be (a material's base colour texture is kept); one that
// cannot is left empty rather than failing the asset (its material keeps its factors).
bool decode_image(tinygltf::Image* image, const int index, std::string*, std::string*, int width,
                  int height, const unsigned char* bytes, int size, void* user) {
  std::string err, warn;
  if (!tinygltf::LoadImageData(image, index, &err, &warn, width, height, bytes, size, user))
    image->image.clear();
  return true;
}

// The checked model of a .glb (`binary`) or .gltf text; `base_dir` resolves external files.
tinygltf::Model load(const std::string& bytes, const std::string& name, bool binary,
                     const std::string& base_dir) {
  std::string text = bytes;
  if (binary) {
    // Header (magic, version, length), then the JSON chunk (length, type "JSON", data).
    auto u32 = [&](std::size_t at) {
      std::uint32_t v;
      std::memcpy(&v, bytes.data() + at, 4);
      return v;
    };
    if (bytes.size() < 20 || bytes.compare(0, 4, "glTF") != 0)
      throw AssetError(name, "", "not a readable glTF asset: no binary glTF header");
    if (u32(16) != 0x4E4F534Au || u32(12) > bytes.size() - 20)
      throw AssetError(name, "", "not a readable glTF asset: the first chunk is not its JSON");
    text = bytes.substr(20, u32(12));
  }
  detail::check_asset_json(text, name);

  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(decode_image, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool ok =
      binary ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                           reinterpret_cast<const unsigned char*>(bytes.data()),
                                           static_cast<unsigned int>(bytes.size()), base_dir)
             : loader.LoadASCIIFromString(&model, &err, &warn, text.data(),
                                          static_cast<unsigned int>(text.size()), base_dir);
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' '))
      err.pop_back();
    throw AssetError(name, "", "not a readable glTF asset: " + err);
  }
  return model;
}

// A file's bytes and whether they are a .glb.
std::pair<std::string, bool> read_file(const std::filesystem::path& path) {
  std::error_code ec;
  const std::string name = path.string();
  if (std::filesystem::is_directory(path, ec))
    throw AssetError(name, "", "cannot read the asset: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw AssetError(name, "", std::string("cannot open the asset: ") + std::strerror(errno));
  // In pieces, stopping past the limit: an endless device cannot hold the reader.
  std::string bytes;
  std::vector<char> piece(std::size_t(1) << 20);
  while (in && bytes.size() <= kMaxAssetBytes) {
    in.read(piece.data(), std::streamsize(piece.size()));
    bytes.append(piece.data(), std::size_t(in.gcount()));
  }
  if (in.bad()) throw AssetError(name, "", "cannot read the asset");
  if (bytes.size() > kMaxAssetBytes)
    throw AssetError(name, "", "the asset is larger than 1 GiB, the most that is read");
  const bool binary = path.extension() == ".glb" || bytes.compare(0, 4, "glTF") == 0;
  return {std::move(bytes), binary};
}

tinygltf::Model load_file(const std::filesystem::path& path) {
  auto [bytes, binary] = read_file(path);
  return load(bytes, path.string(), binary, path.parent_path().string());
}

// A 4x4 whose every element is finite and within the bound.
bool bounded(const Mat4f& m) {
  return std::all_of(m.begin(), m.end(), [](float x) { return std::abs(x) <= kMaxAssetMetres; });
}

// Invertible without an overflow: the inverse is bounded too.
bool invertible(const Mat4f& m) {
  const float a = m[0], b = m[4], c = m[8], d = m[1], e = m[5], f = m[9], g = m[2], h = m[6],
              i = m[10];
  const double det = double(a) * (double(e) * i - double(f) * h) -
                     double(b) * (double(d) * i - double(f) * g) +
                     double(c) * (double(d) * h - double(e) * g);
  return std::isfinite(det) && std::abs(det) > 1e-12 && bounded(inverse_affine(m));
}

std::vector<float> vectors_from_gltf(const std::vector<float>& v) {
  std::vector<float> out(v.size());
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
    std::array<float, 3> c = detail::from_gltf(v[i], v[i + 1], v[i + 2]);
    out[i] = c[0], out[i + 1] = c[1], out[i + 2] = c[2];
  }
  return out;
}

// Turns a checked model into a CharacterAsset; every problem names the part of the file.
class CharacterReader {
 public:
  CharacterReader(const tinygltf::Model& model, const std::string& name)
      : model_(model), name_(name) {}

  CharacterAsset read() {
    if (model_.skins.empty()) fail("", "no skin (a character must be rigged)");
    parents();
    globals();
    CharacterAsset asset;
    asset.name = name_;
    joints(asset);
    for (std::size_t i = 0; i < model_.nodes.size(); ++i) {
      const tinygltf::Node& node = model_.nodes[i];
      if (node.mesh < 0 || node.skin != 0) continue;
      const tinygltf::Mesh& mesh = model_.meshes[std::size_t(node.mesh)];
      for (std::size_t k = 0; k < mesh.primitives.size(); ++k)
        primitive(mesh, std::size_t(node.mesh), k, asset);
    }
    if (asset.primitives.empty()) fail("", "no triangle mesh uses skin 0");
    return asset;
  }

 private:
  [[noreturn]] void fail(const std::string& pointer, const std::string& problem) const {
    throw AssetError(name_, pointer, problem);
  }

  static std::string node_pointer(std::size_t i) { return pointer_child("/nodes", i); }

  // One parent a node, and no cycles.
  void parents() {
    const std::size_t n = model_.nodes.size();
    parent_.assign(n, -1);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < model_.nodes[i].children.size(); ++k) {
        const int c = model_.nodes[i].children[k];
        if (parent_[std::size_t(c)] >= 0 || std::size_t(c) == i)
          fail(pointer_child(pointer_child(node_pointer(i), "children"), k),
               "node " + std::to_string(c) + " has another parent already (node " +
                   std::to_string(parent_[std::size_t(c)]) + ")");
        parent_[std::size_t(c)] = int(i);
      }
    // Walking up from a node may take at most n steps; 0 unknown, 1 on a path up, 2 rooted.
    std::vector<int> state(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<std::size_t> path;
      int at = int(i);
      while (at >= 0 && state[std::size_t(at)] == 0) {
        state[std::size_t(at)] = 1;
        path.push_back(std::size_t(at));
        at = parent_[std::size_t(at)];
      }
      if (at >= 0 && state[std::size_t(at)] == 1)
        fail(node_pointer(std::size_t(at)), "the node hierarchy has a cycle through this node");
      for (std::size_t p : path)
        state[p] = 2;
    }
  }

  // World transforms (glTF frame), parents first, without recursion.
  void globals() {
    const std::size_t n = model_.nodes.size();
    global_.assign(n, identity4f());
    std::vector<bool> done(n, false);
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<std::size_t> chain;
      for (int at = int(i); at >= 0 && !done[std::size_t(at)]; at = parent_[std::size_t(at)])
        chain.push_back(std::size_t(at));
      for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
        const tinygltf::Node& node = model_.nodes[*it];
        Mat4f local;
        if (node.matrix.size() == 16)
          for (int k = 0; k < 16; ++k)
            local[std::size_t(k)] = float(node.matrix[std::size_t(k)]);
        else
          local = detail::compose_trs(node.translation, node.rotation, node.scale);
        const int p = parent_[*it];
        global_[*it] = p >= 0 ? multiply(global_[std::size_t(p)], local) : local;
        done[*it] = true;
      }
    }
  }

  void joints(CharacterAsset& asset) const {
    const tinygltf::Skin& skin = model_.skins[0];
    const std::string sp = "/skins/0";
    if (skin.joints.size() > 65536) fail(pointer_child(sp, "joints"), "more than 65,536 joints");
    std::map<int, int> joint_of_node;
    for (std::size_t j = 0; j < skin.joints.size(); ++j) {
      auto [it, fresh] = joint_of_node.emplace(skin.joints[j], int(j));
      if (!fresh)
        fail(pointer_child(pointer_child(sp, "joints"), j),
             "node " + std::to_string(skin.joints[j]) + " is already joint " +
                 std::to_string(it->second));
    }
    std::vector<Mat4f> ibm(skin.joints.size(), identity4f());
    if (skin.inverseBindMatrices >= 0) {
      const std::size_t a = std::size_t(skin.inverseBindMatrices);
      std::vector<float> f = floats(a, 16, "inverseBindMatrices");
      if (f.size() != 16 * skin.joints.size())
        fail(pointer_child("/accessors", a), "inverseBindMatrices has " +
                                                 std::to_string(f.size() / 16) + " matrices for " +
                                                 std::to_string(skin.joints.size()) + " joints");
      for (std::size_t j = 0; j < skin.joints.size(); ++j) {
        std::copy(f.begin() + std::ptrdiff_t(16 * j), f.begin() + std::ptrdiff_t(16 * j + 16),
                  ibm[j].begin());
        if (!invertible(ibm[j]))
          fail(pointer_child("/accessors", a),
               "inverse bind matrix " + std::to_string(j) +
                   " cannot be inverted within 1e6 (a scale of 0, or elements beyond 1e6)");
      }
    }
    for (std::size_t j = 0; j < skin.joints.size(); ++j) {
      const std::size_t node = std::size_t(skin.joints[j]);
      const std::string np = node_pointer(node);
      if (!bounded(global_[node]))
        fail(np, "its world transform (with its parents') has an element beyond 1e6");
      SkinJoint joint;
      joint.name =
          model_.nodes[node].name.empty() ? "joint_" + std::to_string(j) : model_.nodes[node].name;
      int p = parent_[node];
      while (p >= 0 && !joint_of_node.count(p))
        p = parent_[std::size_t(p)];
      Mat4f rest = global_[node];
      if (p >= 0) {
        if (!invertible(global_[std::size_t(p)]))
          fail(node_pointer(std::size_t(p)),
               "the joint's world transform cannot be inverted within 1e6 (a scale of 0?)");
        joint.parent = joint_of_node.at(p);
        rest = multiply(inverse_affine(global_[std::size_t(p)]), global_[node]);
      }
      joint.rest_local = detail::matrix_from_gltf(rest);
      joint.inverse_bind = detail::matrix_from_gltf(ibm[j]);
      if (asset.joint_index(joint.name) >= 0)
        fail(pointer_child(np, "name"), "two joints named \"" + joint.name + "\"");
      asset.joints.push_back(joint);
    }
  }

  // A decoded 8-bit RGB or RGBA texture as RGB; null for none or one that did not decode.
  std::shared_ptr<const TextureImage> base_color_texture(int texture) const {
    if (texture < 0 || std::size_t(texture) >= model_.textures.size()) return nullptr;
    const int source = model_.textures[std::size_t(texture)].source;
    if (source < 0 || std::size_t(source) >= model_.images.size()) return nullptr;
    const tinygltf::Image& img = model_.images[std::size_t(source)];
    const int c = img.component;
    if (img.bits != 8 || (c != 3 && c != 4) || img.width <= 0 || img.height <= 0 ||
        img.image.size() != std::size_t(c) * img.width * img.height)
      return nullptr;
    auto out = std::make_shared<TextureImage>();
    out->name = img.name;
    out->width = img.width;
    out->height = img.height;
    out->rgb.reserve(std::size_t(3) * img.width * img.height);
    for (std::size_t p = 0; p < img.image.size(); p += std::size_t(c))
      out->rgb.insert(out->rgb.end(), img.image.begin() + std::ptrdiff_t(p),
                      img.image.begin() + std::ptrdiff_t(p) + 3);
    return out;
  }

  int material_index(int gltf_material, CharacterAsset& asset) {
    auto it = material_of_.find(gltf_material);
    if (it != material_of_.end()) return it->second;
    Material mat;
    if (gltf_material >= 0) {
      const tinygltf::Material& g = model_.materials[std::size_t(gltf_material)];
      mat.name = g.name.empty() ? "material_" + std::to_string(gltf_material) : g.name;
      const std::vector<double>& c = g.pbrMetallicRoughness.baseColorFactor;
      if (c.size() == 4) mat.base_color = {float(c[0]), float(c[1]), float(c[2]), float(c[3])};
      mat.metallic = float(g.pbrMetallicRoughness.metallicFactor);
      mat.roughness = float(g.pbrMetallicRoughness.roughnessFactor);
      mat.base_color_texture = base_color_texture(g.pbrMetallicRoughness.baseColorTexture.index);
      if (auto ext = g.extensions.find("KHR_materials_sheen"); ext != g.extensions.end()) {
        const tinygltf::Value& sheen = ext->second;
        const tinygltf::Value& colour = sheen.Get("sheenColorFactor");
        if (colour.IsArray() && colour.ArrayLen() == 3)
          for (int i = 0; i < 3; ++i)
            if (colour.Get(i).IsNumber())
              mat.sheen_color[i] = float(colour.Get(i).GetNumberAsDouble());
        const tinygltf::Value& r = sheen.Get("sheenRoughnessFactor");
        if (r.IsNumber()) mat.sheen_roughness = float(r.GetNumberAsDouble());
      }
    } else {
      mat.name = "default";
    }
    asset.materials.push_back(mat);
    const int ours = static_cast<int>(asset.materials.size()) - 1;
    material_of_[gltf_material] = ours;
    return ours;
  }

  void primitive(const tinygltf::Mesh& mesh, std::size_t m, std::size_t k, CharacterAsset& asset) {
    const tinygltf::Primitive& prim = mesh.primitives[k];
    if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) return;  // points, lines
    const std::string where =
        pointer_child(pointer_child(pointer_child("/meshes", m), "primitives"), k);
    auto attribute = [&](const char* key) {
      auto it = prim.attributes.find(key);
      return it == prim.attributes.end() ? -1 : it->second;
    };
    if (attribute("POSITION") < 0) fail(pointer_child(where, "attributes"), "no POSITION");
    if (attribute("JOINTS_0") < 0 || attribute("WEIGHTS_0") < 0)
      fail(pointer_child(where, "attributes"), "no JOINTS_0/WEIGHTS_0 (not skinned)");
    SkinPrimitive p;
    p.name = mesh.name.empty() ? "primitive_" + std::to_string(k) : mesh.name;
    if (mesh.primitives.size() > 1) p.name += "_" + std::to_string(k);
    if (prim.extras.IsObject() && prim.extras.Has("name") && prim.extras.Get("name").IsString())
      p.name = prim.extras.Get("name").Get<std::string>();
    p.material = material_index(prim.material, asset);

    const std::size_t positions = std::size_t(attribute("POSITION"));
    p.positions = vectors_from_gltf(floats(positions, 3, "POSITION"));
    for (float x : p.positions)
      if (!(std::abs(x) <= kMaxAssetMetres))
        fail(pointer_child("/accessors", positions), "a position beyond 1e6: " + number_text(x));
    const std::size_t count = p.vertex_count();
    if (attribute("NORMAL") >= 0)
      p.normals = vectors_from_gltf(floats(std::size_t(attribute("NORMAL")), 3, "NORMAL"));
    if (attribute("TEXCOORD_0") >= 0)
      p.uvs = floats(std::size_t(attribute("TEXCOORD_0")), 2, "TEXCOORD_0");
    else
      p.uvs.assign(2 * count, 0.0f);
    const std::size_t joints_at = std::size_t(attribute("JOINTS_0"));
    const std::size_t weights_at = std::size_t(attribute("WEIGHTS_0"));
    const std::vector<std::uint32_t> joints = uints(joints_at, 4, "JOINTS_0");
    p.weights = floats(weights_at, 4, "WEIGHTS_0");
    for (auto [name, size, per] :
         {std::tuple{"NORMAL", p.normals.size(), 3}, std::tuple{"TEXCOORD_0", p.uvs.size(), 2},
          std::tuple{"JOINTS_0", joints.size(), 4}, std::tuple{"WEIGHTS_0", p.weights.size(), 4}})
      if (size != std::size_t(per) * count && !(size == 0 && std::string(name) == "NORMAL"))
        fail(pointer_child(pointer_child(where, "attributes"), name),
             "has " + std::to_string(size / std::size_t(per)) + " elements, POSITION has " +
                 std::to_string(count));
    const std::size_t joint_count = model_.skins[0].joints.size();
    p.joints.resize(joints.size());
    for (std::size_t v = 0; v < count; ++v) {
      float sum = 0;
      for (std::size_t s = 0; s < 4; ++s) {
        const std::uint32_t j = joints[4 * v + s];
        const float w = p.weights[4 * v + s];
        if (j >= joint_count)
          fail(pointer_child("/accessors", joints_at),
               "vertex " + std::to_string(v) + ": joint index " + std::to_string(j) +
                   " out of range (skin 0 has " + std::to_string(joint_count) + " joints)");
        if (!(w >= 0))
          fail(pointer_child("/accessors", weights_at),
               "vertex " + std::to_string(v) + ": negative weight " + number_text(w));
        p.joints[4 * v + s] = std::uint16_t(j);
        sum += w;
      }
      if (!(sum > 0))
        fail(pointer_child("/accessors", weights_at),
             "vertex " + std::to_string(v) + " has no weight");
      for (std::size_t s = 0; s < 4; ++s)
        p.weights[4 * v + s] /= sum;
    }
    if (prim.indices >= 0) {
      const std::size_t at = std::size_t(prim.indices);
      p.indices = uints(at, 1, "indices");
      if (p.indices.size() % 3)
        fail(pointer_child("/accessors", at),
             "index count " + std::to_string(p.indices.size()) + " is not a multiple of 3");
      for (std::uint32_t idx : p.indices)
        if (idx >= count)
          fail(pointer_child("/accessors", at), "index " + std::to_string(idx) + " out of range (" +
                                                    std::to_string(count) + " vertices)");
    } else {
      if (count % 3) fail(where, "vertex count not a multiple of 3 (no indices)");
      for (std::size_t v = 0; v < count; ++v)
        p.indices.push_back(std::uint32_t(v));
    }
    if (p.normals.empty()) p.normals = area_weighted_normals(p);
    asset.primitives.push_back(std::move(p));
  }

  static std::vector<float> area_weighted_normals(const SkinPrimitive& p) {
    const std::size_t count = p.vertex_count();
    std::vector<float> normals(3 * count, 0.0f);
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
          normals[3 * p.indices[t + std::size_t(s)] + std::size_t(d)] += nn[d];
    }
    for (std::size_t v = 0; v < count; ++v) {
      float* nv = &normals[3 * v];
      float len = std::sqrt(nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2]);
      if (len > 0 && std::isfinite(len))
        nv[0] /= len, nv[1] /= len, nv[2] /= len;
      else
        nv[0] = 0, nv[1] = 0, nv[2] = 1.0f;
    }
    return normals;
  }

  // Accessor `index` as `components` values an element, each checked for bounds and finite.
  // `use` names what it is read as.
  template <typename F>
  std::size_t visit(std::size_t index, int components, const char* use, bool integers,
                    F&& f) const {
    const tinygltf::Accessor& a = model_.accessors[index];
    const std::string at = pointer_child("/accessors", index);
    static const std::map<int, std::pair<int, const char*>> kTypes = {
        {TINYGLTF_TYPE_SCALAR, {1, "SCALAR"}},
        {TINYGLTF_TYPE_VEC2, {2, "VEC2"}},
        {TINYGLTF_TYPE_VEC3, {3, "VEC3"}},
        {TINYGLTF_TYPE_VEC4, {4, "VEC4"}},
        {TINYGLTF_TYPE_MAT4, {16, "MAT4"}}};
    auto type = kTypes.find(a.type);
    if (type == kTypes.end() || type->second.first != components) {
      const char* wanted = "?";
      for (const auto& [t, c] : kTypes)
        if (c.first == components) wanted = c.second;
      fail(pointer_child(at, "type"), std::string(use) + " needs " + wanted + " elements");
    }
    const bool integer_type = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                              a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                              a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    if (integers && !integer_type)
      fail(pointer_child(at, "componentType"),
           std::string(use) + " needs unsigned integers (5121, 5123 or 5125)");
    if (a.sparse.isSparse) fail(pointer_child(at, "sparse"), "sparse accessors are not supported");
    if (a.bufferView < 0) {  // all zeros, as the spec says
      for (std::size_t i = 0; i < a.count; ++i)
        for (int k = 0; k < components; ++k)
          f(i, k, 0.0);
      return a.count;
    }
    const tinygltf::BufferView& v = model_.bufferViews[std::size_t(a.bufferView)];
    const tinygltf::Buffer& b = model_.buffers[std::size_t(v.buffer)];
    const std::size_t size = std::size_t(tinygltf::GetComponentSizeInBytes(a.componentType));
    const std::size_t element = size * std::size_t(components);
    const std::size_t stride = v.byteStride ? v.byteStride : element;
    // Every element inside the view, and the view inside the buffer (sizes are below 2^30).
    const std::size_t view_end = std::min<std::size_t>(b.data.size(), v.byteOffset + v.byteLength);
    if (v.byteOffset > view_end || a.count > view_end ||
        v.byteOffset + a.byteOffset + stride * (a.count - 1) + element > view_end)
      fail(at, "its " + std::to_string(a.count) + " elements run past the end of buffer view " +
                   std::to_string(a.bufferView) + " or its buffer");
    const std::size_t start = v.byteOffset + a.byteOffset;
    for (std::size_t i = 0; i < a.count; ++i) {
      const unsigned char* p = b.data.data() + start + i * stride;
      for (int k = 0; k < components; ++k) {
        const unsigned char* c = p + std::size_t(k) * size;
        // The JSON check allowed only glTF's component types.
        const double x = *detail::component_value(a.componentType, a.normalized, c);
        if (!std::isfinite(float(x)))
          fail(at, "element " + std::to_string(i) + " of " + use + " is not a finite number (" +
                       number_text(x) + ")");
        f(i, k, x);
      }
    }
    return a.count;
  }

  std::vector<float> floats(std::size_t index, int components, const char* use) const {
    std::vector<float> out;
    out.reserve(model_.accessors[index].count * std::size_t(components));
    visit(index, components, use, false,
          [&](std::size_t, int, double x) { out.push_back(float(x)); });
    return out;
  }

  std::vector<std::uint32_t> uints(std::size_t index, int components, const char* use) const {
    std::vector<std::uint32_t> out;
    visit(index, components, use, true,
          [&](std::size_t, int, double x) { out.push_back(std::uint32_t(x)); });
    return out;
  }

  const tinygltf::Model& model_;
  const std::string& name_;
  std::vector<int> parent_;
  std::vector<Mat4f> global_;
  std::map<int, int> material_of_;
};

}  // namespace

AssetSummary inspect_asset(const std::filesystem::path& path) {
  const tinygltf::Model model = load_file(path);
  return {int(model.meshes.size()), int(model.nodes.size()), int(model.skins.size()),
          int(model.animations.size()), int(model.materials.size())};
}

CharacterAsset read_character(const std::filesystem::path& path) {
  const tinygltf::Model model = load_file(path);
  return CharacterReader(model, path.string()).read();
}

CharacterAsset read_character_glb_bytes(const std::string& bytes, const std::string& name) {
  const tinygltf::Model model = load(bytes, name, true, "");
  return CharacterReader(model, name).read();
}

}  // namespace liondance::cast
