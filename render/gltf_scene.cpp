#include "render/gltf_scene.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <tuple>
#include <utility>

#include "render/camera.h"
#include "render/lights.h"
#include "render/limits.h"

namespace liondance::render {

const std::vector<std::string>& supported_gltf_extensions() {
  static const std::vector<std::string> kSupported{
      "KHR_lights_punctual", "KHR_materials_emissive_strength", "KHR_materials_sheen",
      "KHR_materials_specular", "KHR_mesh_quantization"};
  return kSupported;
}

namespace {

namespace fs = std::filesystem;

// tinygltf decodes images with stb_image by default; keep the encoded bytes instead so that
// OpenImageIO decodes them (and so that no pixels are decoded twice). width = -1 marks them.
bool keep_encoded_image(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void*) {
  image->image.assign(bytes, bytes + size);
  image->width = image->height = -1;
  return true;
}

class Loader {
 public:
  Loader(const fs::path& file, const ColourConfig& colour, OiioTextures& textures)
      : file_(file), colour_(colour), textures_(textures) {}

  GltfScene load(float aspect);

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw SceneInputError(file_.string() + ": " + what);
  }
  void warn(const std::string& what) { result_.warnings.push_back(what); }

  void parse();
  void check_extensions();
  RGB factor_colour(const std::vector<double>& v, RGB fallback) const;
  void check_material(const Material& m, size_t index, const std::string& name) const;
  std::vector<float> read_accessor(int index, int components) const;
  std::vector<uint32_t> read_indices(int index) const;
  std::shared_ptr<const TextureSampler> texture(int index, TextureRole role, int tex_coord);
  void add_materials();
  void visit(int node, const Mat4& parent, int depth);
  void add_primitive(const tinygltf::Primitive& p, const std::string& name, const Mat4& transform,
                     std::vector<Mesh>& out);
  void include_bounds(const Mesh& mesh, const Mat4& world);
  void count_mesh_uses(int node, int depth);
  int prototype(int mesh);
  void add_light(const tinygltf::Light& light, const Mat4& world, const std::string& name);
  void default_camera(float aspect);

