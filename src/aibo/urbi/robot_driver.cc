#include "aibo/urbi/robot_driver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <thread>

#include <Eigen/Core>

#include "aibo/urbi/urbi_client.h"

namespace wearlab::aibo {
namespace {

using Clock = std::chrono::steady_clock;
using Joints = std::array<double, kUrbiLegJointCount>;

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kMPerCm = 0.01;
// values per sensor reply: 12 angles, 12 duties, 3 accelerations, 4 paws, 3 IR distances
constexpr std::size_t kSampleValues = 2 * kUrbiLegJointCount + 3 + 4 + 3;

// one sensor reply, in SI
struct Sample {
  double time_s = 0.0;  // robot clock [s]
  Joints joint_rad{};
  Joints duty{};
  std::array<double, 3> accel_m_s2{};
  std::array<bool, 4> paws{};
  double ir_chest_m = 0.0;
  double ir_near_m = 0.0;
  double ir_far_m = 0.0;
};

std::vector<UrbiRef> sample_refs(const std::string& pwm_attribute) {
  std::vector<UrbiRef> refs;
  for (auto j : kUrbiLegJoints) refs.push_back({std::string(j), "val"});
  for (auto j : kUrbiLegJoints) refs.push_back({std::string(j), pwm_attribute});
  for (auto a : kUrbiAccelerometers) refs.push_back({std::string(a), "val"});
  for (auto p : kUrbiPawSwitches) refs.push_back({std::string(p), "val"});
  for (auto d : kUrbiDistanceSensors) refs.push_back({std::string(d), "val"});
  return refs;
}

// converts a reply to a sample, checking every value is plausible
std::optional<Sample> parse_sample(const UrbiReply& reply, const std::vector<UrbiRef>& refs,
                                   std::string* error) {
  auto values = parse_urbi_number_list(reply.text, error);
  if (!values) return std::nullopt;
  const auto bad = [&](std::size_t k, const std::string& expected) {
    *error = "reply [" + reply.tag + "]: " + refs[k].device + "." + refs[k].attribute + " = " +
             format_urbi_number((*values)[k]) + ", expected " + expected;
    return std::nullopt;
  };
  if (values->size() != kSampleValues) {
    *error = "reply [" + reply.tag + "]: " + std::to_string(values->size()) +
             " values, expected " + std::to_string(kSampleValues);
    return std::nullopt;
  }
  Sample s;
  s.time_s = 1e-3 * static_cast<double>(reply.timestamp_ms);
  std::size_t k = 0;
  for (int j = 0; j < kUrbiLegJointCount; ++j, ++k) {
    if (std::abs((*values)[k]) > 360.0) return bad(k, "an angle within ±360 deg");
    s.joint_rad[j] = (*values)[k] * kRadPerDeg;
  }
  for (int j = 0; j < kUrbiLegJointCount; ++j, ++k) {
    if (std::abs((*values)[k]) > 1.0) return bad(k, "a duty in [-1, 1]");
    s.duty[j] = (*values)[k];
  }
  for (int a = 0; a < 3; ++a, ++k) s.accel_m_s2[a] = (*values)[k];
  for (int p = 0; p < 4; ++p, ++k) {
    if ((*values)[k] != 0.0 && (*values)[k] != 1.0) return bad(k, "0 or 1");
    s.paws[p] = (*values)[k] == 1.0;
  }
  std::array<double*, 3> ir = {&s.ir_chest_m, &s.ir_near_m, &s.ir_far_m};
  for (int d = 0; d < 3; ++d, ++k) {
    if ((*values)[k] < 0.0) return bad(k, "a distance >= 0 cm");
    *ir[d] = (*values)[k] * kMPerCm;
  }
  return s;
}

// a duration for messages, e.g. "30" or "0.25"
std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

Joints blend(const Joints& from, const Joints& to, double fraction) {
  const double f = std::clamp(fraction, 0.0, 1.0);
  Joints out{};
  for (int j = 0; j < kUrbiLegJointCount; ++j) out[j] = from[j] + f * (to[j] - from[j]);
  return out;
}

double angle_between(const std::array<double, 3>& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d v(a[0], a[1], a[2]);
  const double n = v.norm() * b.norm();
  if (!(n > 0.0)) return 0.0;
  return std::acos(std::clamp(v.dot(b) / n, -1.0, 1.0));
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("robot trial option " + what);
}

void check_options(const RobotTrialOptions& o) {
  require(is_numeric_host(o.host), "host '" + o.host +
                                       "' is not a numeric IPv4/IPv6 address or 'localhost' "
                                       "(name lookup has no timeout: give the robot's IP address)");
  require(o.port >= 1 && o.port <= 65535, "port " + std::to_string(o.port) + " is not in 1..65535");
  require(o.laps >= 1, "laps must be >= 1, got " + std::to_string(o.laps));
  require(o.lap_distance_m > 0.0, "lap_distance_m must be > 0");
  require(o.box_distance_m > 0.0, "box_distance_m must be > 0");
  require(o.box_confirm_frames >= 1, "box_confirm_frames must be >= 1");
  require(o.min_lap_s >= 0.0, "min_lap_s must be >= 0");
  require(o.stand_blend_s >= 0.0 && o.stand_s >= o.stand_blend_s,
          "stand_s must be >= stand_blend_s >= 0");
  require(o.stop_blend_s >= 0.0 && o.settle_s >= 0.0, "stop_blend_s, settle_s must be >= 0");
  require(std::isfinite(o.turn_rad_per_cycle) && o.turn_rad_per_cycle != 0.0,
          "turn_rad_per_cycle must be finite and non-zero");
  require(o.turn_angle_rad > 0.0, "turn_angle_rad must be > 0");
  require(o.turn_efficiency > 0.0, "turn_efficiency must be > 0");
  require(std::isfinite(o.steering_trim_rad_per_cycle), "steering_trim_rad_per_cycle must be finite");
  require(o.lap_time_limit_s > 0.0 && o.turn_time_limit_s > 0.0, "time limits must be > 0");
  require(o.fall_tilt_rad > 0.0 && o.fall_hold_s >= 0.0, "fall_tilt_rad > 0, fall_hold_s >= 0");
  require(o.connect_timeout_s > 0.0 && o.reply_timeout_s > 0.0, "timeouts must be > 0, got " +
                                                                    std::to_string(o.reply_timeout_s));
  require(o.pace_s >= 0.0 && o.pace_s < 1.0, "pace_s must lie in [0, 1) s");
  require(o.trial_time_limit_s > 0.0, "trial_time_limit_s must be > 0");
  require(!o.pwm_attribute.empty(), "pwm_attribute must not be empty");
}

// the genes of the turn on the spot: the same gait with no forward advance
GaitGenes turning_genes(const GaitGenes& genes) {
  GeneVector values = genes.values();
  values[gene_index(Gene::kMaximumForwardSpeed)] = 0.0;
  return GaitGenes(values);
}

WalkOptions turning_options(const RobotTrialOptions& o) {
  WalkOptions w = o.walk;
  w.max_turn_rad_per_cycle = std::max(w.max_turn_rad_per_cycle, std::abs(o.turn_rad_per_cycle));
  return w;
}

WalkOptions walking_options(const RobotTrialOptions& o) {
  WalkOptions w = o.walk;
  w.max_turn_rad_per_cycle =
      std::max(w.max_turn_rad_per_cycle, std::abs(o.steering_trim_rad_per_cycle));
  return w;
}

// what the robot is doing
enum class Phase { kStand, kWalk, kSettle, kTurn };

// why an exchange failed: the reason and whether the connection is gone
struct Failure {
  std::string reason;
  bool connection_lost = false;
};

class TrialRun {
 public:
  TrialRun(const GaitGenes& genes, const RobotTrialOptions& options,
           const std::atomic<bool>& stop)
      : o_(options),
        stop_(stop),
        walk_(genes, walking_options(options)),
        turn_(turning_genes(genes), turning_options(options)),
        refs_(sample_refs(options.pwm_attribute)),
        stand_(walk_.stand_frame().targets.as_array()) {
    result_.telemetry.has_targets = true;
    result_.telemetry.has_paws = true;
    result_.telemetry.has_ir_chest = true;
    result_.telemetry.has_ir_near = true;
    result_.telemetry.has_ir_far = true;
  }

