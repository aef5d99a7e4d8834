# the Python module's tests: pytest under /usr/bin/python3 with PYTHONPATH=build/python; the
# driver exits 77 (a skip, with its reason) when the module was not built or pytest is missing
if(EXISTS /usr/bin/python3)
  add_test(NAME PythonModule.Pytest
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py
      ${PROJECT_BINARY_DIR}/python ${CMAKE_CURRENT_SOURCE_DIR}/wearlab_module_test.py)
  set_tests_properties(PythonModule.Pytest PROPERTIES
    SKIP_RETURN_CODE 77
    TIMEOUT 900
    ENVIRONMENT "WEARLAB_BINARY=$<TARGET_FILE:wearlab>;WEARLAB_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp;WEARLAB_TEST=1")
endif()
