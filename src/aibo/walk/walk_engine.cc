#include "aibo/walk/walk_engine.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace wearlab::aibo {
namespace {

// front-to-hind J1 distance (aibo-ers7.md §1.2: RS-DEF BODY_LENGTH = 130; UNSW theta4)
constexpr double kBodyLength_m = 0.130;

double smoothstep(double x) {
  const double t = std::clamp(x, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("walk engine: " + message);
}

}  // namespace

std::array<double, 3 * kLegCount> JointTargets::as_array() const {
  std::array<double, 3 * kLegCount> out{};
  for (int i = 0; i < kLegCount; ++i) {
    out[3 * i] = legs[i].rotator_rad;
    out[3 * i + 1] = legs[i].elevator_rad;
    out[3 * i + 2] = legs[i].knee_rad;
  }
  return out;
}

JointTargets interpolate_targets(const JointTargets& from, const JointTargets& to,
                                 double fraction) {
  const double w = std::clamp(fraction, 0.0, 1.0);
  JointTargets out;
  for (int i = 0; i < kLegCount; ++i) {
    out.legs[i].rotator_rad =
        from.legs[i].rotator_rad + w * (to.legs[i].rotator_rad - from.legs[i].rotator_rad);
    out.legs[i].elevator_rad =
        from.legs[i].elevator_rad + w * (to.legs[i].elevator_rad - from.legs[i].elevator_rad);
    out.legs[i].knee_rad =
        from.legs[i].knee_rad + w * (to.legs[i].knee_rad - from.legs[i].knee_rad);
  }
  return out;
}

WalkEngine::WalkEngine(const GaitGenes& genes, const WalkOptions& options)
    : genes_(genes), options_(options) {
  // options
  require(options.frame_s > 0.0, "frame_s must be > 0, got " + std::to_string(options.frame_s));
  require(options.duty_factor > 0.0 && options.duty_factor < 1.0,
          "duty_factor must lie in (0, 1), got " + std::to_string(options.duty_factor));
  require(options.start_ramp_s >= 0.0, "start_ramp_s must be >= 0");
  require(options.max_turn_rad_per_cycle >= 0.0, "max_turn_rad_per_cycle must be >= 0");
  require(options.turn_slew_rad_per_cycle_s > 0.0, "turn_slew_rad_per_cycle_s must be > 0");
  require(options.reach_margin_m >= 0.0, "reach_margin_m must be >= 0");
  require(options.carry_overlap >= 0.0 && options.carry_overlap <= 1.0,
          "carry_overlap must lie in [0, 1], got " + std::to_string(options.carry_overlap));
  require(options.carry_ramp > 0.0 && options.carry_ramp <= 0.5,
          "carry_ramp must lie in (0, 0.5], got " + std::to_string(options.carry_ramp));

  // genes the walk cannot run at all
  const double h_front_m = genes.front_shoulder_height_m();
  const double h_back_m = genes.back_shoulder_height_m();
  require(genes.cycle_frequency_hz() > 0.0, "g09 (steps per second) must be > 0, got " +
                                                std::to_string(genes[Gene::kStepsPerSecond]));
  require(genes.advance_per_cycle_m() >= 0.0,
          "g10 (maximum forward speed) must be >= 0, got " +
              std::to_string(genes[Gene::kMaximumForwardSpeed]));
  require(h_front_m > paw_radius_m() && h_back_m > paw_radius_m(),
          "shoulder heights g01, g02 must exceed the paw radius");
  require(std::abs(h_back_m - h_front_m) < kBodyLength_m,
          "|g02 - g01| must be below the 130 mm body length");
  require(genes.front_step_height_m() >= 0.0 && genes.back_step_height_m() >= 0.0,
          "step heights g03, g04 must be >= 0");
  require(genes[Gene::kFrontForwardFactor] > 0.0 && genes[Gene::kBackForwardFactor] > 0.0,
          "forward factors g19, g20 must be > 0");

  // timing and body pose (UNSW: theta4 = asin((hb - hf) / BODY_LENGTH), aibo-ers7.md §3.1)
  WalkParameters& p = parameters_;
  p.cycle_period_s = 1.0 / genes.cycle_frequency_hz();
  p.advance_per_cycle_m = genes.advance_per_cycle_m();
  p.commanded_speed_m_s = p.advance_per_cycle_m / p.cycle_period_s;
  p.duty_factor = options.duty_factor;
  p.body_pitch_rad = std::asin((h_back_m - h_front_m) / kBodyLength_m);
  p.body_height_m = 0.5 * (h_front_m + h_back_m);
  const double c = std::cos(p.body_pitch_rad);
  const double s = std::sin(p.body_pitch_rad);
  // body -> world is a rotation about body y by the pitch; these are world axes in the body frame
  p.up_body = Eigen::Vector3d(-s, 0.0, c);
  p.forward_body = Eigen::Vector3d(c, 0.0, s);
  const Eigen::Vector3d left_body = Eigen::Vector3d::UnitY();
  p.locus_corners = locus_corners(genes);
  require(p.locus_corners[3].along > p.locus_corners[0].along,
          "the touchdown corner (g17 = " + std::to_string(genes[Gene::kBackLocusX4]) +
              ") must lie ahead of the lift-off corner (g11 = " +
              std::to_string(genes[Gene::kFrontLocusX1]) + "): expected g11 < g17");
  p.stance_speed_m_s =
      p.commanded_speed_m_s * (p.locus_corners[3].along - p.locus_corners[0].along);

  // per leg: shoulder, mid-stance paw on the ground, swing height, timing
  for (Leg leg : kAllLegs) {
    const int i = static_cast<int>(leg);
    const bool front = is_front(leg);
    const double side = is_left(leg) ? 1.0 : -1.0;
    p.shoulder_body_m[i] = hip_position_body(leg);
    const double forward_m =
        front ? genes.front_forward_offset_m() : -genes.back_rearward_offset_m();
    const double outward_m = front ? genes.front_step_width_m() : genes.back_step_width_m();
    const double drop_m = (front ? h_front_m : h_back_m) - paw_radius_m();
    p.stance_centre_body_m[i] = p.shoulder_body_m[i] + forward_m * p.forward_body +
                                side * outward_m * left_body - drop_m * p.up_body;
    p.paw_ground_m[i] = Eigen::Vector2d(p.stance_centre_body_m[i].dot(p.forward_body),
                                        p.stance_centre_body_m[i].dot(left_body));
    p.step_height_m[i] = front ? genes.front_step_height_m() : genes.back_step_height_m();
    p.forward_factor[i] =
        front ? genes[Gene::kFrontForwardFactor] : genes[Gene::kBackForwardFactor];
    // trot: LF with RH, RF with LH half a cycle later
    p.phase_offset[i] = (leg == Leg::kLeftFront || leg == Leg::kRightHind) ? 0.0 : 0.5;
    // the shortest hip-paw distance: J1 and J2 turn about the hip, so it is the knee's upper limit
    LegAngles folded;
    folded.knee_rad = leg_joint_limits(leg).upper.knee_rad;
    p.min_reach_m[i] = (paw_position_body(leg, folded) - p.shoulder_body_m[i]).norm();
  }
}

double WalkEngine::leg_phase(Leg leg, double cycle_phase) const {
  const double phase = cycle_phase - parameters_.phase_offset[static_cast<int>(leg)];
  return phase - std::floor(phase);
}

FootLocus WalkEngine::leg_locus(Leg leg, double amplitude, double turn_rad_per_cycle) const {
  const WalkParameters& p = parameters_;
  const int i = static_cast<int>(leg);

  // the stance stroke: while the paw is down for duty * T the body moves forward by
  // duty * advance and yaws by duty * turn, so relative to the body the paw moves back by
  // duty * (advance - turn * y, turn * x) in the ground plane (x, y: the paw's mid-stance point)
  const Eigen::Vector2d& r = p.paw_ground_m[i];
  const double along_m =
      amplitude * p.duty_factor * (p.advance_per_cycle_m - turn_rad_per_cycle * r.y());
  const double across_m = amplitude * p.duty_factor * (turn_rad_per_cycle * r.x());

  FootLocusParams params;
  params.stance_centre_m = p.stance_centre_body_m[i];
  params.stroke_m = along_m * p.forward_body + across_m * Eigen::Vector3d::UnitY();
  params.up = p.up_body;
  params.step_height_m = amplitude * p.step_height_m[i];
  params.duty_factor = p.duty_factor;
  params.forward_factor = p.forward_factor[i];
  params.corners = p.locus_corners;
  params.carry_overlap = options_.carry_overlap;
  params.carry_ramp = options_.carry_ramp;
  return FootLocus(params);
}

WalkFrame WalkEngine::frame_at(const WalkState& state) const {
  WalkFrame frame;
  frame.time_s = state.time_s;
  frame.cycle_phase = state.cycle_phase;
  frame.amplitude = state.amplitude;
  for (Leg leg : kAllLegs) {
    const int i = static_cast<int>(leg);
    const FootLocus locus = leg_locus(leg, state.amplitude, state.turn_rad_per_cycle);
    const double phase = leg_phase(leg, state.cycle_phase);
    frame.paw_target_body_m[i] = locus.position_m(phase);
    frame.in_stance[i] = locus.in_stance(phase);

    // a swing paw that would come closer to the hip than the folded leg reaches is lifted less:
    // the largest lift l with |ground - hip + l up| = reach (the first root of the quadratic)
    const double lift_m = locus.locus_point(phase).up * locus.params().step_height_m;
    const Eigen::Vector3d& up = parameters_.up_body;
    const Eigen::Vector3d ground =
        frame.paw_target_body_m[i] - lift_m * up - parameters_.shoulder_body_m[i];
    const double reach_m = parameters_.min_reach_m[i] + options_.reach_margin_m;
    if (!frame.in_stance[i] && lift_m > 0.0 && (ground + lift_m * up).norm() < reach_m &&
        ground.norm() > reach_m) {
      const double b = ground.dot(up);
      const double c = ground.squaredNorm() - reach_m * reach_m;
      const double lowered_m = -b - std::sqrt(std::max(b * b - c, 0.0));
      frame.paw_target_body_m[i] = parameters_.shoulder_body_m[i] + ground + lowered_m * up;
      frame.lift_limited[i] = true;
      ++frame.lift_limited_count;
    }

    const LegIkResult ik = solve_leg_ik(leg, frame.paw_target_body_m[i]);
    frame.targets.legs[i] = ik.angles;
    frame.reachable[i] = ik.reachable;
    if (!ik.reachable) ++frame.unreachable_count;
  }
  return frame;
}

WalkFrame WalkEngine::stand_frame() const {
  return frame_at(initial_state());
}

WalkFrame WalkEngine::advance(WalkState& state, double turn_command_rad_per_cycle) const {
  const double dt_s = options_.frame_s;

  // time, stride ramp and trot phase
  state.time_s += dt_s;
  state.amplitude =
      options_.start_ramp_s > 0.0 ? smoothstep(state.time_s / options_.start_ramp_s) : 1.0;
  state.cycle_phase += dt_s / parameters_.cycle_period_s;
  state.cycle_phase -= std::floor(state.cycle_phase);

  // steering: bounded, and slewed so that the paw targets stay continuous
  const double bound = options_.max_turn_rad_per_cycle;
  const double wanted = std::isfinite(turn_command_rad_per_cycle)
                            ? std::clamp(turn_command_rad_per_cycle, -bound, bound)
                            : 0.0;
  const double max_step = options_.turn_slew_rad_per_cycle_s * dt_s;
  state.turn_rad_per_cycle += std::clamp(wanted - state.turn_rad_per_cycle, -max_step, max_step);

  WalkFrame frame = frame_at(state);
  ++state.frames;
  state.unreachable_solves += frame.unreachable_count;
  if (frame.unreachable_count > 0) ++state.unreachable_frames;
  if (frame.lift_limited_count > 0) ++state.lift_limited_frames;
  return frame;
}

double WalkEngine::turn_for_heading_error(double heading_error_rad, double gain_per_cycle) const {
  if (!std::isfinite(heading_error_rad) || !std::isfinite(gain_per_cycle)) return 0.0;
  const double bound = options_.max_turn_rad_per_cycle;
  return std::clamp(gain_per_cycle * heading_error_rad, -bound, bound);
}

}  // namespace wearlab::aibo
