#include "physics/pd_servo.h"

#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "physics/robot_model.h"

namespace wearlab::physics {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// inside its limits the servo is the PD law kp (q* - q) + kd (qd* - qd)
TEST(PdServo, TorqueIsPdLawInsideLimits) {
  const PdServo servo(2.0, 0.1, 10.0, 5.0);
  EXPECT_DOUBLE_EQ(servo.torque_nm(1.0, 0.5, 0.25, -1.0), 2.0 * 0.75 + 0.1 * 1.5);
}

// the torque limit clamps both ways and can be changed between calls
TEST(PdServo, TorqueLimitClampsAndCanChangeEveryStep) {
  PdServo servo(100.0, 0.0, 1.5, kInf);
  EXPECT_DOUBLE_EQ(servo.torque_nm(1.0, 0.0, 0.0, 0.0), 1.5);
  EXPECT_DOUBLE_EQ(servo.torque_nm(-1.0, 0.0, 0.0, 0.0), -1.5);
  servo.set_torque_limit_nm(0.25);
  EXPECT_DOUBLE_EQ(servo.torque_nm(1.0, 0.0, 0.0, 0.0), 0.25);
  servo.set_torque_bounds_nm(-0.1, 0.7);
  EXPECT_DOUBLE_EQ(servo.torque_nm(1.0, 0.0, 0.0, 0.0), 0.7);
  EXPECT_DOUBLE_EQ(servo.torque_nm(-1.0, 0.0, 0.0, 0.0), -0.1);
  servo.set_torque_limit_nm(0.0);
  EXPECT_DOUBLE_EQ(servo.torque_nm(1.0, 0.0, 0.0, 0.0), 0.0);
}

// above the speed limit torque that would speed the joint up is cut, braking torque is kept
TEST(PdServo, SpeedLimitCutsOnlyAcceleratingTorque) {
  const PdServo servo(10.0, 0.0, kInf, 2.0);
  EXPECT_DOUBLE_EQ(servo.torque_nm(1.0, 0.0, 0.0, 1.9), 10.0);
  EXPECT_DOUBLE_EQ(servo.torque_nm(1.0, 0.0, 0.0, 2.1), 0.0);
  EXPECT_DOUBLE_EQ(servo.torque_nm(-1.0, 0.0, 0.0, 2.1), -10.0);
  EXPECT_DOUBLE_EQ(servo.torque_nm(-1.0, 0.0, 0.0, -2.1), 0.0);
}

// a backlash b gives no torque for |error| <= b/2 and the PD law on |error| - b/2 beyond
TEST(PdServo, BacklashIsADeadBandOfItsWidth) {
  PdServo servo(4.0, 1.0, kInf, kInf);
  servo.set_backlash_rad(0.2);
  EXPECT_DOUBLE_EQ(servo.torque_nm(0.0, 0.0, 0.099, 3.0), 0.0);
  EXPECT_DOUBLE_EQ(servo.torque_nm(0.0, 0.0, -0.1, -3.0), 0.0);
  EXPECT_NEAR(servo.torque_nm(0.0, 0.0, 0.3, 0.0), -4.0 * 0.2, 1e-15);
  EXPECT_NEAR(servo.torque_nm(0.0, 0.0, -0.3, 0.5), 4.0 * 0.2 - 0.5, 1e-15);
}

// a servo built for a joint takes the URDF effort and velocity limits
TEST(PdServo, ForJointTakesUrdfLimits) {
  Joint joint;
  joint.effort_limit = 1.25;
  joint.velocity_limit = 6.0;
  const PdServo servo = PdServo::for_joint(joint, 3.0, 0.1);
  EXPECT_DOUBLE_EQ(servo.torque_upper_nm(), 1.25);
  EXPECT_DOUBLE_EQ(servo.torque_lower_nm(), -1.25);
  EXPECT_DOUBLE_EQ(servo.speed_limit_rad_s(), 6.0);
}

// each command adds ki e dt to the integral: after n steps at a held error e it is n ki e dt
TEST(PdServo, IntegralGrowsByKiErrorDtPerCommand) {
  PdServo servo(2.0, 0.0, 10.0, kInf);
  servo.set_integral_gain(50.0, 0.001);
  for (int k = 0; k < 10; ++k) servo.command_nm(0.1, 0.0, 0.0, 0.0);
  EXPECT_NEAR(servo.integral_nm(), 10 * 50.0 * 0.1 * 0.001, 1e-12);
  // the law then reads kp e + integral
  EXPECT_NEAR(servo.torque_nm(0.1, 0.0, 0.0, 0.0), 2.0 * 0.1 + 0.05, 1e-12);
}

// while the output is clamped in the error's direction the integral is held (no wind-up)
TEST(PdServo, IntegralHoldsWhileOutputIsSaturated) {
  PdServo servo(100.0, 0.0, 1.0, kInf);
  servo.set_integral_gain(50.0, 0.001);
  for (int k = 0; k < 100; ++k) EXPECT_DOUBLE_EQ(servo.command_nm(0.5, 0.0, 0.0, 0.0), 1.0);
  EXPECT_EQ(servo.integral_nm(), 0.0);
}

// negative gains, limits or backlash are rejected
TEST(PdServo, RejectsOutOfRangeParameters) {
  EXPECT_THROW(PdServo(-1.0, 0.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(PdServo(1.0, -0.1, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(PdServo(1.0, 0.1, -1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(PdServo(1.0, 0.1, 1.0, 0.0), std::invalid_argument);
  PdServo servo(1.0, 0.1, 1.0, 1.0);
  EXPECT_THROW(servo.set_backlash_rad(-0.01), std::invalid_argument);
  EXPECT_THROW(servo.set_torque_bounds_nm(1.0, 0.1), std::invalid_argument);
  EXPECT_THROW(servo.set_integral_gain(-1.0, 0.001), std::invalid_argument);
  EXPECT_THROW(servo.set_integral_gain(1.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace wearlab::physics
