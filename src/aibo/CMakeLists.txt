# wearlab_aibo: everything ERS-7 (see DESIGN.md); depends on physics, wear and deal.
# One folder per concern; includes point one way: walk <- protocol <- sim, urbi <- validation.
add_library(wearlab_aibo STATIC
  walk/leg_kinematics.cc
  walk/gait_genes.cc
  walk/foot_locus.cc
  walk/walk_engine.cc
  protocol/course.cc
  protocol/trial_protocol.cc
  validation/lap_log.cc
  sim/simulated_robot.cc
  sim/course_scene.cc
  sim/plausibility.cc
  sim/simulated_trial_robot.cc
  sim/trial.cc
  sim/service_life.cc
  sim/live_simulation.cc
  urbi/urbi_protocol.cc
  urbi/urbi_client.cc
  urbi/urbi_server.cc
  urbi/robot_driver.cc
  validation/validation.cc
  validation/calibration.cc
)
target_include_directories(wearlab_aibo PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(wearlab_aibo PUBLIC wearlab_physics wearlab_wear wearlab_deal wearlab_io Eigen3::Eigen
  PRIVATE wearlab_warnings tomlplusplus::tomlplusplus)
