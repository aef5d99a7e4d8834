#include "aibo/walk/leg_kinematics.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include <gtest/gtest.h>

namespace wearlab::aibo {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double deg(double d) {
  return d * kPi / 180.0;
}

// grid points lo, ..., hi (n >= 2)
double grid(double lo, double hi, int i, int n) {
  return lo + (hi - lo) * i / (n - 1);
}

void expect_near_vec(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tol_m) {
  EXPECT_NEAR(actual.x(), expected.x(), tol_m);
  EXPECT_NEAR(actual.y(), expected.y(), tol_m);
  EXPECT_NEAR(actual.z(), expected.z(), tol_m);
}

// Hand-computed geometry (aibo-ers7.md §1.2): hip (+-65, +-62.5, 0) mm; knee 9 mm forward on
// front legs and backward on hind legs, 4.7 mm outward, 69.5 mm down; paw ball centre at the
// Tekkotsu foot frame: front 65.434 mm at 4.4088 deg backward of straight down,
// 65.434 sin(4.4088 deg) = 5.030053 mm, 65.434 cos(4.4088 deg) = 65.240378 mm; hind 67.647 mm
// at 11.537 deg forward, 67.647 sin(11.537 deg) = 13.529447 mm, 67.647 cos(11.537 deg) =
// 66.280243 mm.
constexpr double kTol = 1e-9;  // [m]: the hand values carry nine decimals

// checks the zero posture: legs straight down, paw below the knee offset
TEST(LegKinematics, ZeroPostureMatchesHandComputedPaw) {
  const LegAngles zero;
  // LF: x = 65 + 9 - 5.030053, y = 62.5 + 4.7, z = -69.5 - 65.240378 [mm]
  expect_near_vec(paw_position_body(Leg::kLeftFront, zero), {0.068969947, 0.0672, -0.134740378},
                  kTol);
  expect_near_vec(paw_position_body(Leg::kRightFront, zero), {0.068969947, -0.0672, -0.134740378},
                  kTol);
  // LH: x = -65 - 9 + 13.529447, z = -69.5 - 66.280243 [mm]
  expect_near_vec(paw_position_body(Leg::kLeftHind, zero), {-0.060470553, 0.0672, -0.135780243},
                  kTol);
  expect_near_vec(paw_position_body(Leg::kRightHind, zero), {-0.060470553, -0.0672, -0.135780243},
                  kTol);
}

// checks a bent knee: at J3 = 90 deg the shank turns a quarter turn, forward on a front leg
TEST(LegKinematics, KneeAtRightAngleMatchesHandComputedPaw) {
  const LegAngles knee90{0.0, 0.0, deg(90.0)};
  // front shank (-5.030053, -65.240378) turned 90 deg forward -> (65.240378, -5.030053) mm
  expect_near_vec(paw_position_body(Leg::kLeftFront, knee90),
                  {0.065 + 0.009 + 0.065240378, 0.0672, -0.0695 - 0.005030053}, kTol);
  // hind shank (13.529447, -66.280243) turned 90 deg backward -> (-66.280243, -13.529447) mm
  expect_near_vec(paw_position_body(Leg::kRightHind, knee90),
                  {-0.065 - 0.009 - 0.066280243, -0.0672, -0.0695 - 0.013529447}, kTol);
}

// checks J1 swings the paw forward on front legs and backward on hind legs, and J2 abducts
TEST(LegKinematics, RotatorAndElevatorAtRightAngleMatchHandComputedPaw) {
  // LF paw relative to its hip at zero: (3.969947, 4.7, -134.740378) mm; J1 = 90 deg turns
  // (x, z) into (-z, x)
  expect_near_vec(paw_position_body(Leg::kLeftFront, {deg(90.0), 0.0, 0.0}),
                  {0.065 + 0.134740378, 0.0672, 0.003969947}, kTol);
  // LH paw relative to its hip: (4.529447 mm towards the middle, 4.7, -135.780243) mm; J1 =
  // 90 deg turns it backward
  expect_near_vec(paw_position_body(Leg::kLeftHind, {deg(90.0), 0.0, 0.0}),
                  {-0.065 - 0.135780243, 0.0672, -0.004529447}, kTol);
  // J2 = 90 deg turns (y, z) into (-z, y) outward, on either side
  expect_near_vec(paw_position_body(Leg::kLeftFront, {0.0, deg(90.0), 0.0}),
                  {0.068969947, 0.0625 + 0.134740378, 0.0047}, kTol);
  expect_near_vec(paw_position_body(Leg::kRightFront, {0.0, deg(90.0), 0.0}),
                  {0.068969947, -0.0625 - 0.134740378, 0.0047}, kTol);
}

// checks that right legs are the mirror images of left legs at identical joint angles
TEST(LegKinematics, RightLegsMirrorLeftLegs) {
  const std::pair<Leg, Leg> pairs[] = {{Leg::kLeftFront, Leg::kRightFront},
                                       {Leg::kLeftHind, Leg::kRightHind}};
  for (const auto& [left, right] : pairs) {
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < 5; ++j) {
        for (int k = 0; k < 5; ++k) {
          const LegAngles q{grid(-2.0, 2.0, i, 5), grid(-0.17, 1.5, j, 5), grid(-0.4, 2.1, k, 5)};
          const Eigen::Vector3d l = paw_position_body(left, q);
          const Eigen::Vector3d r = paw_position_body(right, q);
          EXPECT_NEAR(r.x(), l.x(), 1e-15);
          EXPECT_NEAR(r.y(), -l.y(), 1e-15);
          EXPECT_NEAR(r.z(), l.z(), 1e-15);
        }
      }
    }
  }
}

