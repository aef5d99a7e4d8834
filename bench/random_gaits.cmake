# random_gaits: gene vectors drawn from the safe ranges, each walked once; every result finite
# or flagged, never an exception (bench/random_gaits.cc). A plain program, not a benchmark.
add_executable(random_gaits ${CMAKE_CURRENT_LIST_DIR}/random_gaits.cc)
target_link_libraries(random_gaits PRIVATE wearlab_aibo wearlab_warnings)
target_compile_definitions(random_gaits PRIVATE WEARLAB_DATA_DIR="${WEARLAB_DATA_DIR}")
