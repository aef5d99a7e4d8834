wearlab_add_test_suite(physics_tests
  SOURCES
    mesh_loader_test.cc
    robot_model_test.cc
    world_test.cc
    heading_friction_solver_test.cc
    pd_servo_test.cc
    rotor_constraint_test.cc
    joint_limit_constraint_test.cc
    health_test.cc
    stand_check_test.cc
  LIBS wearlab_physics)

# `wearlab robot check` on the shipped ERS-7 and the test robots (needs /usr/bin/python3)
if(EXISTS /usr/bin/python3)
  add_test(NAME RobotCheck.ShippedAndTestRobotsLoadAndStand
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/robot_check_test.py
      --wearlab $<TARGET_FILE:wearlab> --source ${PROJECT_SOURCE_DIR}
      --tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp/robot_check)
  set_tests_properties(RobotCheck.ShippedAndTestRobotsLoadAndStand PROPERTIES TIMEOUT 120)
endif()
