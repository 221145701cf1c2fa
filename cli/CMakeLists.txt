add_executable(liondance
  animate_command.cpp
  assets_command.cpp
  compare_command.cpp
  contact_sheet.cpp
  farm_command.cpp
  performers_command.cpp
  main.cpp
  piles_command.cpp
  plan_command.cpp
  render_command.cpp
  render_gltf_command.cpp
  version_command.cpp
)
target_include_directories(liondance PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(liondance PRIVATE LIONDANCE_VERSION="${PROJECT_VERSION}")
target_link_libraries(liondance PRIVATE
  liondance::shot liondance::pipeline liondance::farm liondance::planner liondance::anim
  liondance::cast liondance::render liondance::compare CLI11::CLI11
  nlohmann_json::nlohmann_json fmt::fmt)
liondance_target_defaults(liondance)
install(TARGETS liondance RUNTIME DESTINATION bin)
