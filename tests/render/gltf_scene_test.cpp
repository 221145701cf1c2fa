// The glTF loader: geometry, hierarchy, materials (colours into the working space), textures,
// extensions, camera, lights, the default camera, and the errors that name the file.

#include "render/gltf_scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "render/film_output.h"
#include "render/renderer.h"
#include "tests/render/gltf_test_scene.h"

namespace liondance::render {
namespace {

namespace fs = std::filesystem;
using testing::quad_scene;

const fs::path kConfig = fs::path(LIONDANCE_SOURCE_DIR) / "render" / "ocio" / "config.ocio";

class GltfSceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "gltf_scene_test_XXXXXX").string();
    ASSERT_TRUE(mkdtemp(pattern.data()));
    dir_ = pattern;
    textures_ = std::make_unique<OiioTextures>(colour_, dir_ / "cache");
  }
  void TearDown() override { fs::remove_all(dir_); }

  GltfScene load(const fs::path& file) { return load_gltf(file, colour_, *textures_, 1.0f); }
  // The loader's error message for `file`, or "" when it loads.
  std::string error(const fs::path& file) {
    try {
      load(file);
    } catch (const SceneInputError& e) {
      return e.what();
    }
    return "";
  }

  ColourConfig colour_ = ColourConfig::load(kConfig);
  fs::path dir_;
  std::unique_ptr<OiioTextures> textures_;
};

void expect_vec(Vec3 got, Vec3 want, float tolerance, const char* what) {
  EXPECT_NEAR(got.x, want.x, tolerance) << what;
  EXPECT_NEAR(got.y, want.y, tolerance) << what;
  EXPECT_NEAR(got.z, want.z, tolerance) << what;
}