  RobotTrialResult run() {
    wall_start_ = Clock::now();
    const LinkResult c = client_.connect(o_.host, o_.port, o_.connect_timeout_s);
    if (!c.ok()) {
      finish_aborted({"connect: " + c.message, true}, false);
      return std::move(result_);
    }

    // the posture before the motors are powered
    auto first = exchange(std::nullopt, "");
    if (!first) {
      finish_aborted(first_failure_, true);
      return std::move(result_);
    }
    initial_pose_ = last_.joint_rad;
    start_phase(Phase::kStand);
    std::string prefix = format_urbi_motors(true) + " ";

    while (true) {
      if (stop_.load()) {
        finish_aborted({"interrupted by the operator", false}, true);
        break;
      }
      if (wall_elapsed_s() > o_.trial_time_limit_s) {
        finish_aborted({"the trial exceeded its wall-clock limit of " +
                            seconds_text(o_.trial_time_limit_s) + " s", false},
                       true);
        break;
      }
      const Joints targets = next_targets();
      pace();
      auto ok = exchange(targets, prefix);
      prefix.clear();
      if (!ok) {
        finish_aborted(first_failure_, true);
        break;
      }
      if (const auto failure = check_fall(); failure) {
        finish_fell(*failure);
        break;
      }
      if (const auto failure = advance_phase(); failure) {
        finish_aborted({*failure, false}, true);
        break;
      }
      if (done_) {
        finish_ok();
        break;
      }
    }
    return std::move(result_);
  }

