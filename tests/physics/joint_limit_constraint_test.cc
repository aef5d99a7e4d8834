#include "physics/joint_limit_constraint.h"

#include <gtest/gtest.h>

namespace wearlab::physics {
namespace {

// the rows exist within 0.02 rad plus four steps of travel of a bound, and nowhere else
TEST(JointLimitConstraint, RowsExistOnlyWithinReachOfABound) {
  btMultiBody body(1, 1.0, btVector3(1, 1, 1), true, false);
  body.setupRevolute(0, 1.0, btVector3(1, 1, 1), -1, btQuaternion::getIdentity(),
                     btVector3(0, 1, 0), btVector3(0, 0, 0), btVector3(0, 0, 0), false);
  body.finalizeMultiDof();
  const JointLimitConstraint limit(&body, 0, -1.0, 1.0);
  // at rest: reach 0.02 rad
  EXPECT_FALSE(limit.within_reach(0.0, 0.0, 0.001));
  EXPECT_FALSE(limit.within_reach(0.979, 0.0, 0.001));
  EXPECT_TRUE(limit.within_reach(0.981, 0.0, 0.001));
  EXPECT_TRUE(limit.within_reach(-0.981, 0.0, 0.001));
  // at 10 rad/s and 1 ms: reach 0.02 + 4 × 0.01 = 0.06 rad, whichever way it moves
  EXPECT_FALSE(limit.within_reach(0.939, 10.0, 0.001));
  EXPECT_TRUE(limit.within_reach(0.941, 10.0, 0.001));
  EXPECT_TRUE(limit.within_reach(-0.941, -10.0, 0.001));
  // beyond a bound the rows always exist
  EXPECT_TRUE(limit.within_reach(1.2, 0.0, 0.001));
  EXPECT_TRUE(limit.within_reach(-1.2, 0.0, 0.001));
}

}  // namespace
}  // namespace wearlab::physics
