liondance_test(render_test SOURCES library_versions_test.cpp LIBS liondance::render)
