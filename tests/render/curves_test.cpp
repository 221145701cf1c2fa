// Curves in the renderer: checking and cutting strands into segments, the centre line's
// geometry, Embree hits, a white strand in a furnace, shadows, motion blur of a moving strand,
// refits, determinism across thread counts and the frame's triangle and strand counts.

#include "render/curves.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>

#include "render/embree_scene.h"
#include "render/renderer.h"
#include "tests/render/render_scenes.h"

namespace lr = liondance::render;

namespace {

// One strand of `n` evenly spaced points from a to b, radius r.
lr::Curves straight_strand(lr::Vec3 a, lr::Vec3 b, int n, float r,
                           lr::Curves::Basis basis = lr::Curves::Basis::kRoundBSpline) {
  lr::Curves c;
  c.name = "strand";
  c.material = "hair";
  c.basis = basis;
  c.control_points.emplace_back();
  for (int i = 0; i < n; ++i)
    c.control_points[0].push_back({lr::lerp(a, b, float(i) / float(n - 1)), r});
  c.points_per_strand = {uint32_t(n)};
  return c;
}

lr::Material white_hair() {
  lr::Material m;
  m.name = "hair";
  m.hair.melanin = 0;
  m.hair.dye = lr::RGB(1.0f);
  m.hair.longitudinal_roughness = 0.3f;
  m.hair.azimuthal_roughness = 0.3f;
  return m;
}

std::string error_of(const lr::Curves& c) {
  try {
    lr::prepare_curves(c);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Curves, SegmentsPerBasis) {
  lr::Curves c = straight_strand({0, 0, 0}, {1, 0, 0}, 7, 0.01f);
  c.points_per_strand = {4, 3};
  c.basis = lr::Curves::Basis::kRoundLinear;
  lr::CurvesData d = lr::prepare_curves(c);
  EXPECT_EQ(d.segments, (std::vector<uint32_t>{0, 1, 2, 4, 5}));
  EXPECT_EQ(d.segment_strand, (std::vector<uint32_t>{0, 0, 0, 1, 1}));
  EXPECT_EQ(d.strand_count, 2u);

  c.points_per_strand = {7};
  c.basis = lr::Curves::Basis::kRoundBSpline;
  EXPECT_EQ(lr::prepare_curves(c).segments, (std::vector<uint32_t>{0, 1, 2, 3}));
  c.basis = lr::Curves::Basis::kRoundBezier;
  EXPECT_EQ(lr::prepare_curves(c).segments, (std::vector<uint32_t>{0, 3}));
}

TEST(Curves, BadShapesNameTheCurvesAndTheStrand) {
  lr::Curves c = straight_strand({0, 0, 0}, {1, 0, 0}, 6, 0.01f);
  c.points_per_strand = {4, 2};
  EXPECT_NE(error_of(c).find("curves 'strand': strand 1 has 2 points"), std::string::npos)
      << error_of(c);
  c.points_per_strand = {6};
  c.basis = lr::Curves::Basis::kRoundBezier;
  EXPECT_NE(error_of(c).find("3 m + 1"), std::string::npos) << error_of(c);
  c.basis = lr::Curves::Basis::kRoundBSpline;
  c.points_per_strand = {4};
  EXPECT_NE(error_of(c).find("adds up to 4 of 6"), std::string::npos) << error_of(c);
  c.points_per_strand = {6};
  c.colours = {lr::RGB(0.5f), lr::RGB(0.5f)};
  EXPECT_NE(error_of(c).find("colours has 2 entries for 1 strands"), std::string::npos);
  c.colours = {lr::RGB(1.5f, 0.5f, 0.5f)};
  EXPECT_NE(error_of(c).find("strand 0: colour outside [0, 1]"), std::string::npos);
  c.colours = {lr::RGB(0.0f)};
  EXPECT_EQ(error_of(c), "") << "black is as dark as hair gets";
  c.colours.clear();
  c.control_points.push_back(c.control_points[0]);
  c.control_points[1].pop_back();
  EXPECT_NE(error_of(c).find("different point counts"), std::string::npos);
  c.control_points.pop_back();
  c.control_points[0][2].radius = -1;
  EXPECT_NE(error_of(c).find("control point 2"), std::string::npos);
}

TEST(Curves, CentreLineInterpolatesBezierEndsAndFollowsStraightBSplines) {
  lr::Curves c = straight_strand({0, 0, 0}, {3, 0, 0}, 4, 0.1f, lr::Curves::Basis::kRoundBezier);
  c.control_points[0][1].position = {1, 1, 0};
  c.transform = lr::Mat4::scale({2, 2, 2});
  const lr::CurvesData d = lr::prepare_curves(c);
  const lr::CurvePointAt start = lr::evaluate_curve(d, 0, 0, 0);
  const lr::CurvePointAt end = lr::evaluate_curve(d, 0, 1, 0);
  EXPECT_NEAR(start.position.x, 0, 1e-6f);
  EXPECT_NEAR(end.position.x, 6, 1e-5f);
  EXPECT_NEAR(start.radius, 0.2f, 1e-6f) << "the radius scales with the transform";
  // The tangent is the derivative of the position.
  const float u = 0.3f, du = 1e-3f;
  const lr::Vec3 fd = (lr::evaluate_curve(d, 0, u + du, 0).position -
                       lr::evaluate_curve(d, 0, u - du, 0).position) /
                      (2 * du);
  const lr::Vec3 t = lr::evaluate_curve(d, 0, u, 0).tangent;
  EXPECT_NEAR(fd.x, t.x, 1e-2f);
  EXPECT_NEAR(fd.y, t.y, 1e-2f);

  // A B-spline pinned to its root by three copies starts exactly there, along the strand.
  lr::Curves pinned = straight_strand({0, 0, 0}, {0, 3, 0}, 4, 0.1f);
  pinned.control_points[0] = {
      {{0, 0, 0}, 0.1f}, {{0, 0, 0}, 0.1f}, {{0, 0, 0}, 0.1f}, {{0, 3, 0}, 0.1f}};
  const lr::CurvePointAt root = lr::evaluate_curve(lr::prepare_curves(pinned), 0, 0, 0);
  EXPECT_NEAR(lr::length(root.position), 0, 1e-6f);
  EXPECT_GT(lr::normalize(root.tangent).y, 0.99f);

  // Evenly spaced collinear B-spline points: the curve moves uniformly along them.
  const lr::CurvesData b = lr::prepare_curves(straight_strand({0, 0, 0}, {5, 0, 0}, 6, 0.1f));
  EXPECT_NEAR(lr::evaluate_curve(b, 1, 0.5f, 0).position.x, 2.5f, 1e-5f);
  EXPECT_NEAR(lr::evaluate_curve(b, 1, 0.5f, 0).tangent.x, 1.0f, 1e-5f);
}

TEST(Curves, EmbreeHitsARoundStrandOnItsSurface) {
  lr::Scene scene;
  scene.curves = {straight_strand({-2, 0, 0}, {2, 0, 0}, 9, 0.1f)};
  lr::EmbreeAccel accel;
  accel.build(scene);
  lr::RayHit hit;
  ASSERT_TRUE(accel.intersect({{0.3f, 0.05f, 5}, {0, 0, -1}}, &hit));
  EXPECT_EQ(hit.curves, 0);
  EXPECT_EQ(hit.mesh, -1);
  // The tube's surface at height 0.05 is sqrt(0.1^2 - 0.05^2) in front of the axis.
  EXPECT_NEAR(hit.t, 5 - std::sqrt(0.01f - 0.0025f), 2e-4f);
  const lr::Vec3 n = lr::normalize(hit.ng);
  EXPECT_NEAR(std::abs(n.y), 0.5f, 1e-2f);
  EXPECT_FALSE(accel.intersect({{0.3f, 0.15f, 5}, {0, 0, -1}}, &hit));
  // A ray leaving the strand skips its own segment.
  lr::RayQuery leaving{{0.3f, 0.05f, 0.09f}, {0, 0, -1}};
  ASSERT_TRUE(accel.intersect(leaving, &hit)) << "the tube's far side";
  leaving.skip_curves = 0;
  leaving.skip_segment = hit.primitive;
  leaving.skip_distance = 0.4f;
  EXPECT_FALSE(accel.intersect(leaving, &hit));
  EXPECT_FALSE(accel.occluded(leaving));
  EXPECT_EQ(accel.strand_count(), 1u);
  EXPECT_EQ(accel.curve_segment_count(), 6u);
}

// A strand in front of the camera inside a uniform environment of radiance 1.
lr::Scene strand_furnace(lr::Curves::Basis basis) {
  lr::Scene scene;
  scene.materials = {white_hair()};
  scene.curves = {straight_strand({-3, 0, 0}, {3, 0, 0}, 10, 0.25f, basis)};
  scene.environment.type = lr::Environment::Type::kUniform;
  scene.environment.colour = lr::RGB(1.0f);
  scene.camera.camera_to_world = lr::Mat4::look_at({0, 0, 3}, {0, 0, 0}, {0, 1, 0});
  scene.camera.vertical_fov_degrees = 10;
  return scene;
}

TEST(CurvesRender, WhiteStrandInAFurnaceReturnsTheEnvironment) {
  using B = lr::Curves::Basis;
  for (const auto basis :
       {B::kRoundBSpline, B::kRoundBezier, B::kRoundLinear, B::kFlatBSpline, B::kFlatLinear}) {
    const lr::Scene scene = strand_furnace(basis);
    lr::RenderSettings s = lr::testing::tiny_settings(16, 12, 64);
    s.max_hair_bounces = 64;
    const lr::RenderResult r = lr::render(scene, s);
    // The middle rows see only the strand (it spans 0.5 m of the 0.52 m the view shows).
    const lr::FilmLayer& beauty = r.film.layer("beauty");
    const lr::FilmLayer& depth = r.film.layer("Z");
    double sum = 0;
    int n = 0;
    for (int y = 4; y < 8; ++y)
      for (int x = 0; x < 16; ++x) {
        ASSERT_TRUE(std::isfinite(depth.at(16, x, y)[0])) << "the strand covers the pixel";
        sum += beauty.at(16, x, y)[1];
        ++n;
      }
    EXPECT_NEAR(sum / n, 1.0, 0.01) << "basis " << int(basis);
    EXPECT_EQ(r.stats.curves, 1u);
  }
}

TEST(CurvesRender, TheRHighlightSitsWhereTheTubeMirrorsTheSun) {
  // Dark hair (only R survives), no cuticle tilt: the sun 60 degrees above the view direction
  // glints where the tube's normal bisects the two, r sin 30 = 0.125 m above the axis (on a
  // ribbon, where h says the tube would be). With h of the wrong sign the glint would sit as
  // far below it.
  for (const auto basis : {lr::Curves::Basis::kRoundBSpline, lr::Curves::Basis::kFlatBSpline,
                           lr::Curves::Basis::kFlatLinear}) {
    lr::Scene scene = strand_furnace(basis);
    scene.environment.type = lr::Environment::Type::kNone;
    lr::Material::Hair& h = scene.materials[0].hair;
    h.melanin = 8;
    h.longitudinal_roughness = 0.15f;
    h.azimuthal_roughness = 0.2f;
    h.cuticle_tilt_degrees = 0;
    scene.sun.enabled = true;
    scene.sun.direction = {0, std::sin(lr::kPi / 3), std::cos(lr::kPi / 3)};
    scene.sun.irradiance = lr::RGB(1.0f);
    lr::RenderSettings s = lr::testing::tiny_settings(16, 12, 64);
    s.max_bounces = 1;
    const lr::RenderResult r = lr::render(scene, s);
    const lr::FilmLayer& beauty = r.film.layer("beauty");
    std::vector<double> rows(12, 0);
    for (int y = 0; y < 12; ++y)
      for (int x = 0; x < 16; ++x)
        rows[size_t(y)] += beauty.at(16, x, y)[1];
    // 0.262 m over 6 rows: 0.125 m up is row 3 (rows from the top).
    const int brightest = int(std::max_element(rows.begin(), rows.end()) - rows.begin());
    const char* what = basis == lr::Curves::Basis::kRoundBSpline ? "round" : "flat";
    EXPECT_GE(brightest, 2) << what;
    EXPECT_LE(brightest, 4) << what;
    EXPECT_GT(rows[3], 3 * rows[8]) << what;
  }
}

TEST(CurvesRender, LightSamplingAndHairSamplingAloneConvergeToTheSame) {
  // Next-event estimation with MIS at fibres against the hair BSDF's sampling alone, under an
  // area light and a sky: the same mean within four standard errors.
  lr::Scene scene = strand_furnace(lr::Curves::Basis::kRoundBSpline);
  lr::Material::Hair& h = scene.materials[0].hair;
  h.melanin = 0.5f;
  h.dye = {0.8f, 0.6f, 0.4f};
  scene.materials.push_back(lr::testing::emitter("light", 2));
  scene.meshes = {lr::testing::quad({-2, 1.5f, 2}, {4, 0, 0}, {0, 0, -4}, "light")};
  scene.environment.colour = lr::RGB(0.2f);
  lr::RenderSettings s = lr::testing::tiny_settings(8, 6, 512);
  s.max_bounces = 4;
  const lr::RenderResult nee = lr::render(scene, s);
  s.next_event_estimation = false;
  s.spp = 4096;
  const lr::RenderResult bsdf = lr::render(scene, s);
  for (int c = 0; c < 3; ++c) {
    const double a = lr::testing::layer_mean(nee.film, "beauty", c);
    const double b = lr::testing::layer_mean(bsdf.film, "beauty", c);
    const double se = std::hypot(lr::testing::beauty_standard_error(nee.film, c),
                                 lr::testing::beauty_standard_error(bsdf.film, c));
    EXPECT_GT(a, 0.05);
    EXPECT_NEAR(a, b, 4 * se) << "channel " << c << ", standard error " << se;
  }
}

TEST(CurvesRender, StrandsCastShadows) {
  lr::Scene scene;
  scene.materials = {white_hair(), lr::testing::lambert("floor", 0.5f)};
  scene.meshes = {lr::testing::ground(3, 0, "floor")};
  // A strand 1 m up along z; the sun 45 degrees towards +x puts its shadow at x = -1.
  scene.curves = {straight_strand({0, 1, -3}, {0, 1, 3}, 8, 0.05f)};
  scene.sun.enabled = true;
  scene.sun.direction = {1, 1, 0};
  scene.sun.irradiance = lr::RGB(1.0f);
  scene.camera.camera_to_world = lr::Mat4::look_at({0, 6, 0}, {0, 0, 0}, {0, 0, -1});
  scene.camera.vertical_fov_degrees = 40;
  lr::RenderSettings s = lr::testing::tiny_settings(64, 64, 4);
  s.max_bounces = 1;
  const lr::RenderResult r = lr::render(scene, s);
  // 6 m up with a 40 degree view: 2 tan(20) 6 = 4.37 m across 64 px, x = -1 at column 17.4.
  const lr::FilmLayer& beauty = r.film.layer("beauty");
  double shadow = 0, lit = 0;
  for (int y = 20; y < 44; ++y) {
    shadow += beauty.at(64, 17, y)[1];
    lit += beauty.at(64, 64 - 1 - 17, y)[1];
  }
  EXPECT_LT(shadow, 0.2 * lit);
}

// A vertical strand that moves from x = -0.5 to x = +0.5 during the frame, against a bright
// background; columns hold the mean darkness over the middle rows.
std::vector<double> column_darkness(bool moving, float shutter_close) {
  lr::Scene scene;
  lr::Material black = white_hair();
  black.hair.melanin = 8;
  scene.materials = {black};
  lr::Curves c = straight_strand({-0.5f, -2, 0}, {-0.5f, 2, 0}, 6, 0.04f);
  if (moving) {
    c.control_points.push_back(c.control_points[0]);
    for (lr::CurvePoint& p : c.control_points[1])
      p.position.x += 1;
  }
  scene.curves = {c};
  scene.environment.type = lr::Environment::Type::kUniform;
  scene.environment.colour = lr::RGB(1.0f);
  scene.camera.camera_to_world = lr::Mat4::look_at({0, 0, 3}, {0, 0, 0}, {0, 1, 0});
  scene.camera.vertical_fov_degrees = 40;
  scene.camera.shutter_close = shutter_close;
  lr::RenderSettings s = lr::testing::tiny_settings(96, 48, 32);
  s.max_bounces = 4;
  s.filter = {lr::FilterType::kBox, 1.0f};  // a sample lands in the pixel it was taken in
  const lr::RenderResult r = lr::render(scene, s);
  std::vector<double> dark(96, 0);
  const lr::FilmLayer& beauty = r.film.layer("beauty");
  for (int x = 0; x < 96; ++x) {
    for (int y = 16; y < 32; ++y)
      dark[size_t(x)] += 1 - beauty.at(96, x, y)[1];
    dark[size_t(x)] /= 16;
  }
  return dark;
}

// Film column of world x on the z = 0 plane for the camera above (pixels from the left edge).
double column_of(double x) {
  const double half_height = 3 * std::tan(20 * M_PI / 180);
  return 48 + x / half_height * 24;
}

TEST(CurvesRender, AMovingStrandSmearsAcrossItsMotionAndAStillOneDoesNot) {
  const std::vector<double> smear = column_darkness(true, 1.0f);
  const std::vector<double> still = column_darkness(true, 0.0f);
  const std::vector<double> single = column_darkness(false, 1.0f);
  const auto extent = [](const std::vector<double>& d, double threshold) {
    int first = -1, last = -1;
    for (int x = 0; x < int(d.size()); ++x)
      if (d[size_t(x)] > threshold) {
        if (first < 0) first = x;
        last = x;
      }
    return std::make_pair(first, last);
  };
  // The strand covers 0.08 m of the 1.08 m it sweeps: ~7 % of the shutter per point.
  const auto moving = extent(smear, 0.01);
  EXPECT_NEAR(moving.first, column_of(-0.54), 2.0);
  EXPECT_NEAR(moving.second, column_of(0.54), 2.0);
  // Shutter closed at 0, or one time step: a sharp strand at x = -0.5, about 1.4 px wide.
  for (const auto& d : {still, single}) {
    const auto e = extent(d, 0.01);
    EXPECT_NEAR(e.first, column_of(-0.54), 1.5);
    EXPECT_LE(e.second - e.first, 3);
  }
  EXPECT_LT(smear[48], 0.2) << "inside the smear each column is covered a short while";
  EXPECT_GT(smear[48], 0.01);
}

// Many random strands over a lit ground, for the determinism and refit tests.
lr::Scene fur_patch(float sway) {
  lr::Scene scene;
  lr::Material hair = white_hair();
  hair.hair.melanin = 0.8f;
  hair.hair.pheomelanin = 0.5f;
  scene.materials = {hair, lr::testing::lambert("floor", 0.5f)};
  scene.meshes = {lr::testing::ground(1, 0, "floor")};
  lr::Curves c;
  c.name = "fur";
  c.material = "hair";
  c.control_points.resize(2);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-0.5f, 0.5f);
  for (int i = 0; i < 300; ++i) {
    const float x = u(rng), z = u(rng);
    for (int k = 0; k < 5; ++k) {
      const float t = float(k) / 4;
      const lr::Vec3 p{x + 0.05f * t * t, 0.3f * t, z};
      c.control_points[0].push_back({p, 0.004f * (1 - 0.8f * t)});
      c.control_points[1].push_back({p + lr::Vec3{sway * t, 0, 0}, 0.004f * (1 - 0.8f * t)});
    }
    c.points_per_strand.push_back(5);
    c.colours.push_back(lr::RGB(0.9f, 0.7f - 0.4f * (u(rng) + 0.5f), 0.4f));
  }
  scene.curves = {c};
  scene.sun.enabled = true;
  scene.sun.direction = {1, 2, 0.5f};
  scene.sun.irradiance = lr::RGB(2.0f);
  scene.environment.type = lr::Environment::Type::kSky;
  scene.camera.camera_to_world = lr::Mat4::look_at({0, 0.8f, 1.2f}, {0, 0.1f, 0}, {0, 1, 0});
  scene.camera.shutter_close = 1;
  return scene;
}

void expect_identical(const lr::Film& a, const lr::Film& b) {
  ASSERT_EQ(a.layers.size(), b.layers.size());
  for (size_t i = 0; i < a.layers.size(); ++i)
    EXPECT_EQ(0, std::memcmp(a.layers[i].pixels.data(), b.layers[i].pixels.data(),
                             a.layers[i].pixels.size() * sizeof(float)))
        << a.layers[i].name;
}

TEST(CurvesRender, BitIdenticalForAnyThreadCountAndTileSize) {
  const lr::Scene scene = fur_patch(0.05f);
  lr::RenderSettings s = lr::testing::tiny_settings(32, 24, 4);
  s.max_bounces = 8;
  s.threads = 1;
  s.tile_size = 8;
  const lr::RenderResult a = lr::render(scene, s);
  s.threads = 2;
  s.tile_size = 5;
  const lr::RenderResult b = lr::render(scene, s);
  expect_identical(a.film, b.film);
  EXPECT_EQ(a.stats.curves, 300u);
  EXPECT_EQ(a.stats.curve_segments, 300u * 2);
  EXPECT_EQ(a.stats.triangles, 2u);
  EXPECT_GT(a.stats.rays, a.stats.camera_rays);
}

TEST(CurvesRender, RefittedStrandsRenderAsFreshlyBuiltOnes) {
  lr::RenderSettings s = lr::testing::tiny_settings(24, 16, 2);
  lr::Renderer renderer;
  renderer.render(fur_patch(0.0f), s);
  const lr::RenderResult refitted = renderer.render(fur_patch(0.1f), s);
  EXPECT_TRUE(refitted.stats.refitted);
  const lr::RenderResult fresh = lr::render(fur_patch(0.1f), s);
  EXPECT_FALSE(fresh.stats.refitted);
  expect_identical(refitted.film, fresh.film);
}

TEST(CurvesRender, UnknownMaterialAndBadHairParametersAreRefused) {
  lr::Scene scene = strand_furnace(lr::Curves::Basis::kRoundBSpline);
  lr::RenderSettings s = lr::testing::tiny_settings(4, 4, 1);
  scene.curves[0].material = "fur";
  try {
    lr::render(scene, s);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("curves 'strand' uses material 'fur'"), std::string::npos)
        << e.what();
  }
  scene.curves[0].material = "hair";
  scene.materials[0].hair.azimuthal_roughness = 2;
  EXPECT_THROW(lr::render(scene, s), std::invalid_argument);
}

}  // namespace
