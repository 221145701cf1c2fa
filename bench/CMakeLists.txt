# Google Benchmark programs (not tests): run them by hand, see docs/planner.md for the table.
add_executable(planner_bench planner_bench.cpp)
target_link_libraries(planner_bench PRIVATE liondance::planner liondance::shot benchmark::benchmark)
target_include_directories(planner_bench PRIVATE ${PROJECT_SOURCE_DIR})
liondance_target_defaults(planner_bench)

# Raw Embree incoherent ray throughput vs the path tracer's rays/s (docs/render.md).
add_executable(embree_rays_bench embree_rays_bench.cpp)
target_link_libraries(embree_rays_bench PRIVATE liondance::render embree TBB::tbb
                      benchmark::benchmark)
target_include_directories(embree_rays_bench PRIVATE ${PROJECT_SOURCE_DIR})
liondance_target_defaults(embree_rays_bench)

# The path tracer's rays/s on the small reference scene, 1 to 8 threads (docs/render.md).
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE liondance::render benchmark::benchmark)
target_include_directories(render_bench PRIVATE ${PROJECT_SOURCE_DIR})
liondance_target_defaults(render_bench)

# The animator: pose_at per frame and building a Performance (docs/anim.md).
add_executable(anim_bench anim_bench.cpp)
target_link_libraries(anim_bench PRIVATE liondance::anim liondance::shot liondance::pipeline
  benchmark::benchmark)
target_include_directories(anim_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(anim_bench PRIVATE LIONDANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
liondance_target_defaults(anim_bench)

# One frame posed and skinned: both dancers and the costume, default assets (docs/cast.md,
# "Benchmark"; budget 5 ms).
target_sources(anim_bench PRIVATE skinning_bench.cpp)
target_link_libraries(anim_bench PRIVATE liondance::cast)

# A frame with and without 100k hair strands, interleaved, and the time ratio (docs/render.md).
add_executable(fur_bench fur_bench.cpp)
target_link_libraries(fur_bench PRIVATE liondance::render)
target_include_directories(fur_bench PRIVATE ${PROJECT_SOURCE_DIR})
liondance_target_defaults(fur_bench)

# One hair strand, ours, for bench/cycles/hair_compare.py (against Cycles' Principled Hair).
add_executable(hair_strand cycles/hair_strand.cpp)
target_link_libraries(hair_strand PRIVATE liondance::render)
target_include_directories(hair_strand PRIVATE ${PROJECT_SOURCE_DIR})
liondance_target_defaults(hair_strand)
