# The characters the motion drives (docs/cast.md): rigged assets, binding them to the rig,
# skinning, costume stretch, and the animated shot as glTF.
add_library(liondance_cast
  asset_generator.cpp
  asset_io.cpp
  asset_io_json.cpp
  cast.cpp
  character.cpp
  character_asset.cpp
  costume_pattern.cpp
  costume_stretch.cpp
  gltf_builder.cpp
  gltf_io.cpp
  groom.cpp
  groom_regions.cpp
  lion_head.cpp
  lion_rig.cpp
  mesh_builder.cpp
  png_writer.cpp
  shot_export.cpp
  skinning.cpp
)
add_library(liondance::cast ALIAS liondance_cast)
target_include_directories(liondance_cast PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(liondance_cast
  PUBLIC liondance::anim liondance::core
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
liondance_target_defaults(liondance_cast)
