#pragma once
// Test fixtures: the worked example of ../shared/references/servo-thermal-wear.md §1.4
// (Faulhaber 1524 SR 006 behind an assumed 200:1, 60 % gear train at 25 °C), and a table
// that gives every servo the same parameters.

#include "wear/servo_params.h"
#include "wear/units.h"

namespace wearlab::wear::testing {

// the worked example's motor and gear; protection far above its hold temperatures
inline ServoParams faulhaber_1524sr_example() {
  ServoParams p;
  p.supply_voltage_v = 7.4;
  p.current_limit_a = 3.0;
  p.gear_ratio = 200.0;
  p.gear_efficiency = 0.6;
  p.backdrive_efficiency = 0.4;
  p.torque_constant_nm_a = 6.0e-3;
  p.resistance_ohm = 5.1;
  p.resistance_ref_k = 22.0 + kZeroCelsiusK;
  p.copper_tempco_per_k = 0.00393;
  p.no_load_current_a = 0.013;
  p.rth_winding_housing_k_w = 10.0;
  p.rth_housing_ambient_k_w = 29.0;
  p.tau_winding_s = 5.6;
  p.tau_housing_s = 220.0;
  p.derate_start_k = 300.0 + kZeroCelsiusK;
  p.winding_max_k = 350.0 + kZeroCelsiusK;
  p.rated_torque_nm = 0.4;
  p.rated_speed_rad_s = 3.0;
  p.gear_wear_life_s = 1000.0 * 3600.0;
  p.backlash_new_rad = 0.005;
  p.backlash_worn_rad = 0.015;
  p.friction_new_nm = 0.02;
  p.friction_worn_nm = 0.04;
  p.gear_wear_life_low_s = 500.0 * 3600.0;
  p.gear_wear_life_high_s = 2000.0 * 3600.0;
  // case-carburized steel designed with S_F = 1 at the knee: 0.4 N·m is the endurance limit,
  // and N = 3e6 (0.4 N·m / τ)^8.738 above it
  p.fatigue_material = GearMaterial::kSteelCaseCarburized;
  p.fatigue_design_torque_nm = 0.4;
  p.fatigue_design_cycles = 3.0e6;
  p.fatigue_design_root_k = 23.0 + kZeroCelsiusK;
  p.fatigue_safety_factor = p.fatigue_safety_factor_low = 1.0;
  p.fatigue_safety_factor_high = 1.2;
  p.fatigue_strength_factor = p.fatigue_strength_factor_high = 1.0;
  p.fatigue_strength_factor_low = 0.8;
  p.fatigue_mean_sensitivity = 0.4;
  p.bearing_life_s = 2000.0 * 3600.0;
  p.bearing_life_low_s = 1000.0 * 3600.0;
  p.bearing_life_high_s = 4000.0 * 3600.0;
  p.bearing_load_exponent = 3.0;
  p.brush_life_s = 2000.0 * 3600.0;
  p.brush_life_low_s = 1000.0 * 3600.0;
  p.brush_life_high_s = 5000.0 * 3600.0;
  p.brush_electrical_share = 0.5;
  p.insulation_life_s = 20000.0 * 3600.0;
  p.insulation_life_low_s = 10000.0 * 3600.0;
  p.insulation_life_high_s = 40000.0 * 3600.0;
  p.insulation_ref_k = 125.0 + kZeroCelsiusK;
  p.insulation_halving_k = 10.0;
  return p;
}

inline ServoTable uniform_table(const ServoParams& params, double ambient_k) {
  PerServo<JointType> types{};
  for (int i = 0; i < kServoCount; ++i) types[i] = static_cast<JointType>(i % kJointTypeCount);
  return ServoTable({params, params, params}, types, ambient_k, "test table");
}

}  // namespace wearlab::wear::testing
