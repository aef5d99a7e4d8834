#include "aibo/protocol/trial_protocol.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

namespace wearlab::aibo {
namespace {

// every end reason, in the order of its enum
constexpr std::array kEndReasons = {
    TrialEndReason::kCompleted,  TrialEndReason::kFell,       TrialEndReason::kTimeout,
    TrialEndReason::kBlewUp,     TrialEndReason::kRobotFault, TrialEndReason::kInterrupted,
    TrialEndReason::kBadReading,
};

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("trial protocol: " + what);
}

// a number for messages, e.g. "30" or "0.25"
std::string number_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

LegJoints blend(const LegJoints& from, const LegJoints& to, double fraction) {
  const double f = std::clamp(fraction, 0.0, 1.0);
  LegJoints out{};
  for (std::size_t j = 0; j < out.size(); ++j) out[j] = from[j] + f * (to[j] - from[j]);
  return out;
}

Eigen::Vector3d vector_of(const std::array<double, 3>& a) {
  return {a[0], a[1], a[2]};
}

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double n = a.norm() * b.norm();
  if (!(n > 0.0)) return 0.0;
  return std::acos(std::clamp(a.dot(b) / n, -1.0, 1.0));
}

// the genes of the turn on the spot: the same gait with no forward advance
GaitGenes turning_genes(const GaitGenes& genes) {
  GeneVector values = genes.values();
  values[gene_index(Gene::kMaximumForwardSpeed)] = 0.0;
  return GaitGenes(values);
}

// walk options whose steering bound admits `turn` [rad per cycle]
WalkOptions steering_options(const WalkOptions& walk, double turn) {
  WalkOptions w = walk;
  w.max_turn_rad_per_cycle = std::max(w.max_turn_rad_per_cycle, std::abs(turn));
  return w;
}

// one run of the protocol on one robot: the phases, the lap timing and the stopping rules
class ProtocolRun {
 public:
  ProtocolRun(const TrialProtocol& p, const GaitGenes& genes, TrialRobot& robot,
              const std::atomic<bool>* stop)
      : p_(p),
        robot_(robot),
        stop_(stop),
        walk_(genes, steering_options(p.walk, std::abs(p.steering_trim_rad_per_cycle) +
                                                  p.walk.max_turn_rad_per_cycle)),
        turn_(turning_genes(genes), steering_options(p.walk, p.turn_rad_per_cycle)),
        stand_(walk_.stand_frame().targets.as_array()) {}

  ProtocolResult run() {
    std::optional<SensorReadings> first = robot_.start(result_.fault);
    if (!first) return end(TrialEndReason::kRobotFault, result_.fault.reason, false);
    last_ = *first;
    forget_bearing_without_vision();
    first_time_s_ = last_.time_s;
    initial_pose_ = last_.joint_rad;
    last_targets_ = initial_pose_;
    start_phase(TrialPhase::kStand);
    while (true) {
      if (stop_ != nullptr && stop_->load()) {
        return end(TrialEndReason::kInterrupted, "interrupted by the operator", true);
      }
      const FrameCommand command = next_command();
      std::optional<SensorReadings> reading = robot_.apply_frame(command, result_.fault);
      if (!reading) return end(TrialEndReason::kRobotFault, result_.fault.reason, true);
      ++result_.frames;
      last_targets_ = command.targets;
      last_ = *reading;
      forget_bearing_without_vision();
      seen_box_ = seen_box_ || last_.box_bearing_rad.has_value();
      if (auto fall = check_fall()) return end(TrialEndReason::kFell, *fall, true);
      if (auto broken = advance_phase()) return end(broken->first, broken->second, true);
      if (done_) return end(TrialEndReason::kCompleted, "", false);
    }
  }

 private:
  using Broken = std::pair<TrialEndReason, std::string>;

