# The animator: footsteps to posed, skinned dancers and costume. Knows nothing of rendering.
add_library(liondance_anim
  asset_io.cpp
  asset_io_json.cpp
  skeleton.cpp
  ik.cpp
  rhythm.cpp
  body.cpp
  performance.cpp
  rehearsal.cpp
  quality.cpp
  # Assets, skinning and export (see docs/anim.md, "Assets, skinning and export").
  asset_generator.cpp
  cast.cpp
  character.cpp
  character_asset.cpp
  costume_stretch.cpp
  gltf_builder.cpp
  gltf_io.cpp
  lion_rig.cpp
  mesh_builder.cpp
  shot_export.cpp
  skinning.cpp
)
add_library(liondance::anim ALIAS liondance_anim)
target_include_directories(liondance_anim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(liondance_anim
  PUBLIC liondance::core liondance::planner
  PRIVATE TinyGLTF::TinyGLTF)
liondance_target_defaults(liondance_anim)
