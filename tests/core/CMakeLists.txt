liondance_test(core_test SOURCES atomic_file_test.cpp fnv_test.cpp image_io_test.cpp LIBS liondance::core)
