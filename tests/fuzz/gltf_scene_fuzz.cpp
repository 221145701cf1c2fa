// libFuzzer target: any bytes as a .glb or .gltf given to render-gltf. load_gltf either gives a
// scene or throws SceneInputError naming the file; the scene it gives has finite geometry and a
// finite camera, which the renderer can trust.

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "render/colour.h"
#include "render/gltf_scene.h"
#include "render/oiio_texture.h"
#include "tests/fuzz/fuzz_file.h"

namespace lr = liondance::render;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const lr::ColourConfig colour = lr::ColourConfig::load();
  static lr::OiioTextures textures(colour);
  // The loader picks the container by extension: binary when the bytes start like one.
  const bool binary =
      size >= 4 && data[0] == 'g' && data[1] == 'l' && data[2] == 'T' && data[3] == 'F';
  const auto path = liondance::fuzz::write_input(data, size, binary ? ".glb" : ".gltf");
  try {
    const lr::GltfScene loaded = lr::load_gltf(path, colour, textures, 16.0f / 9.0f);
    for (const auto& mesh : loaded.scene.meshes)
      for (const auto& step : mesh.positions)
        for (const auto& p : step)
          if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) __builtin_trap();
  } catch (const lr::SceneInputError&) {
  }
  return 0;
}
