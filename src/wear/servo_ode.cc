#include "wear/servo_ode.h"

#include <algorithm>
#include <cmath>

#include "wear/damage.h"
#include "wear/motor.h"
#include "wear/thermal.h"

namespace wearlab::wear {
namespace {

double sign(double x) {
  return (x > 0.0) - (x < 0.0);
}

bool drives(const ServoInputs& inputs) {
  return inputs.torque_nm * inputs.speed_rad_s >= 0.0;
}

}  // namespace

DeliveredTorque delivered_torque(const ServoParams& params, const ServoInputs& inputs,
                                 double winding_k) {
  const TorqueLimits limits = torque_limits(params, winding_k, inputs.speed_rad_s);
  const bool driving = drives(inputs);
  const double limit_nm = driving ? limits.drive_nm : limits.brake_nm;
  if (std::abs(inputs.torque_nm) <= limit_nm) return {inputs.torque_nm, 0.0, false};
  const double s = sign(inputs.torque_nm);
  return {s * limit_nm, s * (driving ? limits.drive_nm_per_k : limits.brake_nm_per_k), true};
}

SampledLoad sampled_load(const ServoParams& params, double joint_torque_nm,
                         double joint_speed_rad_s) {
  return sampled_load(params, joint_torque_nm, joint_torque_nm, joint_speed_rad_s);
}

SampledLoad sampled_load(const ServoParams& params, double motor_torque_nm, double gear_torque_nm,
                         double joint_speed_rad_s) {
  const double joint_torque_nm = motor_torque_nm;
  // the resistance does not enter any of these: any temperature will do
  const MotorPoint motor =
      motor_point(params, params.resistance_ref_k, joint_torque_nm, joint_speed_rad_s);
  SampledLoad load;
  load.current_sq_a2 = motor.current_a * motor.current_a;
  load.housing_loss_w = motor.gear_loss_w + motor.friction_loss_w;
  load.emf_power_w = params.torque_constant_nm_a * motor.motor_speed_rad_s * motor.current_a;
  load.work_w = joint_torque_nm * joint_speed_rad_s;
  load.gear_wear_per_s = gear_wear_rate_per_s(params, gear_torque_nm, joint_speed_rad_s);
  load.bearing_per_s = bearing_damage_rate_per_s(params, gear_torque_nm, joint_speed_rad_s);
  load.brush_per_s = brush_wear_rate_per_s(params, joint_speed_rad_s, motor.current_a);
  return load;
}

void servo_derivative(const ServoParams& params, const ServoInputs& inputs,
                      std::span<const double, kStateSize> y, std::span<double, kStateSize> ydot) {
  const double winding_k = y[kWindingK];
  const double housing_k = y[kHousingK];
  if (inputs.sampled) {
    // the interval's means: copper loss from I_rms², everything else temperature-free
    const SampledLoad& load = inputs.load;
    const double copper_w = load.current_sq_a2 * winding_resistance_ohm(params, winding_k);
    const ThermalRates rates = thermal_rates(params, winding_k, housing_k, inputs.ambient_k,
                                             copper_w, load.housing_loss_w);
    ydot[kWindingK] = rates.winding_k_s;
    ydot[kHousingK] = rates.housing_k_s;
    ydot[kGearWearState] = load.gear_wear_per_s;
    ydot[kBearingState] = load.bearing_per_s;
    ydot[kBrushState] = load.brush_per_s;
    ydot[kInsulationState] = insulation_ageing_rate_per_s(params, winding_k);
    ydot[kElectricalEnergyJ] = copper_w + load.emf_power_w;
    ydot[kHeatLostJ] = (housing_k - inputs.ambient_k) / params.rth_housing_ambient_k_w;
    ydot[kWorkJ] = load.work_w;
    return;
  }
  const double omega = inputs.speed_rad_s;
  const DeliveredTorque torque = delivered_torque(params, inputs, winding_k);
  const MotorPoint motor = motor_point(params, winding_k, torque.torque_nm, omega);

  // temperatures: copper loss heats the winding, gear and friction losses the housing
  const ThermalRates rates =
      thermal_rates(params, winding_k, housing_k, inputs.ambient_k, motor.copper_loss_w,
                    motor.gear_loss_w + motor.friction_loss_w);
  ydot[kWindingK] = rates.winding_k_s;
  ydot[kHousingK] = rates.housing_k_s;

  // damage rates
  ydot[kGearWearState] = gear_wear_rate_per_s(params, torque.torque_nm, omega);
  ydot[kBearingState] = bearing_damage_rate_per_s(params, torque.torque_nm, omega);
  ydot[kBrushState] = brush_wear_rate_per_s(params, omega, motor.current_a);
  ydot[kInsulationState] = insulation_ageing_rate_per_s(params, winding_k);

  // energy accounts
  ydot[kElectricalEnergyJ] = motor.electrical_power_w;
  ydot[kHeatLostJ] = (housing_k - inputs.ambient_k) / params.rth_housing_ambient_k_w;
  ydot[kWorkJ] = torque.torque_nm * omega;
}

void servo_jacobian(const ServoParams& params, const ServoInputs& inputs,
                    std::span<const double, kStateSize> y,
                    std::span<double, kStateSize * kStateSize> jacobian) {
  std::fill(jacobian.begin(), jacobian.end(), 0.0);
  auto at = [&](int row, int col) -> double& { return jacobian[col * kStateSize + row]; };

  const double winding_k = y[kWindingK];
  const double omega = inputs.speed_rad_s;
  const double cw = winding_capacity_j_k(params);
  const double ch = housing_capacity_j_k(params);
  const double r1 = params.rth_winding_housing_k_w;
  const double r2 = params.rth_housing_ambient_k_w;

  // column T_h (both modes)
  at(kWindingK, kHousingK) = 1.0 / (r1 * cw);
  at(kHousingK, kHousingK) = -(1.0 / r1 + 1.0 / r2) / ch;
  at(kHeatLostJ, kHousingK) = 1.0 / r2;

  if (inputs.sampled) {
    // column T_w: only the copper loss and the insulation depend on the winding temperature
    const double dcopper =
        inputs.load.current_sq_a2 * params.resistance_ohm * params.copper_tempco_per_k;  // [W/K]
    at(kWindingK, kWindingK) = (dcopper - 1.0 / r1) / cw;
    at(kHousingK, kWindingK) = 1.0 / (r1 * ch);
    at(kInsulationState, kWindingK) = insulation_ageing_slope_per_s_k(params, winding_k);
    at(kElectricalEnergyJ, kWindingK) = dcopper;
    return;
  }
  const DeliveredTorque torque = delivered_torque(params, inputs, winding_k);
  const MotorPoint motor = motor_point(params, winding_k, torque.torque_nm, omega);
  const double k = params.torque_constant_nm_a;

  // chain rule through the delivered torque (non-zero only while the clamp is engaged)
  const double dtau = torque.torque_nm_per_k;  // [N·m/K]
  const double dtau_m = motor.torque_gain * dtau;
  const double di = dtau_m / k;                                          // [A/K]
  const double dr = params.resistance_ohm * params.copper_tempco_per_k;  // [Ω/K]
  const double dcopper = 2.0 * motor.current_a * motor.resistance_ohm * di +
                         motor.current_a * motor.current_a * dr;         // [W/K]
  const double dgear = dtau_m * motor.motor_speed_rad_s - dtau * omega;  // [W/K]

  // column T_w
  at(kWindingK, kWindingK) = (dcopper - 1.0 / r1) / cw;
  at(kHousingK, kWindingK) = (1.0 / r1 + dgear) / ch;
  at(kInsulationState, kWindingK) = insulation_ageing_slope_per_s_k(params, winding_k);
  at(kElectricalEnergyJ, kWindingK) = dcopper + k * motor.motor_speed_rad_s * di;
  if (dtau != 0.0) {
    // the torque-driven rates depend on T_w only through the clamped torque
    at(kGearWearState, kWindingK) =
        sign(torque.torque_nm) * dtau * std::abs(omega) /
        (params.rated_torque_nm * params.rated_speed_rad_s * params.gear_wear_life_s);
    const double load = std::abs(torque.torque_nm) / params.rated_torque_nm;
    const double p = params.bearing_load_exponent;
    at(kBearingState, kWindingK) = std::abs(omega) / params.rated_speed_rad_s * p *
                                   std::pow(load, p - 1.0) * sign(torque.torque_nm) * dtau /
                                   params.rated_torque_nm / params.bearing_life_s;
    at(kBrushState, kWindingK) = std::abs(omega) / params.rated_speed_rad_s *
                                 params.brush_electrical_share * sign(motor.current_a) * di /
                                 rated_current_a(params) / params.brush_life_s;
    at(kWorkJ, kWindingK) = dtau * omega;
  }
}

void servo_roots(const ServoParams& params, const ServoInputs& inputs,
                 std::span<const double, kStateSize> y, std::span<double, kRootCount> g) {
  const double winding_k = y[kWindingK];
  g[kRootDerateStart] = winding_k - params.derate_start_k;
  g[kRootWindingMax] = winding_k - params.winding_max_k;
  if (inputs.sampled) {
    // the physics applied the limits step by step: no clamp or current switch in the ODE
    g[kRootTorqueLimit] = 1.0;
    g[kRootCurrentLimit] = 1.0;
    return;
  }

  const TorqueLimits limits = torque_limits(params, winding_k, inputs.speed_rad_s);
  const bool driving = drives(inputs);
  g[kRootTorqueLimit] = (driving ? limits.drive_nm : limits.brake_nm) - std::abs(inputs.torque_nm);

  // the voltage-allowed current against (drive) or with (brake) the back-EMF
  const double emf_v =
      params.torque_constant_nm_a * std::abs(params.gear_ratio * inputs.speed_rad_s);
  const double voltage_current_a = (params.supply_voltage_v + (driving ? -emf_v : emf_v)) /
                                   winding_resistance_ohm(params, winding_k);
  g[kRootCurrentLimit] = voltage_current_a - params.current_limit_a;
}

}  // namespace wearlab::wear
