# wearlab_physics: URDF (urdfdom) + meshes (assimp) -> Bullet btMultiBody world (see DESIGN.md).
add_library(wearlab_physics STATIC
  mesh_loader.cc
  robot_model.cc
  heading_friction_solver.cc
  world.cc
  joint_limit_constraint.cc
  rotor_constraint.cc
  pd_servo.cc
  health.cc
  stand_check.cc
)
target_include_directories(wearlab_physics PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(wearlab_physics
  PUBLIC wearlab_bullet Eigen3::Eigen urdfdom::urdfdom_model assimp::assimp
  PRIVATE wearlab_warnings)