  fs::path file_;
  const ColourConfig& colour_;
  OiioTextures& textures_;
  tinygltf::Model model_;
  GltfScene result_;
  std::string rec709_;  // the config's linear Rec.709, for factors
  std::map<std::tuple<int, TextureRole>, std::shared_ptr<const TextureSampler>> texture_cache_;
  std::vector<std::string> material_names_;
  std::vector<int> mesh_uses_;       // nodes that show each mesh
  std::vector<int> mesh_prototype_;  // its Prototype when shown more than once, else -1
  struct PendingLight {
    Vec3 position;
    RGB intensity;
    std::string name;  // its node's
    std::string what;  // "light 'L' (node 'N')", for messages
  };
  std::vector<PendingLight> pending_lights_;  // point/spot lights, sized once bounds are known
  bool have_camera_ = false;
  bool have_lights_ = false;
  Vec3 bounds_min_{std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                   std::numeric_limits<float>::max()};
  Vec3 bounds_max_{-std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(),
                   -std::numeric_limits<float>::max()};
};

// A number as the file might spell it: "1e+38", "0.5".
std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// Node transform: a matrix (column-major in glTF) or T * R * S.
Mat4 local_transform(const tinygltf::Node& node) {
  Mat4 m;
  if (node.matrix.size() == 16) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        m.m[r][c] = float(node.matrix[size_t(c * 4 + r)]);
    return m;
  }
  Mat4 t, r, s;
  if (node.translation.size() == 3)
    t = Mat4::translate(
        {float(node.translation[0]), float(node.translation[1]), float(node.translation[2])});
  if (node.rotation.size() == 4) {
    const double x = node.rotation[0], y = node.rotation[1], z = node.rotation[2],
                 w = node.rotation[3];
    const double rows[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                               {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                               {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        r.m[i][j] = float(rows[i][j]);
  }
  if (node.scale.size() == 3)
    s = Mat4::scale({float(node.scale[0]), float(node.scale[1]), float(node.scale[2])});
  return t * r * s;
}

double number(const tinygltf::Value& object, const char* key, double fallback) {
  if (!object.IsObject() || !object.Has(key)) return fallback;
  const tinygltf::Value& v = object.Get(key);
  return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
}

std::vector<double> numbers(const tinygltf::Value& object, const char* key) {
  std::vector<double> out;
  if (!object.IsObject() || !object.Has(key)) return out;
  const tinygltf::Value& v = object.Get(key);
  if (!v.IsArray()) return out;
  for (size_t i = 0; i < v.ArrayLen(); ++i)
    if (v.Get(int(i)).IsNumber()) out.push_back(v.Get(int(i)).GetNumberAsDouble());
  return out;
}

TextureWrap wrap(int gl) {
  switch (gl) {
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
      return TextureWrap::kClamp;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
      return TextureWrap::kMirror;
    default:
      return TextureWrap::kRepeat;
  }
}

// A UV sphere of `radius` around `centre` (for a punctual light's stand-in).
Mesh sphere(const std::string& name, Vec3 centre, float radius) {
  constexpr int kRings = 8, kSegments = 16;
  Mesh mesh;
  mesh.name = name;
  std::vector<Vec3> p, n;
  for (int i = 0; i <= kRings; ++i) {
    float theta = kPi * float(i) / kRings;
    for (int j = 0; j <= kSegments; ++j) {
      float phi = 2 * kPi * float(j) / kSegments;
      Vec3 d{std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
      p.push_back(centre + d * radius);
      n.push_back(d);
    }
  }
  for (int i = 0; i < kRings; ++i)
    for (int j = 0; j < kSegments; ++j) {
      uint32_t a = uint32_t(i * (kSegments + 1) + j), b = a + kSegments + 1;
      mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  mesh.positions.push_back(std::move(p));
  mesh.normals.push_back(std::move(n));
  return mesh;
}

void Loader::parse() {
  std::error_code ec;
  if (!fs::is_regular_file(file_, ec)) fail("no such file");
  tinygltf::TinyGLTF gltf;
  gltf.SetImageLoader(keep_encoded_image, nullptr);
  std::string err, warn_text;
  // .glb starts with the magic "glTF"; anything else is read as JSON
  char magic[4] = {};
  {
    std::FILE* f = std::fopen(file_.c_str(), "rb");
    if (!f) fail("cannot open the file");
    size_t n = std::fread(magic, 1, 4, f);
    std::fclose(f);
    if (n < 4) std::memset(magic, 0, 4);
  }
  bool ok = false;
  try {
    ok = std::memcmp(magic, "glTF", 4) == 0
             ? gltf.LoadBinaryFromFile(&model_, &err, &warn_text, file_.string())
             : gltf.LoadASCIIFromFile(&model_, &err, &warn_text, file_.string());
  } catch (const std::exception& e) {
    err = e.what();  // tinygltf's JSON parser may throw on malformed input
  }
  if (!ok) fail("not a readable glTF 2.0 file: " + (err.empty() ? warn_text : err));
  // Missing external images are reported by name when a material uses them
  size_t begin = 0;
  while (begin < warn_text.size()) {
    size_t end = warn_text.find('\n', begin);
    if (end == std::string::npos) end = warn_text.size();
    std::string line = warn_text.substr(begin, end - begin);
    if (!line.empty() && line.rfind("Failed to load external 'uri' for image", 0) != 0) warn(line);
    begin = end + 1;
  }
}

void Loader::check_extensions() {
  const auto& supported = supported_gltf_extensions();
  for (const std::string& ext : model_.extensionsRequired)
    if (std::find(supported.begin(), supported.end(), ext) == supported.end())
      fail("requires the glTF extension " + ext + ", which liondance does not support");
  for (const std::string& ext : model_.extensionsUsed)
    if (std::find(supported.begin(), supported.end(), ext) == supported.end())
      warn("extension " + ext + " is ignored");
}

RGB Loader::factor_colour(const std::vector<double>& v, RGB fallback) const {
  RGB c = v.size() >= 3 ? RGB(float(v[0]), float(v[1]), float(v[2])) : fallback;
  if (rec709_.empty() || rec709_ == colour_.working_space()) return c;
  std::array<float, 3> w = colour_.convert({c.r, c.g, c.b}, rec709_, colour_.working_space());
  return {w[0], w[1], w[2]};
}

// Any accessor as floats, `components` per element (normalised integers map to [0,1]/[-1,1]).
std::vector<float> Loader::read_accessor(int index, int components) const {
  if (index < 0 || size_t(index) >= model_.accessors.size())
    fail("accessor " + std::to_string(index) + " does not exist");
  const tinygltf::Accessor& a = model_.accessors[size_t(index)];
  const int have = tinygltf::GetNumComponentsInType(uint32_t(a.type));
  const int size = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
  if (have != components || size <= 0)
    fail("accessor " + std::to_string(index) + " has " + std::to_string(have) +
         " components, expected " + std::to_string(components));
  // Counts and strides come from the file: bound them before any arithmetic or allocation
  if (a.count > (size_t(1) << 28))
    fail("accessor " + std::to_string(index) + " has an implausible count");
  std::vector<float> out(a.count * size_t(components), 0.0f);

  auto convert = [&](const unsigned char* p) -> float {
    switch (a.componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float f;
        std::memcpy(&f, p, 4);
        return f;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return a.normalized ? float(*p) / 255.0f : *p;
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        float v = float(int8_t(*p));
        return a.normalized ? std::max(v / 127.0f, -1.0f) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, 2);
        return a.normalized ? float(v) / 65535.0f : float(v);
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t v;
        std::memcpy(&v, p, 2);
        return a.normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        uint32_t v;
        std::memcpy(&v, p, 4);
        return float(v);
      }
      default:
        fail("accessor " + std::to_string(index) + " has an unknown component type");
    }
  };
  // The bytes of `count` elements from a buffer view, bounds-checked
  auto view_bytes = [&](int view, size_t offset, size_t stride, size_t count, size_t element) {
    if (view < 0 || size_t(view) >= model_.bufferViews.size())
      fail("accessor " + std::to_string(index) + " names a missing buffer view");
    const tinygltf::BufferView& bv = model_.bufferViews[size_t(view)];
    if (bv.buffer < 0 || size_t(bv.buffer) >= model_.buffers.size())
      fail("buffer view " + std::to_string(view) + " names a missing buffer");
    const std::vector<unsigned char>& data = model_.buffers[size_t(bv.buffer)].data;
    if (stride > 256 || count > data.size() || bv.byteOffset > data.size() || offset > data.size())
      fail("accessor " + std::to_string(index) + " reads past the end of its buffer");
    size_t begin = bv.byteOffset + offset;
    size_t end = count == 0 ? begin : begin + (count - 1) * stride + element;
    if (end > data.size() || end > bv.byteOffset + bv.byteLength)
      fail("accessor " + std::to_string(index) + " reads past the end of its buffer");
    return data.data() + begin;
  };

  const size_t element = size_t(size) * size_t(components);
  if (a.bufferView >= 0) {
    if (size_t(a.bufferView) >= model_.bufferViews.size())
      fail("accessor " + std::to_string(index) + " names a missing buffer view");
    const tinygltf::BufferView& bv = model_.bufferViews[size_t(a.bufferView)];
    size_t stride = bv.byteStride ? bv.byteStride : element;
    const unsigned char* base = view_bytes(a.bufferView, a.byteOffset, stride, a.count, element);
    for (size_t i = 0; i < a.count; ++i)
      for (int c = 0; c < components; ++c)
        out[i * size_t(components) + size_t(c)] = convert(base + i * stride + size_t(c * size));
  }
  if (a.sparse.isSparse) {
    // Sparse substitution: indices and values of the elements that differ
    const size_t n = size_t(a.sparse.count);
    const int index_size =
        tinygltf::GetComponentSizeInBytes(uint32_t(a.sparse.indices.componentType));
    if (index_size <= 0) fail("accessor " + std::to_string(index) + " has bad sparse indices");
    const unsigned char* idx =
        view_bytes(a.sparse.indices.bufferView, size_t(a.sparse.indices.byteOffset),
                   size_t(index_size), n, size_t(index_size));
    const unsigned char* val = view_bytes(a.sparse.values.bufferView,
                                          size_t(a.sparse.values.byteOffset), element, n, element);
    for (size_t k = 0; k < n; ++k) {
      uint32_t target = 0;
      if (index_size == 1) target = idx[k];
      if (index_size == 2) {
        uint16_t v;
        std::memcpy(&v, idx + 2 * k, 2);
        target = v;
      }
      if (index_size == 4) std::memcpy(&target, idx + 4 * k, 4);
      if (target >= a.count)
        fail("accessor " + std::to_string(index) + " sparse index out of range");
      for (int c = 0; c < components; ++c)
        out[target * size_t(components) + size_t(c)] =
            convert(val + k * element + size_t(c * size));
    }
  }
  return out;
}

std::vector<uint32_t> Loader::read_indices(int index) const {
  if (index < 0 || size_t(index) >= model_.accessors.size())
    fail("index accessor " + std::to_string(index) + " does not exist");
  const tinygltf::Accessor& a = model_.accessors[size_t(index)];
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    fail("index accessor " + std::to_string(index) + " is not an unsigned integer type");
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT || a.sparse.isSparse ||
      a.bufferView < 0) {
    std::vector<float> f = read_accessor(index, 1);
    return std::vector<uint32_t>(f.begin(), f.end());
  }
  // 32-bit indices do not survive a trip through float beyond 2^24: copy them as they are
  // (read_accessor has checked the bounds)
  read_accessor(index, 1);
  const tinygltf::BufferView& bv = model_.bufferViews.at(size_t(a.bufferView));
  const std::vector<unsigned char>& data = model_.buffers.at(size_t(bv.buffer)).data;
  size_t stride = bv.byteStride ? bv.byteStride : 4;
  size_t begin = bv.byteOffset + a.byteOffset;
  std::vector<uint32_t> out(a.count);
  for (size_t i = 0; i < a.count; ++i)
    std::memcpy(&out[i], data.data() + begin + i * stride, 4);
  return out;
}

std::shared_ptr<const TextureSampler> Loader::texture(int index, TextureRole role, int tex_coord) {
  if (index < 0) return nullptr;
  if (size_t(index) >= model_.textures.size())
    fail("texture " + std::to_string(index) + " does not exist");
  if (tex_coord != 0)
    warn("texture " + std::to_string(index) + " uses TEXCOORD_" + std::to_string(tex_coord) +
         "; TEXCOORD_0 is used instead");
  auto key = std::make_tuple(index, role);
  if (auto it = texture_cache_.find(key); it != texture_cache_.end()) return it->second;

  const tinygltf::Texture& t = model_.textures[size_t(index)];
  if (t.source < 0 || size_t(t.source) >= model_.images.size())
    fail("texture " + std::to_string(index) + " has no image");
  const tinygltf::Image& image = model_.images[size_t(t.source)];
  TextureOptions options;
  options.role = role;
  if (t.sampler >= 0 && size_t(t.sampler) < model_.samplers.size()) {
    options.wrap_s = wrap(model_.samplers[size_t(t.sampler)].wrapS);
    options.wrap_t = wrap(model_.samplers[size_t(t.sampler)].wrapT);
  }

  // An external file by its path; an embedded image by "<file>#image<i>.<ext>"
  const bool external = !image.uri.empty() && image.uri.rfind("data:", 0) != 0;
  std::string name;
  if (external) {
    name = (file_.parent_path() / image.uri).string();
    if (image.image.empty())
      throw SceneInputError("missing texture " + name + " (image " + std::to_string(t.source) +
                            " of " + file_.string() + ")");
  } else {
    std::string ext = image.mimeType == "image/jpeg" ? ".jpg" : ".png";
    name = file_.string() + "#image" + std::to_string(t.source) + ext;
    if (image.image.empty()) fail("image " + std::to_string(t.source) + " has no data");
  }
  std::shared_ptr<const TextureSampler> sampler;
  try {
    sampler = textures_.load_memory(name, image.image, options);
  } catch (const TextureError& e) {
    throw SceneInputError(std::string(e.what()) + " (in " + file_.string() + ")");
  }
  texture_cache_[key] = sampler;
  return sampler;
}

// A material whose factors overflowed a float, or whose emission the renderer cannot represent.
void Loader::check_material(const Material& m, size_t index, const std::string& name) const {
  const std::string what =
      "material " + std::to_string(index) + (name.empty() ? "" : " '" + name + "'");
  for (float v : {m.metallic, m.roughness, m.specular, m.emissive_strength, m.sheen_roughness,
                  m.normal_scale})
    if (!std::isfinite(v)) fail(what + ": a factor is not finite (as a float)");
  for (const RGB& c : {m.base_colour, m.emission, m.sheen_colour})
    if (!c.is_finite()) fail(what + ": a colour factor is not finite (as a float)");
  const double emitted = double(m.emission.max_abs_component()) * std::abs(m.emissive_strength);
  if (!(emitted <= kMaxRadiance))
    fail(what + ": emissiveFactor times emissiveStrength is " + number_text(emitted) +
         ", above the " + number_text(kMaxRadiance) + " the renderer represents");
}

void Loader::add_materials() {
  for (size_t i = 0; i < model_.materials.size(); ++i) {
    const tinygltf::Material& g = model_.materials[i];
    Material m;
    m.name = "gltf:" + std::to_string(i) + ":" + g.name;
    const tinygltf::PbrMetallicRoughness& pbr = g.pbrMetallicRoughness;
    m.base_colour = factor_colour(pbr.baseColorFactor, RGB(1.0f));
    m.metallic = float(pbr.metallicFactor);
    m.roughness = float(pbr.roughnessFactor);
    m.base_colour_texture =
        texture(pbr.baseColorTexture.index, TextureRole::kColour, pbr.baseColorTexture.texCoord);
    m.metallic_roughness_texture = texture(pbr.metallicRoughnessTexture.index, TextureRole::kData,
                                           pbr.metallicRoughnessTexture.texCoord);
    m.normal_texture = texture(g.normalTexture.index, TextureRole::kData, g.normalTexture.texCoord);
    m.normal_scale = float(g.normalTexture.scale);
    m.emission = factor_colour(g.emissiveFactor, RGB(0.0f));
    m.emissive_texture =
        texture(g.emissiveTexture.index, TextureRole::kColour, g.emissiveTexture.texCoord);
    if (g.occlusionTexture.index >= 0)
      warn("material " + std::to_string(i) + ": occlusion texture ignored (path tracing)");
    if (g.alphaMode != "OPAQUE" && !g.alphaMode.empty())
      warn("material " + std::to_string(i) + ": alphaMode " + g.alphaMode + " rendered opaque");

    auto ext = [&](const char* name) -> const tinygltf::Value* {
      auto it = g.extensions.find(name);
      return it == g.extensions.end() ? nullptr : &it->second;
    };
    if (const tinygltf::Value* e = ext("KHR_materials_emissive_strength"))
      m.emissive_strength = float(number(*e, "emissiveStrength", 1.0));
    if (const tinygltf::Value* e = ext("KHR_materials_sheen")) {
      m.sheen_colour = factor_colour(numbers(*e, "sheenColorFactor"), RGB(0.0f));
      m.sheen_roughness = float(number(*e, "sheenRoughnessFactor", 0.0));
      if (e->Has("sheenColorTexture") || e->Has("sheenRoughnessTexture"))
        warn("material " + std::to_string(i) + ": sheen textures ignored (factors used)");
    }
    if (const tinygltf::Value* e = ext("KHR_materials_specular")) {
      m.specular = float(number(*e, "specularFactor", 1.0));
      if (e->Has("specularColorFactor") || e->Has("specularTexture"))
        warn("material " + std::to_string(i) + ": specular colour and textures ignored");
    }
    check_material(m, i, g.name);
    material_names_.push_back(m.name);
    result_.scene.materials.push_back(std::move(m));
  }
}

void Loader::add_primitive(const tinygltf::Primitive& p, const std::string& name,
                           const Mat4& transform, std::vector<Mesh>& out) {
  if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
      p.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
    warn(name + ": points and lines are not rendered");
    return;
  }
  auto attribute = [&](const char* key) {
    auto it = p.attributes.find(key);
    return it == p.attributes.end() ? -1 : it->second;
  };
  const int position = attribute("POSITION");
  if (position < 0) fail(name + " has no POSITION");
  Mesh mesh;
  mesh.name = name;
  mesh.transform = transform;
  if (p.material >= 0) {
    if (size_t(p.material) >= material_names_.size())
      fail(name + " names material " + std::to_string(p.material) + ", which does not exist");
    mesh.material = material_names_[size_t(p.material)];
  }
  std::vector<float> v = read_accessor(position, 3);
  // The glTF validator's ACCESSOR_INVALID_FLOAT: a vertex nowhere has no place in a scene.
  for (size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      fail(name + ": POSITION (accessor " + std::to_string(position) + ") of vertex " +
           std::to_string(i / 3) + " is not finite");
  std::vector<Vec3>& points = mesh.positions.emplace_back(v.size() / 3);
  for (size_t i = 0; i < points.size(); ++i)
    points[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
  if (int normal = attribute("NORMAL"); normal >= 0) {
    std::vector<float> n = read_accessor(normal, 3);
    if (n.size() != v.size()) fail(name + ": NORMAL and POSITION counts differ");
    for (size_t i = 0; i < n.size(); ++i)
      if (!std::isfinite(n[i]))
        fail(name + ": NORMAL (accessor " + std::to_string(normal) + ") of vertex " +
             std::to_string(i / 3) + " is not finite");
    std::vector<Vec3>& normals = mesh.normals.emplace_back(n.size() / 3);
    for (size_t i = 0; i < normals.size(); ++i)
      normals[i] = {n[3 * i], n[3 * i + 1], n[3 * i + 2]};
  }
  if (int uv = attribute("TEXCOORD_0"); uv >= 0) {
    std::vector<float> t = read_accessor(uv, 2);
    if (t.size() / 2 != points.size()) fail(name + ": TEXCOORD_0 and POSITION counts differ");
    for (size_t i = 0; i < t.size(); ++i)
      if (!std::isfinite(t[i]))
        fail(name + ": TEXCOORD_0 (accessor " + std::to_string(uv) + ") of vertex " +
             std::to_string(i / 2) + " is not finite");
    mesh.uvs.resize(points.size());
    for (size_t i = 0; i < mesh.uvs.size(); ++i)
      mesh.uvs[i] = {t[2 * i], t[2 * i + 1]};
  }
  std::vector<uint32_t> order;
  if (p.indices >= 0) {
    order = read_indices(p.indices);
  } else {
    order.resize(points.size());
    for (size_t i = 0; i < order.size(); ++i)
      order[i] = uint32_t(i);
  }
  for (uint32_t i : order)
    if (i >= points.size()) fail(name + ": index " + std::to_string(i) + " out of range");
  // Strips and fans become triangle lists (winding kept)
  if (p.mode == TINYGLTF_MODE_TRIANGLES) {
    order.resize(order.size() / 3 * 3);
    mesh.indices = std::move(order);
  } else {
    for (size_t i = 2; i < order.size(); ++i) {
      if (p.mode == TINYGLTF_MODE_TRIANGLE_FAN)
        mesh.indices.insert(mesh.indices.end(), {order[0], order[i - 1], order[i]});
      else if (i % 2 == 0)
        mesh.indices.insert(mesh.indices.end(), {order[i - 2], order[i - 1], order[i]});
      else
        mesh.indices.insert(mesh.indices.end(), {order[i - 1], order[i - 2], order[i]});
    }
  }
  if (!p.targets.empty()) warn(name + ": morph targets ignored (rest shape rendered)");
  if (mesh.indices.empty()) return;
  out.push_back(std::move(mesh));
}

void Loader::include_bounds(const Mesh& mesh, const Mat4& world) {
  const Mat4 m = world * mesh.transform;
  for (const Vec3& p : mesh.positions.at(0)) {
    Vec3 w = m.point(p);
    bounds_min_ = min(bounds_min_, w);
    bounds_max_ = max(bounds_max_, w);
  }
}

void Loader::count_mesh_uses(int index, int depth) {
  if (index < 0 || size_t(index) >= model_.nodes.size() || depth > 256) return;  // visit() fails
  const tinygltf::Node& node = model_.nodes[size_t(index)];
  if (node.mesh >= 0 && size_t(node.mesh) < mesh_uses_.size()) ++mesh_uses_[size_t(node.mesh)];
  for (int child : node.children)
    count_mesh_uses(child, depth + 1);
}

// The Prototype of a mesh that several nodes show: its BVH is built once and instanced.
int Loader::prototype(int mesh_index) {
  int& p = mesh_prototype_[size_t(mesh_index)];
  if (p >= 0) return p;
  const tinygltf::Mesh& mesh = model_.meshes[size_t(mesh_index)];
  auto proto = std::make_shared<Prototype>();
  proto->name = mesh.name.empty() ? "mesh " + std::to_string(mesh_index) : mesh.name;
  for (size_t i = 0; i < mesh.primitives.size(); ++i)
    add_primitive(mesh.primitives[i], proto->name + "/" + std::to_string(i), Mat4::identity(),
                  proto->meshes);
  p = int(result_.scene.prototypes.size());
  result_.scene.prototypes.push_back(std::move(proto));
  return p;
}

void Loader::add_light(const tinygltf::Light& light, const Mat4& world, const std::string& name) {
  const std::string what =
      "light '" + (light.name.empty() ? name : light.name) + "' (node '" + name + "')";
  // In double: a float would overflow to Inf and the light would silently go dark
  double brightest = light.intensity;
  for (double c : light.color)
    brightest = std::max(brightest, light.intensity * std::abs(c));
  if (!std::isfinite(light.intensity) || !(light.intensity >= 0) ||
      !(std::abs(brightest) <= kMaxRadiance))
    fail(what + ": intensity " + number_text(light.intensity) + " is beyond what the renderer " +
         "represents (finite, >= 0, colour times intensity at most " + number_text(kMaxRadiance) +
         ")");
  RGB colour = factor_colour(light.color, RGB(1.0f)) * float(light.intensity);
  if (!colour.is_finite()) fail(what + ": its colour is not finite");
  have_lights_ = true;
  if (light.type == "directional") {
    if (result_.scene.sun.enabled) {
      warn(name + ": only the first directional light is used (as the sun)");
      return;
    }
    Sun& sun = result_.scene.sun;
    sun.enabled = true;
    sun.direction = normalize(world.vector({0, 0, 1}));  // the light shines down its -Z
    sun.irradiance = colour;                             // lux, 1:1 as irradiance
    if (!isfinite(sun.direction)) fail(what + ": its node's transform gives it no direction");
    try {
      SunLight::from(sun);  // its radiance must be representable
    } catch (const std::invalid_argument& e) {
      fail(what + ": " + e.what());
    }
    return;
  }
  // Point and spot lights: the renderer has no punctual lights, so a small emissive sphere of
  // the same intensity stands in (radiance = I / (pi r^2)); a spot's cone is ignored.
  if (light.type == "spot") warn(name + ": spot light rendered as a point light (cone ignored)");
  const Vec3 position = world.point({0, 0, 0});
  if (!(isfinite(position) && std::max({std::abs(position.x), std::abs(position.y),
                                        std::abs(position.z)}) <= kMaxCoordinate))
    fail(what + ": its position is not finite or beyond " + number_text(kMaxCoordinate));
  pending_lights_.push_back({position, colour, name, what});
}

void Loader::visit(int index, const Mat4& parent, int depth) {
  if (index < 0 || size_t(index) >= model_.nodes.size())
    fail("node " + std::to_string(index) + " does not exist");
  if (depth > 256) fail("the node hierarchy is deeper than 256 (a cycle?)");
  const tinygltf::Node& node = model_.nodes[size_t(index)];
  const Mat4 world = parent * local_transform(node);
  const std::string name = node.name.empty() ? "node " + std::to_string(index) : node.name;

  if (node.mesh >= 0) {
    if (size_t(node.mesh) >= model_.meshes.size())
      fail(name + " names mesh " + std::to_string(node.mesh) + ", which does not exist");
    const tinygltf::Mesh& mesh = model_.meshes[size_t(node.mesh)];
    if (node.skin >= 0) warn(name + ": skinning ignored (bind pose rendered)");
    if (mesh_uses_[size_t(node.mesh)] > 1) {
      // Shown by several nodes: one Prototype, one Instance per node
      int p = prototype(node.mesh);
      result_.scene.instances.push_back({p, world});
      for (const Mesh& m : result_.scene.prototypes[size_t(p)]->meshes)
        include_bounds(m, world);
    } else {
      size_t first = result_.scene.meshes.size();
      for (size_t p = 0; p < mesh.primitives.size(); ++p)
        add_primitive(mesh.primitives[p], name + "/" + mesh.name + "/" + std::to_string(p), world,
                      result_.scene.meshes);
      for (size_t m = first; m < result_.scene.meshes.size(); ++m)
        include_bounds(result_.scene.meshes[m], Mat4::identity());
    }
  }
  if (node.camera >= 0 && !have_camera_) {
    if (size_t(node.camera) >= model_.cameras.size())
      fail(name + " names camera " + std::to_string(node.camera) + ", which does not exist");
    const tinygltf::Camera& c = model_.cameras[size_t(node.camera)];
    if (c.type == "perspective") {
      if (const std::string problem = camera_transform_problem(world); !problem.empty())
        fail("camera node '" + name + "': " + problem);
      const double yfov = c.perspective.yfov;
      if (!(yfov > 0 && yfov < kPi))
        fail("camera node '" + name + "': yfov " + number_text(yfov) +
             " is not a field of view in (0, pi) radians");
      Camera& camera = result_.scene.camera;
      camera.camera_to_world = world;
      camera.vertical_fov_degrees = float(yfov) * 180.0f / kPi;
      have_camera_ = true;
    } else {
      warn(name + ": " + c.type + " camera not supported; looking for a perspective one");
    }
  }
  if (auto it = node.extensions.find("KHR_lights_punctual"); it != node.extensions.end()) {
    int light = int(number(it->second, "light", -1));
    if (light < 0 || size_t(light) >= model_.lights.size())
      fail(name + " names light " + std::to_string(light) + ", which does not exist");
    add_light(model_.lights[size_t(light)], world, name);
  }
  for (int child : node.children)
    visit(child, world, depth + 1);
}

void Loader::default_camera(float aspect) {
  // Frame the bounding sphere from the front (+Z), a little above, with a 40 degree lens
  Camera& camera = result_.scene.camera;
  camera.vertical_fov_degrees = 40.0f;
  Vec3 centre{0, 0, 0};
  float radius = 1.0f;
  if (bounds_min_.x <= bounds_max_.x) {
    centre = (bounds_min_ + bounds_max_) * 0.5f;
    radius = std::max(0.5f * length(bounds_max_ - bounds_min_), 1e-3f);
  }
  const float half_v = 0.5f * camera.vertical_fov_degrees * kPi / 180.0f;
  const float half = std::min(half_v, std::atan(std::tan(half_v) * aspect));
  const float distance = radius / std::sin(half) * 1.05f;
  const Vec3 eye = centre + normalize(Vec3{0.0f, 0.35f, 1.0f}) * distance;
  camera.camera_to_world = Mat4::look_at(eye, centre, {0, 1, 0});
  if (const std::string problem = camera_transform_problem(camera.camera_to_world);
      !problem.empty())
    fail("no camera in the file, and the one framing the scene's bounds fails: " + problem);
}

GltfScene Loader::load(float aspect) {
  // Read and check the file
  parse();
  check_extensions();
  rec709_ = colour_.linear_rec709();
  if (rec709_.empty())
    throw SceneInputError("OCIO config " + colour_.source() +
                          " has no linear Rec.709 colour space for glTF colours");

  // Materials, then the default scene's node trees
  add_materials();
  std::vector<int> roots;
  if (model_.defaultScene >= 0 && size_t(model_.defaultScene) < model_.scenes.size())
    roots = model_.scenes[size_t(model_.defaultScene)].nodes;
  else if (!model_.scenes.empty())
    roots = model_.scenes[0].nodes;
  else
    for (size_t i = 0; i < model_.nodes.size(); ++i)
      roots.push_back(int(i));  // no scene: every node is a root
  mesh_uses_.assign(model_.meshes.size(), 0);
  mesh_prototype_.assign(model_.meshes.size(), -1);
  for (int root : roots)
    count_mesh_uses(root, 0);
  for (int root : roots)
    visit(root, Mat4::identity(), 0);

  // Point and spot lights as small emissive spheres: 1% of the scene's size, at most 5 cm
  float size = bounds_min_.x <= bounds_max_.x ? length(bounds_max_ - bounds_min_) : 1.0f;
  float radius = std::clamp(0.01f * size, 1e-3f, 0.05f);
  for (const PendingLight& light : pending_lights_) {
    Material m;
    m.name = "gltf:light:" + light.name;
    m.base_colour = RGB(0.0f);
    m.specular = 0.0f;
    const double radiance =
        double(light.intensity.max_abs_component()) / (double(kPi) * radius * radius);
    if (!(radiance <= kMaxRadiance))
      fail(light.what + ": its stand-in sphere (radius " + number_text(radius) +
           " m) would have a radiance of " + number_text(radiance) + ", above the " +
           number_text(kMaxRadiance) + " the renderer represents");
    m.emission = light.intensity / (kPi * radius * radius);
    result_.scene.materials.push_back(m);
    Mesh s = sphere(m.name, light.position, radius);
    s.material = m.name;
    result_.scene.meshes.push_back(std::move(s));
  }

  // Something to see by when the file brings no light at all
  bool emissive = false;
  for (const Material& m : result_.scene.materials)
    emissive = emissive || (m.emission.max_component() * m.emissive_strength > 0);
  if (!have_lights_ && !emissive) {
    result_.scene.environment.type = Environment::Type::kUniform;
    result_.scene.environment.colour = RGB(1.0f);
    warn("no lights in the file: lit by a uniform white environment");
  }
  if (!have_camera_) default_camera(aspect);
  result_.camera_from_file = have_camera_;
  if (result_.scene.meshes.empty() && result_.scene.instances.empty())
    warn("the scene has no triangles");
  return std::move(result_);
}

}  // namespace

GltfScene load_gltf(const std::filesystem::path& file, const ColourConfig& colour,
                    OiioTextures& textures, float aspect) {
  return Loader(file, colour, textures).load(aspect);
}

}  // namespace liondance::render
