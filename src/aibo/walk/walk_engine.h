#pragma once
/// The 20-gene trot: genes -> trot timing (diagonal pairs LF+RH and RF+LH half a cycle apart)
/// -> one foot locus per leg -> inverse kinematics of the ERS-7 leg -> joint targets every 8 ms
/// joint frame (../shared/references/aibo-ers7.md §2: "the joint command/sensor frame is 8 ms"),
/// interpolated linearly for a faster servo loop. docs/genes.md explains how each gene enters.
///
/// Description apart from state: a WalkEngine (genes, options and the parameters derived from
/// them) is an immutable value; the phase, time and steering of one walk live in a WalkState
/// that the caller owns and passes to advance(). Paw targets outside the leg's workspace are
/// counted in the frame and the state, never thrown. A swing target nearer the hip than the
/// folded leg reaches (knee at its upper limit) is lifted less, just enough to stay
/// reach_margin_m outside that distance; such frames are counted too (lift_limited).
///
/// Example:
///   WalkEngine engine(gait_preset("thesis-gen002"));
///   WalkState state = engine.initial_state();        // the stand pose
///   WalkFrame frame = engine.advance(state, 0.0);     // 8 ms later, starting to walk

#include <array>

#include <Eigen/Core>

#include "aibo/walk/foot_locus.h"
#include "aibo/walk/gait_genes.h"
#include "aibo/walk/leg_kinematics.h"

namespace wearlab::aibo {

/// ERS-7 joint frame [s] (aibo-ers7.md §2: TK-INFO FrameTime = 8, RS-DEF JOINT_FRAME_MS = 8).
inline constexpr double kJointFrameS = 0.008;

/// Joint targets of all four legs, indexed by Leg.
struct JointTargets {
  std::array<LegAngles, kLegCount> legs{};  ///< per leg J1, J2, J3 [rad]

