# The animator's motion: footsteps to posed dancers as a function of time. Knows nothing of
# the characters (cast/) or of rendering.
add_library(liondance_anim
  skeleton.cpp
  ik.cpp
  rhythm.cpp
  body.cpp
  performance.cpp
  timeline.cpp
  trajectory.cpp
  flight.cpp
  keys.cpp
  posture.cpp
  grip.cpp
  high_stand.cpp
  legs.cpp
  quality.cpp
)
add_library(liondance::anim ALIAS liondance_anim)
target_include_directories(liondance_anim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(liondance_anim PUBLIC liondance::core liondance::planner)
liondance_target_defaults(liondance_anim)