  // a protocol without vision walks on the steering trim and dead reckoning alone
  void forget_bearing_without_vision() {
    if (!p_.vision) last_.box_bearing_rad.reset();
  }
  double phase_elapsed_s() const { return last_.time_s - phase_start_s_; }
  int lap_number() const { return static_cast<int>(result_.lap_times_s.size()) + 1; }
  void note(double time_s, const std::string& what) {
    result_.events.push_back({time_s - first_time_s_, what});
  }

  void start_phase(TrialPhase phase) {
    static constexpr const char* kNames[] = {"stand", "lap", "settle", "turn"};
    const std::string name = kNames[static_cast<int>(phase)];
    note(last_.time_s,
         phase == TrialPhase::kWalk ? name + " " + std::to_string(lap_number()) : name);
    phase_ = phase;
    phase_start_s_ = last_.time_s;
    phase_from_ = last_targets_;
    below_count_ = 0;
    engine_state_ = WalkState{};
    heading_rad_ = 0.0;
  }

  // the command of the frame the robot applies next
  FrameCommand next_command() {
    FrameCommand c;
    c.phase = phase_;
    const double applies_s = phase_elapsed_s() + p_.walk.frame_s;
    const auto fraction = [&](double blend_s) { return blend_s > 0.0 ? applies_s / blend_s : 1.0; };
    switch (phase_) {
      case TrialPhase::kStand:
        c.targets = blend(initial_pose_, stand_, fraction(p_.stand_blend_s));
        break;
      case TrialPhase::kSettle:
        c.targets = blend(phase_from_, stand_, fraction(p_.stop_blend_s));
        break;
      case TrialPhase::kWalk:
      case TrialPhase::kTurn:
        walk_frame(c);
        break;
    }
    return c;
  }

  // steps the walk engine until it is one frame ahead of the robot's clock
  void walk_frame(FrameCommand& c) {
    const bool turning = phase_ == TrialPhase::kTurn;
    const WalkEngine& engine = turning ? turn_ : walk_;
    const double steer = turning ? p_.turn_rad_per_cycle : lap_steering();
    const long wanted =
        static_cast<long>(std::floor(phase_elapsed_s() / p_.walk.frame_s + 1e-6)) + 1;
    const double cycles_per_frame = p_.walk.frame_s / engine.parameters().cycle_period_s;
    c.targets = last_targets_;
    c.in_stance = last_stance_;
    while (engine_state_.frames < wanted) {
      const long unreachable_before = engine_state_.unreachable_frames;
      const WalkFrame frame = engine.advance(engine_state_, steer);
      result_.unreachable_frames += engine_state_.unreachable_frames - unreachable_before;
      heading_rad_ += engine_state_.amplitude * engine_state_.turn_rad_per_cycle * cycles_per_frame;
      c.targets = frame.targets.as_array();
      c.in_stance = frame.in_stance;
    }
    last_stance_ = c.in_stance;
  }

  // steering of a lap: toward the box on a robot that sees it, plus the trim
  double lap_steering() const {
    const double toward_box = last_.box_bearing_rad ? walk_.turn_for_heading_error(
                                                          *last_.box_bearing_rad, p_.steering_gain)
                                                    : 0.0;
    return toward_box + p_.steering_trim_rad_per_cycle;
  }

  // a fall: the robot says so, or the accelerometer tilted from its standing direction
  std::optional<std::string> check_fall() {
    const Eigen::Vector3d accel = vector_of(last_.accel_m_s2);
    const std::string where = phase_ == TrialPhase::kWalk ? "in lap " + std::to_string(lap_number())
                                                          : "while " + phase_name();
    if (last_.fallen) return "fell " + where;
    if (phase_ == TrialPhase::kStand) {
      // the standing reference: the mean acceleration once the stand pose is reached
      if (phase_elapsed_s() >= p_.stand_blend_s) gravity_sum_ += accel;
      return std::nullopt;
    }
    if (angle_between(accel, gravity_sum_) <= p_.fall_tilt_rad) {
      tilted_since_s_.reset();
      return std::nullopt;
    }
    if (!tilted_since_s_) tilted_since_s_ = last_.time_s;
    if (last_.time_s - *tilted_since_s_ < p_.fall_hold_s) return std::nullopt;
    char tilt[32];
    std::snprintf(tilt, sizeof tilt, "%.3g", angle_between(accel, gravity_sum_) * kDegPerRad);
    return "fell " + where + " (tilted " + tilt + " deg from standing)";
  }

