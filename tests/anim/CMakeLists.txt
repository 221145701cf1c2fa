liondance_test(anim_test SOURCES asset_io_test.cpp LIBS liondance::anim TinyGLTF::TinyGLTF)
