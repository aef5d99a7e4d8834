#include "physics/rotor_constraint.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace wearlab::physics {
namespace {

// the island of the first collider of a multibody (the solver groups constraints by island)
int island_of(const btMultiBody* body) {
  if (const btMultiBodyLinkCollider* base = body->getBaseCollider()) return base->getIslandTag();
  for (int i = 0; i < body->getNumLinks(); ++i) {
    if (const btMultiBodyLinkCollider* c = body->getLink(i).m_collider) return c->getIslandTag();
  }
  return -1;
}

}  // namespace

// the row acts on body A alone: with no body B, the solver does not compute a second (zero)
// articulated-body response per row, which halves the row's setup cost
RotorConstraint::RotorConstraint(btMultiBody* body, int link)
    : btMultiBodyConstraint(body, nullptr, link, -1, 1, false,
                            MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR) {
  finalizeMultiDof();
}

void RotorConstraint::set_rotor(double armature_kg_m2, double gear_torque_limit_nm) {
  armature_kg_m2_ = armature_kg_m2;
  gear_torque_limit_nm_ = gear_torque_limit_nm;
}

void RotorConstraint::set_drive(double motor_torque_nm, double joint_speed_rad_s,
                                double time_step_s) {
  time_step_s_ = time_step_s;
  target_speed_ = joint_speed_rad_s + motor_torque_nm * time_step_s / armature_kg_m2_;
  setMaxAppliedImpulse(gear_torque_limit_nm_ * time_step_s);
}

double RotorConstraint::gear_torque_nm() const {
  return m_data[0] / time_step_s_;
}

void RotorConstraint::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  m_numDofsFinalized = m_jacSizeBoth;
  jacobianA(0)[6 + m_bodyA->getLink(m_linkA).m_dofOffset] = 1;
}

int RotorConstraint::getIslandIdA() const {
  return island_of(m_bodyA);
}
int RotorConstraint::getIslandIdB() const {
  return island_of(m_bodyA);
}

void RotorConstraint::createConstraintRows(btMultiBodyConstraintArray& rows,
                                           btMultiBodyJacobianData& data,
                                           const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  btMultiBodySolverConstraint& row = rows.expandNonInitializing();
  // the other side of the row is the solver's fixed body
  row.m_solverBodyIdA = data.m_fixedBodyId;
  row.m_solverBodyIdB = data.m_fixedBodyId;
  row.m_orgConstraint = this;
  row.m_orgDofIndex = 0;
  const btVector3 zero(0, 0, 0);
  fillMultiBodyConstraint(row, data, jacobianA(0), jacobianB(0), zero, zero, zero, zero, 0.0, info,
                          -m_maxAppliedImpulse, m_maxAppliedImpulse);

  // the row's own effective inverse inertia d = J M⁻¹ Jᵀ, and the joint speed before the
  // solve; then rewrite the row so that its fixed point is q̇⁺ + λ/A = target
  const int ndof = m_bodyA->getNumDofs() + 6;
  double d = 0.0;
  double speed = 0.0;
  for (int i = 0; i < ndof; ++i) {
    const double j = data.m_jacobians[row.m_jacAindex + i];
    d += j * data.m_deltaVelocitiesUnitImpulse[row.m_jacAindex + i];
    speed += j * m_bodyA->getVelocityVector()[i];
  }
  const double compliance = 1.0 / armature_kg_m2_;  // [1/(kg·m²)]
  const double inverse = 1.0 / (d + compliance);
  row.m_jacDiagABInv = inverse;
  row.m_cfm = compliance * inverse;
  row.m_rhs = (target_speed_ - speed) * inverse;
  row.m_rhsPenetration = 0.0;
  row.m_appliedImpulse = 0.0;
  row.m_appliedPushImpulse = 0.0;
  row.m_lowerLimit = -m_maxAppliedImpulse;
  row.m_upperLimit = m_maxAppliedImpulse;
}

}  // namespace wearlab::physics
