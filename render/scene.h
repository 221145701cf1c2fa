#pragma once
// The renderer's scene API: what the shot pipeline (and the glTF loader) hand the path tracer
// for one frame. Plain value types; nothing here knows about Embree or threads.
//
// Conventions: world space is right-handed, Y-up, metres (glTF). Colours are linear RGB in the
// scene's working space. Time: every mesh's time steps are spread evenly over the normalised
// frame interval [0, 1]; the camera's shutter opens and closes inside it (docs/render.md).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/math.h"
#include "render/texture.h"

namespace liondance::render {

// glTF metallic-roughness with KHR_materials_emissive_strength, KHR_materials_sheen and the
// specular factor of KHR_materials_specular. Textures are optional; a texture's value multiplies
// its factor, as in glTF.
struct Material {
  std::string name;
  RGB base_colour{0.8f};
  float metallic = 0.0f;
  float roughness = 0.5f;  // perceptual; the GGX alpha is roughness^2
  // Scales the dielectric specular layer (KHR_materials_specular's specularFactor): 0 makes a
  // pure Lambert material, 1 is glTF's default F0 = 0.04 (IOR 1.5).
  float specular = 1.0f;
  RGB emission{0.0f};  // glTF emissiveFactor
  float emissive_strength = 1.0f;
  RGB sheen_colour{0.0f};  // KHR_materials_sheen: black means no sheen
  float sheen_roughness = 0.0f;
  // Base colour (RGB), metallic-roughness (G = roughness, B = metallic, as glTF), tangent-space
  // normal map (RGB in [0,1], scaled by normal_scale) and emissive colour.
  std::shared_ptr<const TextureSampler> base_colour_texture;
  std::shared_ptr<const TextureSampler> metallic_roughness_texture;
  std::shared_ptr<const TextureSampler> normal_texture;
  float normal_scale = 1.0f;
  std::shared_ptr<const TextureSampler> emissive_texture;
  // How Curves that use this material scatter (meshes ignore it): the hair model of Chiang,
  // Bitterli, Tappan & Burley 2016 (docs/render.md, "Curves and hair"). The fibre's absorption
  // is sigma_a = melanin * (0.419, 0.697, 1.37) + pheomelanin * (0.187, 0.4, 1.05) + the
  // absorption that gives `dye` as the colour of a fibre of this azimuthal roughness (Chiang et
  // al.'s mapping; white adds none). Dyed hair: melanin 0 and a dye colour.
  struct Hair {
    float melanin = 1.3f;      // eumelanin concentration: 0 white, ~1.3 brown, ~8 black
    float pheomelanin = 0.0f;  // pheomelanin concentration (red, blond hair)
    RGB dye{1.0f};  // colour in [0, 1] (0: as dark as the mapping goes); Curves::colours per strand
    float longitudinal_roughness = 0.3f;  // beta_m in [0, 1]
    float azimuthal_roughness = 0.3f;     // beta_n in [0, 1]
    float cuticle_tilt_degrees = 2.0f;    // alpha: scales tilt the lobes (R up, TT and TRT down)
    float ior = 1.55f;                    // keratin
  } hair;
};

// A triangle mesh. positions[s] holds every vertex at time step s (one step: static; several:
// deformation motion blur, steps evenly spread over the frame interval [0, 1]). normals, when
// present, has the same shape; uvs is per vertex, shared by all steps. Surfaces are two-sided:
// shading uses the side the ray arrives from, and emission leaves both sides.
struct Mesh {
  std::string name;
  std::string material;  // a Material::name in Scene::materials; empty = a default grey
  std::vector<std::vector<Vec3>> positions;
  std::vector<std::vector<Vec3>> normals;
  std::vector<Vec2> uvs;
  std::vector<uint32_t> indices;  // 3 per triangle
  Mat4 transform;                 // object to world (for a Prototype's mesh: to prototype space)
};

// Strands of hair or fur: each strand is a run of control points (position and radius), cut into
// cubic or linear segments by `basis`. Every strand's points are stored one after another in
// control_points[s] (all strands, flat: no per-strand allocation), strand i taking the next
// points_per_strand[i] of them. control_points has one entry per time step (one step: static;
// several: deformation motion blur, steps evenly spread over [0, 1], every step with the same
// number of points), as Mesh::positions. Radii are in world units before `transform` (which
// scales them by the cube root of its determinant's magnitude). Shaded with the material's
// Material::hair parameters.
//
// Points per strand and segments: kRoundBSpline and kFlatBSpline need n >= 4 points and make
// n - 3 segments (cardinal cubic B-spline: C2-continuous, but it does not pass through its
// points; give the root and the tip three times to pin the strand to them); kRoundBezier needs
// n = 3k + 1 (k cubic segments sharing end points); kRoundLinear and kFlatLinear need n >= 2
// (n - 1 segments). Round curves are true swept tubes (close-ups); flat ones are ray-facing
// ribbons, cheaper, for fur seen from afar. Bad shapes throw std::invalid_argument naming the
// curves and the strand.
struct CurvePoint {
  Vec3 position;
  float radius = 0;  // x, y, z, r: exactly Embree's RTC_FORMAT_FLOAT4 curve vertex
};

struct Curves {
  enum class Basis { kRoundBSpline, kRoundBezier, kRoundLinear, kFlatBSpline, kFlatLinear };
  std::string name;
  std::string material;  // a Material::name; its `hair` parameters shade the strands
  Basis basis = Basis::kRoundBSpline;
  std::vector<std::vector<CurvePoint>> control_points;  // [time step][point], all strands
  std::vector<uint32_t> points_per_strand;              // one entry per strand
  // Empty, or one colour per strand in [0, 1]: replaces Material::hair.dye for that strand.
  std::vector<RGB> colours;
  Mat4 transform;  // object to world
};

// Static geometry that is placed many times (the ground, the piles). A Renderer builds each
// Prototype's BVH once, at high quality, and reuses it for every frame for as long as the same
// shared_ptr is handed in. Its meshes should have one time step.
struct Prototype {
  std::string name;
  std::vector<Mesh> meshes;
};

struct Instance {
  int prototype = 0;  // index into Scene::prototypes
  Mat4 transform;     // prototype to world
};

// A distant light with an angular diameter (the sun's is about 0.53 degrees), sampled as a cone.
// `irradiance` is what it delivers to a surface facing it, so its radiance is
// irradiance / (pi * sin^2(angular_diameter / 2)).
struct Sun {
  bool enabled = false;
  Vec3 direction{0, 1, 0};  // towards the sun; need not be normalised
  RGB irradiance{0.0f};
  float angular_diameter_degrees = 0.53f;
};

// What rays that leave the scene see. Directions map to the lat-long image by
// u = 0.5 + atan2(d.x, -d.z) / (2 pi), v = acos(d.y) / pi (v = 0 is straight up, u = 0.5 is -Z),
// after the inverse of `rotation` is applied to d.
struct Environment {
  enum class Type { kNone, kUniform, kSky, kImage, kPhysicalSky };
  Type type = Type::kNone;
  RGB colour{0.0f};  // kUniform: the radiance
  float intensity = 1.0f;
  // kSky, a gradient sky (docs/render.md): zenith colour straight up, horizon colour at the
  // horizon, blended by (d.y)^(1/sky_exponent); ground colour below the horizon; plus a
  // circumsolar glow of sky_glow * exp(-(1 - cos angle to the sun) / sky_glow_width) around
  // the Sun's direction when the sun is enabled.
  RGB sky_zenith{0.10f, 0.25f, 0.60f};
  RGB sky_horizon{0.60f, 0.70f, 0.85f};
  RGB sky_ground{0.20f, 0.18f, 0.15f};
  float sky_exponent = 2.0f;
  RGB sky_glow{0.0f};
  float sky_glow_width = 0.02f;
  // kPhysicalSky: Preetham et al.'s clear sky (render/sky.h) for the Sun's direction (used
  // whether or not the sun itself is enabled) and `sky_turbidity` in [1.7, 10] (2 very clear, 3
  // clear, 6 hazy): CIE XYZ with Y in kcd/m^2, converted to the working space's RGB by
  // `sky_xyz_to_rgb` (row-major; the default is linear Rec.709 / sRGB primaries, D65) and scaled
  // by `intensity`; below the horizon `sky_ground`.
  float sky_turbidity = 3.0f;
  float sky_xyz_to_rgb[3][3] = {{3.2404542f, -1.5371385f, -0.4985314f},
                                {-0.9692660f, 1.8760108f, 0.0415560f},
                                {0.0556434f, -0.2040259f, 1.0572252f}};
  // kImage: an HDR lat-long map, `image_width` x `image_height` RGB float pixels, row-major
  // from the top row (v = 0); importance-sampled.
  int image_width = 0;
  int image_height = 0;
  std::vector<float> image_rgb;
  Mat4 rotation;  // environment to world
};

// A perspective camera looking down its local -Z with +Y up (glTF). The vertical field of view
// comes from focal_length_mm and sensor_height_mm when focal_length_mm > 0, else from
// vertical_fov_degrees. f_stop > 0 turns on a thin lens (aperture diameter = focal length /
// f-stop) focused at focus_distance; 0 is a pinhole. Rays get times uniformly in
// [shutter_open, shutter_close], a sub-interval of the frame interval [0, 1].
struct Camera {
  Mat4 camera_to_world;
  float vertical_fov_degrees = 40.0f;
  float focal_length_mm = 0.0f;
  float sensor_height_mm = 24.0f;
  float f_stop = 0.0f;
  float focus_distance = 10.0f;
  float shutter_open = 0.0f;
  float shutter_close = 0.0f;
};

struct Scene {
  std::vector<Mesh> meshes;    // per-frame (possibly deforming) geometry, in world space
  std::vector<Curves> curves;  // per-frame hair and fur
  std::vector<std::shared_ptr<const Prototype>> prototypes;
  std::vector<Instance> instances;
  std::vector<Material> materials;
  Sun sun;
  Environment environment;
  Camera camera;
};

enum class FilterType { kBox, kGaussian, kBlackmanHarris };

// The pixel filter, applied by filter importance sampling: `width` is the full support in
// pixels (a Gaussian's sigma is width / 6). The default, Blackman-Harris over 3 px, is what
// Cycles' default "Blackman-Harris, filter_width 1.5 px" renders: Cycles doubles that width
// for this filter (scene/film.cpp, filter_table), so its window spans +-1.5 px.
struct PixelFilter {
  FilterType type = FilterType::kBlackmanHarris;
  float width = 3.0f;
};

struct RenderSettings {
  int width = 640;
  int height = 360;
  int spp = 16;
  // Scattering events per path: 0 shows emitters (and the environment) seen directly, 1 is
  // direct lighting. The diffuse (Lambert, sheen) and glossy (GGX) limits count continuations.
  int max_bounces = 8;
  int max_diffuse_bounces = 8;
  int max_glossy_bounces = 8;
  // Scattering off curves (every hair lobe, reflection and transmission alike). Light in fur
  // needs many of them; max_bounces still caps the path.
  int max_hair_bounces = 8;
  int russian_roulette_depth = 3;  // first bounce at which paths may be terminated
  uint32_t seed = 0;
  int frame = 0;
  int threads = 0;  // 0: all hardware threads
  int tile_size = 16;
  PixelFilter filter;
  bool transparent_background = false;  // true: rays from the camera that miss give alpha 0
  // Light sampling with MIS (true) or BSDF sampling alone (false: for tests and comparisons).
  bool next_event_estimation = true;
};

}  // namespace liondance::render
