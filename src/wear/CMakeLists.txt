# wearlab_wear: servo electrical, thermal and wear/damage model integrated with CVODE
# (docs/servo-model.md). Knows no Bullet and no robot geometry.
add_library(wearlab_wear STATIC
  servo_params.cc
  motor.cc
  thermal.cc
  damage.cc
  servo_ode.cc
  rainflow.cc
  gear_fatigue.cc
  servo_bank.cc
  load_profile.cc
)
target_include_directories(wearlab_wear PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(wearlab_wear
  PUBLIC SUNDIALS::cvode SUNDIALS::nvecserial
  PRIVATE tomlplusplus::tomlplusplus wearlab_warnings)
