# Fuzz targets: the readers of hostile input (shot files, glTF scenes, frame lists, frames on
# disk). With LIONDANCE_FUZZ (clang) each is a libFuzzer binary (scripts/fuzz runs them for a
# bounded time); otherwise each is linked with replay_main.cpp. Either way CTest runs every
# target once over its seed corpus and its regressions (inputs that once crashed it).

function(liondance_fuzz_target name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  if(LIONDANCE_FUZZ)
    add_executable(${name}_fuzz ${name}_fuzz.cpp)
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
    set(flags -runs=0)
  else()
    add_executable(${name}_fuzz ${name}_fuzz.cpp replay_main.cpp)
    set(flags "")
  endif()
  target_include_directories(${name}_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name}_fuzz PRIVATE ${F_LIBS})
  liondance_target_defaults(${name}_fuzz)
  add_test(NAME fuzz_corpus_${name}
           COMMAND ${name}_fuzz ${flags} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
endfunction()

liondance_fuzz_target(shot_reader LIBS liondance::shot)
liondance_fuzz_target(frame_list LIBS liondance::pipeline)
liondance_fuzz_target(frame_check LIBS liondance::pipeline)
liondance_fuzz_target(gltf_scene LIBS liondance::render)
