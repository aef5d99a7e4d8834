wearlab_add_test_suite(aibo_tests
  SOURCES
    walk/leg_kinematics_test.cc
    walk/robot_description_test.cc
    walk/gait_genes_test.cc
    walk/foot_locus_test.cc
    walk/walk_engine_test.cc
    validation/lap_log_test.cc
    urbi/urbi_protocol_test.cc
    urbi/urbi_client_test.cc
    urbi/urbi_server_test.cc
    urbi/robot_driver_test.cc
    validation/validation_test.cc
    validation/calibration_test.cc
    sim/simulated_robot_test.cc
    sim/trial_test.cc
    sim/live_simulation_test.cc
  LIBS wearlab_aibo urdfdom::urdfdom_model)