 private:
  double wall_elapsed_s() const {
    return std::chrono::duration<double>(Clock::now() - wall_start_).count();
  }
  double phase_elapsed_s() const { return last_.time_s - phase_start_s_; }

  void note(const std::string& what) {
    result_.events.push_back({last_.time_s - first_time_s_, what});
  }

  void start_phase(Phase phase) {
    switch (phase) {
      case Phase::kStand: note("stand"); break;
      case Phase::kWalk: note("lap " + std::to_string(result_.lap_times_s.size() + 1)); break;
      case Phase::kSettle: note("settle"); break;
      case Phase::kTurn: note("turn"); break;
    }
    phase_ = phase;
    phase_start_s_ = last_.time_s;
    phase_from_ = last_targets_;
    below_count_ = 0;
    if (phase == Phase::kWalk || phase == Phase::kTurn) {
      engine_state_ = WalkState{};
      heading_rad_ = 0.0;
    }
    if (phase == Phase::kWalk) lap_start_s_ = last_.time_s;
  }

  // the targets of the frame that the robot applies next
  Joints next_targets() {
    const double applies_s = phase_elapsed_s() + o_.walk.frame_s;
    switch (phase_) {
      case Phase::kStand:
        return blend(initial_pose_, stand_,
                     o_.stand_blend_s > 0.0 ? applies_s / o_.stand_blend_s : 1.0);
      case Phase::kSettle:
        return blend(phase_from_, stand_,
                     o_.stop_blend_s > 0.0 ? applies_s / o_.stop_blend_s : 1.0);
      case Phase::kWalk:
      case Phase::kTurn: break;
    }
    // step the engine until it is one frame ahead of the robot's clock
    const bool turning = phase_ == Phase::kTurn;
    const WalkEngine& engine = turning ? turn_ : walk_;
    const double command = turning ? o_.turn_rad_per_cycle : o_.steering_trim_rad_per_cycle;
    const long wanted =
        static_cast<long>(std::floor(phase_elapsed_s() / o_.walk.frame_s + 1e-6)) + 1;
    const double cycles_per_frame = o_.walk.frame_s / engine.parameters().cycle_period_s;
    if (engine_state_.frames >= wanted) return last_targets_;
    WalkFrame frame;
    while (engine_state_.frames < wanted) {
      const long unreachable_before = engine_state_.unreachable_frames;
      frame = engine.advance(engine_state_, command);
      result_.unreachable_frames += engine_state_.unreachable_frames - unreachable_before;
      heading_rad_ += engine_state_.amplitude * engine_state_.turn_rad_per_cycle * cycles_per_frame;
    }
    return frame.targets.as_array();
  }

