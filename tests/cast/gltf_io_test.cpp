// Character assets through .glb bytes and files (tinygltf) and back.

#include "cast/gltf_io.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "cast/asset_generator.h"

namespace liondance::cast {
namespace {

void expect_same(const CharacterAsset& a, const CharacterAsset& b) {
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    EXPECT_EQ(a.joints[j].name, b.joints[j].name);
    EXPECT_EQ(a.joints[j].parent, b.joints[j].parent);
    for (int k = 0; k < 16; ++k) {
      EXPECT_NEAR(a.joints[j].rest_local[k], b.joints[j].rest_local[k], 1e-5) << j << " " << k;
      EXPECT_EQ(a.joints[j].inverse_bind[k], b.joints[j].inverse_bind[k]) << j << " " << k;
    }
  }
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (std::size_t m = 0; m < a.materials.size(); ++m) {
    EXPECT_EQ(a.materials[m].name, b.materials[m].name);
    EXPECT_EQ(a.materials[m].base_color, b.materials[m].base_color);
  }
  ASSERT_EQ(a.primitives.size(), b.primitives.size());
  for (std::size_t k = 0; k < a.primitives.size(); ++k) {
    const SkinPrimitive &p = a.primitives[k], &q = b.primitives[k];
    EXPECT_EQ(p.name, q.name);
    EXPECT_EQ(p.material, q.material);
    // The y-up conversion swaps and negates components: exact in floating point.
    EXPECT_EQ(p.positions, q.positions);
    EXPECT_EQ(p.normals, q.normals);
    EXPECT_EQ(p.uvs, q.uvs);
    EXPECT_EQ(p.joints, q.joints);
    EXPECT_EQ(p.indices, q.indices);
    ASSERT_EQ(p.weights.size(), q.weights.size());
    for (std::size_t i = 0; i < p.weights.size(); ++i)
      EXPECT_NEAR(p.weights[i], q.weights[i], 1e-7);
  }
}

TEST(GltfIo, GeneratedAssetsRoundTripThroughGlbBytes) {
  for (const CharacterAsset& asset : {default_dancer_asset(), default_costume_asset()}) {
    SCOPED_TRACE(asset.name);
    expect_same(asset, read_character_glb_bytes(character_glb_bytes(asset), asset.name));
  }
}

TEST(GltfIo, RoundTripThroughAFile) {
  const CharacterAsset asset = default_dancer_asset();
  const auto path = std::filesystem::temp_directory_path() / "liondance_gltf_io_test.glb";
  write_character_glb(asset, path);
  expect_same(asset, read_character(path));
  std::filesystem::remove(path);
}

TEST(GltfIo, FileIsYUp) {
  // The dancer stands along +z in liondance, so along +y in the file: the head's bind
  // translation (inverse of the inverse bind matrix) is high in y, near zero in z.
  CharacterAsset asset = default_dancer_asset();
  asset.joints.resize(1);  // keep it small: the pelvis
  asset.primitives.clear();
  const std::string bytes = character_glb_bytes(asset);
  const std::size_t at = bytes.find("\"translation\":[");
  ASSERT_NE(at, std::string::npos);
  // pelvis at (0, 0, 0.9275) z up -> (0, 0.9275, -0) y up
  EXPECT_NE(bytes.substr(at, 40).find("0.927"), std::string::npos) << bytes.substr(at, 40);
  EXPECT_EQ(bytes.substr(at, 40).find("[0.927"), std::string::npos) << bytes.substr(at, 40);
}

TEST(GltfIo, UnrigedOrCorruptFilesAreErrorsNamingThePath) {
  EXPECT_THROW(read_character_glb_bytes("glTF nope", "x.glb"), std::runtime_error);
  try {
    read_character("/nonexistent/user.glb");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/user.glb"), std::string::npos);
  }
}

}  // namespace
}  // namespace liondance::cast
