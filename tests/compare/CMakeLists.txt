# liondance compare: idiff thresholds, FLIP, the statistical test, sequence reports, and the
# real binary's exit codes.
liondance_test(compare_test PREFIX "compare." SOURCES compare_test.cpp
  LIBS liondance::compare OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
add_dependencies(compare_test liondance)