  // keeps at least pace_s of wall time between frames
  void pace() {
    if (o_.pace_s <= 0.0) return;
    const auto due = last_send_ + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(o_.pace_s));
    if (Clock::now() < due) std::this_thread::sleep_until(due);
  }

  // sends `prefix`, the targets (if any) and a tagged read; waits for the read's reply
  bool exchange(const std::optional<Joints>& targets, const std::string& prefix) {
    std::string tag = "f";
    tag += std::to_string(next_tag_++);
    std::string line = prefix;
    if (targets) line += format_urbi_joint_targets(*targets) + " ";
    line += format_urbi_read(tag, refs_) + "\n";
    last_send_ = Clock::now();
    LinkResult r = client_.send(line, o_.reply_timeout_s);
    if (r.ok() && targets) {
      ++result_.frames;
      last_targets_ = *targets;
    }
    UrbiReply reply;
    if (r.ok()) r = client_.await_reply(tag, reply, o_.reply_timeout_s);
    if (!r.ok()) {
      first_failure_ = {std::string(link_status_name(r.status)) + ": " + r.message,
                        r.status == LinkStatus::kClosed || r.status == LinkStatus::kFailed};
      return false;
    }
    latency_sum_s_ += std::chrono::duration<double>(Clock::now() - last_send_).count();
    std::string error;
    auto sample = parse_sample(reply, refs_, &error);
    if (!sample) {
      first_failure_ = {"malformed: " + error, false};
      return false;
    }
    if (result_.exchanges > 0 && sample->time_s < last_.time_s) {
      first_failure_ = {"malformed: the robot's clock went back from " +
                            format_urbi_number(last_.time_s) + " s to " +
                            format_urbi_number(sample->time_s) + " s",
                        false};
      return false;
    }
    if (result_.exchanges == 0) first_time_s_ = sample->time_s;
    ++result_.exchanges;
    last_ = *sample;
    record(targets ? *targets : last_.joint_rad);
    return true;
  }

  // appends the newest sample to the telemetry (one frame per robot timestamp)
  void record(const Joints& targets) {
    auto& frames = result_.telemetry.frames;
    const double t = last_.time_s - first_time_s_;
    if (!frames.empty() && t <= frames.back().time_s) return;
    TelemetryFrame f;
    f.time_s = t;
    f.joint_rad = last_.joint_rad;
    f.duty = last_.duty;
    f.accel_m_s2 = last_.accel_m_s2;
    f.target_rad = targets;
    f.paw_contact = last_.paws;
    f.ir_chest_m = last_.ir_chest_m;
    f.ir_near_m = last_.ir_near_m;
    f.ir_far_m = last_.ir_far_m;
    frames.push_back(f);
  }

