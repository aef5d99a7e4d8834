#pragma once
/// Electrical model of one servo: a brushed DC motor behind a gear train, fed by the battery
/// through a current-limited driver (docs/servo-model.md §1).
///
///   ω_m = N ω_j
///   τ_m = τ_j / (N η_g)   when τ_j ω_j >= 0 (the motor drives the load, or holds it)
///   τ_m = τ_j η_b / N     when τ_j ω_j <  0 (the load drives the motor back)
///   I   = τ_m / k_M + I_0 sign(ω_m)
///   U   = R(T_w) I + k_M ω_m,      R(T_w) = R_ref (1 + α (T_w − T_ref))
///   P_cu = I² R(T_w),  P_fric = k_M I_0 |ω_m|,  P_gear = τ_m ω_m − τ_j ω_j,  P_el = U I
///
/// so that P_el = P_cu + P_fric + P_gear + τ_j ω_j exactly. The torque the servo can
/// deliver is bounded by |U| <= V, |I| <= I_max and the thermal derating factor.

#include "wear/servo_params.h"

namespace wearlab::wear {

/// The motor's state for one joint torque and speed at one winding temperature.
struct MotorPoint {
  double motor_speed_rad_s = 0.0;   ///< ω_m [rad/s]
  double motor_torque_nm = 0.0;     ///< τ_m, shaft torque after motor friction [N·m]
  double torque_gain = 0.0;         ///< ∂τ_m/∂τ_j on this branch [-]
  double current_a = 0.0;           ///< I [A]
  double voltage_v = 0.0;           ///< terminal voltage U [V]
  double resistance_ohm = 0.0;      ///< R(T_w) [Ω]
  double copper_loss_w = 0.0;       ///< P_cu, heat in the winding [W]
  double friction_loss_w = 0.0;     ///< P_fric, brush and bearing friction (into the housing) [W]
  double gear_loss_w = 0.0;         ///< P_gear, gear train loss (into the housing) [W]
  double electrical_power_w = 0.0;  ///< P_el = U I, drawn from the supply (negative: returned) [W]
};

/// Operating point for joint torque `joint_torque_nm` [N·m] and joint speed
/// `joint_speed_rad_s` [rad/s] with the winding at `winding_k` [K]. No limits applied.
MotorPoint motor_point(const ServoParams& params, double winding_k, double joint_torque_nm,
                       double joint_speed_rad_s);

/// Winding resistance R(T_w) [Ω] at `winding_k` [K].
double winding_resistance_ohm(const ServoParams& params, double winding_k);

/// Over-temperature derating factor: 1 up to `derate_start_k`, falling linearly to 0 at
/// `winding_max_k`, 0 above [-].
double derating_factor(const ServoParams& params, double winding_k);

/// Largest torque magnitudes the servo can deliver at one joint speed and winding
/// temperature, with their derivatives with respect to the winding temperature.
struct TorqueLimits {
  /// Largest torque in the direction of motion (or holding, at zero speed) [N·m]; negative
  /// above the no-load speed, where even full forward voltage brakes the joint.
  double drive_nm = 0.0;
  double brake_nm = 0.0;        ///< torque against the motion [N·m]; equals drive_nm at zero speed
  double drive_nm_per_k = 0.0;  ///< ∂drive_nm/∂T_w [N·m/K]
  double brake_nm_per_k = 0.0;  ///< ∂brake_nm/∂T_w [N·m/K]
};

/// Torque limits from the supply voltage, the current limit (both signs) and the derating
/// factor at joint speed `joint_speed_rad_s` [rad/s] and winding temperature `winding_k` [K].
/// Driving, the train passes η_f·N·τ_m; braking (back-driven), N·τ_m/η_b (Modelica LossyGear,
/// ../shared/references/ers7-actuator.md §4), so the brake limit is at most
/// N·k_M·(I_max + I_0)/η_b.
TorqueLimits torque_limits(const ServoParams& params, double winding_k, double joint_speed_rad_s);

/// Current at the rated joint torque and speed [A] (weights the brush wear).
double rated_current_a(const ServoParams& params);

/// Joint speed at which the motor, unloaded, draws its no-load current at the full supply
/// voltage with the winding at `winding_k` [rad/s].
double no_load_speed_rad_s(const ServoParams& params, double winding_k);

}  // namespace wearlab::wear
