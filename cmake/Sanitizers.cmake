# LIONDANCE_SANITIZE="address,undefined" builds every target with those sanitizers (clang or GCC);
# any report aborts the process, so a test that trips one fails. LIONDANCE_FUZZ=ON (clang only)
# adds libFuzzer's coverage instrumentation to everything and builds the fuzz targets in
# tests/fuzz. scripts/sanitize configures both in build-sanitize/.

set(LIONDANCE_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")
option(LIONDANCE_FUZZ "Build the libFuzzer targets (clang)" OFF)

if(LIONDANCE_SANITIZE)
  add_compile_options(-fsanitize=${LIONDANCE_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${LIONDANCE_SANITIZE})
endif()

if(LIONDANCE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LIONDANCE_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