  // a fall: the accelerometer tilted away from its standing direction for fall_hold_s
  std::optional<std::string> check_fall() {
    if (phase_ == Phase::kStand) {
      // the standing reference: mean acceleration once the stand pose is reached
      if (phase_elapsed_s() >= o_.stand_blend_s) {
        gravity_sum_ += Eigen::Vector3d(last_.accel_m_s2[0], last_.accel_m_s2[1],
                                        last_.accel_m_s2[2]);
      }
      return std::nullopt;
    }
    if (angle_between(last_.accel_m_s2, gravity_sum_) <= o_.fall_tilt_rad) {
      tilted_since_s_.reset();
      return std::nullopt;
    }
    if (!tilted_since_s_) tilted_since_s_ = last_.time_s;
    if (last_.time_s - *tilted_since_s_ < o_.fall_hold_s) return std::nullopt;
    return "fell in lap " + std::to_string(result_.lap_times_s.size() + 1) + " (tilted " +
           format_urbi_number(angle_between(last_.accel_m_s2, gravity_sum_) / kRadPerDeg) +
           " deg from standing)";
  }

  // moves the protocol on after a reply; a message when a limit was broken
  std::optional<std::string> advance_phase() {
    const std::string lap = "lap " + std::to_string(result_.lap_times_s.size() + 1);
    switch (phase_) {
      case Phase::kStand:
        if (phase_elapsed_s() >= o_.stand_s) {
          if (gravity_sum_.norm() == 0.0) {
            gravity_sum_ = Eigen::Vector3d(last_.accel_m_s2[0], last_.accel_m_s2[1],
                                           last_.accel_m_s2[2]);
          }
          if (!(gravity_sum_.norm() > 0.0)) {
            return std::string("the accelerometer read zero while standing");
          }
          start_phase(Phase::kWalk);
        }
        return std::nullopt;
      case Phase::kWalk: {
        const double lap_s = last_.time_s - lap_start_s_;
        if (lap_s > 0.0 && lap_s >= o_.min_lap_s && last_.ir_chest_m < o_.box_distance_m) {
          if (below_count_++ == 0) box_seen_s_ = last_.time_s;
        } else {
          below_count_ = 0;
        }
        if (below_count_ >= o_.box_confirm_frames) {
          result_.lap_times_s.push_back(box_seen_s_ - lap_start_s_);
          result_.events.push_back({box_seen_s_ - first_time_s_, "box"});
          next_after_settle_ =
              static_cast<int>(result_.lap_times_s.size()) < o_.laps ? Phase::kTurn : Phase::kStand;
          start_phase(Phase::kSettle);
          return std::nullopt;
        }
        if (lap_s > o_.lap_time_limit_s) {
          return lap + ": no box within " + seconds_text(o_.lap_time_limit_s) + " s";
        }
        return std::nullopt;
      }
      case Phase::kTurn:
        if (heading_rad_ * o_.turn_efficiency >= o_.turn_angle_rad) {
          next_after_settle_ = Phase::kWalk;
          start_phase(Phase::kSettle);
          return std::nullopt;
        }
        if (phase_elapsed_s() > o_.turn_time_limit_s) {
          return "turn before " + lap + ": not done within " +
                 seconds_text(o_.turn_time_limit_s) + " s";
        }
        return std::nullopt;
      case Phase::kSettle:
        if (phase_elapsed_s() >= o_.stop_blend_s + o_.settle_s) {
          if (next_after_settle_ == Phase::kStand) {
            note("done");
            done_ = true;
          } else {
            start_phase(next_after_settle_);
          }
        }
        return std::nullopt;
    }
    return std::nullopt;
  }

  // sends `motors off` and a read after it; reconnects once if the connection was lost
  void send_stop(bool connection_lost) {
    if (connection_lost) {
      client_.close();
      const LinkResult c = client_.connect(o_.host, o_.port,
                                           std::min(o_.connect_timeout_s, 1.0));
      if (!c.ok()) return;
    }
    std::string tag = "stop";
    tag += std::to_string(next_tag_++);
    const std::string line =
        format_urbi_motors(false) + " " + format_urbi_read(tag, {{"accelZ", "val"}}) + "\n";
    if (!client_.send(line, o_.reply_timeout_s).ok()) return;
    result_.stop_sent = true;
    UrbiReply reply;
    result_.stop_acknowledged = client_.await_reply(tag, reply, o_.reply_timeout_s).ok();
  }

