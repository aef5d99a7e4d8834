#include "aibo/walk/leg_kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace wearlab::aibo {
namespace {

// Geometry of robots/aibo_ers7/aibo_ers7.urdf (sources in robots/aibo_ers7/SOURCES.md). Every
// leg is written in the "canonical" frame of the left front leg: hip at the origin, x forward,
// y outward, z up. A leg's body-frame vectors are the canonical ones with x negated for the
// hind legs and y negated for the right legs; the mirrored joint axes of the URDF make the
// joint angles identical in both frames.

// J1/J2 axis crossing, body frame: +-65 mm fore-aft, +-62.5 mm lateral [m] (§1.2 [TK-KIN], [WB]).
constexpr double kHipForwardM = 0.065;
constexpr double kHipLateralM = 0.0625;

// knee axis relative to the hip at J1 = J2 = 0: 9 mm forward (backward on hind legs), 4.7 mm
// outward, 69.5 mm down [m] (§1.2 [RS-GEO] tLeg, [WB] J3 anchor).
constexpr double kKneeXM = 0.009;
constexpr double kKneeYM = 0.0047;
constexpr double kKneeZM = -0.0695;

// paw-ball centre relative to the knee at J3 = 0, canonical frame [m]: Tekkotsu foot frames
// 65.434 mm at 4.4088 deg (front) and 67.647 mm at 11.537 deg (hind) from the thigh's
// downward direction, towards the body's middle (§1.2 [TK-KIN]):
// front x = -65.434 sin(4.4088 deg), z = -65.434 cos(4.4088 deg);
// hind  x = -67.647 sin(11.537 deg), z = -67.647 cos(11.537 deg).
constexpr double kFrontPawXM = -0.005030053;
constexpr double kFrontPawZM = -0.065240378;
constexpr double kHindPawXM = -0.013529447;
constexpr double kHindPawZM = -0.066280243;

// paw-ball radius: Tekkotsu ERS7Info BallOfFootRadius = 23.433 / 2 mm (§1.2 [TK-INFO]).
constexpr double kPawRadiusM = 0.0117165;

// joint limits [deg]: Sony's software limits, J1 split front/rear (§1.3; SOURCES.md).
constexpr double kFrontRotatorMinDeg = -115.0;
constexpr double kFrontRotatorMaxDeg = 130.0;
constexpr double kHindRotatorMinDeg = -130.0;
constexpr double kHindRotatorMaxDeg = 115.0;
constexpr double kElevatorMinDeg = -10.0;
constexpr double kElevatorMaxDeg = 88.0;
constexpr double kKneeMinDeg = -25.0;
constexpr double kKneeMaxDeg = 122.0;

// a solution this far outside a limit still counts as within it (then clamped) [rad]
constexpr double kLimitToleranceRad = 1e-9;
// a cosine this far beyond +-1 is rounding, not an unreachable target
constexpr double kCosineTolerance = 1e-12;

constexpr double deg_to_rad(double deg) {
  return deg * std::numbers::pi / 180.0;
}

double sign_x(Leg leg) {
  return is_front(leg) ? 1.0 : -1.0;
}
double sign_y(Leg leg) {
  return is_left(leg) ? 1.0 : -1.0;
}

// body-frame vector <-> canonical-frame vector (the mirror is its own inverse)
Eigen::Vector3d mirror(Leg leg, const Eigen::Vector3d& v) {
  return {sign_x(leg) * v.x(), sign_y(leg) * v.y(), v.z()};
}

Eigen::Vector3d knee_offset() {
  return {kKneeXM, kKneeYM, kKneeZM};
}

Eigen::Vector3d paw_offset(Leg leg) {
  return is_front(leg) ? Eigen::Vector3d(kFrontPawXM, 0.0, kFrontPawZM)
                       : Eigen::Vector3d(kHindPawXM, 0.0, kHindPawZM);
}

// canonical J1 and J3: rotation about -y (positive swings a downward vector forward)
Eigen::Vector3d swing(double q_rad, const Eigen::Vector3d& v) {
  const double c = std::cos(q_rad);
  const double s = std::sin(q_rad);
  return {c * v.x() - s * v.z(), v.y(), s * v.x() + c * v.z()};
}

// canonical J2: rotation about +x (positive swings a downward vector outward)
Eigen::Vector3d abduct(double q_rad, const Eigen::Vector3d& v) {
  const double c = std::cos(q_rad);
  const double s = std::sin(q_rad);
  return {v.x(), c * v.y() - s * v.z(), s * v.y() + c * v.z()};
}

// paw centre relative to the hip, canonical frame [m]
Eigen::Vector3d canonical_paw(Leg leg, const LegAngles& q) {
  const Eigen::Vector3d shank = knee_offset() + swing(q.knee_rad, paw_offset(leg));
  return swing(q.rotator_rad, abduct(q.elevator_rad, shank));
}

LegAngles clamp_to_limits(const LegAngles& q, const LegJointLimits& limits) {
  return {std::clamp(q.rotator_rad, limits.lower.rotator_rad, limits.upper.rotator_rad),
          std::clamp(q.elevator_rad, limits.lower.elevator_rad, limits.upper.elevator_rad),
          std::clamp(q.knee_rad, limits.lower.knee_rad, limits.upper.knee_rad)};
}

}  // namespace