TEST_F(GltfSceneTest, LoadsGeometryHierarchyMaterialCameraAndSun) {
  fs::path file = dir_ / "quad.glb";
  ASSERT_TRUE(testing::write_glb(quad_scene(dir_ / "white.png"), file));
  GltfScene g = load(file);
  const Scene& s = g.scene;

  ASSERT_EQ(s.meshes.size(), 1u);
  const Mesh& mesh = s.meshes[0];
  EXPECT_EQ(mesh.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  ASSERT_EQ(mesh.positions.size(), 1u);
  ASSERT_EQ(mesh.positions[0].size(), 4u);
  ASSERT_EQ(mesh.normals.size(), 1u);
  EXPECT_EQ(mesh.uvs.size(), 4u);
  // Parent (x + 0.5) times child (y + 0.25)
  expect_vec(mesh.transform.point(mesh.positions[0][2]), {1.5f, 1.25f, 0.0f}, 1e-6f, "corner");

  // The material: Rec.709 red factor in ACEScg, the embedded white texture, extensions
  ASSERT_EQ(s.materials.size(), 1u);
  const Material& m = s.materials[0];
  EXPECT_EQ(mesh.material, m.name);
  EXPECT_NEAR(m.base_colour.r, 0.6131f, 1e-3f);
  EXPECT_NEAR(m.base_colour.g, 0.0702f, 1e-3f);
  EXPECT_NEAR(m.base_colour.b, 0.0206f, 1e-3f);
  EXPECT_FLOAT_EQ(m.roughness, 0.7f);
  EXPECT_FLOAT_EQ(m.metallic, 0.0f);
  ASSERT_TRUE(m.base_colour_texture);
  RGB white = m.base_colour_texture->colour({{0.5f, 0.5f}, {0, 0}, {0, 0}});
  EXPECT_NEAR(white.r, 1.0f, 2e-3f);
  EXPECT_NEAR(white.b, 1.0f, 2e-3f);
  EXPECT_FLOAT_EQ(m.emissive_strength, 3.0f);
  EXPECT_NEAR(m.sheen_colour.g, 0.5f, 1e-4f);
  EXPECT_FLOAT_EQ(m.sheen_roughness, 0.25f);

  // Camera at z = 3 looking down -Z with the file's field of view
  EXPECT_TRUE(g.camera_from_file);
  expect_vec(s.camera.camera_to_world.point({0, 0, 0}), {0, 0, 3}, 1e-6f, "camera");
  EXPECT_NEAR(s.camera.vertical_fov_degrees, 0.8f * 180.0f / kPi, 1e-4f);

  // The directional light shines down -Z: the sun is towards +Z
  EXPECT_TRUE(s.sun.enabled);
  expect_vec(s.sun.direction, {0, 0, 1}, 1e-6f, "sun");
  EXPECT_NEAR(s.sun.irradiance.g, 2.0f, 1e-4f);
  EXPECT_EQ(s.environment.type, Environment::Type::kNone);
}

TEST_F(GltfSceneTest, LitQuadRendersLambertAlbedoTimesIrradianceOverPi) {
  // A pure Lambert quad (specularFactor 0, no sheen) facing a sun of irradiance 2: every pixel
  // on it is albedo * 2 / pi, with the Rec.709 red factor arriving in ACEScg
  tinygltf::Model model = quad_scene(dir_ / "white.png");
  tinygltf::Material& material = model.materials[0];
  material.extensions.erase("KHR_materials_sheen");
  tinygltf::Value::Object specular;
  specular["specularFactor"] = tinygltf::Value(0.0);
  material.extensions["KHR_materials_specular"] = tinygltf::Value(specular);
  model.extensionsUsed.push_back("KHR_materials_specular");
  ASSERT_TRUE(testing::write_glb(model, dir_ / "lambert.glb"));
  GltfScene g = load(dir_ / "lambert.glb");
  EXPECT_FLOAT_EQ(g.scene.materials.at(0).specular, 0.0f);

  RenderSettings settings;
  settings.width = settings.height = 16;
  settings.spp = 4;
  settings.threads = 2;
  RenderResult result = render(g.scene, settings);
  const FilmLayer& beauty = result.film.layer("beauty");
  const float* centre = beauty.at(16, 10, 6);  // well inside the quad (upper right of centre)
  EXPECT_NEAR(centre[0], 0.6131f * 2 / kPi, 0.01f);
  EXPECT_NEAR(centre[1], 0.0702f * 2 / kPi, 0.005f);
  EXPECT_NEAR(centre[2], 0.0206f * 2 / kPi, 0.005f);
  const float* corner = beauty.at(16, 0, 15);  // left of and below the quad: nothing
  EXPECT_EQ(corner[0], 0.0f);
}

TEST_F(GltfSceneTest, MeshesShownBySeveralNodesBecomeInstances) {
  tinygltf::Model model = quad_scene(dir_ / "white.png");
  tinygltf::Node copy;
  copy.name = "copy";
  copy.mesh = 0;
  copy.translation = {-10, 0, 0};  // out of view
  model.nodes.push_back(copy);
  model.scenes[0].nodes.push_back(int(model.nodes.size() - 1));
  ASSERT_TRUE(testing::write_glb(model, dir_ / "instances.glb"));
  GltfScene g = load(dir_ / "instances.glb");
  EXPECT_TRUE(g.scene.meshes.empty());
  ASSERT_EQ(g.scene.prototypes.size(), 1u);
  ASSERT_EQ(g.scene.prototypes[0]->meshes.size(), 1u);
  ASSERT_EQ(g.scene.instances.size(), 2u);
  expect_vec(g.scene.instances[0].transform.point({0, 0, 0}), {0.5f, 0.25f, 0}, 1e-6f, "first");
  expect_vec(g.scene.instances[1].transform.point({0, 0, 0}), {-10, 0, 0}, 1e-6f, "second");

  // The instance in view renders like the plain mesh
  RenderSettings settings;
  settings.width = settings.height = 16;
  settings.spp = 2;
  settings.threads = 2;
  RenderResult result = render(g.scene, settings);
  EXPECT_GT(result.film.layer("beauty").at(16, 10, 6)[0], 0.1f);
  EXPECT_EQ(result.film.layer("beauty").at(16, 0, 15)[0], 0.0f);
}

TEST_F(GltfSceneTest, IndicesOfEveryTypeAndTriangleStrips) {
  // Unsigned-byte strip 0 1 3 2 -> triangles (0 1 3) (3 1 2), the spec's winding
  tinygltf::Model strip = quad_scene(dir_ / "white.png");
  const uint8_t bytes[] = {0, 1, 3, 2};
  int view = testing::add_view(strip, bytes, sizeof(bytes));
  strip.meshes[0].primitives[0].indices = testing::add_accessor(
      strip, view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_SCALAR, 4);
  strip.meshes[0].primitives[0].mode = TINYGLTF_MODE_TRIANGLE_STRIP;
  ASSERT_TRUE(testing::write_glb(strip, dir_ / "strip.glb"));
  EXPECT_EQ(load(dir_ / "strip.glb").scene.meshes.at(0).indices,
            (std::vector<uint32_t>{0, 1, 3, 3, 1, 2}));

  // Unsigned-int triangle list
  tinygltf::Model list = quad_scene(dir_ / "white.png");
  const uint32_t ints[] = {3, 2, 1, 1, 0, 3};
  view = testing::add_view(list, ints, sizeof(ints));
  list.meshes[0].primitives[0].indices = testing::add_accessor(
      list, view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, 6);
  ASSERT_TRUE(testing::write_glb(list, dir_ / "ints.glb"));
  EXPECT_EQ(load(dir_ / "ints.glb").scene.meshes.at(0).indices,
            (std::vector<uint32_t>{3, 2, 1, 1, 0, 3}));

  // No indices: vertices in order (4 vertices -> one triangle, the rest dropped)
  tinygltf::Model none = quad_scene(dir_ / "white.png");
  none.meshes[0].primitives[0].indices = -1;
  ASSERT_TRUE(testing::write_glb(none, dir_ / "none.glb"));
  EXPECT_EQ(load(dir_ / "none.glb").scene.meshes.at(0).indices, (std::vector<uint32_t>{0, 1, 2}));

  // An index past the vertices is an error naming the file
  tinygltf::Model bad = quad_scene(dir_ / "white.png");
  const uint8_t past[] = {0, 1, 9};
  view = testing::add_view(bad, past, sizeof(past));
  bad.meshes[0].primitives[0].indices = testing::add_accessor(
      bad, view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_SCALAR, 3);
  ASSERT_TRUE(testing::write_glb(bad, dir_ / "past.glb"));
  std::string e = error(dir_ / "past.glb");
  EXPECT_NE(e.find((dir_ / "past.glb").string()), std::string::npos) << e;
}

TEST_F(GltfSceneTest, DefaultCameraFramesTheBounds) {
  tinygltf::Model model = quad_scene(dir_ / "white.png");
  model.scenes[0].nodes = {0, 3};  // no camera node
  fs::path file = dir_ / "nocamera.glb";
  ASSERT_TRUE(testing::write_glb(model, file));
  GltfScene g = load(file);
  EXPECT_FALSE(g.camera_from_file);
  // Every corner of the quad is inside the image, and the quad's centre is near the middle
  ExrCamera c = exr_camera(g.scene.camera, 64, 64);
  auto ndc = [&](Vec3 p) {
    float o[4];
    for (int j = 0; j < 4; ++j)
      o[j] = p.x * c.world_to_ndc[0][j] + p.y * c.world_to_ndc[1][j] + p.z * c.world_to_ndc[2][j] +
             c.world_to_ndc[3][j];
    return std::array<float, 3>{o[0] / o[3], o[1] / o[3], o[3]};
  };
  for (Vec3 corner : {Vec3{-0.5f, -0.75f, 0}, Vec3{1.5f, -0.75f, 0}, Vec3{1.5f, 1.25f, 0},
                      Vec3{-0.5f, 1.25f, 0}}) {
    auto p = ndc(corner);
    EXPECT_GT(p[2], 0.0f);  // in front
    EXPECT_GT(p[0], 0.0f);
    EXPECT_LT(p[0], 1.0f);
    EXPECT_GT(p[1], 0.0f);
    EXPECT_LT(p[1], 1.0f);
  }
  auto centre = ndc({0.5f, 0.25f, 0});
  EXPECT_NEAR(centre[0], 0.5f, 1e-4f);
  EXPECT_NEAR(centre[1], 0.5f, 1e-4f);
}

TEST_F(GltfSceneTest, PointLightBecomesAnEmissiveSphereOfTheSameIntensity) {
  tinygltf::Model model = quad_scene(dir_ / "white.png");
  model.lights[0].type = "point";
  model.lights[0].intensity = 5.0;
  model.nodes[3].translation = {0, 0, 1};
  fs::path file = dir_ / "point.glb";
  ASSERT_TRUE(testing::write_glb(model, file));
  GltfScene g = load(file);
  EXPECT_FALSE(g.scene.sun.enabled);
  ASSERT_EQ(g.scene.meshes.size(), 2u);
  const Mesh& sphere = g.scene.meshes[1];
  const Material* light = nullptr;
  for (const Material& m : g.scene.materials)
    if (m.name == sphere.material) light = &m;
  ASSERT_TRUE(light);
  // Radius from a vertex; radiance * pi r^2 is the intensity
  float r = length(sphere.positions[0][0] - Vec3{0, 0, 1});
  EXPECT_NEAR(light->emission.g * kPi * r * r, 5.0f, 1e-3f);
}

TEST_F(GltfSceneTest, CamerasThatCannotRenderAreErrorsNamingTheNode) {
  // Node 2 is the camera
  const auto expect_refused = [&](const char* what, auto edit, const char* problem) {
    tinygltf::Model model = quad_scene(dir_ / "white.png");
    edit(model.nodes[2]);
    const fs::path file = dir_ / (std::string(what) + ".glb");
    ASSERT_TRUE(testing::write_glb(model, file));
    const std::string e = error(file);
    EXPECT_NE(e.find(file.string()), std::string::npos) << what << ": " << e;
    EXPECT_NE(e.find("camera node 'camera'"), std::string::npos) << what << ": " << e;
    EXPECT_NE(e.find(problem), std::string::npos) << what << ": " << e;
  };
  expect_refused(
      "scale0",
      [](tinygltf::Node& n) {
        n.scale = {0, 0, 0};
      },
      "no extent");
  expect_refused(
      "zero", [](tinygltf::Node& n) { n.matrix.assign(16, 0.0); }, "no extent");
  expect_refused(
      "far",
      [](tinygltf::Node& n) {
        n.translation = {1e38, 0, 0};
      },
      "beyond");
  expect_refused(
      "overflow",
      [](tinygltf::Node& n) {
        n.translation = {0, 1e39, 0};
      },
      "not finite");
  tinygltf::Model model = quad_scene(dir_ / "white.png");
  model.cameras[0].perspective.yfov = 4;
  const fs::path file = dir_ / "wide.glb";
  ASSERT_TRUE(testing::write_glb(model, file));
  EXPECT_NE(error(file).find("yfov 4"), std::string::npos) << error(file);
}

TEST_F(GltfSceneTest, LightsAndEmissionTooBrightToRenderAreErrorsNamingThem) {
  // They used to overflow a float to Inf and leave the frame black, with exit 0
  const auto expect_refused = [&](const char* what, auto edit, const char* named) {
    tinygltf::Model model = quad_scene(dir_ / "white.png");
    edit(model);
    const fs::path file = dir_ / (std::string(what) + ".glb");
    ASSERT_TRUE(testing::write_glb(model, file));
    const std::string e = error(file);
    EXPECT_NE(e.find(file.string()), std::string::npos) << what << ": " << e;
    EXPECT_NE(e.find(named), std::string::npos) << what << ": " << e;
  };
  expect_refused(
      "sun38", [](tinygltf::Model& m) { m.lights[0].intensity = 1e38; }, "node 'sun'");
  expect_refused(
      "sun39", [](tinygltf::Model& m) { m.lights[0].intensity = 1e39; }, "node 'sun'");
  expect_refused(
      "point",
      [](tinygltf::Model& m) {
        m.lights[0].type = "point";
        m.lights[0].name = "bulb";
        m.lights[0].intensity = 1e16;  // fits, but not on a sphere of a few millimetres
      },
      "light 'bulb' (node 'sun')");
  expect_refused(
      "emissive",
      [](tinygltf::Model& m) {
        m.materials[0].emissiveFactor = {1, 1, 1};
        m.materials[0].extensions["KHR_materials_emissive_strength"] =
            tinygltf::Value(tinygltf::Value::Object{{"emissiveStrength", tinygltf::Value(1e38)}});
      },
      "material 0 'red'");
  // The brightest of these that fit still load
  tinygltf::Model model = quad_scene(dir_ / "white.png");
  model.lights[0].intensity = 1e6;
  const fs::path file = dir_ / "bright.glb";
  ASSERT_TRUE(testing::write_glb(model, file));
  EXPECT_EQ(error(file), "");
}

TEST_F(GltfSceneTest, MissingFileIsAnErrorNamingIt) {
  fs::path file = dir_ / "absent.glb";
  std::string e = error(file);
  EXPECT_NE(e.find(file.string()), std::string::npos) << e;
}

TEST_F(GltfSceneTest, CorruptFilesAreErrorsNamingThem) {
  fs::path json = dir_ / "corrupt.gltf";
  testing::write_text(json, "{ \"asset\": { \"version\": \"2.0\" }, \"meshes\": [ {");
  std::string e = error(json);
  EXPECT_NE(e.find(json.string()), std::string::npos) << e;

  fs::path glb = dir_ / "truncated.glb";
  testing::write_text(glb, "glTF\x02\0\0\0garbage");
  e = error(glb);
  EXPECT_NE(e.find(glb.string()), std::string::npos) << e;

  // An accessor that reads past its buffer
  nlohmann::json j = testing::gltf_json(quad_scene(dir_ / "white.png"));
  j["accessors"][0]["count"] = 1000;
  fs::path bounds = dir_ / "bounds.gltf";
  testing::write_text(bounds, j.dump());
  e = error(bounds);
  EXPECT_NE(e.find(bounds.string()), std::string::npos) << e;
  EXPECT_NE(e.find("past the end"), std::string::npos) << e;

  // Counts and indices from a hostile file are errors, not crashes or huge allocations
  for (auto [key, value] : {std::pair<const char*, double>{"count", 1e15},
                            std::pair<const char*, double>{"bufferView", 99},
                            std::pair<const char*, double>{"byteOffset", 1e15}}) {
    nlohmann::json hostile = testing::gltf_json(quad_scene(dir_ / "white.png"));
    hostile["accessors"][3][key] = std::uint64_t(value);  // the index accessor
    testing::write_text(bounds, hostile.dump());
    e = error(bounds);
    EXPECT_NE(e.find(bounds.string()), std::string::npos) << key << ": " << e;
  }
}

TEST_F(GltfSceneTest, UnsupportedRequiredExtensionIsAnError) {
  nlohmann::json j = testing::gltf_json(quad_scene(dir_ / "white.png"));
  j["extensionsUsed"].push_back("KHR_draco_mesh_compression");
  j["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  fs::path file = dir_ / "draco.gltf";
  testing::write_text(file, j.dump());
  std::string e = error(file);
  EXPECT_NE(e.find(file.string()), std::string::npos) << e;
  EXPECT_NE(e.find("KHR_draco_mesh_compression"), std::string::npos) << e;

  // A supported one that is required loads
  j["extensionsRequired"] = {"KHR_materials_sheen"};
  testing::write_text(file, j.dump());
  EXPECT_EQ(error(file), "");
}

TEST_F(GltfSceneTest, MissingTextureIsAnErrorNamingTheTexture) {
  nlohmann::json j = testing::gltf_json(quad_scene(dir_ / "white.png"));
  j["images"][0] = {{"uri", "textures/missing_albedo.png"}};
  fs::path file = dir_ / "missing_texture.gltf";
  testing::write_text(file, j.dump());
  std::string e = error(file);
  EXPECT_NE(e.find((dir_ / "textures/missing_albedo.png").string()), std::string::npos) << e;
}

}  // namespace
}  // namespace liondance::render
