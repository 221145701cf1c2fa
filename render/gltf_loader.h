#pragma once
// Inside the glTF loader (render/gltf_scene.h): the Loader that turns one tinygltf model into a
// GltfScene, shared by the files that do its parts — gltf_scene.cpp (file, node tree, camera,
// bounds), gltf_geometry.cpp (accessors and primitives), gltf_materials.cpp (materials and
// textures) and gltf_lights.cpp (KHR_lights_punctual). Not for use outside render/.

#include <tiny_gltf.h>

#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "render/gltf_scene.h"

namespace liondance::render::gltf {

// A number as the file might spell it: "1e+38", "0.5".
std::string number_text(double v);
// A number or an array of numbers from an extension's JSON object (fallback / empty if absent).
double number(const tinygltf::Value& object, const char* key, double fallback);
std::vector<double> numbers(const tinygltf::Value& object, const char* key);

class Loader {
 public:
  Loader(const std::filesystem::path& file, const ColourConfig& colour, OiioTextures& textures)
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
  void add_pending_lights();

  std::filesystem::path file_;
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

}  // namespace liondance::render::gltf
