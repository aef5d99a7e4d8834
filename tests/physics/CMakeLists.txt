wearlab_add_test_suite(physics_tests
  SOURCES
    mesh_loader_test.cc
    robot_model_test.cc
    world_test.cc
    pd_servo_test.cc
    rotor_constraint_test.cc
    joint_limit_constraint_test.cc
    health_test.cc
    stand_check_test.cc
  LIBS wearlab_physics)
