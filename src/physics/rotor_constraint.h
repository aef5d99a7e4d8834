#pragma once
/// A geared motor's rotor coupled rigidly to one joint of a Bullet multibody, solved inside
/// Bullet's constraint solver (docs/simulated-robot.md, "Reflected rotor inertia").
///
/// A rotor of reflected inertia A = N²·J_rotor [kg·m²] turns with the joint (a rigid gear).
/// Over one step of length dt the motor torque τ [N·m, joint side] accelerates the rotor and
/// the rotor passes the impulse λ [N·m·s] on to the link:
///
///     A (q̇⁺ − q̇⁻) = τ dt − λ    ⇔    q̇⁺ + λ / A = q̇⁻ + τ dt / A
///
/// which is one velocity row with target q̇⁻ + τ dt / A and constraint force mixing 1/A, solved
/// together with contacts and limits. The transmitted impulse is bounded by what the gear
/// train can carry, |λ| <= τ_gear,max dt; the rotor inertia is exact (semi-implicit Euler),
/// so a joint cannot reverse within a step under a bounded torque.

#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

namespace wearlab::physics {

/// The rotor row of one revolute or prismatic joint (Bullet link `link`, one degree of freedom).
class RotorConstraint final : public btMultiBodyConstraint {
 public:
  /// @param[in] body  the multibody (must outlive the constraint).
  /// @param[in] link  Bullet link index of the joint's child link.
  RotorConstraint(btMultiBody* body, int link);

  /// Sets the reflected inertia A [kg·m²] (> 0) and the largest torque the gear train passes
  /// to the link [N·m] (> 0, may be +inf).
  void set_rotor(double armature_kg_m2, double gear_torque_limit_nm);
  /// Sets the motor torque for the next step [N·m] and the joint speed at its start [rad/s],
  /// with the step length [s].
  void set_drive(double motor_torque_nm, double joint_speed_rad_s, double time_step_s);
  /// Torque the gear passed to the link in the last step [N·m] (λ / dt).
  double gear_torque_nm() const;

  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override;
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
  void debugDraw(btIDebugDraw*) override {}

 private:
  double armature_kg_m2_ = 1.0;
  double gear_torque_limit_nm_ = 0.0;
  double target_speed_ = 0.0;  // q̇⁻ + τ dt / A
  double time_step_s_ = 1.0;
};

}  // namespace wearlab::physics
