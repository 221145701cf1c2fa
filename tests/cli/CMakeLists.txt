liondance_test(cli_test SOURCES cli_test.cpp performers_cli_test.cpp high_stand_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(cli_test liondance)

# liondance animate / assets (runs the binary; exports, reports, bad shot fields).
liondance_test(animate_cli_test SOURCES animate_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(animate_cli_test liondance)

# liondance render (runs the binary on a tiny shot: frames, resume after a kill, errors).
liondance_test(render_cli_test SOURCES render_cli_test.cpp render_extremes_cli_test.cpp
  set_sky_cli_test.cpp
  LIBS liondance::pipeline nlohmann_json::nlohmann_json OpenEXR::OpenEXR)
add_dependencies(render_cli_test liondance)