  std::string phase_name() const {
    static constexpr const char* kNames[] = {"standing", "walking", "settling", "turning"};
    return kNames[static_cast<int>(phase_)];
  }

  // moves the protocol on after a reading; the end and its reason when a limit was broken
  std::optional<Broken> advance_phase() {
    switch (phase_) {
      case TrialPhase::kStand:
        return advance_stand();
      case TrialPhase::kWalk:
        return advance_lap();
      case TrialPhase::kTurn:
        return advance_turn();
      case TrialPhase::kSettle:
        advance_settle();
        return std::nullopt;
    }
    return std::nullopt;
  }

  std::optional<Broken> advance_stand() {
    if (phase_elapsed_s() < p_.stand_s) return std::nullopt;
    if (gravity_sum_.norm() == 0.0) gravity_sum_ = vector_of(last_.accel_m_s2);
    if (!(gravity_sum_.norm() > 0.0)) {
      return Broken{TrialEndReason::kBadReading, "the accelerometer read zero while standing"};
    }
    start_phase(TrialPhase::kWalk);
    return std::nullopt;
  }

  // the stopping rule of a lap: the chest sensor below the stop distance for a few frames
  std::optional<Broken> advance_lap() {
    const double lap_s = phase_elapsed_s();
    if (lap_s > 0.0 && lap_s >= p_.min_lap_s && last_.ir_chest_m < p_.course.stop_distance_m) {
      if (below_count_++ == 0) box_seen_s_ = last_.time_s;
    } else {
      below_count_ = 0;
    }
    if (below_count_ >= p_.box_confirm_frames) {
      result_.lap_times_s.push_back(box_seen_s_ - phase_start_s_);
      const int lap = lap_number() - 1;
      result_.lap_distances_m.push_back(standing_chest_m_
                                            ? lap_distance_m(p_.course, lap, *standing_chest_m_)
                                            : lap_distance_m(p_.course, lap));
      result_.lap_flags.push_back(
          lap_flag(result_.lap_times_s.back(), result_.lap_distances_m.back()));
      note(box_seen_s_, "box");
      after_settle_ = lap_number() <= p_.laps ? TrialPhase::kTurn : TrialPhase::kStand;
      start_phase(TrialPhase::kSettle);
      return std::nullopt;
    }
    if (lap_s > p_.lap_time_limit_s) {
      return Broken{TrialEndReason::kTimeout, "lap " + std::to_string(lap_number()) +
                                                  ": no box within " +
                                                  number_text(p_.lap_time_limit_s) + " s"};
    }
    return std::nullopt;
  }

  // why a lap's timing is doubtful ("" when it is plausible)
  std::string lap_flag(double time_s, double distance_m) const {
    char text[160];
    if (time_s <= p_.min_lap_s + p_.walk.frame_s + 1e-9) {
      std::snprintf(text, sizeof text,
                    "ended at its minimum time (%.3f s): the chest saw something at once", time_s);
      return text;
    }
    const double cm_s = 100.0 * distance_m / time_s;
    if (cm_s < p_.plausible_min_cm_s || cm_s > p_.plausible_max_cm_s) {
      std::snprintf(text, sizeof text, "implausible speed %.1f cm/s (expected %g to %g)", cm_s,
                    p_.plausible_min_cm_s, p_.plausible_max_cm_s);
      return text;
    }
    return "";
  }

