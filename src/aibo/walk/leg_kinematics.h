#pragma once
/// Forward and inverse kinematics of the ERS-7 leg (three revolute joints: J1 rotator, J2
/// elevator, J3 knee), in the same frames and with the same geometry as
/// robots/aibo_ers7/aibo_ers7.urdf (numbers and their sources: robots/aibo_ers7/SOURCES.md).
///
/// Body frame: x forward, y left, z up; origin midway between the four J1 axes (Tekkotsu's
/// BaseFrame, ../shared/references/aibo-ers7.md §1.2). Joint angles are the URDF's joint
/// coordinates, which are the robot's own (OPEN-R / URBI) joint values in radians, so that a
/// target can be sent to the real robot as it is (Tekkotsu's DH chain [TK-KIN], §1.2):
/// - zero is the leg straight down (the paw within 5 mm fore-aft of its J1 axis);
/// - J1 positive swings the paw away from the body's middle: forward for a front leg,
///   backward for a hind leg (the hind legs are the fore-aft mirror of the front legs);
/// - J2 positive moves the paw away from the body sideways (abduction), on both sides;
/// - J3 positive bends the knee: the front paw moves forward, the hind paw backward.
/// Left and right legs are mirror images across the body's x-z plane with identical joint
/// angles: paw_position_body(right, q) is paw_position_body(left, q) with y negated.

#include <array>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace wearlab::aibo {

/// The four legs, in the URBI / Tekkotsu order (legLF, legRF, legLH, legRH).
enum class Leg : int { kLeftFront = 0, kRightFront = 1, kLeftHind = 2, kRightHind = 3 };
inline constexpr int kLegCount = 4;
inline constexpr std::array<Leg, kLegCount> kAllLegs = {Leg::kLeftFront, Leg::kRightFront,
                                                        Leg::kLeftHind, Leg::kRightHind};

/// Paw names in leg order: the URDF's paw links (origin at the paw-ball centre) and the URBI
/// devices of the paw switches (aibo-ers7.md §4.1).
inline constexpr std::array<std::string_view, kLegCount> kPawNames = {"pawLF", "pawRF", "pawLH",
                                                                      "pawRH"};

/// True for the two front legs.
constexpr bool is_front(Leg leg) {
  return leg == Leg::kLeftFront || leg == Leg::kRightFront;
}
/// True for the two left legs.
constexpr bool is_left(Leg leg) {
  return leg == Leg::kLeftFront || leg == Leg::kLeftHind;
}

/// Joint angles of one leg [rad], in URDF joint coordinates.
struct LegAngles {
  double rotator_rad = 0.0;   ///< J1
  double elevator_rad = 0.0;  ///< J2
  double knee_rad = 0.0;      ///< J3
};

/// Position limits of one leg's joints [rad] (Sony's software limits, SOURCES.md).
struct LegJointLimits {
  LegAngles lower;  ///< smallest allowed angle of each joint [rad]
  LegAngles upper;  ///< largest allowed angle of each joint [rad]
};

/// Why an inverse-kinematics target was or was not reached.
enum class LegIkStatus {
  kReachable,   ///< solved exactly, within the joint limits
  kOutOfReach,  ///< no posture of the knee-bent branch puts the paw there (or a non-finite target)
  kJointLimit,  ///< every knee-bent posture that reaches it lies outside the joint limits
};

/// Result of an inverse-kinematics solve.
struct LegIkResult {
  /// The solution when `reachable`; otherwise a posture within the joint limits near the target
  /// (the target pulled into the leg's reach and each angle clamped to its limits: close to the
  /// target, not the exact closest point).
  LegAngles angles;
  bool reachable = false;  ///< true exactly when `status == LegIkStatus::kReachable`
  LegIkStatus status = LegIkStatus::kOutOfReach;  ///< reachable, or why not
  double residual_m = 0.0;  ///< |FK(angles) - target| [m]; +inf for a non-finite target
};

/// `a_rad` [rad] wrapped into (−π, π] [rad].
double wrap_angle(double a_rad);

/// Paw-ball radius [m].
double paw_radius_m();

/// Point where the J1 and J2 axes of `leg` cross, in the body frame [m] (the leg's "shoulder"
/// or "hip"; its height above the ground is rUNSWift's hF / hB).
Eigen::Vector3d hip_position_body(Leg leg);

/// Joint limits of `leg` [rad].
LegJointLimits leg_joint_limits(Leg leg);

/// True when every angle of `q` lies within `leg_joint_limits(leg)` widened by `tolerance_rad`.
bool within_joint_limits(Leg leg, const LegAngles& q, double tolerance_rad = 0.0);

/// Two-letter leg code used in joint and link names: "LF", "RF", "LH", "RH".
std::string leg_code(Leg leg);

/// URDF / URBI name of joint `joint_number` (1 = rotator, 2 = elevator, 3 = knee) of `leg`,
/// e.g. "legLF1".
/// @throws std::invalid_argument when `joint_number` is not 1, 2 or 3.
std::string leg_joint_name(Leg leg, int joint_number);

/// URDF name of the paw link of `leg` (its origin is the paw-ball centre), e.g. "pawLF"
/// (`kPawNames`).
std::string paw_link_name(Leg leg);

/// Centre of the paw ball in the body frame [m] for the given joint angles.
Eigen::Vector3d paw_position_body(Leg leg, const LegAngles& q);

/// Joint angles that put the paw-ball centre at `paw_body_m` (body frame [m]) on the branch the
/// ERS-7 walks with: the knee bent beyond the angle at which hip, knee and paw line up (11.8°
/// front, 18.9° hind), and of the two elevator angles that give the paw's lateral position the
/// one with the paw below the J1 axis, unless only the other keeps the joints within their
/// limits (a leg lifted sideways above the horizontal).
///
/// Closed form, exact to rounding (no iteration is needed): the J1 and J2 axes cross and the
/// knee axis is parallel to J1 at J2 = 0, so the knee follows from the hip-paw distance, then
/// J2 from the lateral coordinate and J1 from the fore-aft angle. Unreachable targets and
/// targets outside the joint limits are reported (`reachable == false`, `status`), never
/// returned silently wrong.
/// @param[in] leg  which leg.
/// @param[in] paw_body_m  paw-ball centre target in the body frame [m] (3).
/// @return the angles, whether and why (not) reached, and the residual [m].
LegIkResult solve_leg_ik(Leg leg, const Eigen::Vector3d& paw_body_m);

}  // namespace wearlab::aibo
