#include "render/gltf_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "render/camera.h"
#include "render/gltf_loader.h"

namespace liondance::render {

const std::vector<std::string>& supported_gltf_extensions() {
  static const std::vector<std::string> kSupported{
      "KHR_lights_punctual", "KHR_materials_emissive_strength", "KHR_materials_sheen",
      "KHR_materials_specular", "KHR_mesh_quantization"};
  return kSupported;
}

namespace gltf {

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

}  // namespace

// A number as the file might spell it: "1e+38", "0.5".
std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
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

  add_pending_lights();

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

}  // namespace gltf

GltfScene load_gltf(const std::filesystem::path& file, const ColourConfig& colour,
                    OiioTextures& textures, float aspect) {
  return gltf::Loader(file, colour, textures).load(aspect);
}

}  // namespace liondance::render
