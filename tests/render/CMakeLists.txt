liondance_test(render_test SOURCES library_versions_test.cpp
  colour_test.cpp environment_map_test.cpp exr_output_test.cpp gltf_scene_test.cpp oiio_texture_test.cpp preview_test.cpp
  render_gltf_cli_test.cpp
  # Light transport (docs/render.md)
  bsdf_test.cpp bsdf_tables_test.cpp camera_test.cpp curves_test.cpp distribution_test.cpp filter_test.cpp
  hair_bsdf_test.cpp integrator_test.cpp sky_test.cpp
  limits_test.cpp
  progress_test.cpp
  renderer_test.cpp sampler_test.cpp
  LIBS liondance::render OpenImageIO::OpenImageIO TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json
  TBB::tbb)
add_dependencies(render_test liondance)

# The project's OCIO config must pass OpenColorIO's own checker (opencolorio-tools).
find_program(OCIOCHECK ociocheck REQUIRED)
add_test(NAME ociocheck_project_config
  COMMAND ${OCIOCHECK} --iconfig ${PROJECT_SOURCE_DIR}/render/ocio/config.ocio)
set_tests_properties(ociocheck_project_config PROPERTIES
  PASS_REGULAR_EXPRESSION "Validation \\*\\*[\r\n]+passed" FAIL_REGULAR_EXPRESSION "ERROR")
