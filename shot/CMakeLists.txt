# Reading shot files into the stages' inputs (JSON with line numbers for every error).
add_library(liondance_shot
  field_reader.cpp
  json_source.cpp
  look.cpp
  pile_overlaps.cpp
  planner_input_json.cpp
  shot.cpp
)
add_library(liondance::shot ALIAS liondance_shot)
target_include_directories(liondance_shot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(liondance_shot
  PUBLIC liondance::core liondance::planner liondance::anim
  PRIVATE nlohmann_json::nlohmann_json)
liondance_target_defaults(liondance_shot)
