#pragma once
/// A joint's position limits as rows of Bullet's constraint solver, created only while the joint
/// could reach a limit within the step (docs/performance.md, "Joint-limit rows").
///
/// Bullet's own `btMultiBodyJointLimitConstraint` adds its two rows (lower and upper bound) in
/// every step, wherever the joint is; each row costs an articulated-body solve when it is set up.
/// A limit row only ever pushes the joint away from its bound, and it can only act when the
/// joint reaches the bound within the step. This constraint therefore creates the rows only
/// while the joint is within `kReachRad + kReachSteps · |q̇| · dt` of either bound, and none
/// elsewhere, where the rows would carry no impulse.

#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>

namespace wearlab::physics {

/// The lower and upper position limit of one revolute or prismatic joint (Bullet link `link`).
class JointLimitConstraint final : public btMultiBodyJointLimitConstraint {
 public:
  /// Distance from a bound within which the rows always exist [rad or m].
  static constexpr double kReachRad = 0.02;
  /// Steps of travel at the present joint speed within which the rows exist.
  static constexpr double kReachSteps = 4.0;

  /// @param[in] body   the multibody (must outlive the constraint).
  /// @param[in] link   Bullet link index of the joint's child link.
  /// @param[in] lower  lower bound [rad or m].
  /// @param[in] upper  upper bound [rad or m], >= lower.
  JointLimitConstraint(btMultiBody* body, int link, double lower, double upper);

  /// Whether the rows exist for a joint at `position` moving at `speed` over a step `dt_s` [s].
  bool within_reach(double position, double speed, double dt_s) const;

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
};

}  // namespace wearlab::physics
