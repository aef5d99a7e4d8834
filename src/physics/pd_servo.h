#pragma once
/// A joint servo computed by the project at the physics rate: a PID law with a torque limit
/// that may change every step (set by a motor model), a speed limit, and a backlash dead band.

namespace wearlab::physics {

struct Joint;

/// PID position servo for one joint. For a revolute joint the units are rad, rad/s and N·m; for a
/// prismatic joint read m, m/s and N.
///
/// torque = clamp(kp·dead_band(q* − q) + kd·(q̇* − q̇), lower, upper), where dead_band(e) is
/// 0 for |e| <= b/2 and e − sign(e)·b/2 beyond (b = backlash width); inside the dead band the
/// gear train is disengaged and no torque at all is transmitted (the damping term is cut too).
/// Speed limit: when |q̇| exceeds it, a torque that would speed the joint up further is cut
/// to zero; torque that brakes is kept.
///
/// With an integral gain ki (`set_integral_gain`), `command_nm` adds ki·∫dead_band(q* − q)dt,
/// integrated once per call over the time step given there (forward Euler). The integral is
/// held while the output is clamped against its direction (conditional integration, no
/// wind-up) and never exceeds the torque bounds by itself. `torque_nm` reads the law without
/// advancing the integral.
///
/// Example:
/// @code
///   PdServo servo(/*kp*/ 5.0, /*kd*/ 0.05, /*torque_limit_nm*/ 1.2, /*speed_limit_rad_s*/ 6.0);
///   servo.set_torque_limit_nm(motor.available_torque_nm());  // every step
///   world.set_joint_torque(j, servo.torque_nm(target, 0.0, world.joint_position(j),
///                                             world.joint_velocity(j)));
/// @endcode
class PdServo {
 public:
  /// @param[in] stiffness_nm_rad  kp [N·m/rad] (>= 0).
  /// @param[in] damping_nm_s_rad  kd [N·m·s/rad] (>= 0).
  /// @param[in] torque_limit_nm  symmetric torque limit [N·m] (>= 0, may be +inf).
  /// @param[in] speed_limit_rad_s  speed limit [rad/s] (> 0, may be +inf).
  /// @throws std::invalid_argument for values out of range or NaN.
  PdServo(double stiffness_nm_rad, double damping_nm_s_rad, double torque_limit_nm,
          double speed_limit_rad_s);

  /// A servo with the joint's URDF effort limit and velocity limit.
  /// @throws std::invalid_argument for gains out of range.
  static PdServo for_joint(const Joint& joint, double stiffness_nm_rad, double damping_nm_s_rad);

  /// Sets kp [N·m/rad] and kd [N·m·s/rad] (both >= 0).
  void set_gains(double stiffness_nm_rad, double damping_nm_s_rad);
  /// Sets a symmetric torque limit [N·m] (>= 0): torque in [−limit, +limit].
  void set_torque_limit_nm(double torque_limit_nm);
  /// Sets an asymmetric torque range [N·m] (lower <= upper), e.g. a motor whose back-EMF
  /// leaves less torque in the direction it turns, or none at all above its no-load speed
  /// (both bounds of one sign: the motor can only brake).
  void set_torque_bounds_nm(double lower_nm, double upper_nm);
  /// Sets the speed limit [rad/s] (> 0).
  void set_speed_limit_rad_s(double speed_limit_rad_s);
  /// Sets the full width of the backlash dead band [rad] (>= 0).
  void set_backlash_rad(double backlash_rad);
  /// Sets the integral gain ki [N·m/(rad·s)] (>= 0) and the time step each `command_nm` call
  /// integrates over [s] (> 0); resets the integral.
  void set_integral_gain(double integral_nm_rad_s, double time_step_s);

  /// The torque to apply [N·m].
  /// @param[in] target_rad  position target q* [rad].
  /// @param[in] target_rad_s  velocity target q̇* [rad/s].
  /// @param[in] position_rad  measured position q [rad].
  /// @param[in] velocity_rad_s  measured velocity q̇ [rad/s].
  double torque_nm(double target_rad, double target_rad_s, double position_rad,
                   double velocity_rad_s) const;
  /// The torque to apply [N·m], as `torque_nm`, after advancing the integral by one time step.
  double command_nm(double target_rad, double target_rad_s, double position_rad,
                    double velocity_rad_s);

  /// kp [N·m/rad].
  double stiffness_nm_rad() const { return stiffness_nm_rad_; }
  /// kd [N·m·s/rad].
  double damping_nm_s_rad() const { return damping_nm_s_rad_; }
  /// Lower torque bound [N·m].
  double torque_lower_nm() const { return torque_lower_nm_; }
  /// Upper torque bound [N·m].
  double torque_upper_nm() const { return torque_upper_nm_; }
  /// Speed limit [rad/s].
  double speed_limit_rad_s() const { return speed_limit_rad_s_; }
  /// Full backlash width [rad].
  double backlash_rad() const { return backlash_rad_; }
  /// ki [N·m/(rad·s)].
  double integral_gain_nm_rad_s() const { return integral_gain_nm_rad_s_; }
  /// The integral term's torque [N·m].
  double integral_nm() const { return integral_nm_; }

 private:
  double stiffness_nm_rad_ = 0.0;
  double damping_nm_s_rad_ = 0.0;
  double torque_lower_nm_ = 0.0;
  double torque_upper_nm_ = 0.0;
  double speed_limit_rad_s_ = 0.0;
  double backlash_rad_ = 0.0;
  double integral_gain_nm_rad_s_ = 0.0;
  double time_step_s_ = 0.0;
  double integral_nm_ = 0.0;  // ki ∫ e dt [N·m]
};

}  // namespace wearlab::physics
