liondance_test(anim_test SOURCES skeleton_test.cpp ik_test.cpp quality_test.cpp performance_test.cpp jump_test.cpp
  default_shot_test.cpp shot_animation_test.cpp high_stand_test.cpp
  LIBS liondance::anim liondance::shot)
