# the Python module `wearlab` (docs/python.md), importable with PYTHONPATH=build/python
pybind11_add_module(wearlab_python MODULE wearlab_module.cc)
set_target_properties(wearlab_python PROPERTIES
  OUTPUT_NAME wearlab
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_compile_definitions(wearlab_python PRIVATE
  WEARLAB_VERSION="${PROJECT_VERSION}"
  WEARLAB_GIT_COMMIT="${WEARLAB_GIT_COMMIT}")
target_link_libraries(wearlab_python PRIVATE wearlab_cli_core wearlab_study wearlab_aibo
  nlohmann_json::nlohmann_json wearlab_warnings)
