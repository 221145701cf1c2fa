# The render farm: a shot's frames split into chunks, a job array per submission (Slurm, or
# child processes on this machine), per-task logs and exit records, status, and the assemble
# step that verifies every frame and writes the review outputs and a manifest.
add_library(liondance_farm
  assemble.cpp
  chunks.cpp
  farm_state.cpp
  job_script.cpp
  local_engine.cpp
  shell.cpp
  submit.cpp
  slurm.cpp
  status.cpp
)
add_library(liondance::farm ALIAS liondance_farm)
target_include_directories(liondance_farm PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(liondance_farm
  PUBLIC liondance::pipeline liondance::shot liondance::core
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt liondance::render)
liondance_target_defaults(liondance_farm)