// checks IK(FK(q)) reproduces the paw (<= 1e-6 m), and q, over the knee-bent workspace
TEST(LegKinematics, InverseOfForwardRecoversPawOverWorkspace) {
  // the knee-bent branch starts where hip, knee and paw line up: the thigh leans
  // atan(9 / 69.5) = 7.3785 deg one way, the shank 4.4088 (front) / 11.537 (hind) deg the other
  const double thigh_deg = std::atan2(9.0, 69.5) * 180.0 / kPi;
  int solved = 0;
  for (const Leg leg : kAllLegs) {
    const LegJointLimits limits = leg_joint_limits(leg);
    const double straight_deg = thigh_deg + (is_front(leg) ? 4.4088 : 11.537);
    constexpr int kN1 = 13, kN2 = 9, kN3 = 11;
    for (int i = 0; i < kN1; ++i) {
      for (int j = 0; j < kN2; ++j) {
        for (int k = 0; k < kN3; ++k) {
          const LegAngles q{grid(limits.lower.rotator_rad, limits.upper.rotator_rad, i, kN1),
                            grid(limits.lower.elevator_rad, limits.upper.elevator_rad, j, kN2),
                            grid(deg(straight_deg + 1.0), limits.upper.knee_rad, k, kN3)};
          const Eigen::Vector3d target = paw_position_body(leg, q);
          const LegIkResult ik = solve_leg_ik(leg, target);
          ASSERT_TRUE(ik.reachable) << leg_code(leg) << " q = " << q.rotator_rad << ", "
                                    << q.elevator_rad << ", " << q.knee_rad;
          EXPECT_EQ(ik.status, LegIkStatus::kReachable);
          EXPECT_LE((paw_position_body(leg, ik.angles) - target).norm(), 1e-6);
          EXPECT_LE(ik.residual_m, 1e-6);
          EXPECT_NEAR(ik.angles.knee_rad, q.knee_rad, 1e-6);
          // the angles themselves are unique while the leg points below the J1 axis; with J2
          // near 88 deg a lifted leg has a second, paw-below posture reaching the same point
          if (q.elevator_rad <= deg(60.0)) {
            EXPECT_NEAR(ik.angles.rotator_rad, q.rotator_rad, 1e-6);
            EXPECT_NEAR(ik.angles.elevator_rad, q.elevator_rad, 1e-6);
          }
          ++solved;
        }
      }
    }
  }
  EXPECT_EQ(solved, 4 * 13 * 9 * 11);
}

// checks every target of a Cartesian grid is either solved exactly in limits or reported
TEST(LegKinematics, CartesianGridTargetsAreSolvedOrReported) {
  for (const Leg leg : kAllLegs) {
    const Eigen::Vector3d hip = hip_position_body(leg);
    int reachable = 0;
    int out_of_reach = 0;
    int beyond_limits = 0;
    constexpr int kN = 17;
    for (int i = 0; i < kN; ++i) {
      for (int j = 0; j < kN; ++j) {
        for (int k = 0; k < kN; ++k) {
          const Eigen::Vector3d target =
              hip + Eigen::Vector3d(grid(-0.16, 0.16, i, kN), grid(-0.16, 0.16, j, kN),
                                    grid(-0.16, 0.16, k, kN));
          const LegIkResult ik = solve_leg_ik(leg, target);
          const double achieved_m = (paw_position_body(leg, ik.angles) - target).norm();
          EXPECT_NEAR(ik.residual_m, achieved_m, 1e-12);
          EXPECT_TRUE(within_joint_limits(leg, ik.angles));
          EXPECT_EQ(ik.reachable, ik.status == LegIkStatus::kReachable);
          if (ik.reachable) {
            EXPECT_LE(achieved_m, 1e-6);
            ++reachable;
          } else {
            // a target reported unreachable is indeed missed by the returned posture
            EXPECT_GT(achieved_m, 1e-6);
            (ik.status == LegIkStatus::kOutOfReach ? out_of_reach : beyond_limits)++;
          }
          // beyond the straight leg (at most 9 + 69.5 + 4.7 + 67.647 mm long) nothing is
          // reachable
          if ((target - hip).norm() > 0.151) {
            EXPECT_EQ(ik.status, LegIkStatus::kOutOfReach);
          }
        }
      }
    }
    EXPECT_GT(reachable, 100) << leg_code(leg);
    EXPECT_GT(out_of_reach, 100) << leg_code(leg);
    EXPECT_GT(beyond_limits, 100) << leg_code(leg);
  }
}