double wrap_angle(double a_rad) {
  const double two_pi = 2.0 * std::numbers::pi;
  a_rad = std::remainder(a_rad, two_pi);
  return a_rad <= -std::numbers::pi ? a_rad + two_pi : a_rad;
}

double paw_radius_m() {
  return kPawRadiusM;
}

Eigen::Vector3d hip_position_body(Leg leg) {
  return {sign_x(leg) * kHipForwardM, sign_y(leg) * kHipLateralM, 0.0};
}

LegJointLimits leg_joint_limits(Leg leg) {
  LegJointLimits limits;
  limits.lower.rotator_rad = deg_to_rad(is_front(leg) ? kFrontRotatorMinDeg : kHindRotatorMinDeg);
  limits.upper.rotator_rad = deg_to_rad(is_front(leg) ? kFrontRotatorMaxDeg : kHindRotatorMaxDeg);
  limits.lower.elevator_rad = deg_to_rad(kElevatorMinDeg);
  limits.upper.elevator_rad = deg_to_rad(kElevatorMaxDeg);
  limits.lower.knee_rad = deg_to_rad(kKneeMinDeg);
  limits.upper.knee_rad = deg_to_rad(kKneeMaxDeg);
  return limits;
}

bool within_joint_limits(Leg leg, const LegAngles& q, double tolerance_rad) {
  const LegJointLimits limits = leg_joint_limits(leg);
  const auto inside = [tolerance_rad](double v, double lo, double hi) {
    return v >= lo - tolerance_rad && v <= hi + tolerance_rad;
  };
  return inside(q.rotator_rad, limits.lower.rotator_rad, limits.upper.rotator_rad) &&
         inside(q.elevator_rad, limits.lower.elevator_rad, limits.upper.elevator_rad) &&
         inside(q.knee_rad, limits.lower.knee_rad, limits.upper.knee_rad);
}

std::string leg_code(Leg leg) {
  switch (leg) {
    case Leg::kLeftFront:
      return "LF";
    case Leg::kRightFront:
      return "RF";
    case Leg::kLeftHind:
      return "LH";
    case Leg::kRightHind:
      return "RH";
  }
  throw std::logic_error("leg_code: invalid Leg value " + std::to_string(static_cast<int>(leg)));
}

std::string leg_joint_name(Leg leg, int joint_number) {
  if (joint_number < 1 || joint_number > 3) {
    throw std::invalid_argument("leg_joint_name: joint number " + std::to_string(joint_number) +
                                " of leg " + leg_code(leg) + " is not 1, 2 or 3");
  }
  return "leg" + leg_code(leg) + std::to_string(joint_number);
}

std::string paw_link_name(Leg leg) {
  return std::string(kPawNames[static_cast<int>(leg)]);
}

Eigen::Vector3d paw_position_body(Leg leg, const LegAngles& q) {
  return hip_position_body(leg) + mirror(leg, canonical_paw(leg, q));
}

