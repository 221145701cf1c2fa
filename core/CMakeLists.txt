# Small pieces every stage may use (file output); nothing domain-specific lives here.
add_library(liondance_core atomic_file.cpp markup.cpp process.cpp)
add_library(liondance::core ALIAS liondance_core)
target_include_directories(liondance_core PUBLIC ${PROJECT_SOURCE_DIR})
liondance_target_defaults(liondance_core)
