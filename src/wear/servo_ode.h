#pragma once
/// The ODE system of one servo: its continuous states, their derivative for piecewise-constant
/// inputs (joint torque command and joint speed), the analytic Jacobian, and the root
/// functions that locate the switches of the over-temperature protection. Pure functions of
/// (parameters, inputs, state); `ServoBank` integrates them with CVODE.
///
/// The torque the servo delivers is the command clamped to the torque limits at the current
/// winding temperature (motor.h), so a hot servo delivers less torque than asked for.

#include <array>
#include <span>

#include "wear/servo_params.h"

namespace wearlab::wear {

/// Index of each continuous state of one servo.
enum StateIndex : int {
  kWindingK = 0,           ///< winding temperature T_w [K]
  kHousingK = 1,           ///< housing temperature T_h [K]
  kGearWearState = 2,      ///< gear wear life used [-]
  kBearingState = 3,       ///< bearing life used [-]
  kBrushState = 4,         ///< brush life used [-]
  kInsulationState = 5,    ///< insulation life used [-]
  kElectricalEnergyJ = 6,  ///< electrical energy drawn from the supply [J]
  kHeatLostJ = 7,          ///< heat given to the ambient air [J]
  kWorkJ = 8,              ///< mechanical work delivered at the joint [J]
  kStateSize = 9,
};

/// Number of root functions of one servo.
inline constexpr int kRootCount = 4;

/// Index of each root function: it crosses zero where the right-hand side switches form.
enum RootIndex : int {
  kRootDerateStart = 0,   ///< T_w − derate_start_k
  kRootWindingMax = 1,    ///< T_w − winding_max_k
  kRootTorqueLimit = 2,   ///< torque limit − |command|: the clamp engages or releases
  kRootCurrentLimit = 3,  ///< voltage-allowed current − current limit
};

/// Interval means of quantities computed at every physics step from that step's delivered
/// joint torque and speed (temperature-independent, so the means are exact over the interval).
struct SampledLoad {
  double current_sq_a2 = 0.0;    ///< mean I² [A²]: copper loss I_rms² R(T_w)
  double housing_loss_w = 0.0;   ///< mean gear and motor friction loss P_gear + P_fric [W]
  double emf_power_w = 0.0;      ///< mean k_M ω_m I [W]: P_el = I_rms² R(T_w) + this
  double work_w = 0.0;           ///< mean τ_j ω_j [W]
  double gear_wear_per_s = 0.0;  ///< mean Archard rate [1/s]
  double bearing_per_s = 0.0;    ///< mean bearing damage rate [1/s]
  double brush_per_s = 0.0;      ///< mean brush wear rate [1/s]

  bool operator==(const SampledLoad&) const = default;
};

/// Inputs held constant over one control interval.
struct ServoInputs {
  double torque_nm = 0.0;    ///< joint torque commanded (or the samples' mean) [N·m]
  double speed_rad_s = 0.0;  ///< joint speed (or the samples' mean) [rad/s]
  double ambient_k = 0.0;    ///< ambient temperature [K]
  /// true: the interval is described by `load` (physics-rate samples of delivered torque);
  /// false: by the constant command `torque_nm`, clamped to the limits inside the ODE.
  bool sampled = false;
  SampledLoad load;  ///< the samples' means (when `sampled`)

  bool operator==(const ServoInputs&) const = default;
};

/// The sampled load of one physics step with delivered joint torque `joint_torque_nm` [N·m]
/// at joint speed `joint_speed_rad_s` [rad/s] (averaging these over an interval gives its
/// `SampledLoad`). The same torque drives the motor and loads the gear teeth.
SampledLoad sampled_load(const ServoParams& params, double joint_torque_nm,
                         double joint_speed_rad_s);
/// The same where the rotor's inertia stands between them: `motor_torque_nm` [N·m] (joint
/// side) sets the current, the winding's heat, the brushes and the work, `gear_torque_nm`
/// [N·m], what the gear train passed to the link, loads the teeth and the bearing.
SampledLoad sampled_load(const ServoParams& params, double motor_torque_nm, double gear_torque_nm,
                         double joint_speed_rad_s);

/// Torque the servo delivers for a command, at one winding temperature.
struct DeliveredTorque {
  double torque_nm = 0.0;        ///< delivered joint torque [N·m]
  double torque_nm_per_k = 0.0;  ///< its derivative with respect to T_w [N·m/K]
  bool limited = false;          ///< true when the command exceeded the limit
};

/// The command of `inputs` clamped to the torque limits with the winding at `winding_k` [K].
DeliveredTorque delivered_torque(const ServoParams& params, const ServoInputs& inputs,
                                 double winding_k);

/// dy/dt of one servo for state `y` (kStateSize) under `inputs`.
void servo_derivative(const ServoParams& params, const ServoInputs& inputs,
                      std::span<const double, kStateSize> y, std::span<double, kStateSize> ydot);

/// Jacobian ∂(dy/dt)/∂y, column-major (entry (i, j) at `jacobian[j * kStateSize + i]`).
void servo_jacobian(const ServoParams& params, const ServoInputs& inputs,
                    std::span<const double, kStateSize> y,
                    std::span<double, kStateSize * kStateSize> jacobian);

/// Root functions (see RootIndex), each continuous in the state.
void servo_roots(const ServoParams& params, const ServoInputs& inputs,
                 std::span<const double, kStateSize> y, std::span<double, kRootCount> g);

}  // namespace wearlab::wear
