# liondance_target_defaults(target): warnings, and floating-point settings that keep results
# identical across machines (no contraction into FMA, no -march=native).
function(liondance_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -ffp-contract=off)
  # GCC 12 reports -Wrestrict on ordinary `"literal" + std::string` at -O3 (GCC bug 105329).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(LIONDANCE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
