#include "cast/cast.h"

#include <functional>

#include "cast/asset_generator.h"
#include "cast/costume_pattern.h"
#include "cast/gltf_io.h"

namespace liondance::cast {

using anim::kHeadDancer;
using anim::kTailDancer;
using anim::Performance;
using anim::Skeleton;

std::vector<CastMember> Cast::members() const {
  return {{&head_dancer, "head_dancer"}, {&tail_dancer, "tail_dancer"}, {&costume, "costume"}};
}

namespace {

Character bind_character(const std::optional<CharacterSource>& source,
                         const std::function<CharacterAsset()>& generate, RigTarget::Part own,
                         const LionRig& rest) {
  if (!source) {
    // Through the .glb bytes, as the committed files are read: the same data either way.
    const CharacterAsset generated = generate();
    return Character(read_character_glb_bytes(character_glb_bytes(generated), generated.name), own,
                     {}, rest);
  }
  return Character(read_character(source->asset), own, source->joint_map, rest);
}

}  // namespace

Cast make_cast(const Performance& performance, const CastSources& sources) {
  const Skeleton& hs = performance.skeleton(kHeadDancer);
  const Skeleton& ts = performance.skeleton(kTailDancer);
  return Cast{bind_character(sources.head_dancer, default_dancer_asset, RigTarget::kHeadDancer,
                             dancer_rest_rig(hs)),
              bind_character(sources.tail_dancer, default_dancer_asset, RigTarget::kTailDancer,
                             dancer_rest_rig(ts)),
              bind_character(
                  sources.costume,
                  [&] {
                    return generate_lion_costume(
                        default_costume_bind_rig(),
                        sources.scheme ? *sources.scheme : default_costume_scheme());
                  },
                  RigTarget::kHeadDancer, costume_bind_rig(hs, ts))};
}

}  // namespace liondance::cast
