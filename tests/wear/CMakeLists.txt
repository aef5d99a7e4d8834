# wear_tests: the servo model, one file per unit of src/wear
set(wear_test_sources
  servo_layout_test.cc
  servo_params_test.cc
  motor_test.cc
  thermal_test.cc
  damage_test.cc
  rainflow_test.cc
  gear_fatigue_test.cc
  servo_ode_test.cc
  servo_bank_test.cc
  load_profile_test.cc
)
wearlab_add_test_suite(wear_tests SOURCES ${wear_test_sources}
  LIBS wearlab_wear nlohmann_json::nlohmann_json Threads::Threads)
