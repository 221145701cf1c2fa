#include <array>
#include <cmath>

#include "render/gltf_loader.h"
#include "render/limits.h"

// glTF materials: metallic-roughness factors in the working space, textures through OIIO, and
// the emissive-strength, sheen and specular extensions.
namespace liondance::render::gltf {

namespace {

TextureWrap wrap(int gl) {
  switch (gl) {
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
      return TextureWrap::kClamp;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
      return TextureWrap::kMirror;
    default:
      return TextureWrap::kRepeat;
  }
}

}  // namespace

RGB Loader::factor_colour(const std::vector<double>& v, RGB fallback) const {
  RGB c = v.size() >= 3 ? RGB(float(v[0]), float(v[1]), float(v[2])) : fallback;
  if (rec709_.empty() || rec709_ == colour_.working_space()) return c;
  std::array<float, 3> w = colour_.convert({c.r, c.g, c.b}, rec709_, colour_.working_space());
  return {w[0], w[1], w[2]};
}

std::shared_ptr<const TextureSampler> Loader::texture(int index, TextureRole role, int tex_coord) {
  if (index < 0) return nullptr;
  if (size_t(index) >= model_.textures.size())
    fail("texture " + std::to_string(index) + " does not exist");
  if (tex_coord != 0)
    warn("texture " + std::to_string(index) + " uses TEXCOORD_" + std::to_string(tex_coord) +
         "; TEXCOORD_0 is used instead");
  auto key = std::make_tuple(index, role);
  if (auto it = texture_cache_.find(key); it != texture_cache_.end()) return it->second;

  const tinygltf::Texture& t = model_.textures[size_t(index)];
  if (t.source < 0 || size_t(t.source) >= model_.images.size())
    fail("texture " + std::to_string(index) + " has no image");
  const tinygltf::Image& image = model_.images[size_t(t.source)];
  TextureOptions options;
  options.role = role;
  if (t.sampler >= 0 && size_t(t.sampler) < model_.samplers.size()) {
    options.wrap_s = wrap(model_.samplers[size_t(t.sampler)].wrapS);
    options.wrap_t = wrap(model_.samplers[size_t(t.sampler)].wrapT);
  }

  // An external file by its path; an embedded image by "<file>#image<i>.<ext>"
  const bool external = !image.uri.empty() && image.uri.rfind("data:", 0) != 0;
  std::string name;
  if (external) {
    name = (file_.parent_path() / image.uri).string();
    if (image.image.empty())
      throw SceneInputError("missing texture " + name + " (image " + std::to_string(t.source) +
                            " of " + file_.string() + ")");
  } else {
    std::string ext = image.mimeType == "image/jpeg" ? ".jpg" : ".png";
    name = file_.string() + "#image" + std::to_string(t.source) + ext;
    if (image.image.empty()) fail("image " + std::to_string(t.source) + " has no data");
  }
  std::shared_ptr<const TextureSampler> sampler;
  try {
    sampler = textures_.load_memory(name, image.image, options);
  } catch (const TextureError& e) {
    throw SceneInputError(std::string(e.what()) + " (in " + file_.string() + ")");
  }
  texture_cache_[key] = sampler;
  return sampler;
}

// A material whose factors overflowed a float, or whose emission the renderer cannot represent.
void Loader::check_material(const Material& m, size_t index, const std::string& name) const {
  const std::string what =
      "material " + std::to_string(index) + (name.empty() ? "" : " '" + name + "'");
  for (float v : {m.metallic, m.roughness, m.specular, m.emissive_strength, m.sheen_roughness,
                  m.normal_scale})
    if (!std::isfinite(v)) fail(what + ": a factor is not finite (as a float)");
  for (const RGB& c : {m.base_colour, m.emission, m.sheen_colour})
    if (!c.is_finite()) fail(what + ": a colour factor is not finite (as a float)");
  const double emitted = double(m.emission.max_abs_component()) * std::abs(m.emissive_strength);
  if (!(emitted <= kMaxRadiance))
    fail(what + ": emissiveFactor times emissiveStrength is " + number_text(emitted) +
         ", above the " + number_text(kMaxRadiance) + " the renderer represents");
}

void Loader::add_materials() {
  for (size_t i = 0; i < model_.materials.size(); ++i) {
    const tinygltf::Material& g = model_.materials[i];
    Material m;
    m.name = "gltf:" + std::to_string(i) + ":" + g.name;
    const tinygltf::PbrMetallicRoughness& pbr = g.pbrMetallicRoughness;
    m.base_colour = factor_colour(pbr.baseColorFactor, RGB(1.0f));
    m.metallic = float(pbr.metallicFactor);
    m.roughness = float(pbr.roughnessFactor);
    m.base_colour_texture =
        texture(pbr.baseColorTexture.index, TextureRole::kColour, pbr.baseColorTexture.texCoord);
    m.metallic_roughness_texture = texture(pbr.metallicRoughnessTexture.index, TextureRole::kData,
                                           pbr.metallicRoughnessTexture.texCoord);
    m.normal_texture = texture(g.normalTexture.index, TextureRole::kData, g.normalTexture.texCoord);
    m.normal_scale = float(g.normalTexture.scale);
    m.emission = factor_colour(g.emissiveFactor, RGB(0.0f));
    m.emissive_texture =
        texture(g.emissiveTexture.index, TextureRole::kColour, g.emissiveTexture.texCoord);
    if (g.occlusionTexture.index >= 0)
      warn("material " + std::to_string(i) + ": occlusion texture ignored (path tracing)");
    if (g.alphaMode != "OPAQUE" && !g.alphaMode.empty())
      warn("material " + std::to_string(i) + ": alphaMode " + g.alphaMode + " rendered opaque");

    auto ext = [&](const char* name) -> const tinygltf::Value* {
      auto it = g.extensions.find(name);
      return it == g.extensions.end() ? nullptr : &it->second;
    };
    if (const tinygltf::Value* e = ext("KHR_materials_emissive_strength"))
      m.emissive_strength = float(number(*e, "emissiveStrength", 1.0));
    if (const tinygltf::Value* e = ext("KHR_materials_sheen")) {
      m.sheen_colour = factor_colour(numbers(*e, "sheenColorFactor"), RGB(0.0f));
      m.sheen_roughness = float(number(*e, "sheenRoughnessFactor", 0.0));
      if (e->Has("sheenColorTexture") || e->Has("sheenRoughnessTexture"))
        warn("material " + std::to_string(i) + ": sheen textures ignored (factors used)");
    }
    if (const tinygltf::Value* e = ext("KHR_materials_specular")) {
      m.specular = float(number(*e, "specularFactor", 1.0));
      if (e->Has("specularColorFactor") || e->Has("specularTexture"))
        warn("material " + std::to_string(i) + ": specular colour and textures ignored");
    }
    check_material(m, i, g.name);
    material_names_.push_back(m.name);
    result_.scene.materials.push_back(std::move(m));
  }
}

}  // namespace liondance::render::gltf