  // the turn ends aimed at the box on a robot that has seen one in this trial, by dead
  // reckoning on one that has not
  std::optional<Broken> advance_turn() {
    const double turned_rad = heading_rad_ * p_.turn_efficiency;
    const bool aimed = last_.box_bearing_rad && turned_rad >= 0.5 * p_.turn_angle_rad &&
                       std::abs(*last_.box_bearing_rad) <= p_.turn_aim_tolerance_rad;
    const bool reckoned = !seen_box_ && turned_rad >= p_.turn_angle_rad;
    if (aimed || reckoned) {
      after_settle_ = TrialPhase::kWalk;
      start_phase(TrialPhase::kSettle);
      return std::nullopt;
    }
    if (phase_elapsed_s() > p_.turn_time_limit_s) {
      return Broken{TrialEndReason::kTimeout, "turn before lap " + std::to_string(lap_number()) +
                                                  ": not done within " +
                                                  number_text(p_.turn_time_limit_s) + " s"};
    }
    return std::nullopt;
  }

  void advance_settle() {
    const bool turn_next = after_settle_ == TrialPhase::kTurn;
    if (turn_next && phase_elapsed_s() >= p_.stop_blend_s) standing_.push_back(last_.ir_chest_m);
    if (phase_elapsed_s() < p_.stop_blend_s + p_.settle_s) return;
    if (turn_next) note_standing_chest();
    if (after_settle_ == TrialPhase::kStand) {
      note(last_.time_s, "done");
      done_ = true;
    } else {
      start_phase(after_settle_);
    }
  }

  // the median chest reading of the standing frames before a turn; none when the box was out
  // of the sensor's range (the next lap then counts the stop distance)
  void note_standing_chest() {
    standing_chest_m_.reset();
    if (!standing_.empty()) {
      std::sort(standing_.begin(), standing_.end());
      const double median_m = standing_[standing_.size() / 2];
      result_.standing_chest_m.push_back(median_m);
      if (median_m > 0.0 && median_m < kChestIrMaxM) standing_chest_m_ = median_m;
    }
    standing_.clear();
  }

  ProtocolResult end(TrialEndReason how, const std::string& reason, bool stop_robot) {
    // a fault of the simulation itself (NaN, runaway motion) is a blow-up, not the robot's
    result_.end = how == TrialEndReason::kRobotFault && result_.fault.numerical
                      ? TrialEndReason::kBlewUp
                      : how;
    result_.reason = reason;
    result_.end_lap =
        phase_ == TrialPhase::kWalk && how != TrialEndReason::kCompleted ? lap_number() : 0;
    result_.robot_time_s = last_.time_s - first_time_s_;
    if (how != TrialEndReason::kCompleted)
      note(last_.time_s, how == TrialEndReason::kFell ? "fell" : "aborted");
    if (how == TrialEndReason::kCompleted) {
      result_.speed_cm_s = speed_cm_s(result_.lap_distances_m, result_.lap_times_s);
    }
    if (stop_robot)
      robot_.stop(result_.fault.connection_lost && how == TrialEndReason::kRobotFault);
    return std::move(result_);
  }

  const TrialProtocol& p_;
  TrialRobot& robot_;
  const std::atomic<bool>* stop_;
  WalkEngine walk_;
  WalkEngine turn_;
  LegJoints stand_{};
  ProtocolResult result_;

  SensorReadings last_;
  double first_time_s_ = 0.0;
  LegJoints initial_pose_{};
  LegJoints last_targets_{};
  std::array<bool, 4> last_stance_{};

  TrialPhase phase_ = TrialPhase::kStand;
  TrialPhase after_settle_ = TrialPhase::kWalk;
  double phase_start_s_ = 0.0;
  LegJoints phase_from_{};
  WalkState engine_state_{};
  double heading_rad_ = 0.0;  // commanded heading change of this turn [rad]
  bool seen_box_ = false;     // a reading of this trial carried the box's bearing
  int below_count_ = 0;
  double box_seen_s_ = 0.0;
  std::vector<double> standing_;            // chest readings standing before a turn [m]
  std::optional<double> standing_chest_m_;  // their median, for the next lap [m]
  Eigen::Vector3d gravity_sum_ = Eigen::Vector3d::Zero();
  std::optional<double> tilted_since_s_;
  bool done_ = false;
};

}  // namespace

