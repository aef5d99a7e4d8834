find_package(GTest REQUIRED)
include(GoogleTest)

# wearlab_add_test_suite(NAME SOURCES... LIBS ...): one test executable per library,
# one source file per unit; every TEST becomes one ctest test, labelled with the suite's name
# (`ctest -L '^wear_tests$'` runs one suite).
function(wearlab_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main wearlab_warnings)
  target_compile_definitions(${name} PRIVATE
    WEARLAB_DATA_DIR="${WEARLAB_DATA_DIR}"
    WEARLAB_SHARED_DIR="${WEARLAB_SHARED_DIR}"
    WEARLAB_BINARY="$<TARGET_FILE:wearlab>"
    WEARLAB_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "WEARLAB_TEST=1" LABELS ${name})
endfunction()

file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
add_subdirectory(io)
add_subdirectory(physics)
add_subdirectory(wear)
add_subdirectory(deal)
add_subdirectory(aibo)
add_subdirectory(study)
add_subdirectory(view)
add_subdirectory(cli)
add_subdirectory(bench)
