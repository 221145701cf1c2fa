# The shot pipeline: a shot file to frames (plan cache, stage, camera, per-frame scenes), frame
# lists, frame checks and digests, the render log, and the review outputs (preview movie, contact sheet).
add_library(liondance_pipeline
  frame_check.cpp
  frame_digest.cpp
  frame_list.cpp
  render_log.cpp
  performance_cache.cpp
  plan_cache.cpp
  planning.cpp
  production.cpp
  review.cpp
  stage.cpp
)
add_library(liondance::pipeline ALIAS liondance_pipeline)
target_include_directories(liondance_pipeline PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(liondance_pipeline
  PUBLIC liondance::shot liondance::anim liondance::cast liondance::render liondance::planner
         liondance::core
  PRIVATE OpenEXR::OpenEXR nlohmann_json::nlohmann_json)
liondance_target_defaults(liondance_pipeline)