  /// The twelve angles in URBI order (LF, RF, LH, RH; each J1, J2, J3) [rad].
  std::array<double, 3 * kLegCount> as_array() const;
  /// Angles of one leg.
  const LegAngles& operator[](Leg leg) const { return legs[static_cast<int>(leg)]; }
};

/// Linear interpolation between two joint frames, `fraction` in [0, 1] (0 gives `from`), for
/// the servo loop between 8 ms frames.
JointTargets interpolate_targets(const JointTargets& from, const JointTargets& to, double fraction);

/// Settings of the walk that are not genes.
struct WalkOptions {
  double frame_s = kJointFrameS;           ///< joint frame [s]
  double duty_factor = 0.5;                ///< stance fraction of the cycle (a trot) [-]
  double start_ramp_s = 1.0;               ///< stand -> full stride, smoothstep ramp [s]
  double max_turn_rad_per_cycle = 0.2;     ///< bound on the steering turn per cycle [rad]
  double turn_slew_rad_per_cycle_s = 1.0;  ///< how fast the applied turn may change [rad/cycle/s]
  /// swing paws stay this far beyond the leg's shortest reach [m]
  double reach_margin_m = 0.002;
  double carry_overlap = 1.0;  ///< FootLocusParams::carry_overlap [-]
  double carry_ramp = 0.25;    ///< FootLocusParams::carry_ramp [-]
};

/// Parameters derived from the genes and options, in SI (body frame: x forward, y left, z up,
/// origin midway between the J1 axes, leg_kinematics.h).
struct WalkParameters {
  double cycle_period_s = 0.0;       ///< 1 / g09 [s]
  double advance_per_cycle_m = 0.0;  ///< g10 / 100 [m]
  double commanded_speed_m_s = 0.0;  ///< advance_per_cycle_m / cycle_period_s [m/s]
  /// Speed of every stance paw backwards along the ground relative to the body:
  /// commanded_speed_m_s * (x4 - x1) / 100 (the stance runs from P4 back to P1) [m/s].
  double stance_speed_m_s = 0.0;
  double duty_factor = 0.5;     ///< [-]
  double body_pitch_rad = 0.0;  ///< nose-down pitch asin((hB - hF) / 0.130 m) [rad]
  double body_height_m = 0.0;   ///< height of the body-frame origin above ground [m]
  Eigen::Vector3d up_body = Eigen::Vector3d::UnitZ();  ///< world up in the body frame
  /// heading (horizontal) in the body frame
  Eigen::Vector3d forward_body = Eigen::Vector3d::UnitX();
  std::array<Eigen::Vector3d, kLegCount> shoulder_body_m{};  ///< J1/J2 axis point of each leg [m]
  /// home position of each paw: the middle of its stance edge, on the ground [m]
  std::array<Eigen::Vector3d, kLegCount> stance_centre_body_m{};
  /// mid-stance paw, horizontal, from the body centre [m]
  std::array<Eigen::Vector2d, kLegCount> paw_ground_m{};
  std::array<double, kLegCount> step_height_m{};   ///< g03 / g04 [m]
  std::array<double, kLegCount> forward_factor{};  ///< g19 / g20 [-]
  std::array<double, kLegCount> phase_offset{};    ///< LF, RH 0; RF, LH 0.5 [cycles]
  LocusCorners locus_corners{};                    ///< P1, P2, P3, P4 from g11..g18
  /// hip-paw distance at the knee's upper limit [m]
  std::array<double, kLegCount> min_reach_m{};
};

/// The state of one walk.
struct WalkState {
  double time_s = 0.0;              ///< time since walking began [s]
  double cycle_phase = 0.0;         ///< trot phase, [0, 1) [cycles]
  double amplitude = 0.0;           ///< stride scale: 0 standing .. 1 full stride [-]
  double turn_rad_per_cycle = 0.0;  ///< applied steering turn (slew-limited) [rad/cycle]
  long frames = 0;                  ///< joint frames produced
  long unreachable_solves = 0;      ///< leg targets outside the workspace or joint limits
  long unreachable_frames = 0;      ///< frames with at least one such leg
  long lift_limited_frames = 0;     ///< frames with a swing lift lowered to the leg's reach
};

/// One joint frame.
struct WalkFrame {
  double time_s = 0.0;                                         ///< [s]
  double cycle_phase = 0.0;                                    ///< [cycles]
  double amplitude = 0.0;                                      ///< [-]
  JointTargets targets;                                        ///< joint targets [rad]
  std::array<Eigen::Vector3d, kLegCount> paw_target_body_m{};  ///< IK targets [m]
  std::array<bool, kLegCount> in_stance{};
  std::array<bool, kLegCount> reachable{};
  /// swing lift lowered to stay within the leg's reach
  std::array<bool, kLegCount> lift_limited{};
  int unreachable_count = 0;   ///< legs of this frame whose target was unreachable
  int lift_limited_count = 0;  ///< legs of this frame whose swing lift was lowered
};

/// The walk engine: an immutable description built from genes and options.
class WalkEngine {
 public:
  /// Throws std::invalid_argument for genes the walk cannot run at all (g09 <= 0, g10 < 0, a
  /// shoulder-height difference beyond the body length, non-positive heights, forward factors
  /// <= 0) or invalid options. Genes outside their safe range are used as they are: clamping is
  /// the caller's decision (clamp_to_safe_range).
  explicit WalkEngine(const GaitGenes& genes, const WalkOptions& options = {});

  const GaitGenes& genes() const { return genes_; }
  const WalkOptions& options() const { return options_; }
  const WalkParameters& parameters() const { return parameters_; }

  /// Standing still in the stand pose (amplitude 0, time 0).
  WalkState initial_state() const { return WalkState{}; }
  /// The stand pose: every paw at its mid-stance point on the ground, body at the genes'
  /// shoulder heights and pitch.
  WalkFrame stand_frame() const;
  /// Moves `state` one joint frame on (ramping up from the stand pose, slewing the applied turn
  /// toward `turn_command_rad_per_cycle`, + = to the left) and returns that frame.
  WalkFrame advance(WalkState& state, double turn_command_rad_per_cycle) const;
  /// The frame that `state` describes, without moving it on.
  WalkFrame frame_at(const WalkState& state) const;

  /// The locus of `leg` for a stride scale `amplitude` [-] and a turn [rad/cycle].
  FootLocus leg_locus(Leg leg, double amplitude, double turn_rad_per_cycle) const;
  /// Phase of `leg` in its own cycle at trot phase `cycle_phase` [cycles].
  double leg_phase(Leg leg, double cycle_phase) const;

  /// Steering turn for a heading error (bearing of the goal minus heading, + = goal to the
  /// left) [rad]: gain * error, bounded by max_turn_rad_per_cycle [rad/cycle].
  double turn_for_heading_error(double heading_error_rad, double gain_per_cycle) const;

 private:
  GaitGenes genes_;
  WalkOptions options_;
  WalkParameters parameters_;
};

}  // namespace wearlab::aibo
