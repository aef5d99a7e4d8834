#include "physics/joint_limit_constraint.h"

#include <cmath>

namespace wearlab::physics {

JointLimitConstraint::JointLimitConstraint(btMultiBody* body, int link, double lower, double upper)
    : btMultiBodyJointLimitConstraint(body, link, lower, upper) {}

bool JointLimitConstraint::within_reach(double position, double speed, double dt_s) const {
  const double reach = kReachRad + kReachSteps * std::abs(speed) * dt_s;
  // the bounds are the ones Bullet's limit keeps (m_lowerBound, m_upperBound)
  return position - m_lowerBound <= reach || m_upperBound - position <= reach;
}

void JointLimitConstraint::createConstraintRows(btMultiBodyConstraintArray& rows,
                                                btMultiBodyJacobianData& data,
                                                const btContactSolverInfo& info) {
  const double position = m_bodyA->getJointPos(m_linkA);
  const double speed = m_bodyA->getJointVel(m_linkA);
  if (!within_reach(position, speed, info.m_timeStep)) return;
  btMultiBodyJointLimitConstraint::createConstraintRows(rows, data, info);
}

}  // namespace wearlab::physics
