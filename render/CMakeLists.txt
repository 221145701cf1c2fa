# The path tracer. It renders meshes, materials, lights and a camera; it knows nothing of lions.
add_library(liondance_render
  library_versions.cpp
)
add_library(liondance::render ALIAS liondance_render)
target_include_directories(liondance_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(liondance_render
  PUBLIC liondance::core
  PRIVATE embree OpenEXR::OpenEXR OpenImageIO::OpenImageIO OpenColorIO::OpenColorIO TBB::tbb)
liondance_target_defaults(liondance_render)
