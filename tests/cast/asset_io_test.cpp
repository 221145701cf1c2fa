#include "cast/asset_io.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>

#include "cast/gltf_io.h"

namespace fs = std::filesystem;

namespace liondance::cast {
namespace {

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

  AssetSummary s = inspect_asset(path);
  EXPECT_EQ(s.nodes, 2);
  EXPECT_EQ(s.materials, 1);
  EXPECT_EQ(s.meshes, 0);
}

TEST(AssetIo, MissingOrCorruptFilesNameThePath) {
  fs::path corrupt = fs::temp_directory_path() / "liondance_corrupt.glb";
  std::ofstream(corrupt) << "glTF but not really";
  for (const fs::path& p : {fs::path("/nonexistent/lion.glb"), corrupt}) {
    try {
      inspect_asset(p);
      FAIL() << "no error for " << p;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
    }
  }
}

// A small rigged asset: two joints (root, child one metre up), one triangle on both.
CharacterAsset small_asset() {
  CharacterAsset a;
  a.name = "small";
  SkinJoint root, tip;
  root.name = "root";
  tip.name = "tip";
  tip.parent = 0;
  tip.rest_local = translation4f(0, 0, 1);
  tip.inverse_bind = translation4f(0, 0, -1);
  a.joints = {root, tip};
  Material m;
  m.name = "cloth";
  a.materials = {m};
  SkinPrimitive p;
  p.name = "tri";
  p.positions = {0, 0, 0, 1, 0, 0, 0, 0, 1};
  p.normals = {0, -1, 0, 0, -1, 0, 0, -1, 0};
  p.uvs = {0, 0, 1, 0, 0, 1};
  p.joints = {0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0};
  p.weights = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  p.indices = {0, 1, 2};
  a.primitives = {p};
  return a;
}

std::uint32_t u32(const std::string& s, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

void put_u32(std::string& s, std::uint32_t v) {
  s.append(reinterpret_cast<const char*>(&v), 4);
}

struct Glb {
  nlohmann::json json;
  std::string bin;  // the BIN chunk's data
};

Glb split(const std::string& glb) {
  const std::uint32_t json_length = u32(glb, 12);
  Glb out{nlohmann::json::parse(glb.substr(20, json_length)), ""};
  const std::size_t bin = 20 + json_length;
  if (bin + 8 <= glb.size()) out.bin = glb.substr(bin + 8, u32(glb, bin));
  return out;
}

std::string join(const Glb& g) {
  std::string json = g.json.dump();
  json.resize((json.size() + 3) / 4 * 4, ' ');
  std::string bin = g.bin;
  bin.resize((bin.size() + 3) / 4 * 4, '\0');
  std::string out = "glTF";
  put_u32(out, 2);
  put_u32(out, std::uint32_t(12 + 8 + json.size() + 8 + bin.size()));
  put_u32(out, std::uint32_t(json.size()));
  put_u32(out, 0x4E4F534Au);
  out += json;
  put_u32(out, std::uint32_t(bin.size()));
  put_u32(out, 0x004E4942u);
  out += bin;
  return out;
}

// The AssetError that reading `glb` gives; fails the test when it reads, or when anything but
// an AssetError comes out.
AssetError error_of(const std::string& glb) {
  try {
    read_character_glb_bytes(glb, "user.glb");
  } catch (const AssetError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an AssetError: " << e.what();
    return AssetError("", "<other>", e.what());
  }
  ADD_FAILURE() << "read without an error";
  return AssetError("", "<none>", "");
}

TEST(AssetIo, TheSmallAssetReads) {
  const CharacterAsset a = read_character_glb_bytes(character_glb_bytes(small_asset()), "s.glb");
  EXPECT_EQ(a.joints.size(), 2u);
  EXPECT_EQ(a.primitives.at(0).vertex_count(), 3u);
}

// Malformed JSON parts of an asset: each an AssetError naming the file and the JSON path, none
// a crash or a library's bare exception text ("vector::_M_range_check").
TEST(AssetIo, MalformedPartsNameTheFileAndTheJsonPath) {
  const Glb good = split(character_glb_bytes(small_asset()));
  const int position = good.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
  const int ibm = good.json["skins"][0]["inverseBindMatrices"];
  const std::string pos = "/accessors/" + std::to_string(position);
  struct Case {
    const char* what;
    std::function<void(nlohmann::json&)> edit;
    std::string pointer, words;
  };
  const Case cases[] = {
      {"a buffer view out of range", [&](auto& j) { j["accessors"][position]["bufferView"] = 99; },
       pos + "/bufferView", "index 99 out of range"},
      {"children not an array", [](auto& j) { j["nodes"][0]["children"] = "1"; },
       "/nodes/0/children", "expected an array"},
      {"a translation too short",
       [](auto& j) {
         j["nodes"][1]["translation"] = {1, 2};
       },
       "/nodes/1/translation", "array of 3 numbers"},
      {"a huge translation",
       [](auto& j) {
         j["nodes"][1]["translation"] = {0, 1e39, 0};
       },
       "/nodes/1/translation/1", "in [-1e+06, 1e+06]"},
      {"a rotation of text",
       [](auto& j) {
         j["nodes"][1]["rotation"] = {0, 0, "0", 1};
       },
       "/nodes/1/rotation/2", "expected a number"},
      {"no joints", [](auto& j) { j["skins"][0]["joints"] = nlohmann::json::array(); },
       "/skins/0/joints", "at least one"},
      {"a joint out of range", [](auto& j) { j["skins"][0]["joints"][1] = 1000; },
       "/skins/0/joints/1", "out of range"},
      {"a joint twice", [](auto& j) { j["skins"][0]["joints"][1] = 0; }, "/skins/0/joints/1",
       "already joint 0"},
      {"a negative attribute",
       [](auto& j) { j["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = -1; },
       "/meshes/0/primitives/0/attributes/POSITION", "expected an index"},
      {"no count", [&](auto& j) { j["accessors"][position].erase("count"); }, pos + "/count",
       "missing required field"},
      {"a count past the buffer", [&](auto& j) { j["accessors"][position]["count"] = 1000000; },
       pos, "run past the end"},
      {"a byte length of text", [](auto& j) { j["bufferViews"][0]["byteLength"] = "big"; },
       "/bufferViews/0/byteLength", "expected a whole number"},
      {"a colour over 1",
       [](auto& j) { j["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"][0] = 2; },
       "/materials/0/pbrMetallicRoughness/baseColorFactor/0", "in [0, 1]"},
      {"a material out of range", [](auto& j) { j["meshes"][0]["primitives"][0]["material"] = 5; },
       "/meshes/0/primitives/0/material", "out of range"},
      {"a scale of zero on a parent joint",
       [](auto& j) {
         j["nodes"][0]["scale"] = {0, 0, 0};
       },
       "/nodes/0", "cannot be inverted"},
      {"two parents", [](auto& j) { j["nodes"][2]["children"] = {1}; }, "/nodes/2/children/0",
       "another parent"},
      {"a cycle", [](auto& j) { j["nodes"][1]["children"] = {0}; }, "/nodes/0", "cycle"},
      {"float joint indices",
       [&](auto& j) {
         const int joints = j["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"];
         j["accessors"][joints]["componentType"] = 5126;
       },
       "", "needs unsigned integers"},
      {"positions as VEC2", [&](auto& j) { j["accessors"][position]["type"] = "VEC2"; },
       pos + "/type", "POSITION needs VEC3"},
      {"deep extras",
       [](auto& j) {
         nlohmann::json deep = 1;
         for (int i = 0; i < 100; ++i)
           deep = nlohmann::json::array({deep});
         j["nodes"][0]["extras"] = deep;
       },
       "/nodes/0/extras/0/0/0", "nested deeper than 64 levels"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    Glb g = good;
    c.edit(g.json);
    const AssetError e = error_of(join(g));
    EXPECT_EQ(e.file(), "user.glb");
    if (!c.pointer.empty())
      EXPECT_EQ(e.pointer().substr(0, c.pointer.size()), c.pointer) << e.what();
    else
      EXPECT_EQ(e.pointer().rfind("/accessors/", 0), 0u) << e.what();
    EXPECT_NE(e.problem().find(c.words), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("user.glb: " + e.pointer() + ": ", 0), 0u) << e.what();
  }
  (void)ibm;
}

// Non-finite numbers are refused wherever they are: in the binary data or as an overflowing
// JSON literal.
TEST(AssetIo, NanAndInfinityAreRefused) {
  const Glb good = split(character_glb_bytes(small_asset()));
  auto byte_offset = [&](int accessor) {
    const nlohmann::json& a = good.json["accessors"][accessor];
    const nlohmann::json& v = good.json["bufferViews"][int(a["bufferView"])];
    return std::size_t(v.value("byteOffset", 0)) + std::size_t(a.value("byteOffset", 0));
  };
  const int position = good.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
  const int weights = good.json["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"];
  const int ibm = good.json["skins"][0]["inverseBindMatrices"];
  struct Case {
    int accessor;
    std::size_t element;
    float value;
    const char* words;
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const Case cases[] = {
      {position, 4, nan, "not a finite number"}, {position, 0, -inf, "not a finite number"},
      {position, 2, 3e38f, "beyond 1e6"},        {weights, 0, nan, "not a finite number"},
      {weights, 1, -0.5f, "negative weight"},    {ibm, 5, inf, "not a finite number"},
      {ibm, 0, 0.0f, "cannot be inverted"}};
  for (const Case& c : cases) {
    SCOPED_TRACE(std::to_string(c.accessor) + " " + std::to_string(c.element));
    Glb g = good;
    std::memcpy(&g.bin[byte_offset(c.accessor) + 4 * c.element], &c.value, 4);
    if (c.value == 0.0f)  // a zero matrix
      for (std::size_t k = 0; k < 16; ++k)
        std::memcpy(&g.bin[byte_offset(c.accessor) + 4 * k], &c.value, 4);
    const AssetError e = error_of(join(g));
    EXPECT_EQ(e.pointer(), "/accessors/" + std::to_string(c.accessor)) << e.what();
    EXPECT_NE(e.problem().find(c.words), std::string::npos) << e.what();
  }
  // 1e999 is no double: the JSON is refused with where it stopped.
  std::string glb = join(good);
  const std::string scale = R"("translation":[)";
  const std::size_t at = glb.find(scale);
  ASSERT_NE(at, std::string::npos);
  glb.replace(at + scale.size(), 1, "1e999,");
  const AssetError e = error_of(glb);
  EXPECT_NE(e.problem().find("not valid JSON"), std::string::npos) << e.what();
  EXPECT_NE(e.problem().find("1e999"), std::string::npos) << e.what();
}

// Bytes changed at random, in the JSON and everywhere: every result is an asset or an
// AssetError (a crash or another exception fails the test).
TEST(AssetIo, RandomlyDamagedAssetsGiveAnAssetError) {
  const std::string good = character_glb_bytes(small_asset());
  const std::size_t json_end = 20 + u32(good, 12);
  std::mt19937 random(24);
  int errors = 0, read = 0;
  for (int round = 0; round < 3000; ++round) {
    std::string glb = good;
    const std::size_t end = round % 3 == 0 ? glb.size() : json_end;
    const int changes = 1 + int(random() % 4);
    for (int k = 0; k < changes; ++k) {
      const std::size_t at = random() % end;
      static constexpr char kBytes[] = "0123456789-.e,:[]{}\"a \xff";
      glb[at] = random() % 2 ? char(random() % 256) : kBytes[random() % (sizeof kBytes - 1)];
    }
    if (round % 7 == 0) glb.resize(random() % glb.size());
    try {
      read_character_glb_bytes(glb, "fuzz.glb");
      ++read;
    } catch (const AssetError& e) {
      ++errors;
      EXPECT_EQ(e.file(), "fuzz.glb");
    } catch (const std::exception& e) {
      ADD_FAILURE() << "round " << round << ": not an AssetError: " << e.what();
    }
  }
  EXPECT_GT(errors, 1000);  // most damage is found
  EXPECT_GT(read, 0);       // and some is harmless (a name, a digit of a weight)
}

TEST(AssetIo, DeepHierarchiesAreReadWithoutRecursion) {
  // 200,000 nodes in one chain above the skin's joints: no stack overflow.
  Glb g = split(character_glb_bytes(small_asset()));
  const std::size_t first = g.json["nodes"].size();
  const std::size_t depth = 200000;
  for (std::size_t i = 0; i < depth; ++i)
    g.json["nodes"].push_back({{"children", {i + 1 < depth ? first + i + 1 : 0}}});
  const CharacterAsset a = read_character_glb_bytes(join(g), "deep.glb");
  EXPECT_EQ(a.joints.size(), 2u);
}

}  // namespace
}  // namespace liondance::cast
