#include "physics/health.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include "physics/world.h"
#include "physics_test_support.h"

namespace wearlab::physics {
namespace {

using testing::data_path;

HealthLimits fall_limits() {
  return HealthLimits{
      .forbidden_contact_links = {"trunk", "head"}, .max_roll_rad = 0.8, .max_pitch_rad = 0.8};
}

InitialState standing() {
  return InitialState{.base_position_m = {0, 0, testing::quadruped_stand_height_m() + 0.002},
                      .joint_positions = testing::quadruped_pose()};
}

// a quadruped standing on PD servos is healthy at every step
TEST(Health, StandingRobotIsOk) {
  const RobotModel model = load_robot_model(data_path("quadruped.urdf"));
  const HealthMonitor monitor(model, fall_limits());
  World world(model, {}, standing());
  const std::vector<PdServo> servos = testing::make_servos(model, 10.0, 0.05);
  for (int k = 0; k < 2000; ++k) {
    testing::servo_step(world, servos, testing::quadruped_pose());
    const HealthReport report = monitor.check(world);
    ASSERT_TRUE(report.ok()) << k << ": " << monitor.describe(report);
  }
  EXPECT_TRUE(testing::no_step_warnings(world));
}

// a quadruped dropped upside down lands on its back, and the trunk touching is reported
TEST(Health, UpsideDownLandingIsReportedAsTrunkContact) {
  const RobotModel model = load_robot_model(data_path("quadruped.urdf"));
  const HealthMonitor monitor(model, HealthLimits{.forbidden_contact_links = {"trunk"}});
  World world(model, {},
              InitialState{.base_position_m = {0, 0, 0.1},
                           .base_orientation = Eigen::Quaterniond(
                               Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()))});
  HealthReport report;
  for (int k = 0; k < 1000 && report.ok(); ++k) {
    world.step();
    report = monitor.check(world);
  }
  ASSERT_EQ(report.status, HealthStatus::kForbiddenContact);
  EXPECT_EQ(report.index, model.link_index("trunk"));
  EXPECT_EQ(monitor.describe(report), "link 'trunk' touches the ground");
  EXPECT_EQ(health_status_name(report.status), "forbidden_contact");
  EXPECT_TRUE(testing::no_step_warnings(world));
}

// the head is merged into the trunk's body, yet its contact is told apart from the trunk's:
// nose-down by 1.2 rad with the legs swung back, the head (r 0.04 m, 0.19 m ahead) lands first
TEST(Health, MergedHeadContactIsReportedAsHead) {
  const RobotModel model = load_robot_model(data_path("quadruped.urdf"));
  const HealthMonitor monitor(model, HealthLimits{.forbidden_contact_links = {"trunk", "head"}});
  std::vector<double> legs_back;
  for (int leg = 0; leg < 4; ++leg) legs_back.insert(legs_back.end(), {0.0, 1.45, 0.0});
  World world(model, {},
              InitialState{.base_position_m = {0, 0, 0.25},
                           .base_orientation =
                               Eigen::Quaterniond(Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitY())),
                           .joint_positions = legs_back});
  HealthReport report;
  for (int k = 0; k < 1000 && report.ok(); ++k) {
    world.step();
    report = monitor.check(world);
  }
  ASSERT_EQ(report.status, HealthStatus::kForbiddenContact);
  EXPECT_EQ(report.index, model.link_index("head"));
  EXPECT_FALSE(world.link_in_ground_contact(model.link_index("trunk")));
  EXPECT_TRUE(testing::no_step_warnings(world));
}

// roll beyond the limit is reported with its value
TEST(Health, RollBeyondLimitIsReported) {
  const RobotModel model = load_robot_model(data_path("quadruped.urdf"));
  InitialState initial = standing();
  initial.base_position_m.z() = 1.0;
  initial.base_orientation = Eigen::AngleAxisd(0.9, Eigen::Vector3d::UnitX());
  const World world(model, {}, initial);
  const HealthReport report = check_health(world, fall_limits());
  EXPECT_EQ(report.status, HealthStatus::kTiltExceeded);
  EXPECT_EQ(report.index, 0);
  EXPECT_NEAR(report.value, 0.9, 1e-12);
  // pitch is measured after yaw: a yawed robot pitched 0.9 rad reports pitch
  initial.base_orientation = Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.9, Eigen::Vector3d::UnitY());
  const HealthReport pitched = check_health(World(model, {}, initial), fall_limits());
  EXPECT_EQ(pitched.status, HealthStatus::kTiltExceeded);
  EXPECT_EQ(pitched.index, 1);
  EXPECT_NEAR(pitched.value, -0.9, 1e-12);
}

// a NaN in the state is reported as not finite, not thrown
TEST(Health, NanIsReportedAsNotFinite) {
  const RobotModel model = load_robot_model(data_path("quadruped.urdf"));
  World world(model, {}, standing());
  world.set_joint_torque(2, std::numeric_limits<double>::quiet_NaN());
  world.step();
  HealthReport report;
  EXPECT_NO_THROW(report = check_health(world, fall_limits()));
  EXPECT_EQ(report.status, HealthStatus::kNotFinite);
  // the world's warnings name the NaN torque's joint
  EXPECT_EQ(world.step_warnings()[WorldWarning::kNonFiniteTorque].count, 1);
  EXPECT_EQ(world.step_warnings()[WorldWarning::kNonFiniteTorque].first_joint, 2);
}

// a base flying at 200 m/s is a runaway
TEST(Health, RunawaySpeedIsReported) {
  const RobotModel model = load_robot_model(data_path("quadruped.urdf"));
  InitialState initial = standing();
  initial.base_position_m.z() = 1.0;
  initial.base_linear_velocity_m_s = {200.0, 0.0, 0.0};
  const HealthReport report = check_health(World(model, {}, initial), fall_limits());
  EXPECT_EQ(report.status, HealthStatus::kRunaway);
  EXPECT_NEAR(report.value, 200.0, 1e-9);
}

// an unknown link name or a non-positive limit is rejected when the monitor is built
TEST(Health, RejectsUnknownLinksAndBadLimits) {
  const RobotModel model = load_robot_model(data_path("quadruped.urdf"));
  EXPECT_THROW(HealthMonitor(model, HealthLimits{.forbidden_contact_links = {"tail"}}),
               std::invalid_argument);
  EXPECT_THROW(HealthMonitor(model, HealthLimits{.max_roll_rad = 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace wearlab::physics