  void summarise() {
    result_.robot_time_s = last_.time_s - first_time_s_;
    result_.wall_time_s = wall_elapsed_s();
    if (result_.robot_time_s > 0.0) {
      result_.frame_rate_hz = static_cast<double>(result_.frames) / result_.robot_time_s;
    }
    if (result_.wall_time_s > 0.0) {
      result_.wall_frame_rate_hz = static_cast<double>(result_.frames) / result_.wall_time_s;
    }
    if (result_.exchanges > 0) {
      result_.mean_reply_latency_s = latency_sum_s_ / static_cast<double>(result_.exchanges);
    }
    client_.close();
  }

  void finish_aborted(const Failure& failure, bool robot_reachable) {
    result_.status = TrialStatus::kAborted;
    result_.abort_reason = failure.reason;
    note("aborted");
    if (robot_reachable) send_stop(failure.connection_lost);
    summarise();
  }

  void finish_fell(const std::string& reason) {
    result_.status = TrialStatus::kFell;
    result_.abort_reason = reason;
    note("fell");
    send_stop(false);
    summarise();
  }

  void finish_ok() {
    result_.status = TrialStatus::kOk;
    double total_s = 0.0;
    for (double t : result_.lap_times_s) total_s += t;
    result_.speed_cm_s = 100.0 * o_.lap_distance_m * static_cast<double>(o_.laps) / total_s;
    if (o_.motors_off_at_end) send_stop(false);
    summarise();
  }

  const RobotTrialOptions& o_;
  const std::atomic<bool>& stop_;
  WalkEngine walk_;
  WalkEngine turn_;
  std::vector<UrbiRef> refs_;
  Joints stand_{};
  UrbiClient client_;
  RobotTrialResult result_;

  Clock::time_point wall_start_{};
  Clock::time_point last_send_{};
  long next_tag_ = 0;
  double latency_sum_s_ = 0.0;
  Failure first_failure_;
  Sample last_;
  double first_time_s_ = 0.0;
  Joints initial_pose_{};
  Joints last_targets_{};

  Phase phase_ = Phase::kStand;
  Phase next_after_settle_ = Phase::kWalk;
  double phase_start_s_ = 0.0;
  Joints phase_from_{};
  WalkState engine_state_{};
  double heading_rad_ = 0.0;     // commanded heading change of this turn [rad]
  double lap_start_s_ = 0.0;
  int below_count_ = 0;
  double box_seen_s_ = 0.0;
  Eigen::Vector3d gravity_sum_ = Eigen::Vector3d::Zero();
  std::optional<double> tilted_since_s_;
  bool done_ = false;
};

}  // namespace

RobotTrialResult run_robot_trial(const GaitGenes& genes, const RobotTrialOptions& options,
                                 const std::atomic<bool>& stop_requested) {
  check_options(options);
  TrialRun run(genes, options, stop_requested);
  return run.run();
}

LapLogRow robot_trial_row(const RobotTrialResult& result, const GaitGenes& genes,
                          const std::string& trial_id, int generation, double lap_distance_m,
                          const std::string& telemetry) {
  LapLogRow row;
  row.robot = "ERS-7";
  row.trial_id = trial_id;
  row.generation = generation;
  row.laps = static_cast<int>(result.lap_times_s.size());
  row.lap_distance_m = lap_distance_m;
  row.speed_cm_s = result.speed_cm_s;
  for (int g = 0; g < kLapLogGeneCount; ++g) row.genes[g] = genes.value(g);
  row.status = result.status;
  row.abort_reason = result.abort_reason;
  row.lap_times_s = result.lap_times_s;
  row.telemetry = telemetry;
  return row;
}

}  // namespace wearlab::aibo
