liondance_test(shot_test SOURCES shot_test.cpp LIBS liondance::shot)
