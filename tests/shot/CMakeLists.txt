liondance_test(shot_test SOURCES shot_test.cpp finish_test.cpp set_sky_camera_test.cpp LIBS liondance::shot nlohmann_json::nlohmann_json)

# The committed shot files against scenes/shot.schema.json (python3-jsonschema).
add_test(NAME shot_schema COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-shot-schema)
