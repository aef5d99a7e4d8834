#pragma once
/// A quick test of whether a robot can stand: PD servos hold every joint at the URDF's
/// reference pose (each joint at 0, clamped into its limits) for a while on a flat floor,
/// from just above the floor, and the base's height, the robot's health and the stepping
/// speed are reported. Used by `wearlab robot check`; it knows no particular robot.

#include <string>
#include <vector>

#include "physics/robot_model.h"
#include "physics/world.h"

namespace wearlab::physics {

/// How the stand is run.
struct StandOptions {
  /// Simulated duration [s] (> 0).
  double duration_s = 2.0;
  /// Gap between the lowest collision point and the floor at the start [m] (>= 0); hulls and
  /// boxes grow by the collision margin, which this should exceed.
  double clearance_m = 0.002;
  /// Largest |roll| and |pitch| of the base that still counts as standing [rad].
  double max_tilt_rad = 0.5;
  /// World settings (time step, solver, self-collision filter); rotors are set by the stand.
  WorldSettings settings{};
};

/// What the stand found.
struct StandReport {
  /// True when the health monitor found nothing all along: finite state, no runaway speed,
  /// no link of the base body on the floor, tilt within `max_tilt_rad`.
  bool healthy = true;
  /// For an unhealthy stand, the first problem (HealthMonitor::describe) and when [s].
  std::string problem;
  /// Height of the root link's origin above the floor at the start [m].
  double base_height_start_m = 0.0;
  /// Height of the root link's origin above the floor at the end [m].
  double base_height_end_m = 0.0;
  /// Steps simulated per second of wall-clock time, servos included [1/s].
  double steps_per_s = 0.0;
  /// Steps simulated.
  int steps = 0;
  /// Simulated time [s].
  double duration_s = 0.0;
  /// Reference pose held [rad] or [m] (num_actuated, actuated order).
  std::vector<double> pose;
  /// `World::warnings()` of the stand's world (e.g. pairs filtered because they overlap).
  std::vector<std::string> world_warnings;
  /// `World::step_warnings()` of the stand's world at the end (none for a healthy stand).
  WorldWarnings step_warnings;
};

/// Servo gains of the stand, from the robot's total mass M [kg] and the base's start height
/// h [m] (at least 0.05 m): kp = 20·M·g·h, so that a quarter of the weight on a lever h
/// deflects a joint by about 1/80 rad; kd = sqrt(kp·M)·h (critical damping of M·h²/4);
/// and a reflected rotor inertia A = 2·kd·dt on every joint, so that the explicit PD law is
/// stable however light a link is (kd·dt/A = 0.5). Torques are clamped to the URDF effort
/// limits. For prismatic joints read N/m, N·s/m and kg with h = 1 m.
struct StandGains {
  /// kp [N·m/rad].
  double stiffness_nm_rad = 0.0;
  /// kd [N·m·s/rad].
  double damping_nm_s_rad = 0.0;
  /// A [kg·m²].
  double armature_kg_m2 = 0.0;
};

/// The gains above for a robot of mass `mass_kg` [kg] starting at height `height_m` [m].
StandGains stand_gains(double mass_kg, double height_m, double time_step_s);

/// Runs the stand.
/// @throws std::invalid_argument for options out of range.
StandReport run_stand(const RobotModel& model, const StandOptions& options = {});

}  // namespace wearlab::physics
