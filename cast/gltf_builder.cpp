#include "cast/gltf_builder.h"

#include "cast/png_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace liondance::cast::detail {

namespace {

// C maps liondance to glTF: rows (1 0 0), (0 0 1), (0 -1 0).
const Mat4f kToGltf = {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1};
const Mat4f kFromGltf = {1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1};

}  // namespace

Mat4f matrix_to_gltf(const Mat4f& m) {
  return multiply(multiply(kToGltf, m), kFromGltf);
}

Mat4f matrix_from_gltf(const Mat4f& m) {
  return multiply(multiply(kFromGltf, m), kToGltf);
}

void decompose_rigid(const Mat4f& m, std::array<float, 3>& t, std::array<float, 4>& q) {
  t = {m[12], m[13], m[14]};
  // Shepperd's method on the rotation part, columns normalised first.
  float r[3][3];
  for (int c = 0; c < 3; ++c) {
    float n =
        std::sqrt(m[4 * c] * m[4 * c] + m[4 * c + 1] * m[4 * c + 1] + m[4 * c + 2] * m[4 * c + 2]);
    if (n == 0.0f) n = 1.0f;
    for (int row = 0; row < 3; ++row)
      r[row][c] = m[4 * c + row] / n;
  }
  const float trace = r[0][0] + r[1][1] + r[2][2];
  double x, y, z, w;
  if (trace > 0) {
    double s = std::sqrt(double(trace) + 1.0) * 2.0;
    w = 0.25 * s;
    x = (r[2][1] - r[1][2]) / s;
    y = (r[0][2] - r[2][0]) / s;
    z = (r[1][0] - r[0][1]) / s;
  } else if (r[0][0] > r[1][1] && r[0][0] > r[2][2]) {
    double s = std::sqrt(1.0 + r[0][0] - r[1][1] - r[2][2]) * 2.0;
    w = (r[2][1] - r[1][2]) / s;
    x = 0.25 * s;
    y = (r[0][1] + r[1][0]) / s;
    z = (r[0][2] + r[2][0]) / s;
  } else if (r[1][1] > r[2][2]) {
    double s = std::sqrt(1.0 + r[1][1] - r[0][0] - r[2][2]) * 2.0;
    w = (r[0][2] - r[2][0]) / s;
    x = (r[0][1] + r[1][0]) / s;
    y = 0.25 * s;
    z = (r[1][2] + r[2][1]) / s;
  } else {
    double s = std::sqrt(1.0 + r[2][2] - r[0][0] - r[1][1]) * 2.0;
    w = (r[1][0] - r[0][1]) / s;
    x = (r[0][2] + r[2][0]) / s;
    y = (r[1][2] + r[2][1]) / s;
    z = 0.25 * s;
  }
  const double n = std::sqrt(x * x + y * y + z * z + w * w);
  if (w < 0) {  // one canonical sign keeps files deterministic and channels continuous-ish
    x = -x, y = -y, z = -z, w = -w;
  }
  q = {float(x / n), float(y / n), float(z / n), float(w / n)};
}

Mat4f compose_trs(const std::vector<double>& t, const std::vector<double>& r,
                  const std::vector<double>& s) {
  double x = 0, y = 0, z = 0, w = 1;
  if (r.size() == 4) x = r[0], y = r[1], z = r[2], w = r[3];
  double sx = 1, sy = 1, sz = 1;
  if (s.size() == 3) sx = s[0], sy = s[1], sz = s[2];
  Mat4f m = identity4f();
  m[0] = float((1 - 2 * (y * y + z * z)) * sx);
  m[1] = float((2 * (x * y + z * w)) * sx);
  m[2] = float((2 * (x * z - y * w)) * sx);
  m[4] = float((2 * (x * y - z * w)) * sy);
  m[5] = float((1 - 2 * (x * x + z * z)) * sy);
  m[6] = float((2 * (y * z + x * w)) * sy);
  m[8] = float((2 * (x * z + y * w)) * sz);
  m[9] = float((2 * (y * z - x * w)) * sz);
  m[10] = float((1 - 2 * (x * x + y * y)) * sz);
  if (t.size() == 3) m[12] = float(t[0]), m[13] = float(t[1]), m[14] = float(t[2]);
  return m;
}

GltfBuilder::GltfBuilder(std::string generator) {
  model_.asset.version = "2.0";
  model_.asset.generator = std::move(generator);
  model_.buffers.emplace_back();
}

int GltfBuilder::add_view(const void* data, std::size_t bytes, int target) {
  std::vector<unsigned char>& buffer = model_.buffers[0].data;
  buffer.resize((buffer.size() + 3) / 4 * 4, 0);  // 4-byte alignment for every component type
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = bytes;
  view.target = target;
  const auto* p = static_cast<const unsigned char*>(data);
  buffer.insert(buffer.end(), p, p + bytes);
  model_.bufferViews.push_back(view);
  return static_cast<int>(model_.bufferViews.size()) - 1;
}

