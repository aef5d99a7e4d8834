# trial_bench: the two-lap trial of thesis-gen002 on one core (physics steps per second,
# real-time factor, and the split of its time between physics, servo model and walk engine);
# see bench/trial_bench.cc
wearlab_add_bench(trial_bench
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/trial_bench.cc ${CMAKE_CURRENT_LIST_DIR}/trial_replay.cc
  LIBS wearlab_aibo)
