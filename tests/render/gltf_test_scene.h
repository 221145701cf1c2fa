#pragma once
// A small glTF scene built with tinygltf's own writer, for the loader and CLI tests: a unit quad
// (facing +Z, unsigned-short indices) under a translated parent node, a red material with an
// embedded 2x2 PNG base-colour texture and emissive strength, a perspective camera at z = 3
// looking down -Z and a directional light shining down -Z.

#include <OpenImageIO/imageio.h>
#include <tiny_gltf.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace liondance::render::testing {

// An 8-bit RGB PNG of `width` x `height` filled with `rgb`, as bytes.
inline std::vector<unsigned char> png_bytes(const std::filesystem::path& scratch, int width,
                                            int height, std::array<unsigned char, 3> rgb) {
  std::vector<unsigned char> pixels;
  for (int i = 0; i < width * height; ++i)
    for (unsigned char c : rgb)
      pixels.push_back(c);
  auto out = OIIO::ImageOutput::create(scratch.string());
  out->open(scratch.string(), OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::UINT8));
  out->write_image(OIIO::TypeDesc::UINT8, pixels.data());
  out->close();
  std::ifstream in(scratch, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline int add_view(tinygltf::Model& m, const void* data, size_t size) {
  tinygltf::Buffer& b = m.buffers[0];
  while (b.data.size() % 4)
    b.data.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = b.data.size();
  view.byteLength = size;
  const auto* p = static_cast<const unsigned char*>(data);
  b.data.insert(b.data.end(), p, p + size);
  m.bufferViews.push_back(view);
  return int(m.bufferViews.size() - 1);
}

inline int add_accessor(tinygltf::Model& m, int view, int component, int type, size_t count) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.componentType = component;
  a.type = type;
  a.count = count;
  m.accessors.push_back(a);
  return int(m.accessors.size() - 1);
}

inline tinygltf::Model quad_scene(const std::filesystem::path& scratch_png) {
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.buffers.emplace_back();
  const float positions[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  const float normals[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  const float uvs[] = {0, 1, 1, 1, 1, 0, 0, 0};
  const uint16_t indices[] = {0, 1, 2, 0, 2, 3};
  int pos = add_accessor(m, add_view(m, positions, sizeof(positions)),
                         TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 4);
  m.accessors[size_t(pos)].minValues = {-1, -1, 0};
  m.accessors[size_t(pos)].maxValues = {1, 1, 0};
  int nrm = add_accessor(m, add_view(m, normals, sizeof(normals)), TINYGLTF_COMPONENT_TYPE_FLOAT,
                         TINYGLTF_TYPE_VEC3, 4);
  int uv = add_accessor(m, add_view(m, uvs, sizeof(uvs)), TINYGLTF_COMPONENT_TYPE_FLOAT,
                        TINYGLTF_TYPE_VEC2, 4);
  int idx = add_accessor(m, add_view(m, indices, sizeof(indices)),
                         TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, 6);

  // Embedded white PNG (so the texture multiplies the factor by 1)
  std::vector<unsigned char> png = png_bytes(scratch_png, 2, 2, {255, 255, 255});
  tinygltf::Image image;
  image.bufferView = add_view(m, png.data(), png.size());
  image.mimeType = "image/png";
  m.images.push_back(image);
  tinygltf::Texture texture;
  texture.source = 0;
  m.textures.push_back(texture);

  tinygltf::Material material;
  material.name = "red";
  material.pbrMetallicRoughness.baseColorFactor = {1, 0, 0, 1};
  material.pbrMetallicRoughness.baseColorTexture.index = 0;
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.7;
  material.emissiveFactor = {0, 0, 0};
  tinygltf::Value::Object sheen;
  sheen["sheenColorFactor"] = tinygltf::Value(
      tinygltf::Value::Array{tinygltf::Value(0.5), tinygltf::Value(0.5), tinygltf::Value(0.5)});
  sheen["sheenRoughnessFactor"] = tinygltf::Value(0.25);
  material.extensions["KHR_materials_sheen"] = tinygltf::Value(sheen);
  tinygltf::Value::Object strength;
  strength["emissiveStrength"] = tinygltf::Value(3.0);
  material.extensions["KHR_materials_emissive_strength"] = tinygltf::Value(strength);
  m.materials.push_back(material);

  tinygltf::Primitive primitive;
  primitive.attributes = {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}};
  primitive.indices = idx;
  primitive.material = 0;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.name = "quad";
  mesh.primitives.push_back(primitive);
  m.meshes.push_back(mesh);

  tinygltf::Camera camera;
  camera.type = "perspective";
  camera.perspective.yfov = 0.8;
  camera.perspective.znear = 0.1;
  camera.perspective.aspectRatio = 1.0;
  m.cameras.push_back(camera);

  tinygltf::Light light;
  light.type = "directional";
  light.color = {1, 1, 1};
  light.intensity = 2.0;
  m.lights.push_back(light);
  m.extensionsUsed = {"KHR_lights_punctual", "KHR_materials_sheen",
                      "KHR_materials_emissive_strength"};

  // Nodes: 0 parent (translate x +0.5) -> 1 quad (translate y +0.25); 2 camera; 3 light
  tinygltf::Node parent, quad, cam, sun;
  parent.name = "parent";
  parent.translation = {0.5, 0, 0};
  parent.children = {1};
  quad.name = "quad";
  quad.mesh = 0;
  quad.translation = {0, 0.25, 0};
  cam.name = "camera";
  cam.camera = 0;
  cam.translation = {0, 0, 3};
  sun.name = "sun";
  tinygltf::Value::Object light_ref;
  light_ref["light"] = tinygltf::Value(0);
  sun.extensions["KHR_lights_punctual"] = tinygltf::Value(light_ref);
  m.nodes = {parent, quad, cam, sun};
  tinygltf::Scene scene;
  scene.nodes = {0, 2, 3};
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  return m;
}

inline bool write_glb(const tinygltf::Model& m, const std::filesystem::path& file) {
  tinygltf::TinyGLTF writer;
  return writer.WriteGltfSceneToFile(&m, file.string(), false, true, false, true);
}

// The model as .gltf JSON (buffers as data URIs), for tests that edit the JSON.
inline nlohmann::json gltf_json(const tinygltf::Model& m) {
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  writer.WriteGltfSceneToStream(&m, out, false, false);
  return nlohmann::json::parse(out.str());
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

}  // namespace liondance::render::testing
