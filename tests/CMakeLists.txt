include(GoogleTest)

# liondance_test(name SOURCES... LIBS ... [PREFIX p]): one GoogleTest binary per module, in
# CTest; PREFIX goes before each test's name (so `ctest -R p` selects the module).
function(liondance_test name)
  cmake_parse_arguments(T "" "PREFIX" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    LIONDANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LIONDANCE_BINARY="$<TARGET_FILE:liondance>")
  liondance_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${T_PREFIX}")
endfunction()

add_subdirectory(core)
add_subdirectory(planner)
add_subdirectory(shot)
add_subdirectory(cli)
add_subdirectory(render)
add_subdirectory(anim)
add_subdirectory(cast)
add_subdirectory(pipeline)
add_subdirectory(farm)
add_subdirectory(compare)
add_subdirectory(fuzz)

add_test(NAME clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format)

# Reference frames of a tiny shot, rendered and compared (thresholds and the statistical test);
# LIONDANCE_UPDATE_REFERENCES=1 rewrites them on purpose.
add_test(NAME reference_frames
         COMMAND ${PROJECT_SOURCE_DIR}/tests/references/run-reference-test
                 $<TARGET_FILE:liondance> ${CMAKE_BINARY_DIR}/reference-frames)