int GltfBuilder::add_accessor(int view, int component_type, int type, std::size_t count) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.byteOffset = 0;
  a.componentType = component_type;
  a.type = type;
  a.count = count;
  model_.accessors.push_back(a);
  return static_cast<int>(model_.accessors.size()) - 1;
}

int GltfBuilder::add_floats(const std::vector<float>& data, int components, int target,
                            bool min_max) {
  static constexpr int kTypes[] = {0, TINYGLTF_TYPE_SCALAR, TINYGLTF_TYPE_VEC2, TINYGLTF_TYPE_VEC3,
                                   TINYGLTF_TYPE_VEC4};
  const std::size_t count = data.size() / components;
  int a = add_accessor(add_view(data.data(), data.size() * sizeof(float), target),
                       TINYGLTF_COMPONENT_TYPE_FLOAT, kTypes[components], count);
  if (min_max && count > 0) {
    std::vector<double> lo(components, std::numeric_limits<double>::infinity());
    std::vector<double> hi(components, -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < count; ++i)
      for (int c = 0; c < components; ++c) {
        lo[c] = std::min(lo[c], double(data[i * components + c]));
        hi[c] = std::max(hi[c], double(data[i * components + c]));
      }
    model_.accessors[a].minValues = lo;
    model_.accessors[a].maxValues = hi;
  }
  return a;
}

int GltfBuilder::add_indices(const std::vector<std::uint32_t>& data) {
  return add_accessor(add_view(data.data(), data.size() * sizeof(std::uint32_t),
                               TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                      TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, data.size());
}

int GltfBuilder::add_joints(const std::vector<std::uint16_t>& data) {
  return add_accessor(
      add_view(data.data(), data.size() * sizeof(std::uint16_t), TINYGLTF_TARGET_ARRAY_BUFFER),
      TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, data.size() / 4);
}

int GltfBuilder::add_matrices(const std::vector<Mat4f>& data) {
  return add_accessor(add_view(data.data(), data.size() * sizeof(Mat4f), 0),
                      TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, data.size());
}

int GltfBuilder::add_material(const Material& m) {
  tinygltf::Material out;
  out.name = m.name;
  out.pbrMetallicRoughness.baseColorFactor = {m.base_color[0], m.base_color[1], m.base_color[2],
                                              m.base_color[3]};
  out.pbrMetallicRoughness.metallicFactor = m.metallic;
  out.pbrMetallicRoughness.roughnessFactor = m.roughness;
  out.doubleSided = true;  // the costume cloth is seen from inside too
  if (const TextureImage* image = m.base_color_texture.get()) {
    int texture = -1;
    for (const auto& [written, index] : textures_)
      if (written == image) texture = index;
    if (texture < 0) {
      const std::string png = png_bytes(*image);
      tinygltf::Image img;
      img.name = image->name;
      img.mimeType = "image/png";
      img.bufferView = add_view(png.data(), png.size(), 0);
      model_.images.push_back(img);
      if (model_.samplers.empty()) {
        tinygltf::Sampler sampler;
        sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
        sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
        sampler.wrapS = sampler.wrapT = TINYGLTF_TEXTURE_WRAP_REPEAT;
        model_.samplers.push_back(sampler);
      }
      tinygltf::Texture tex;
      tex.name = image->name;
      tex.source = static_cast<int>(model_.images.size()) - 1;
      tex.sampler = 0;
      model_.textures.push_back(tex);
      texture = static_cast<int>(model_.textures.size()) - 1;
      textures_.emplace_back(image, texture);
    }
    out.pbrMetallicRoughness.baseColorTexture.index = texture;
    out.pbrMetallicRoughness.baseColorTexture.texCoord = 0;
  }
  if (m.sheen_color != std::array<float, 3>{0.0f, 0.0f, 0.0f}) {
    tinygltf::Value::Object sheen;
    sheen["sheenColorFactor"] = tinygltf::Value(tinygltf::Value::Array{
        tinygltf::Value(double(m.sheen_color[0])), tinygltf::Value(double(m.sheen_color[1])),
        tinygltf::Value(double(m.sheen_color[2]))});
    sheen["sheenRoughnessFactor"] = tinygltf::Value(double(m.sheen_roughness));
    out.extensions["KHR_materials_sheen"] = tinygltf::Value(sheen);
    auto& used = model_.extensionsUsed;
    if (std::find(used.begin(), used.end(), "KHR_materials_sheen") == used.end())
      used.push_back("KHR_materials_sheen");
  }
  model_.materials.push_back(out);
  return static_cast<int>(model_.materials.size()) - 1;
}

void GltfBuilder::require_room(double bytes) const {
  // The JSON chunk and the headers take a little of the 2^32 - 1 bytes too.
  constexpr double kMostBuffer = 4294967295.0 - 64.0 * 1024 * 1024;
  const double needed = double(model_.buffers[0].data.size()) + bytes;
  if (needed <= kMostBuffer) return;
  char text[160];
  std::snprintf(text, sizeof text,
                "the glTF binary would need %.1f GB: a .glb holds at most 4.29 GB (2^32 bytes)",
                needed / 1e9);
  throw std::length_error(text);
}

std::string GltfBuilder::glb_bytes() {
  require_room(0.0);
  std::vector<unsigned char>& buffer = model_.buffers[0].data;
  buffer.resize((buffer.size() + 3) / 4 * 4, 0);
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model_, out, false, true))
    throw std::runtime_error("tinygltf could not serialise the model");
  return out.str();
}

