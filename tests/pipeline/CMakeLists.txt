liondance_test(pipeline_test
  SOURCES frame_list_test.cpp plan_cache_test.cpp production_test.cpp frame_check_test.cpp
    frame_digest_test.cpp render_log_test.cpp stage_camera_test.cpp
  LIBS liondance::pipeline OpenImageIO::OpenImageIO)
