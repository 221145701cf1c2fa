liondance_test(cli_test SOURCES cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(cli_test liondance)

# liondance animate / assets (runs the binary; exports, reports, bad shot fields).
liondance_test(animate_cli_test SOURCES animate_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(animate_cli_test liondance)
