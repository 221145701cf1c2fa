# The path tracer. It renders meshes, materials, lights and a camera; it knows nothing of lions.
add_library(liondance_render
  library_versions.cpp
  # Output side (colour management, EXR, previews): docs/colour-and-output.md
  colour.cpp
  environment_map.cpp
  exr_output.cpp
  film_output.cpp
  gltf_geometry.cpp
  gltf_lights.cpp
  gltf_materials.cpp
  gltf_scene.cpp
  oiio_texture.cpp
  output_file.cpp
  preview.cpp
  # Light transport (the path tracer's core): docs/render.md
  bsdf.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/bsdf_tables.inc
  camera.cpp
  curves.cpp
  distribution.cpp
  embree_curves.cpp
  embree_scene.cpp
  environment.cpp
  film.cpp
  filter.cpp
  hair_bsdf.cpp
  integrator.cpp
  lights.cpp
  math.cpp
  memory.cpp
  progress.cpp
  renderer.cpp
  sky.cpp
  texture.cpp
)
add_library(liondance::render ALIAS liondance_render)

# The lobes' closed forms, direction samplers and Sobol points: what the build-time integration of
# the BSDF albedo tables needs (render/bsdf_tables.h), so they come first.
add_library(liondance_render_lobes STATIC bsdf_tables.cpp microfacet.cpp sampler.cpp)
target_include_directories(liondance_render_lobes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(liondance_render_lobes PRIVATE TBB::tbb)
liondance_target_defaults(liondance_render_lobes)
add_executable(make_bsdf_tables tools/make_bsdf_tables.cpp)
target_link_libraries(make_bsdf_tables PRIVATE liondance_render_lobes)
set_target_properties(make_bsdf_tables PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
liondance_target_defaults(make_bsdf_tables)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/bsdf_tables.inc
  COMMAND make_bsdf_tables ${CMAKE_CURRENT_BINARY_DIR}/bsdf_tables.inc
  DEPENDS make_bsdf_tables
  COMMENT "Integrating the BSDF albedo tables")
target_include_directories(liondance_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(liondance_render PUBLIC liondance_render_lobes)
target_include_directories(liondance_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(liondance_render
  PUBLIC liondance::core
  PRIVATE embree OpenEXR::OpenEXR OpenColorIO::OpenColorIO TBB::tbb)
liondance_target_defaults(liondance_render)

# The project's OCIO config: found beside an installed executable (share/liondance/ocio), else
# in the source tree.
target_compile_definitions(liondance_render PRIVATE
  LIONDANCE_OCIO_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/ocio/config.ocio"
  LIONDANCE_VERSION="${PROJECT_VERSION}")
target_link_libraries(liondance_render PRIVATE TinyGLTF::TinyGLTF)
install(FILES ocio/config.ocio DESTINATION share/liondance/ocio)
