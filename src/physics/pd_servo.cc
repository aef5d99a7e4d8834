#include "physics/pd_servo.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "physics/robot_model.h"

namespace wearlab::physics {
namespace {

void require(bool ok, const std::string& what, double value, const std::string& expected) {
  if (!ok) {
    throw std::invalid_argument("PdServo: " + what + " = " + std::to_string(value) + "; expected " +
                                expected);
  }
}

}  // namespace

PdServo::PdServo(double stiffness_nm_rad, double damping_nm_s_rad, double torque_limit_nm,
                 double speed_limit_rad_s) {
  set_gains(stiffness_nm_rad, damping_nm_s_rad);
  set_torque_limit_nm(torque_limit_nm);
  set_speed_limit_rad_s(speed_limit_rad_s);
}

PdServo PdServo::for_joint(const Joint& joint, double stiffness_nm_rad, double damping_nm_s_rad) {
  return PdServo(stiffness_nm_rad, damping_nm_s_rad, joint.effort_limit, joint.velocity_limit);
}

void PdServo::set_gains(double stiffness_nm_rad, double damping_nm_s_rad) {
  require(std::isfinite(stiffness_nm_rad) && stiffness_nm_rad >= 0.0, "stiffness_nm_rad",
          stiffness_nm_rad, ">= 0");
  require(std::isfinite(damping_nm_s_rad) && damping_nm_s_rad >= 0.0, "damping_nm_s_rad",
          damping_nm_s_rad, ">= 0");
  stiffness_nm_rad_ = stiffness_nm_rad;
  damping_nm_s_rad_ = damping_nm_s_rad;
}

void PdServo::set_torque_limit_nm(double torque_limit_nm) {
  require(torque_limit_nm >= 0.0, "torque_limit_nm", torque_limit_nm, ">= 0");
  torque_lower_nm_ = -torque_limit_nm;
  torque_upper_nm_ = torque_limit_nm;
}

void PdServo::set_torque_bounds_nm(double lower_nm, double upper_nm) {
  require(!std::isnan(lower_nm), "lower_nm", lower_nm, "a number");
  require(upper_nm >= lower_nm, "upper_nm", upper_nm, ">= lower_nm = " + std::to_string(lower_nm));
  torque_lower_nm_ = lower_nm;
  torque_upper_nm_ = upper_nm;
}

void PdServo::set_speed_limit_rad_s(double speed_limit_rad_s) {
  require(speed_limit_rad_s > 0.0, "speed_limit_rad_s", speed_limit_rad_s, "> 0");
  speed_limit_rad_s_ = speed_limit_rad_s;
}

void PdServo::set_backlash_rad(double backlash_rad) {
  require(std::isfinite(backlash_rad) && backlash_rad >= 0.0, "backlash_rad", backlash_rad, ">= 0");
  backlash_rad_ = backlash_rad;
}

void PdServo::set_integral_gain(double integral_nm_rad_s, double time_step_s) {
  require(std::isfinite(integral_nm_rad_s) && integral_nm_rad_s >= 0.0, "integral_nm_rad_s",
          integral_nm_rad_s, ">= 0");
  require(std::isfinite(time_step_s) && time_step_s > 0.0, "time_step_s", time_step_s, "> 0");
  integral_gain_nm_rad_s_ = integral_nm_rad_s;
  time_step_s_ = time_step_s;
  integral_nm_ = 0.0;
}

double PdServo::command_nm(double target_rad, double target_rad_s, double position_rad,
                           double velocity_rad_s) {
  if (integral_gain_nm_rad_s_ > 0.0) {
    const double error_rad = target_rad - position_rad;
    const double half_band_rad = 0.5 * backlash_rad_;
    if (std::abs(error_rad) > half_band_rad) {
      // integrate unless the output already sits at the bound the error pushes toward
      const double engaged_error_rad = error_rad - std::copysign(half_band_rad, error_rad);
      const double output_nm = torque_nm(target_rad, target_rad_s, position_rad, velocity_rad_s);
      const bool pushing_up = engaged_error_rad > 0.0;
      const bool saturated =
          pushing_up ? output_nm >= torque_upper_nm_ : output_nm <= torque_lower_nm_;
      if (!saturated) {
        integral_nm_ += integral_gain_nm_rad_s_ * engaged_error_rad * time_step_s_;
        integral_nm_ = std::clamp(integral_nm_, std::min(torque_lower_nm_, 0.0),
                                  std::max(torque_upper_nm_, 0.0));
      }
    }
  }
  return torque_nm(target_rad, target_rad_s, position_rad, velocity_rad_s);
}

double PdServo::torque_nm(double target_rad, double target_rad_s, double position_rad,
                          double velocity_rad_s) const {
  // position error through the backlash dead band; inside it the gears do not touch
  const double error_rad = target_rad - position_rad;
  const double half_band_rad = 0.5 * backlash_rad_;
  if (std::abs(error_rad) <= half_band_rad) return 0.0;
  const double engaged_error_rad = error_rad - std::copysign(half_band_rad, error_rad);

  // PID law, clamped to the available torque
  double torque_nm = stiffness_nm_rad_ * engaged_error_rad + integral_nm_ +
                     damping_nm_s_rad_ * (target_rad_s - velocity_rad_s);
  torque_nm = std::clamp(torque_nm, torque_lower_nm_, torque_upper_nm_);

  // above the speed limit, no torque that would speed the joint up
  if (std::abs(velocity_rad_s) > speed_limit_rad_s_ && torque_nm * velocity_rad_s > 0.0) {
    return 0.0;
  }
  return torque_nm;
}

}  // namespace wearlab::physics
