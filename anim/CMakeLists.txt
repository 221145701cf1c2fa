# The animator: footsteps to posed, skinned dancers and costume. Knows nothing of rendering.
add_library(liondance_anim
  asset_io.cpp
)
add_library(liondance::anim ALIAS liondance_anim)
target_include_directories(liondance_anim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(liondance_anim
  PUBLIC liondance::core liondance::planner
  PRIVATE TinyGLTF::TinyGLTF)
liondance_target_defaults(liondance_anim)