double speed_cm_s(const std::vector<double>& lap_distances_m,
                  const std::vector<double>& lap_times_s) {
  double distance_m = 0.0;
  double time_s = 0.0;
  for (double d : lap_distances_m) distance_m += d;
  for (double t : lap_times_s) time_s += t;
  return time_s > 0.0 ? 100.0 * distance_m / time_s : 0.0;
}

void validate_protocol(const TrialProtocol& p) {
  validate_course(p.course);
  require(p.laps >= 1, "laps must be >= 1, got " + std::to_string(p.laps));
  require(p.box_confirm_frames >= 1, "box_confirm_frames must be >= 1");
  require(p.min_lap_s >= 0.0, "min_lap_s must be >= 0");
  require(p.stand_blend_s >= 0.0 && p.stand_s >= p.stand_blend_s,
          "stand_s must be >= stand_blend_s >= 0");
  require(p.stop_blend_s >= 0.0 && p.settle_s >= 0.0, "stop_blend_s, settle_s must be >= 0");
  require(
      std::isfinite(p.turn_rad_per_cycle) && p.turn_rad_per_cycle != 0.0,
      "turn_rad_per_cycle = " + number_text(p.turn_rad_per_cycle) + " (expected finite, non-zero)");
  require(p.turn_angle_rad > 0.0, "turn_angle_rad must be > 0");
  require(p.turn_efficiency > 0.0,
          "turn_efficiency = " + number_text(p.turn_efficiency) + " (expected > 0)");
  require(p.turn_aim_tolerance_rad > 0.0, "turn_aim_tolerance_rad must be > 0");
  require(std::isfinite(p.steering_trim_rad_per_cycle),
          "steering_trim_rad_per_cycle = " + number_text(p.steering_trim_rad_per_cycle) +
              " (expected finite)");
  require(p.steering_gain >= 0.0, "steering_gain must be >= 0");
  require(p.lap_time_limit_s > 0.0,
          "lap_time_limit_s = " + number_text(p.lap_time_limit_s) + " (expected > 0)");
  require(p.turn_time_limit_s > 0.0,
          "turn_time_limit_s = " + number_text(p.turn_time_limit_s) + " (expected > 0)");
  require(p.fall_tilt_rad > 0.0 && p.fall_hold_s >= 0.0, "fall_tilt_rad > 0, fall_hold_s >= 0");
  require(p.plausible_min_cm_s >= 0.0 && p.plausible_max_cm_s > p.plausible_min_cm_s,
          "plausible_max_cm_s must exceed plausible_min_cm_s >= 0");
}

std::string_view trial_end_reason_name(TrialEndReason reason) {
  switch (reason) {
    case TrialEndReason::kCompleted:
      return "completed";
    case TrialEndReason::kFell:
      return "fell";
    case TrialEndReason::kTimeout:
      return "timeout";
    case TrialEndReason::kBlewUp:
      return "blew-up";
    case TrialEndReason::kRobotFault:
      return "robot-fault";
    case TrialEndReason::kInterrupted:
      return "interrupted";
    case TrialEndReason::kBadReading:
      return "bad-reading";
  }
  return "robot-fault";
}

TrialEndReason parse_trial_end_reason(std::string_view name) {
  for (TrialEndReason reason : kEndReasons) {
    if (trial_end_reason_name(reason) == name) return reason;
  }
  std::string known;
  for (TrialEndReason reason : kEndReasons) {
    known += (known.empty() ? "" : ", ") + std::string(trial_end_reason_name(reason));
  }
  throw std::invalid_argument("trial end reason '" + std::string(name) + "': unknown (expected " +
                              known + ")");
}

ProtocolResult run_protocol(const TrialProtocol& protocol, const GaitGenes& genes,
                            TrialRobot& robot, const std::atomic<bool>* stop_requested) {
  validate_protocol(protocol);
  ProtocolRun run(protocol, genes, robot, stop_requested);
  return run.run();
}

}  // namespace wearlab::aibo