// checks a target farther than the straight leg is reported out of reach, with the gap
TEST(LegKinematics, TargetBeyondFullExtensionIsOutOfReach) {
  for (const Leg leg : kAllLegs) {
    const Eigen::Vector3d target = hip_position_body(leg) + Eigen::Vector3d(0.0, 0.0, -0.2);
    const LegIkResult ik = solve_leg_ik(leg, target);
    EXPECT_FALSE(ik.reachable);
    EXPECT_EQ(ik.status, LegIkStatus::kOutOfReach);
    // the straight leg is shorter than 9 + 69.5 + 4.7 + 67.647 = 150.8 mm
    EXPECT_GT(ik.residual_m, 0.2 - 0.1508);
  }
}

// checks the hip itself (closer than the folded leg can reach) is reported out of reach
TEST(LegKinematics, TargetAtHipIsOutOfReach) {
  const LegIkResult ik = solve_leg_ik(Leg::kLeftFront, hip_position_body(Leg::kLeftFront));
  EXPECT_FALSE(ik.reachable);
  EXPECT_EQ(ik.status, LegIkStatus::kOutOfReach);
  EXPECT_GT(ik.residual_m, 0.0);
}

// checks a paw that needs the knee beyond 122 deg is reported and the knee held at its limit
TEST(LegKinematics, TargetNeedingKneeBeyondLimitIsReported) {
  for (const Leg leg : kAllLegs) {
    const Eigen::Vector3d target = paw_position_body(leg, {deg(20.0), deg(10.0), deg(140.0)});
    const LegIkResult ik = solve_leg_ik(leg, target);
    EXPECT_FALSE(ik.reachable) << leg_code(leg);
    EXPECT_EQ(ik.status, LegIkStatus::kJointLimit) << leg_code(leg);
    EXPECT_DOUBLE_EQ(ik.angles.knee_rad, deg(122.0));
    EXPECT_GT(ik.residual_m, 1e-3);
  }
}

// checks a paw that needs J1 beyond its limit is reported (front +130 deg, hind +115 deg)
TEST(LegKinematics, TargetNeedingRotatorBeyondLimitIsReported) {
  for (const Leg leg : kAllLegs) {
    const Eigen::Vector3d target = paw_position_body(leg, {deg(150.0), deg(5.0), deg(60.0)});
    const LegIkResult ik = solve_leg_ik(leg, target);
    EXPECT_FALSE(ik.reachable) << leg_code(leg);
    EXPECT_EQ(ik.status, LegIkStatus::kJointLimit) << leg_code(leg);
    EXPECT_DOUBLE_EQ(ik.angles.rotator_rad, deg(is_front(leg) ? 130.0 : 115.0));
    EXPECT_GT(ik.residual_m, 1e-3);
  }
}

// checks a paw tucked under the body (J2 below -10 deg) is reported
TEST(LegKinematics, TargetNeedingInwardElevatorBeyondLimitIsReported) {
  for (const Leg leg : kAllLegs) {
    const Eigen::Vector3d target = paw_position_body(leg, {deg(-20.0), deg(-30.0), deg(70.0)});
    const LegIkResult ik = solve_leg_ik(leg, target);
    EXPECT_FALSE(ik.reachable) << leg_code(leg);
    EXPECT_EQ(ik.status, LegIkStatus::kJointLimit) << leg_code(leg);
    EXPECT_DOUBLE_EQ(ik.angles.elevator_rad, deg(-10.0));
  }
}

