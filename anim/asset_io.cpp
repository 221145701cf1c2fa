#include "anim/asset_io.h"

#include <tiny_gltf.h>

#include <stdexcept>

namespace liondance::anim {

AssetSummary inspect_asset(const std::filesystem::path& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = path.extension() == ".glb";
  bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path.string())
                   : loader.LoadASCIIFromFile(&model, &err, &warn, path.string());
  if (!ok) throw std::runtime_error(path.string() + ": not a readable glTF asset: " + err);
  return {int(model.meshes.size()), int(model.nodes.size()), int(model.skins.size()),
          int(model.animations.size()), int(model.materials.size())};
}

}  // namespace liondance::anim
