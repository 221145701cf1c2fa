add_library(liondance_planner
  configuration.cpp
  connection_bound.cpp
  field.cpp
  high_stand.cpp
  layout.cpp
  layout_competition.cpp
  layout_fields.cpp
  flight.cpp
  legality.cpp
  move.cpp
  plan_svg.cpp
  reach_svg.cpp
  plan.cpp
  search.cpp
  troupe.cpp
)
add_library(liondance::planner ALIAS liondance_planner)
target_include_directories(liondance_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(liondance_planner PUBLIC liondance::core)
liondance_target_defaults(liondance_planner)