LegIkResult solve_leg_ik(Leg leg, const Eigen::Vector3d& paw_body_m) {
  LegIkResult result;
  if (!paw_body_m.allFinite()) {
    result.status = LegIkStatus::kOutOfReach;
    result.residual_m = std::numeric_limits<double>::infinity();
    return result;
  }
  const LegJointLimits limits = leg_joint_limits(leg);
  const Eigen::Vector3d target = mirror(leg, paw_body_m - hip_position_body(leg));
  const Eigen::Vector3d knee = knee_offset();
  const Eigen::Vector3d paw = paw_offset(leg);
  bool in_reach = true;

  // knee from the hip-paw distance: |knee + swing(q3) paw|^2 = |knee|^2 + |paw|^2 +
  // 2 (a cos q3 + b sin q3) = ... + 2 r cos(q3 - straight), bent branch q3 > straight
  const double a = knee.x() * paw.x() + knee.z() * paw.z();
  const double b = knee.z() * paw.x() - knee.x() * paw.z();
  const double r = std::hypot(a, b);
  const double straight_rad = std::atan2(b, a);
  double cos_bend = (target.squaredNorm() - knee.squaredNorm() - paw.squaredNorm()) / (2.0 * r);
  if (std::abs(cos_bend) > 1.0 + kCosineTolerance) in_reach = false;
  cos_bend = std::clamp(cos_bend, -1.0, 1.0);
  // (the bent branch starts at the straight angle, 11.8 / 18.9 deg, above the -25 deg limit)
  const double knee_exact_rad = straight_rad + std::acos(cos_bend);
  const bool knee_beyond_limit = knee_exact_rad > limits.upper.knee_rad + kLimitToleranceRad;
  LegAngles q;
  q.knee_rad = std::clamp(knee_exact_rad, limits.lower.knee_rad, limits.upper.knee_rad);

  // elevator from the lateral coordinate, which J1 leaves unchanged: the leg vector in the J1
  // frame is abduct(q2, shank), whose y is |shank_yz| cos(q2 + phase); two roots, the first
  // with the paw below the J1 axis
  const Eigen::Vector3d shank = knee + swing(q.knee_rad, paw);
  const double shank_yz = std::hypot(shank.y(), shank.z());
  const double phase = std::atan2(shank.z(), shank.y());
  double cos_lateral = target.y() / shank_yz;
  if (std::abs(cos_lateral) > 1.0 + kCosineTolerance) in_reach = false;
  cos_lateral = std::clamp(cos_lateral, -1.0, 1.0);

  // rotator from the fore-aft angle between the leg vector and the target; the paw-below root
  // unless only the other one keeps the joints within their limits
  const auto with_elevator = [&](double elevator_rad) {
    LegAngles candidate = q;
    candidate.elevator_rad = elevator_rad;
    const Eigen::Vector3d leg_in_j1 = abduct(elevator_rad, shank);
    candidate.rotator_rad =
        wrap_angle(std::atan2(target.x(), -target.z()) - std::atan2(leg_in_j1.x(), -leg_in_j1.z()));
    return candidate;
  };
  q = with_elevator(wrap_angle(-phase - std::acos(cos_lateral)));
  if (!within_joint_limits(leg, q, kLimitToleranceRad)) {
    const LegAngles other = with_elevator(wrap_angle(-phase + std::acos(cos_lateral)));
    if (within_joint_limits(leg, other, kLimitToleranceRad)) q = other;
  }

  // classify, clamp to the limits, and measure what was achieved
  if (!in_reach) {
    result.status = LegIkStatus::kOutOfReach;
  } else if (knee_beyond_limit || !within_joint_limits(leg, q, kLimitToleranceRad)) {
    result.status = LegIkStatus::kJointLimit;
  } else {
    result.status = LegIkStatus::kReachable;
  }
  result.reachable = result.status == LegIkStatus::kReachable;
  result.angles = clamp_to_limits(q, limits);
  result.residual_m = (paw_position_body(leg, result.angles) - paw_body_m).norm();
  return result;
}

}  // namespace wearlab::aibo
