# Small pieces every stage may use (file output, child processes, the image seam); nothing
# domain-specific lives here.
add_library(liondance_core atomic_file.cpp image_io.cpp markup.cpp process.cpp)
add_library(liondance::core ALIAS liondance_core)
target_include_directories(liondance_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(liondance_core PRIVATE ${CMAKE_DL_LIBS})
liondance_target_defaults(liondance_core)

# The OpenImageIO plugin (core/image_io.h): loaded at run time, found beside the executables at
# ../lib/liondance/ in the build tree and in an installed tree alike.
add_library(liondance_oiio MODULE oiio_plugin.cpp)
target_include_directories(liondance_oiio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(liondance_oiio PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(liondance_oiio PROPERTIES
  OUTPUT_NAME liondance-oiio PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/liondance
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
liondance_target_defaults(liondance_oiio)
target_compile_definitions(liondance_core PRIVATE
  LIONDANCE_OIIO_PLUGIN_BUILD_PATH="$<TARGET_FILE:liondance_oiio>")
# Whatever links core can read images: build the plugin with it.
add_dependencies(liondance_core liondance_oiio)
install(TARGETS liondance_oiio LIBRARY DESTINATION lib/liondance)