// checks the zero posture's paw is reached on the bent branch with the knee at twice the
// straight-leg angle (the hip-paw distance depends on the knee only through cos(q3 - straight))
TEST(LegKinematics, ZeroPosturePawIsReachedWithKneeAtTwiceTheStraightAngle) {
  const double thigh_deg = std::atan2(9.0, 69.5) * 180.0 / kPi;  // 7.3785 deg
  for (const Leg leg : kAllLegs) {
    const Eigen::Vector3d target = paw_position_body(leg, LegAngles{});
    const LegIkResult ik = solve_leg_ik(leg, target);
    EXPECT_TRUE(ik.reachable);
    EXPECT_LE(ik.residual_m, 1e-12);
    // (1e-7 rad: the paw vectors are the Tekkotsu polar values rounded to 1 nm)
    EXPECT_NEAR(ik.angles.knee_rad, deg(2.0 * (thigh_deg + (is_front(leg) ? 4.4088 : 11.537))),
                1e-7);
    EXPECT_NEAR(ik.angles.elevator_rad, 0.0, 1e-9);
  }
}

// checks the rUNSWift nominal stance (front 100 mm, back 132 mm hip heights, paws under the
// hips, body pitched by asin(32 / 130)) is reachable within limits
TEST(LegKinematics, RunswiftNominalStanceIsReachable) {
  const double pitch_rad = std::asin((0.132 - 0.100) / 0.130);
  for (const Leg leg : kAllLegs) {
    const double drop_m = (is_front(leg) ? 0.100 : 0.132) - paw_radius_m();
    // straight down in the world, seen from the nose-down pitched body frame
    const Eigen::Vector3d offset(drop_m * std::sin(pitch_rad), (is_left(leg) ? 1.0 : -1.0) * 0.0047,
                                 -drop_m * std::cos(pitch_rad));
    const LegIkResult ik = solve_leg_ik(leg, hip_position_body(leg) + offset);
    EXPECT_TRUE(ik.reachable) << leg_code(leg);
    EXPECT_LE(ik.residual_m, 1e-9);
    EXPECT_NEAR(ik.angles.elevator_rad, 0.0, 1e-9);
  }
}

// checks a non-finite target is reported, not solved
TEST(LegKinematics, NonFiniteTargetIsReported) {
  const LegIkResult ik = solve_leg_ik(Leg::kRightHind, Eigen::Vector3d(0.0, std::nan(""), 0.0));
  EXPECT_FALSE(ik.reachable);
  EXPECT_EQ(ik.status, LegIkStatus::kOutOfReach);
  EXPECT_TRUE(std::isinf(ik.residual_m));
}

// checks the joint limits are Sony's software limits, J1 split front/rear (aibo-ers7.md §1.3)
TEST(LegKinematics, JointLimitsAreSonySoftwareLimits) {
  for (const Leg leg : kAllLegs) {
    const LegJointLimits limits = leg_joint_limits(leg);
    EXPECT_DOUBLE_EQ(limits.lower.rotator_rad, deg(is_front(leg) ? -115.0 : -130.0));
    EXPECT_DOUBLE_EQ(limits.upper.rotator_rad, deg(is_front(leg) ? 130.0 : 115.0));
    EXPECT_DOUBLE_EQ(limits.lower.elevator_rad, deg(-10.0));
    EXPECT_DOUBLE_EQ(limits.upper.elevator_rad, deg(88.0));
    EXPECT_DOUBLE_EQ(limits.lower.knee_rad, deg(-25.0));
    EXPECT_DOUBLE_EQ(limits.upper.knee_rad, deg(122.0));
  }
  EXPECT_TRUE(within_joint_limits(Leg::kLeftFront, {deg(130.0), deg(88.0), deg(-25.0)}));
  EXPECT_FALSE(within_joint_limits(Leg::kLeftHind, {deg(130.0), 0.0, 0.0}));
  EXPECT_TRUE(within_joint_limits(Leg::kLeftHind, {deg(130.0), 0.0, 0.0}, deg(15.0)));
}

// checks joint and link names follow URBI (legLF1 ... legRH3, pawLF ... pawRH)
TEST(LegKinematics, NamesFollowUrbi) {
  EXPECT_EQ(leg_joint_name(Leg::kLeftFront, 1), "legLF1");
  EXPECT_EQ(leg_joint_name(Leg::kRightFront, 2), "legRF2");
  EXPECT_EQ(leg_joint_name(Leg::kLeftHind, 3), "legLH3");
  EXPECT_EQ(leg_joint_name(Leg::kRightHind, 1), "legRH1");
  EXPECT_EQ(paw_link_name(Leg::kRightHind), "pawRH");
  EXPECT_THROW(leg_joint_name(Leg::kLeftFront, 4), std::invalid_argument);
  EXPECT_NEAR(paw_radius_m(), 0.023433 / 2.0, 1e-12);
}

}  // namespace
}  // namespace wearlab::aibo
