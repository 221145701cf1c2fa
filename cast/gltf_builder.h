#pragma once
// Internal to the anim library (includes tiny_gltf.h, which is heavy): appends typed arrays to
// one binary buffer as glTF buffer views and accessors, and converts between liondance's z-up
// frame and glTF's y-up frame.
//
// Frame convention: liondance (x, y, z) with z up is glTF (x, z, -y) with y up, a rotation of
// -90 degrees about x. The lion faces +x in both; Blender's importer maps glTF back to
// (x, y, z) z up, so a file opens in Blender with liondance's own coordinates.

#include <tiny_gltf.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cast/character_asset.h"

namespace liondance::cast::detail {

// Positions, normals and directions.
inline std::array<float, 3> to_gltf(float x, float y, float z) {
  return {x, z, -y};
}
inline std::array<float, 3> from_gltf(float x, float y, float z) {
  return {x, -z, y};
}
// Quaternions (x, y, z, w): the vector part turns like a direction.
inline std::array<float, 4> quat_to_gltf(const std::array<float, 4>& q) {
  return {q[0], q[2], -q[1], q[3]};
}
// Matrices: C M C^T, with C the rotation above.
Mat4f matrix_to_gltf(const Mat4f& m);
Mat4f matrix_from_gltf(const Mat4f& m);

// Rigid transform to translation + rotation quaternion (x, y, z, w); scale is dropped.
void decompose_rigid(const Mat4f& m, std::array<float, 3>& t, std::array<float, 4>& q);
Mat4f compose_trs(const std::vector<double>& t, const std::vector<double>& r,
                  const std::vector<double>& s);

class GltfBuilder {
 public:
  explicit GltfBuilder(std::string generator);

  tinygltf::Model& model() { return model_; }

  // Each returns the accessor index. `target` is the buffer view target (0 for none).
  int add_floats(const std::vector<float>& data, int components, int target, bool min_max);
  int add_indices(const std::vector<std::uint32_t>& data);
  int add_joints(const std::vector<std::uint16_t>& data);
  int add_matrices(const std::vector<Mat4f>& data);
  // A material; its texture (an embedded PNG, repeat-wrapped) is written once however many
  // materials share it, and its sheen as KHR_materials_sheen.
  int add_material(const Material& m);

  // The whole model as .glb bytes (deterministic: same model, same bytes). Throws
  // std::length_error when the buffer does not fit a .glb (require_room).
  std::string glb_bytes();
  // Throws std::length_error ("... would need N GB ...") unless `bytes` more fit the buffer of a
  // .glb, whose lengths are 32-bit: 4 GiB for the whole file. Before a large array is made.
  void require_room(double bytes) const;

 private:
  int add_view(const void* data, std::size_t bytes, int target);
  int add_accessor(int view, int component_type, int type, std::size_t count);

  tinygltf::Model model_;
  std::vector<std::pair<const TextureImage*, int>> textures_;  // written so far: glTF texture
};

// One component of an accessor element at `c`, as a number: normalised integers are scaled to
// [0, 1] or [-1, 1] (glTF 2.0, 3.11.4); nothing for a component type glTF does not have.
std::optional<double> component_value(int component_type, bool normalized, const unsigned char* c);

// Reads accessor `index` of `model` as floats (normalised integers are scaled to [0, 1]),
// `components` a element. Throws std::runtime_error on a malformed accessor.
std::vector<float> read_floats(const tinygltf::Model& model, int index, int components);
std::vector<std::uint32_t> read_uints(const tinygltf::Model& model, int index, int components);

// Loads a .glb (binary) or .gltf file. Throws std::runtime_error naming the file.
tinygltf::Model load_model(const std::filesystem::path& path);

}  // namespace liondance::cast::detail
