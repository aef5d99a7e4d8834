#pragma once
/// Physics plausibility of a simulated trial, as data: how the paws meet the ground, how fast
/// the joints turn against what their motors can do, how often the torque limit clips, how far
/// the body sags standing and walking, and what the walk costs, each computed from per-frame
/// records (docs/simulated-robot.md, "Plausibility"). Pure functions of the records; no physics
/// here.

#include <array>
#include <concepts>
#include <type_traits>
#include <vector>

#include <Eigen/Geometry>

#include "wear/servo_layout.h"

namespace wearlab::aibo {

/// One 8 ms joint frame of a simulated trial, as the plausibility measures need it.
struct PlausibilityFrame {
  bool walking = false;                   ///< a walk or turn frame (not standing)
  bool standing = false;                  ///< a stand or settle frame
  std::array<bool, 4> intended_stance{};  ///< the walk's stance per paw (LF, RF, LH, RH)
  std::array<bool, 4> paw_contact{};      ///< paw on the ground at the frame's end
  /// per paw, the horizontal travel over the frame of the paw ball's material point that was
  /// lowest at the frame's start (`contact_point_travel_m`) [m]: slip, not rolling
  std::array<double, 4> paw_contact_travel_m{};
  /// per paw, the height of the paw ball's lowest point above the ground at the frame's end
  /// [m] (negative: pressed into the pad)
  std::array<double, 4> paw_clearance_m{};
  bool non_paw_contact = false;         ///< a lower leg, the body or the head on the ground
  double non_paw_normal_force_n = 0.0;  ///< the ground's normal force on those links [N]
  double ground_normal_force_n = 0.0;   ///< the ground's normal force on every link [N]
  wear::PerServo<double> joint_speed_peak_rad_s{};  ///< largest |q̇| within the frame [rad/s]
  wear::PerServo<double> no_load_speed_rad_s{};     ///< each motor's no-load speed now [rad/s]
  int servo_steps = 0;                              ///< servo commands in the frame (12 per step)
  int torque_limited_steps = 0;                     ///< of those, clipped by the available torque
  double body_height_m = 0.0;                       ///< body-frame origin above the ground [m]
  double commanded_height_m = 0.0;                  ///< the walk's body height [m]
  double base_xy_m[2] = {0.0, 0.0};                 ///< body origin on the ground plane [m]
  double electrical_energy_j = 0.0;  ///< all servos' electrical energy in the frame [J]
};

/// The plausibility measures of one trial (the keys of `wearlab trial --json` "plausibility").
struct Plausibility {
  /// Smallest, over the paws, share of intended-stance walking frames with the paw in contact [-].
  double stance_contact_fraction_min = 1.0;
  /// Largest, over the paws, share of intended-swing walking frames with the paw in contact [-]:
  /// a paw dragged along the ground instead of carried (0 for a walk that lifts every paw).
  double swing_contact_fraction_max = 0.0;
  /// Touchdowns beyond the first within one intended stance, all paws: a paw that left the
  /// ground within its stance and came back, whether it bounced or was unloaded for a frame.
  int double_touchdowns = 0;
  /// Largest height the paw ball's lowest point rose above the ground between two touchdowns
  /// of one stance [mm] (0 without a double touchdown): how far off the ground a double
  /// touchdown went, a bounce clearing the carpet, an unloaded paw hardly leaving it.
  double double_touchdown_rise_mm_max = 0.0;
  /// Largest horizontal travel of the paw's contact point while in contact within one stance
  /// (slip; a ball rolling on the ground does not count) [mm].
  double slip_per_stance_mm_max = 0.0;
  /// Share of walking frames that end with a lower leg, the body or the head on the ground [-]:
  /// the robot leaning on more than its paws (0 for a walk on its paws alone).
  double non_paw_contact_fraction = 0.0;
  /// Share of the ground's normal force, over the walking frames' ends, that those links carry
  /// [-].
  double non_paw_load_fraction = 0.0;
  /// Largest |joint speed| in any frame [rad/s].
  double joint_speed_max_rad_s = 0.0;
  /// Share of (frame, joint) samples above the joint motor's no-load speed [-].
  double joint_speed_over_no_load_fraction = 0.0;
  /// Largest ratio, over frames and joints, of a joint's peak |q̇| to its own motor's no-load
  /// speed at its winding temperature then [-]: issue 9's joint-speed target reads it (<= 1.1).
  double joint_speed_over_no_load_max = 0.0;
  /// Share of servo commands clipped by the available torque [-].
  double torque_limited_fraction = 0.0;
  /// Commanded less measured body height, mean over standing frames [mm] (+ = sagging).
  double stance_sag_mm = 0.0;
  /// Commanded less measured body height, mean over walking frames [mm] (+ = sagging): the
  /// stance legs' sag under a walk's load, which the swing paws' lift must clear.
  double walk_sag_mm = 0.0;
  /// Electrical energy / (m g × horizontal distance walked) [-]; 0 when nothing was walked.
  double cost_of_transport = 0.0;
};

/// Calls `visit(key, field)` for every measure of `p` (a Plausibility, const or not), under
/// its key in `wearlab trial --json` "plausibility": the one list of the measures that the
/// trial's JSON, the study's journal and the study's trials.csv columns are written from.
template <class P, class Visit>
requires std::same_as<std::remove_const_t<P>, Plausibility>
void visit_plausibility(P& p, Visit&& visit) {
  visit("stance_contact_fraction_min", p.stance_contact_fraction_min);
  visit("swing_contact_fraction_max", p.swing_contact_fraction_max);
  visit("double_touchdowns", p.double_touchdowns);
  visit("double_touchdown_rise_mm_max", p.double_touchdown_rise_mm_max);
  visit("slip_per_stance_mm_max", p.slip_per_stance_mm_max);
  visit("non_paw_contact_fraction", p.non_paw_contact_fraction);
  visit("non_paw_load_fraction", p.non_paw_load_fraction);
  visit("joint_speed_max_rad_s", p.joint_speed_max_rad_s);
  visit("joint_speed_over_no_load_fraction", p.joint_speed_over_no_load_fraction);
  visit("joint_speed_over_no_load_max", p.joint_speed_over_no_load_max);
  visit("torque_limited_fraction", p.torque_limited_fraction);
  visit("stance_sag_mm", p.stance_sag_mm);
  visit("walk_sag_mm", p.walk_sag_mm);
  visit("cost_of_transport", p.cost_of_transport);
}

/// Horizontal travel [m] of the material point of a ball of radius `radius_m` that is its lowest
/// point (world −z) in pose `from`, when the ball moves to pose `to`. A ball rolling without
/// slipping travels 0 to first order in the rotation; a ball sliding without turning travels as
/// far as its centre.
double contact_point_travel_m(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to,
                              double radius_m);

/// The measures of `frames` for a robot of mass `mass_kg` [kg] under gravity `gravity_m_s2`.
Plausibility plausibility_of(const std::vector<PlausibilityFrame>& frames, double mass_kg,
                             double gravity_m_s2 = 9.81);

}  // namespace wearlab::aibo
