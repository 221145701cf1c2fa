# Image comparison for regression tests: idiff thresholds, FLIP, a statistical test, and
# sequence reports. docs/compare.md has the metrics.
add_library(liondance_compare
  compare.cpp
  difference.cpp
  flip.cpp
  html_report.cpp
  image.cpp
  statistical.cpp
)
add_library(liondance::compare ALIAS liondance_compare)
target_include_directories(liondance_compare PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(liondance_compare
  PUBLIC liondance::core
)
liondance_target_defaults(liondance_compare)
