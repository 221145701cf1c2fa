liondance_test(cli_test SOURCES cli_test.cpp LIBS)
add_dependencies(cli_test liondance)