namespace {

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

// Visits component k of element i as a double (normalised integers mapped to [0, 1]).
template <typename F>
void for_each_component(const tinygltf::Model& model, int index, int components, F&& f) {
  if (index < 0 || index >= int(model.accessors.size()))
    throw std::runtime_error("accessor " + std::to_string(index) + " does not exist");
  const tinygltf::Accessor& a = model.accessors[index];
  if (component_count(a.type) != components)
    throw std::runtime_error("accessor " + std::to_string(index) + " has " +
                             std::to_string(component_count(a.type)) + " components, expected " +
                             std::to_string(components));
  if (a.sparse.isSparse)
    throw std::runtime_error("accessor " + std::to_string(index) + " is sparse (unsupported)");
  if (a.bufferView < 0) {  // all zeros, as the spec says
    for (std::size_t i = 0; i < a.count; ++i)
      for (int k = 0; k < components; ++k)
        f(i, k, 0.0);
    return;
  }
  const tinygltf::BufferView& v = model.bufferViews.at(a.bufferView);
  const tinygltf::Buffer& b = model.buffers.at(v.buffer);
  const int size = tinygltf::GetComponentSizeInBytes(a.componentType);
  if (size <= 0) throw std::runtime_error("accessor " + std::to_string(index) + ": bad type");
  const std::size_t stride = v.byteStride ? v.byteStride : std::size_t(size) * components;
  const std::size_t start = v.byteOffset + a.byteOffset;
  if (a.count > 0 && start + stride * (a.count - 1) + std::size_t(size) * components >
                         std::min(b.data.size(), v.byteOffset + v.byteLength))
    throw std::runtime_error("accessor " + std::to_string(index) + " runs past its buffer");
  for (std::size_t i = 0; i < a.count; ++i) {
    const unsigned char* p = b.data.data() + start + i * stride;
    for (int k = 0; k < components; ++k) {
      const unsigned char* c = p + k * size;
      const std::optional<double> x = component_value(a.componentType, a.normalized, c);
      if (!x)
        throw std::runtime_error("accessor " + std::to_string(index) +
                                 ": unsupported component type");
      f(i, k, *x);
    }
  }
}

}  // namespace

std::optional<double> component_value(int component_type, bool normalized, const unsigned char* c) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f32;
      std::memcpy(&f32, c, 4);
      return f32;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? *c / 255.0 : *c;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t u;
      std::memcpy(&u, c, 2);
      return normalized ? u / 65535.0 : u;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t u;
      std::memcpy(&u, c, 4);
      return u;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      std::int8_t s8;
      std::memcpy(&s8, c, 1);
      return normalized ? std::max(s8 / 127.0, -1.0) : s8;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t s16;
      std::memcpy(&s16, c, 2);
      return normalized ? std::max(s16 / 32767.0, -1.0) : s16;
    }
    default:
      return std::nullopt;
  }
}

std::vector<float> read_floats(const tinygltf::Model& model, int index, int components) {
  if (index < 0 || index >= int(model.accessors.size()))
    throw std::runtime_error("accessor " + std::to_string(index) + " does not exist");
  std::vector<float> out(model.accessors[index].count * components);
  for_each_component(model, index, components,
                     [&](std::size_t i, int k, double x) { out[i * components + k] = float(x); });
  return out;
}

std::vector<std::uint32_t> read_uints(const tinygltf::Model& model, int index, int components) {
  if (index < 0 || index >= int(model.accessors.size()))
    throw std::runtime_error("accessor " + std::to_string(index) + " does not exist");
  std::vector<std::uint32_t> out(model.accessors[index].count * components);
  for_each_component(model, index, components, [&](std::size_t i, int k, double x) {
    out[i * components + k] = std::uint32_t(x);
  });
  return out;
}

tinygltf::Model load_model(const std::filesystem::path& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = path.extension() == ".glb";
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path.string())
                         : loader.LoadASCIIFromFile(&model, &err, &warn, path.string());
  if (!ok) throw std::runtime_error(path.string() + ": not a readable glTF asset: " + err);
  return model;
}

}  // namespace liondance::cast::detail
