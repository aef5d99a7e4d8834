# the wearlab command: one file per subcommand, all registered in main.cc
set(cli_sources
  main.cc
  trial_command.cc
  servo_command.cc
  life_command.cc
  optimize_command.cc
  study_command.cc
  plot_command.cc
  validate_command.cc
  calibrate_command.cc
  aibo_command.cc
  robot_command.cc
  view_command.cc
  report_command.cc
)
# the default study, embedded so that `wearlab study` runs without a spec file
file(READ ${PROJECT_SOURCE_DIR}/studies/quick.toml QUICK_TOML)
configure_file(quick_spec.h.in ${CMAKE_CURRENT_BINARY_DIR}/quick_spec.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/studies/quick.toml)

# what the subcommands share with the Python module (python/): data folders, gene sources, the
# trial set-up and the --json objects
add_library(wearlab_cli_core STATIC cli_support.cc command_core.cc)
target_include_directories(wearlab_cli_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(wearlab_cli_core PRIVATE WEARLAB_DATA_DIR="${WEARLAB_DATA_DIR}")
target_link_libraries(wearlab_cli_core PUBLIC wearlab_study wearlab_aibo CLI11::CLI11
  nlohmann_json::nlohmann_json PRIVATE wearlab_warnings)

add_executable(wearlab ${cli_sources})
target_include_directories(wearlab PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(wearlab PRIVATE
  WEARLAB_DATA_DIR="${WEARLAB_DATA_DIR}"
  WEARLAB_VERSION="${PROJECT_VERSION}"
  WEARLAB_GIT_COMMIT="${WEARLAB_GIT_COMMIT}")
target_link_libraries(wearlab PRIVATE wearlab_cli_core wearlab_view wearlab_study wearlab_aibo CLI11::CLI11
  nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus wearlab_warnings)
