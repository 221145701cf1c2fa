#include "anim/asset_io.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

TEST(AssetIo, ReadsBackABinaryGltfWrittenByTinyGltf) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "liondance test";
  tinygltf::Node a, b;
  a.name = "root";
  a.children = {1};
  b.name = "child";
  model.nodes = {a, b};
  tinygltf::Material m;
  m.name = "red";
  model.materials = {m};
  model.scenes.push_back({});
  model.scenes[0].nodes = {0};
  model.defaultScene = 0;
  fs::path path = fs::temp_directory_path() / "liondance_asset_io_test.glb";
  tinygltf::TinyGLTF writer;
  ASSERT_TRUE(writer.WriteGltfSceneToFile(&model, path.string(), true, true, false, true));

  liondance::anim::AssetSummary s = liondance::anim::inspect_asset(path);
  EXPECT_EQ(s.nodes, 2);
  EXPECT_EQ(s.materials, 1);
  EXPECT_EQ(s.meshes, 0);
}

TEST(AssetIo, MissingOrCorruptFilesNameThePath) {
  fs::path corrupt = fs::temp_directory_path() / "liondance_corrupt.glb";
  std::ofstream(corrupt) << "glTF but not really";
  for (const fs::path& p : {fs::path("/nonexistent/lion.glb"), corrupt}) {
    try {
      liondance::anim::inspect_asset(p);
      FAIL() << "no error for " << p;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
    }
  }
}
