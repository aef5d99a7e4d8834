#include "physics/joint_limit_constraint.h"

#include <cmath>

namespace wearlab::physics {

JointLimitConstraint::JointLimitConstraint(btMultiBody* body, int link, double lower, double upper)
    : btMultiBodyJointLimitConstraint(body, link, lower, upper), lower_(lower), upper_(upper) {}

bool JointLimitConstraint::within_reach(double position, double speed, double dt_s) const {
  const double reach = kReachRad + kReachSteps * std::abs(speed) * dt_s;
  return position - lower_ <= reach || upper_ - position <= reach;
}

void JointLimitConstraint::createConstraintRows(btMultiBodyConstraintArray& rows,
                                                btMultiBodyJacobianData& data,
                                                const btContactSolverInfo& info) {
  const double position = m_bodyA->getJointPos(m_linkA);
  const double speed = m_bodyA->getJointVel(m_linkA);
  if (!within_reach(position, speed, info.m_timeStep)) return;
  const int before = rows.size();
  btMultiBodyJointLimitConstraint::createConstraintRows(rows, data, info);
  rows_created_ += rows.size() - before;
}

}  // namespace wearlab::physics
