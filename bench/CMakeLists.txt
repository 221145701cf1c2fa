# Google Benchmark programs (not tests): run them by hand, see docs/planner.md for the table.
add_executable(planner_bench planner_bench.cpp)
target_link_libraries(planner_bench PRIVATE liondance::planner benchmark::benchmark)
target_include_directories(planner_bench PRIVATE ${PROJECT_SOURCE_DIR})
liondance_target_defaults(planner_bench)
