#include "anim/asset_io.h"

#include "anim/gltf_builder.h"

namespace liondance::anim {

AssetSummary inspect_asset(const std::filesystem::path& path) {
  const tinygltf::Model model = detail::load_model(path);
  return {int(model.meshes.size()), int(model.nodes.size()), int(model.skins.size()),
          int(model.animations.size()), int(model.materials.size())};
}

}  // namespace liondance::anim
