# wearlab: wear-vs-convergence testbed for gait learning on a simulated Sony AIBO ERS-7.
cmake_minimum_required(VERSION 3.18)
project(wearlab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "build type" FORCE)
endif()

option(WEARLAB_BUILD_TESTS "build the GoogleTest suite" ON)
option(WEARLAB_BUILD_BENCH "build the benchmarks in bench/" ON)
option(WEARLAB_BUILD_MUJOCO_BENCH "build bench/mujoco_replay_bench when MuJoCo is installed" ON)
option(WEARLAB_FUZZ "build the libFuzzer targets in fuzz/ (clang only; docs/hardening.md)" OFF)
option(WEARLAB_SANITIZE "build everything with -fsanitize=address,undefined (scripts/sanitize.sh)" OFF)

# every object file instrumented for the fuzzer and the sanitizers; the fuzz targets add
# libFuzzer's main at link time (fuzz/CMakeLists.txt)
if(WEARLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "WEARLAB_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(WEARLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
option(WEARLAB_PYTHON "build the Python module wearlab into build/python when pybind11 is installed" ON)

# every dependency comes from Debian 12 packages (see README.md for why each is there)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(urdfdom_headers REQUIRED)
find_package(assimp REQUIRED)
find_package(SUNDIALS REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# the Python module (docs/python.md): pybind11-dev and python3-dev for /usr/bin/python3; without
# them the rest builds as before. Its libraries go into a shared object, so code is PIC.
if(WEARLAB_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    message(STATUS "wearlab: Python module on (pybind11 ${pybind11_VERSION}, ${Python3_EXECUTABLE}) -> build/python")
  else()
    message(STATUS "wearlab: Python module off: needs pybind11-dev and python3-dev (apt-get install pybind11-dev python3-dev)")
    set(WEARLAB_PYTHON OFF)
  endif()
endif()

# MPI (Debian's Open MPI: libopenmpi-dev, openmpi-bin) for studies over many machines
# (docs/scaling.md). AUTO: on when found; ON: required; OFF: never. Without it `wearlab study`
# runs on one machine (threads, or --shard I/N for job arrays).
set(WEARLAB_MPI "AUTO" CACHE STRING "build the MPI study runner: AUTO (when found), ON or OFF")
set_property(CACHE WEARLAB_MPI PROPERTY STRINGS AUTO ON OFF)
set(WEARLAB_HAVE_MPI OFF)
if(NOT WEARLAB_MPI STREQUAL "OFF")
  find_package(MPI COMPONENTS C QUIET)
  if(MPI_C_FOUND)
    set(WEARLAB_HAVE_MPI ON)
    message(STATUS "wearlab: MPI study runner on (${MPI_C_LIBRARIES}; mpiexec: ${MPIEXEC_EXECUTABLE})")
  elseif(WEARLAB_MPI STREQUAL "ON")
    message(FATAL_ERROR "wearlab: WEARLAB_MPI=ON but no MPI was found: install libopenmpi-dev and "
      "openmpi-bin (scripts/install-deps.sh), or configure with -DWEARLAB_MPI=OFF or AUTO")
  else()
    message(STATUS "wearlab: MPI not found, the MPI study runner is off (install libopenmpi-dev "
      "openmpi-bin for it; --shard I/N works without)")
  endif()
endif()

# the trial viewer (docs/viewer.md): three.js from npm, pinned in web/package-lock.json and
# installed by `npm ci` at build time, is embedded so that every viewer page inlines it. AUTO: on
# when npm is found; ON: required; OFF: never (then `wearlab view` says how to enable it).
set(WEARLAB_VIEWER "AUTO" CACHE STRING "bundle three.js for the trial viewer: AUTO (when npm is found), ON or OFF")
set_property(CACHE WEARLAB_VIEWER PROPERTY STRINGS AUTO ON OFF)
set(WEARLAB_HAVE_VIEWER OFF)
if(NOT WEARLAB_VIEWER STREQUAL "OFF")
  find_program(WEARLAB_NPM npm)
  if(WEARLAB_NPM)
    set(WEARLAB_HAVE_VIEWER ON)
    message(STATUS "wearlab: trial viewer on (three.js from web/package-lock.json via ${WEARLAB_NPM})")
  elseif(WEARLAB_VIEWER STREQUAL "ON")
    message(FATAL_ERROR "wearlab: WEARLAB_VIEWER=ON but npm was not found: install npm "
      "(scripts/install-deps.sh), or configure with -DWEARLAB_VIEWER=OFF or AUTO")
  else()
    message(STATUS "wearlab: npm not found, the trial viewer is off (install npm for it)")
  endif()
else()
  message(STATUS "wearlab: trial viewer off (WEARLAB_VIEWER=OFF)")
endif()

# Bullet: Debian's double-precision build, linked by name (its BulletConfig.cmake uses
# relative paths; see ../shared/references/physics-performance.md §3.1, §7)
find_path(BULLET_DOUBLE_INCLUDE_DIR btBulletDynamicsCommon.h PATH_SUFFIXES bullet REQUIRED)
foreach(lib BulletDynamics BulletCollision LinearMath)
  find_library(BULLET_${lib}_LIBRARY NAMES ${lib}-float64 REQUIRED)
endforeach()
add_library(wearlab_bullet INTERFACE)
target_include_directories(wearlab_bullet SYSTEM INTERFACE ${BULLET_DOUBLE_INCLUDE_DIR})
target_compile_definitions(wearlab_bullet INTERFACE BT_USE_DOUBLE_PRECISION)
target_link_libraries(wearlab_bullet INTERFACE
  ${BULLET_BulletDynamics_LIBRARY} ${BULLET_BulletCollision_LIBRARY} ${BULLET_LinearMath_LIBRARY})

# warnings on for the project's own code
add_library(wearlab_warnings INTERFACE)
target_compile_options(wearlab_warnings INTERFACE -Wall -Wextra -Wpedantic)

# where the robot descriptions and studies live, and the project's read-only shared data
set(WEARLAB_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}" CACHE PATH "folder holding robots/ and studies/")
set(WEARLAB_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "the project's shared data")

# git commit for meta.json
execute_process(COMMAND git rev-parse HEAD WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  OUTPUT_VARIABLE WEARLAB_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT WEARLAB_GIT_COMMIT)
  set(WEARLAB_GIT_COMMIT "unknown")
endif()

# libraries in dependency order: cli -> {study, view} -> aibo -> {physics, wear, deal}; aibo
# and view read CSV through io
add_subdirectory(src/io)
add_subdirectory(src/physics)
add_subdirectory(src/wear)
add_subdirectory(src/deal)
add_subdirectory(src/aibo)
add_subdirectory(src/study)
add_subdirectory(src/view)
add_subdirectory(src/cli)
if(WEARLAB_PYTHON)
  add_subdirectory(python)
endif()

if(WEARLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(tests/python)
endif()
if(WEARLAB_FUZZ)
  add_subdirectory(fuzz)
endif()
if(WEARLAB_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
