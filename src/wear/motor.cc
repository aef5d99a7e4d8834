#include "wear/motor.h"

#include <algorithm>
#include <cmath>

namespace wearlab::wear {
namespace {

double sign(double x) {
  return (x > 0.0) - (x < 0.0);
}

}  // namespace

double winding_resistance_ohm(const ServoParams& params, double winding_k) {
  return params.resistance_ohm *
         (1.0 + params.copper_tempco_per_k * (winding_k - params.resistance_ref_k));
}

double derating_factor(const ServoParams& params, double winding_k) {
  const double span_k = params.winding_max_k - params.derate_start_k;
  return std::clamp((params.winding_max_k - winding_k) / span_k, 0.0, 1.0);
}

MotorPoint motor_point(const ServoParams& params, double winding_k, double joint_torque_nm,
                       double joint_speed_rad_s) {
  MotorPoint p;
  const double n = params.gear_ratio;
  const double k = params.torque_constant_nm_a;
  p.motor_speed_rad_s = n * joint_speed_rad_s;

  // gear train: forward efficiency when driving or holding, backdrive efficiency otherwise
  const bool driving = joint_torque_nm * joint_speed_rad_s >= 0.0;
  p.torque_gain = driving ? 1.0 / (n * params.gear_efficiency) : params.backdrive_efficiency / n;
  p.motor_torque_nm = p.torque_gain * joint_torque_nm;

  // motor: current for the shaft torque plus the friction current, terminal voltage
  const double omega_sign = sign(p.motor_speed_rad_s);
  p.current_a = p.motor_torque_nm / k + params.no_load_current_a * omega_sign;
  p.resistance_ohm = winding_resistance_ohm(params, winding_k);
  p.voltage_v = p.resistance_ohm * p.current_a + k * p.motor_speed_rad_s;

  // power split
  p.copper_loss_w = p.current_a * p.current_a * p.resistance_ohm;
  p.friction_loss_w = k * params.no_load_current_a * std::abs(p.motor_speed_rad_s);
  p.gear_loss_w = p.motor_torque_nm * p.motor_speed_rad_s - joint_torque_nm * joint_speed_rad_s;
  p.electrical_power_w = p.voltage_v * p.current_a;
  return p;
}

TorqueLimits torque_limits(const ServoParams& params, double winding_k, double joint_speed_rad_s) {
  const double n = params.gear_ratio;
  const double k = params.torque_constant_nm_a;
  const double v = params.supply_voltage_v;
  const double i_max = params.current_limit_a;
  const double omega_m = std::abs(n * joint_speed_rad_s);
  const double moving = omega_m > 0.0 ? 1.0 : 0.0;
  const double i0 = params.no_load_current_a * moving;

  const double r = winding_resistance_ohm(params, winding_k);
  const double dr_dk = params.resistance_ohm * params.copper_tempco_per_k;
  const double f = derating_factor(params, winding_k);
  const double span_k = params.winding_max_k - params.derate_start_k;
  const bool derating = winding_k > params.derate_start_k && winding_k < params.winding_max_k;
  const double df_dk = derating ? -1.0 / span_k : 0.0;

  // current available in each direction: the current limit, or what the voltage allows
  // against (drive) or with (brake) the back-EMF; above the no-load speed even full forward
  // voltage drives less current than the back-EMF, down to the negative current limit
  auto available = [&](double emf_sign, double& current_a, double& dcurrent_dk) {
    const double voltage_current_a = (v + emf_sign * k * omega_m) / r;
    if (voltage_current_a >= i_max) {
      current_a = i_max;
      dcurrent_dk = 0.0;
    } else if (voltage_current_a <= -i_max) {
      current_a = -i_max;
      dcurrent_dk = 0.0;
    } else {
      current_a = voltage_current_a;
      dcurrent_dk = -voltage_current_a * dr_dk / r;
    }
  };
  double drive_i = 0.0;
  double drive_di = 0.0;
  double brake_i = 0.0;
  double brake_di = 0.0;
  available(-1.0, drive_i, drive_di);
  available(+1.0, brake_i, brake_di);

  TorqueLimits limits;
  // driving: the friction current is spent before any torque reaches the gear; above the
  // no-load speed the net current is negative, the motor brakes and the train is back-driven
  const double drive_net_a = drive_i - i0;
  const double drive_gain =
      drive_net_a >= 0.0 ? n * params.gear_efficiency * k : n * k / params.backdrive_efficiency;
  limits.drive_nm = f * drive_gain * drive_net_a;
  limits.drive_nm_per_k = drive_gain * (df_dk * drive_net_a + f * drive_di);
  // braking: friction helps, and the gear train carries the load back at η_b
  if (moving > 0.0) {
    const double brake_gain = n * k / params.backdrive_efficiency;
    const double brake_net_a = brake_i + i0;
    limits.brake_nm = f * brake_gain * brake_net_a;
    limits.brake_nm_per_k = brake_gain * (df_dk * brake_net_a + f * brake_di);
  } else {
    limits.brake_nm = limits.drive_nm;
    limits.brake_nm_per_k = limits.drive_nm_per_k;
  }
  return limits;
}

double rated_current_a(const ServoParams& params) {
  return params.rated_torque_nm /
             (params.gear_ratio * params.gear_efficiency * params.torque_constant_nm_a) +
         params.no_load_current_a;
}

double no_load_speed_rad_s(const ServoParams& params, double winding_k) {
  const double r = winding_resistance_ohm(params, winding_k);
  return (params.supply_voltage_v - r * params.no_load_current_a) /
         (params.torque_constant_nm_a * params.gear_ratio);
}

}  // namespace wearlab::wear
