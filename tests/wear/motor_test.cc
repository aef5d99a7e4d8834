#include "wear/motor.h"

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "faulhaber_example.h"

namespace wearlab::wear {
namespace {

using testing::faulhaber_1524sr_example;

const std::string kShippedPath = std::string(WEARLAB_DATA_DIR) + "/robots/aibo_ers7/servos.toml";

// holding torque through the gear gives the worked example's motor torque and current (§1.4)
TEST(Motor, HoldTableCurrentsMatchWorkedExample) {
  const ServoParams p = faulhaber_1524sr_example();
  const double joint_nm[] = {0.2, 0.3, 0.5};
  const double motor_mnm[] = {1.67, 2.50, 4.17};
  const double current_a[] = {0.278, 0.417, 0.694};
  for (int i = 0; i < 3; ++i) {
    const MotorPoint m = motor_point(p, 25.0 + kZeroCelsiusK, joint_nm[i], 0.0);
    EXPECT_NEAR(m.motor_torque_nm * 1e3, motor_mnm[i], 0.005) << joint_nm[i];
    EXPECT_NEAR(m.current_a, current_a[i], 0.0005) << joint_nm[i];
  }
  // the worked example: P_J at 25 °C for the 0.3 N·m hold is 0.90 W
  EXPECT_NEAR(motor_point(p, 25.0 + kZeroCelsiusK, 0.3, 0.0).copper_loss_w, 0.90, 0.005);
}

// electrical power equals copper, friction and gear losses plus joint power, in every quadrant
TEST(Motor, PowerSplitsIntoLossesAndWork) {
  const ServoParams p = faulhaber_1524sr_example();
  const double torques[] = {0.3, -0.3, 0.0, 0.45};
  const double speeds[] = {2.0, 2.0, -1.5, 0.0};
  for (double tau : torques) {
    for (double omega : speeds) {
      const MotorPoint m = motor_point(p, 60.0 + kZeroCelsiusK, tau, omega);
      const double balance = m.copper_loss_w + m.friction_loss_w + m.gear_loss_w + tau * omega;
      EXPECT_NEAR(m.electrical_power_w, balance, 1e-12) << tau << " " << omega;
      EXPECT_GE(m.gear_loss_w, 0.0) << tau << " " << omega;
    }
  }
}

// the shipped servos are an RE-max 17 frame (NAO: 11 900 rpm no-load, 15.1 mN·m stall) wound
// for 7.4 V through NAO's 150.27:1: k_M = 7.4 / 1246.2, R = k_M² · 1246.2 / 15.1e-3, and the
// stall, no-load and brake bound by hand from those (servos.toml's header)
TEST(Motor, ShippedServosMatchTheirMotorThroughTheGearTrain) {
  const ServoTable table = load_servo_table(kShippedPath);
  const double no_load_motor_rad_s = 11900.0 * 2.0 * std::numbers::pi / 60.0;
  const double k_nm_a = 7.4 / no_load_motor_rad_s;                       // 5.938e-3
  const double r_ohm = k_nm_a * k_nm_a * no_load_motor_rad_s / 15.1e-3;  // 2.910
  const double reference_k = 22.0 + kZeroCelsiusK;
  const double stall_nm = 0.6561 * 150.27 * k_nm_a * (7.4 / r_ohm - 0.01314);  // 1.481
  const double no_load_rad_s = (7.4 - r_ohm * 0.01314) / (k_nm_a * 150.27);    // 8.250
  for (int s = 0; s < kServoCount; ++s) {
    const ServoParams& p = table.params(s);
    EXPECT_NEAR(torque_limits(p, reference_k, 1e-9).drive_nm, stall_nm, 2e-3) << s;
    EXPECT_NEAR(no_load_speed_rad_s(p, reference_k), no_load_rad_s, 2e-3) << s;
    const double bound_nm = p.gear_ratio * p.torque_constant_nm_a *
                            (p.current_limit_a + p.no_load_current_a) / p.backdrive_efficiency;
    EXPECT_NEAR(p.fatigue_design_torque_nm, bound_nm, 1e-3 * bound_nm) << s;
  }
}

// no braking torque the shipped servos can apply, at any speed, reaches the bound
// N k (I_max + I0) / eta_b of the back-driven train, and none comes near 5x stall
TEST(Motor, ShippedBrakeLimitStaysWithinTheBackDrivenTrain) {
  const ServoTable table = load_servo_table(kShippedPath);
  const ServoParams& p = table.params(0);
  const double reference_k = 22.0 + kZeroCelsiusK;
  const double stall_nm = torque_limits(p, reference_k, 0.0).drive_nm;
  const double bound_nm = p.gear_ratio * p.torque_constant_nm_a *
                          (p.current_limit_a + p.no_load_current_a) / p.backdrive_efficiency;
  for (double speed = 0.1; speed < 20.0; speed *= 1.5) {
    const TorqueLimits l = torque_limits(p, reference_k, speed);
    EXPECT_LE(l.brake_nm, bound_nm * (1.0 + 1e-12)) << speed;
    EXPECT_LT(l.brake_nm, 2.5 * stall_nm) << speed;  // 1/(eta_f eta_b) = 2.32, plus I0
  }
}

// the shipped output stage is sized for the largest torque the servo's motor can put through
// it, the back-driven limit N k_M (I_max + I_0) / eta_b (servos.toml, docs/servo-model.md §8)
TEST(Motor, ShippedFatigueDesignTorqueIsTheBackDrivenLimit) {
  const ServoTable table = load_servo_table(kShippedPath);
  for (int s = 0; s < kServoCount; ++s) {
    const ServoParams& p = table.params(s);
    const double bound_nm = p.gear_ratio * p.torque_constant_nm_a *
                            (p.current_limit_a + p.no_load_current_a) / p.backdrive_efficiency;
    EXPECT_NEAR(p.fatigue_design_torque_nm, bound_nm, 1e-3 * bound_nm) << s;
  }
}

// the alternative servos are a 1524 SR 006 at 7.4 V through 257:1 at 0.9^4: stall eta N k (V/R -
// I0), no-load (V - R I0) / (k N), by hand from the datasheet numbers (22 °C)
TEST(Motor, Faulhaber1524ServosMatchTheirMotorThroughTheGearTrain) {
  const ServoTable table =
      load_servo_table(std::string(WEARLAB_DATA_DIR) + "/robots/aibo_ers7/servos-1524sr.toml");
  const double reference_k = 22.0 + kZeroCelsiusK;
  const double stall_nm = 0.6561 * 257.0 * 6.0e-3 * (1.451 - 0.013);    // 1.4549 N·m
  const double no_load_rad_s = (7.4 - 5.1 * 0.013) / (6.0e-3 * 257.0);  // 4.756 rad/s
  for (int s : {0, 1, 2}) {
    EXPECT_NEAR(torque_limits(table.params(s), reference_k, 1e-9).drive_nm, stall_nm, 1e-3);
    EXPECT_NEAR(no_load_speed_rad_s(table.params(s), reference_k), no_load_rad_s, 1e-3);
  }
}

// the drive limit follows the voltage's speed–torque line (hand computation at 3 rad/s)
TEST(Motor, DriveLimitFallsAlongSpeedTorqueLine) {
  ServoParams p = faulhaber_1524sr_example();
  p.current_limit_a = 10.0;  // voltage-limited everywhere
  const double t_k = 40.0 + kZeroCelsiusK;
  const double r = 5.1 * (1.0 + 0.00393 * 18.0);
  const double omega = 3.0;  // [rad/s]
  const double voltage_current = (7.4 - 6.0e-3 * 200.0 * omega) / r;
  const double expected = 200.0 * 0.6 * 6.0e-3 * (voltage_current - 0.013);
  EXPECT_NEAR(torque_limits(p, t_k, omega).drive_nm, expected, 1e-12);
  EXPECT_NEAR(torque_limits(p, t_k, -omega).drive_nm, expected, 1e-12);
  // beyond the no-load speed full forward voltage drives a negative current: the motor brakes,
  // back-driven through the train, N k (I - I0) / eta_b
  const double fast = 1.2 * no_load_speed_rad_s(p, t_k);
  const double braking_current = (7.4 - 6.0e-3 * 200.0 * fast) / r;
  EXPECT_LT(braking_current, 0.0);
  EXPECT_NEAR(torque_limits(p, t_k, fast).drive_nm,
              200.0 * 6.0e-3 * (braking_current - 0.013) / p.backdrive_efficiency, 1e-12);
}

// a hot winding's higher resistance lowers the stall torque as R(T) says
TEST(Motor, HotWindingLowersStallTorque) {
  ServoParams p = faulhaber_1524sr_example();
  p.current_limit_a = 10.0;
  const double cold = torque_limits(p, 22.0 + kZeroCelsiusK, 0.0).drive_nm;
  const double hot = torque_limits(p, 100.0 + kZeroCelsiusK, 0.0).drive_nm;
  EXPECT_NEAR(hot / cold, 1.0 / (1.0 + 0.00393 * 78.0), 1e-12);
}

// the current limit caps the stall torque when the voltage would allow more
TEST(Motor, CurrentLimitCapsStallTorque) {
  ServoParams p = faulhaber_1524sr_example();
  p.current_limit_a = 0.5;
  EXPECT_NEAR(torque_limits(p, 25.0 + kZeroCelsiusK, 0.0).drive_nm, 200.0 * 0.6 * 6.0e-3 * 0.5,
              1e-12);
}

// derating: full torque below the start, linear to zero at the limit, zero beyond
TEST(Motor, DeratingFallsLinearlyToZeroAtLimit) {
  ServoParams p = faulhaber_1524sr_example();
  p.derate_start_k = 100.0 + kZeroCelsiusK;
  p.winding_max_k = 120.0 + kZeroCelsiusK;
  EXPECT_EQ(derating_factor(p, 99.0 + kZeroCelsiusK), 1.0);
  EXPECT_NEAR(derating_factor(p, 105.0 + kZeroCelsiusK), 0.75, 1e-12);
  EXPECT_NEAR(derating_factor(p, 110.0 + kZeroCelsiusK), 0.5, 1e-12);
  EXPECT_EQ(derating_factor(p, 120.0 + kZeroCelsiusK), 0.0);
  EXPECT_EQ(derating_factor(p, 130.0 + kZeroCelsiusK), 0.0);
  // the torque limit carries the factor (current-limited here, so R(T) plays no part)
  p.current_limit_a = 0.5;
  const double full = 200.0 * 0.6 * 6.0e-3 * 0.5;
  EXPECT_NEAR(torque_limits(p, 110.0 + kZeroCelsiusK, 0.0).drive_nm, 0.5 * full, 1e-12);
  EXPECT_EQ(torque_limits(p, 121.0 + kZeroCelsiusK, 0.0).drive_nm, 0.0);
}

// the limits' temperature derivatives match central differences
TEST(Motor, LimitDerivativesMatchFiniteDifferences) {
  ServoParams p = faulhaber_1524sr_example();
  p.derate_start_k = 100.0 + kZeroCelsiusK;
  p.winding_max_k = 120.0 + kZeroCelsiusK;
  const double h = 1e-4;  // [K]
  for (double t_c : {60.0, 110.0}) {
    for (double omega : {0.0, 2.0}) {
      const double t_k = t_c + kZeroCelsiusK;
      const TorqueLimits l = torque_limits(p, t_k, omega);
      const TorqueLimits up = torque_limits(p, t_k + h, omega);
      const TorqueLimits down = torque_limits(p, t_k - h, omega);
      EXPECT_NEAR(l.drive_nm_per_k, (up.drive_nm - down.drive_nm) / (2 * h), 1e-7);
      EXPECT_NEAR(l.brake_nm_per_k, (up.brake_nm - down.brake_nm) / (2 * h), 1e-7);
    }
  }
}

// braking is stronger than driving: the back-EMF helps and the gear carries load back at η_b
TEST(Motor, BrakeLimitExceedsDriveLimitWhenMoving) {
  const ServoParams p = faulhaber_1524sr_example();
  const TorqueLimits l = torque_limits(p, 25.0 + kZeroCelsiusK, 2.0);
  EXPECT_GT(l.brake_nm, l.drive_nm);
  const TorqueLimits still = torque_limits(p, 25.0 + kZeroCelsiusK, 0.0);
  EXPECT_EQ(still.brake_nm, still.drive_nm);
}

}  // namespace
}  // namespace wearlab::wear
