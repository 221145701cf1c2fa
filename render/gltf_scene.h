#pragma once
// glTF 2.0 (.gltf, .glb) into the renderer's Scene, through tinygltf: meshes, node hierarchy,
// metallic-roughness materials and their textures, KHR_materials_emissive_strength,
// KHR_materials_sheen, KHR_materials_specular, KHR_lights_punctual and perspective cameras.
// The support matrix and every approximation: docs/colour-and-output.md.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/colour.h"
#include "render/oiio_texture.h"
#include "render/scene.h"

namespace liondance::render {

// A glTF file that cannot be used (missing, corrupt, an unsupported required extension, a
// missing texture): what() names the file. The CLI answers it with exit code 2.
class SceneInputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct GltfScene {
  Scene scene;
  bool camera_from_file = false;      // false: the default camera framing the bounds
  std::vector<std::string> warnings;  // features read approximately or skipped
};

// Loads `file`. glTF colour factors (linear Rec.709) and colour textures (sRGB) are converted
// into `colour`'s working space; data textures are not. `aspect` (width / height) is used
// to frame the default camera. Throws SceneInputError.
GltfScene load_gltf(const std::filesystem::path& file, const ColourConfig& colour,
                    OiioTextures& textures, float aspect);

// The extensions load_gltf understands (others in extensionsRequired are an error).
const std::vector<std::string>& supported_gltf_extensions();

}  // namespace liondance::render
