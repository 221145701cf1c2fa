#pragma once
// The characters of a shot: the head dancer, the tail dancer and the lion costume, each bound
// to the performance's rig. The generated assets (asset_generator.h) unless the shot names
// its own rigged glTF files.

#include <filesystem>
#include <optional>
#include <vector>

#include "anim/performance.h"
#include "cast/character.h"
#include "cast/skinning.h"

namespace liondance::cast {

struct CostumeScheme;  // costume_pattern.h

// A user's character: a .glb / .gltf path and the map from its joint names to rig targets.
struct CharacterSource {
  std::filesystem::path asset;
  JointMap joint_map;
};

struct CastSources {
  std::optional<CharacterSource> head_dancer, tail_dancer, costume;  // nullopt: generated
  // The generated costume's colours (costume_pattern.h); nullptr: the default scheme.
  const CostumeScheme* scheme = nullptr;
};

struct Cast {
  Character head_dancer;
  Character tail_dancer;
  Character costume;

  // Skinning order (and mesh name prefixes): head_dancer, tail_dancer, costume.
  std::vector<CastMember> members() const;
};

// Binds each character against the performance's skeletons: dancers against their rest pose at
// the origin, the costume against costume_bind_rig. Throws std::runtime_error (unreadable
// asset) or std::invalid_argument (bad joint map), naming the file.
Cast make_cast(const anim::Performance& performance, const CastSources& sources = {});

}  // namespace liondance::cast
