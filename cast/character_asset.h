#pragma once
// A rigged character as stored in a .glb asset: skin joints with their bind matrices, skinned
// triangle primitives and their materials. Plain data, in liondance's frame (metres, z up);
// anim/gltf_io.h converts to and from glTF's y-up frame.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace liondance::cast {

// Column-major 4x4, as glTF stores matrices: element (row r, column c) is m[4 * c + r].
using Mat4f = std::array<float, 16>;

Mat4f identity4f();
Mat4f multiply(const Mat4f& a, const Mat4f& b);  // a * b
Mat4f inverse_affine(const Mat4f& m);            // m must be affine (last row 0 0 0 1)
Mat4f translation4f(float x, float y, float z);

// An 8-bit RGB image, sRGB-encoded, row-major from the top row (glTF's v = 0), u to the right.
struct TextureImage {
  std::string name;
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // 3 bytes a pixel
};

struct Material {
  std::string name;
  std::array<float, 4> base_color{0.8f, 0.8f, 0.8f, 1.0f};  // linear RGBA
  float metallic = 0.0f;
  float roughness = 0.8f;
  // Multiplies base_color (glTF's baseColorTexture, on TEXCOORD_0); null: none.
  std::shared_ptr<const TextureImage> base_color_texture = nullptr;
  // KHR_materials_sheen: the cloth's sheen (linear RGB; black: none) and its roughness.
  std::array<float, 3> sheen_color{0.0f, 0.0f, 0.0f};
  float sheen_roughness = 0.0f;
};

// A joint of the character's skin. `parent` indexes joints (-1 for a root); `rest_local` is
// the joint's transform relative to its parent (to the asset's origin for a root) in the bind
// pose, and `inverse_bind` the inverse of its world transform in the bind pose.
struct SkinJoint {
  std::string name;
  int parent = -1;
  Mat4f rest_local = identity4f();
  Mat4f inverse_bind = identity4f();
};

// Triangles skinned to at most four joints per vertex. Arrays are flat: 3 floats a position or
// normal, 2 a UV (v down, glTF's convention), 4 joint indices and 4 weights a vertex; weights
// of a vertex sum to 1, unused slots have joint 0 and weight 0.
struct SkinPrimitive {
  std::string name;
  int material = 0;  // index into CharacterAsset::materials
  std::vector<float> positions, normals, uvs;
  std::vector<std::uint16_t> joints;
  std::vector<float> weights;
  std::vector<std::uint32_t> indices;

  std::size_t vertex_count() const { return positions.size() / 3; }
};

struct CharacterAsset {
  std::string name;
  std::vector<SkinJoint> joints;
  std::vector<SkinPrimitive> primitives;
  std::vector<Material> materials;

  int joint_index(const std::string& joint_name) const;  // -1 when absent
  // World transform of every joint in the bind pose, from rest_local.
  std::vector<Mat4f> bind_world() const;
};

}  // namespace liondance::cast
