# mujoco_replay_bench: MuJoCo replaying the trial's joint targets beside the full trial (the
# speed target of docs/performance.md). Optional: built only when Debian's libmujoco-dev (with
# libqhull-dev, which it needs) is installed; nothing else in the build needs MuJoCo.
if(WEARLAB_BUILD_MUJOCO_BENCH)
  find_package(mujoco 2.2 CONFIG QUIET)
  find_library(WEARLAB_QHULL_LIBRARY NAMES qhull_r)
  if(mujoco_FOUND AND WEARLAB_QHULL_LIBRARY)
    message(STATUS "wearlab: MuJoCo ${mujoco_VERSION} found: building bench/mujoco_replay_bench")
    wearlab_add_bench(mujoco_replay_bench
      SOURCES ${CMAKE_CURRENT_LIST_DIR}/mujoco_replay_bench.cc
              ${CMAKE_CURRENT_LIST_DIR}/trial_replay.cc
      LIBS wearlab_aibo mujoco::mujoco)
  else()
    message(STATUS "wearlab: MuJoCo or qhull not found (apt-get install libmujoco-dev "
                   "libqhull-dev): bench/mujoco_replay_bench is not built")
  endif()
else()
  message(STATUS "wearlab: WEARLAB_BUILD_MUJOCO_BENCH is OFF: "
                 "bench/mujoco_replay_bench is not built")
endif()
