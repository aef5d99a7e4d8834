# wearlab_study: study specs, the runner, CSV/JSON writers and statistics (DESIGN.md).
add_library(wearlab_study STATIC
  statistics.cc
  study_spec.cc
  output_files.cc
  shell_command.cc
  study_runner.cc
  study_report.cc
  study.cc
  provenance.cc
  shard.cc
  merge.cc
  mpi_runner.cc
)
target_include_directories(wearlab_study PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(wearlab_study PUBLIC wearlab_aibo nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE wearlab_warnings tomlplusplus::tomlplusplus CLI11::CLI11 assimp::assimp)
if(WEARLAB_HAVE_MPI)
  target_link_libraries(wearlab_study PRIVATE MPI::MPI_C)
  set_property(SOURCE mpi_runner.cc APPEND PROPERTY COMPILE_DEFINITIONS
    WEARLAB_HAVE_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)  # the C API only
endif()

# provenance.cc: how this build was made, for meta.json. urdfdom installs no version file, so
# its version comes from pkg-config at configure time ("unknown" without pkg-config).
find_package(PkgConfig QUIET)
set(wearlab_urdfdom_version "unknown")
if(PKG_CONFIG_FOUND)
  execute_process(COMMAND ${PKG_CONFIG_EXECUTABLE} --modversion urdfdom
    OUTPUT_VARIABLE wearlab_urdfdom_pc_version OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(wearlab_urdfdom_pc_version)
    set(wearlab_urdfdom_version "${wearlab_urdfdom_pc_version}")
  endif()
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" wearlab_build_type_upper)
set_property(SOURCE provenance.cc APPEND PROPERTY COMPILE_DEFINITIONS
  WEARLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  WEARLAB_CXX_COMPILER_ID="${CMAKE_CXX_COMPILER_ID}"
  WEARLAB_CXX_COMPILER_VERSION="${CMAKE_CXX_COMPILER_VERSION}"
  WEARLAB_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  WEARLAB_CXX_FLAGS="${CMAKE_CXX_FLAGS}"
  WEARLAB_BUILD_TYPE_FLAGS="${CMAKE_CXX_FLAGS_${wearlab_build_type_upper}}"
  WEARLAB_URDFDOM_VERSION="${wearlab_urdfdom_version}"
  WEARLAB_URDFDOM_HEADERS_VERSION="${urdfdom_headers_VERSION}")
