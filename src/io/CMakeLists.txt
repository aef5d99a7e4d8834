# wearlab_io: text formats shared by the readers of every library (CSV records). Knows no robot,
# no servo and no learner.
add_library(wearlab_io STATIC
  csv.cc
)
target_include_directories(wearlab_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(wearlab_io PRIVATE wearlab_warnings)
