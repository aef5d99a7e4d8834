# the Python module's tests: pytest under /usr/bin/python3 with PYTHONPATH=build/python; the
# driver exits 77 (a skip, with its reason) when the module was not built or pytest is missing
if(EXISTS /usr/bin/python3)
  add_test(NAME PythonModule.Pytest
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py
      ${PROJECT_BINARY_DIR}/python ${CMAKE_CURRENT_SOURCE_DIR}/wearlab_module_test.py)
  set(python_test_environment
    "WEARLAB_BINARY=$<TARGET_FILE:wearlab>;WEARLAB_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp;WEARLAB_TEST=1")
  # under the sanitizers the instrumented module runs inside an uninstrumented python: the ASan
  # runtime must be loaded first (LD_PRELOAD), with the C++ runtime beside it so that ASan finds
  # the real __cxa_throw, and leak checking is off because the interpreter keeps its own objects
  # until exit (the C++ tests check the same code for leaks)
  if(WEARLAB_SANITIZE)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
      set(asan_runtime_name libclang_rt.asan-x86_64.so)
    else()
      set(asan_runtime_name libasan.so)
    endif()
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${asan_runtime_name}
      OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT EXISTS "${asan_runtime}")
      message(FATAL_ERROR "WEARLAB_SANITIZE: the ASan runtime ${asan_runtime_name} was not found "
        "(${CMAKE_CXX_COMPILER} -print-file-name gave '${asan_runtime}')")
    endif()
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
      OUTPUT_VARIABLE cxx_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND python_test_environment "LD_PRELOAD=${asan_runtime}:${cxx_runtime}"
      "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
  set_tests_properties(PythonModule.Pytest PROPERTIES
    SKIP_RETURN_CODE 77
    TIMEOUT 900
    ENVIRONMENT "${python_test_environment}")
endif()
