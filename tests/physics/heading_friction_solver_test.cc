#include "physics/heading_friction_solver.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "physics/pd_servo.h"
#include "physics/world.h"
#include "physics_test_support.h"

namespace wearlab::physics {
namespace {

using testing::data_path;
using testing::kG;

// rotation about the vertical by `yaw_rad`
Eigen::Quaterniond yaw(double yaw_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
}

// A box turned 30° about the vertical and sliding along, across and diagonally to its own
// heading decelerates at mu g (mu = 0.5 link x 1.0 ground) straight against its velocity, as
// Coulomb friction does, with the rows along its heading as with Bullet's world axes.
TEST(HeadingFrictionSolver, SlidingBoxDeceleratesAtMuGAgainstItsVelocity) {
  const RobotModel model = load_robot_model(data_path("box.urdf"));
  const double mu = 0.5;
  for (double direction_rad : {0.0, std::numbers::pi / 2, std::numbers::pi / 4, 2.0}) {
    const Eigen::Vector3d direction(std::cos(direction_rad), std::sin(direction_rad), 0.0);
    World world(model,
                WorldSettings{.ground_friction = 1.0, .friction_rows = FrictionRows::kHeading},
                InitialState{.base_position_m = {0, 0, 0.05},
                             .base_orientation = yaw(std::numbers::pi / 6),
                             .base_linear_velocity_m_s = 2.0 * direction});
    for (int k = 0; k < 200; ++k) world.step();
    const Eigen::Vector3d v = world.base_linear_velocity_m_s();
    EXPECT_NEAR(v.dot(direction), 2.0 - mu * kG * 0.2, 0.02 * mu * kG * 0.2) << direction_rad;
    EXPECT_NEAR(v.cross(direction).norm(), 0.0, 1e-4) << direction_rad;
    EXPECT_TRUE(testing::no_step_warnings(world));
  }
}

// where the test quadruped lands after a shove that makes its paws slip, in its own start
// frame (position [m] and heading change [rad]), for a start turned by `yaw_rad`
Eigen::Vector3d shoved_quadruped(double yaw_rad, FrictionRows rows) {
  const RobotModel model = load_robot_model(data_path("quadruped.urdf"));
  const std::vector<double> pose = testing::quadruped_pose();
  const Eigen::Quaterniond turn = yaw(yaw_rad);
  // a shove of 0.6 m/s at 60° to the heading and a spin of 2 rad/s
  const Eigen::Vector3d shove_m_s = turn * Eigen::Vector3d(0.3, 0.52, 0.0);
  World world(model, WorldSettings{.friction_rows = rows},
              InitialState{.base_position_m = {0, 0, testing::quadruped_stand_height_m()},
                           .base_orientation = turn,
                           .base_linear_velocity_m_s = shove_m_s,
                           .base_angular_velocity_rad_s = {0, 0, 2.0},
                           .joint_positions = pose});
  const std::vector<PdServo> servos = testing::make_servos(model, 10.0, 0.05);
  for (int k = 0; k < 1500; ++k) testing::servo_step(world, servos, pose);
  const Eigen::Vector3d p = turn.inverse() * world.base_position_m();
  return {p.x(), p.y(), world.base_rpy_rad().z() - yaw_rad};
}

// Physics does not depend on which way the world's axes point: the shoved quadruped slides,
// spins and settles to the same place in its own frame whether it starts facing 0, 30° or
// -45°, with the friction rows along its heading (to rounding, 1e-9); with Bullet's rows along
// the world's axes the same shove ends 3 mm away at 30° from where it ends at 0.
TEST(HeadingFrictionSolver, ShovedQuadrupedEndsTheSameAtEveryHeading) {
  const Eigen::Vector3d at_zero = shoved_quadruped(0.0, FrictionRows::kHeading);
  EXPECT_GT(at_zero.head<2>().norm(), 0.01);  // it did slide
  for (double yaw_rad : {std::numbers::pi / 6, -std::numbers::pi / 4}) {
    const Eigen::Vector3d turned = shoved_quadruped(yaw_rad, FrictionRows::kHeading);
    EXPECT_NEAR((turned - at_zero).head<2>().norm(), 0.0, 1e-9) << yaw_rad;
    EXPECT_NEAR(std::remainder(turned.z() - at_zero.z(), 2 * std::numbers::pi), 0.0, 1e-9)
        << yaw_rad;
  }
  const Eigen::Vector3d world_zero = shoved_quadruped(0.0, FrictionRows::kWorldAxes);
  const Eigen::Vector3d world_turned =
      shoved_quadruped(std::numbers::pi / 6, FrictionRows::kWorldAxes);
  EXPECT_GT((world_turned - world_zero).head<2>().norm(), 1e-3);
  EXPECT_GT(std::abs(world_turned.z() - world_zero.z()), 1e-3);
}

}  // namespace
}  // namespace wearlab::physics
