#include "aibo/urbi/robot_driver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <thread>

#include "aibo/urbi/urbi_client.h"

namespace wearlab::aibo {
namespace {

using Clock = std::chrono::steady_clock;
using Joints = wear::PerServo<double>;

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kMPerCm = 0.01;
constexpr std::size_t kMaxIgnoredErrors = 64;

// what one sensor read asks for, in order: 12 angles, 12 duties (if read), 3 accelerations,
// 4 paws, 3 IR distances, then ball.visible and ball.x (if the robot sees the boxes)
struct SampleLayout {
  bool pwm = false;
  bool vision = false;
  std::vector<UrbiRef> refs;
};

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
  std::optional<double> box_bearing_rad;  // + = left [rad]; empty when no box is seen
};

SampleLayout sample_layout(const RobotTrialOptions& o) {
  SampleLayout layout;
  layout.pwm = o.read_pwm;
  layout.vision = o.protocol.vision;
  auto& refs = layout.refs;
  for (auto j : wear::kServoNames) refs.push_back({std::string(j), "val"});
  if (layout.pwm) {
    for (auto j : wear::kServoNames) refs.push_back({std::string(j), o.pwm_attribute});
  }
  for (auto a : kUrbiAccelerometers) refs.push_back({std::string(a), "val"});
  for (auto p : kPawNames) refs.push_back({std::string(p), "val"});
  for (auto d : kUrbiDistanceSensors) refs.push_back({std::string(d), "val"});
  if (layout.vision) {
    refs.push_back({std::string(kUrbiVisionObject), "visible"});
    refs.push_back({std::string(kUrbiVisionObject), "x"});
  }
  return layout;
}

// converts a reply to a sample, checking every value is plausible
std::optional<Sample> parse_sample(const UrbiReply& reply, const SampleLayout& layout,
                                   std::string* error) {
  const std::vector<UrbiRef>& refs = layout.refs;
  auto values = parse_urbi_number_list(reply.text, error);
  if (!values) return std::nullopt;
  const auto bad = [&](std::size_t k, const std::string& expected) {
    *error = "reply [" + reply.tag + "]: " + refs[k].device + "." + refs[k].attribute + " = " +
             format_urbi_number((*values)[k]) + ", expected " + expected;
    return std::nullopt;
  };
  if (values->size() != refs.size()) {
    *error = "reply [" + reply.tag + "]: " + std::to_string(values->size()) + " values, expected " +
             std::to_string(refs.size());
    return std::nullopt;
  }
  Sample s;
  s.time_s = 1e-3 * static_cast<double>(reply.timestamp_ms);
  std::size_t k = 0;
  for (int j = 0; j < wear::kServoCount; ++j, ++k) {
    if (std::abs((*values)[k]) > 360.0) return bad(k, "an angle within ±360 deg");
    s.joint_rad[j] = (*values)[k] * kRadPerDeg;
  }
  if (layout.pwm) {
    for (int j = 0; j < wear::kServoCount; ++j, ++k) {
      if (std::abs((*values)[k]) > 1.0) return bad(k, "a duty in [-1, 1]");
      s.duty[j] = (*values)[k];
    }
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
  if (layout.vision) {
    const double visible = (*values)[k];
    if (visible != 0.0 && visible != 1.0) return bad(k, "0 or 1");
    const double x = (*values)[++k];
    if (std::abs(x) > 0.5) return bad(k, "an image position in [-0.5, 0.5]");
    // + x is right of the image centre; + bearing is to the left
    if (visible == 1.0) s.box_bearing_rad = -x * kErs7CameraXFovRad;
  }
  return s;
}

// a duration for messages, e.g. "30" or "0.25"
std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("robot trial option " + what);
}

void check_options(const RobotTrialOptions& o) {
  require(is_numeric_host(o.host), "host '" + o.host +
                                       "' is not a numeric IPv4/IPv6 address or 'localhost' "
                                       "(name lookup has no timeout: give the robot's IP address)");
  require(o.port >= 1 && o.port <= 65535, "port " + std::to_string(o.port) + " is not in 1..65535");
  require(o.connect_timeout_s > 0.0 && o.reply_timeout_s > 0.0,
          "timeouts must be > 0, got " + std::to_string(o.reply_timeout_s));
  require(o.pace_s >= 0.0 && o.pace_s < 1.0, "pace_s must lie in [0, 1) s");
  require(o.trial_time_limit_s > 0.0, "trial_time_limit_s must be > 0");
  require(o.max_joint_speed_rad_s > 0.0, "max_joint_speed_rad_s must be > 0");
  require(o.min_battery >= 0.0 && o.min_battery < 1.0, "min_battery must lie in [0, 1)");
  require(o.watchdog_s == 0.0 || o.watchdog_s >= 0.1,
          "watchdog_s must be 0 (none) or >= 0.1 s, got " + std::to_string(o.watchdog_s));
  require(!o.read_pwm || !o.pwm_attribute.empty(), "pwm_attribute must not be empty");
}

}  // namespace

// the connection to the robot and the record of its exchanges
struct UrbiTrialRobot::Link {
  explicit Link(const RobotTrialOptions& options) : o(options), layout(sample_layout(options)) {
    result.telemetry.has_targets = true;
    result.telemetry.has_paws = true;
    result.telemetry.has_ir_chest = true;
    result.telemetry.has_ir_near = true;
    result.telemetry.has_ir_far = true;
  }

  double wall_elapsed_s() const {
    return std::chrono::duration<double>(Clock::now() - wall_start).count();
  }

  // keeps at least pace_s of wall time between frames
  void pace() const {
    if (o.pace_s <= 0.0) return;
    const auto due = last_send + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(o.pace_s));
    if (Clock::now() < due) std::this_thread::sleep_until(due);
  }

  // sends `prefix`, the targets (if any) and a tagged read; waits for the read's reply
  bool exchange(const std::optional<Joints>& targets, const std::string& prefix,
                RobotFault& fault) {
    std::string tag = "f";
    tag += std::to_string(next_tag++);
    std::string line = prefix;
    if (targets) line += format_urbi_joint_targets(*targets) + " ";
    line += format_urbi_read(tag, layout.refs) + "\n";
    last_send = Clock::now();
    LinkResult r = client.send(line, o.reply_timeout_s);
    if (r.ok() && targets) ++result.frames;
    UrbiReply reply;
    if (r.ok()) r = client.await_reply(tag, reply, o.reply_timeout_s);
    note_ignored_errors();
    if (!r.ok()) {
      fault = {std::string(link_status_name(r.status)) + ": " + r.message,
               r.status == LinkStatus::kClosed || r.status == LinkStatus::kFailed, false};
      return false;
    }
    latency_sum_s += std::chrono::duration<double>(Clock::now() - last_send).count();
    std::string error;
    auto sample = parse_sample(reply, layout, &error);
    if (!sample) {
      fault = {"malformed: " + error, false, false};
      return false;
    }
    if (result.exchanges > 0 && sample->time_s < last.time_s) {
      fault = {"malformed: the robot's clock went back from " + format_urbi_number(last.time_s) +
                   " s to " + format_urbi_number(sample->time_s) + " s",
               false, false};
      return false;
    }
    if (result.exchanges == 0) first_time_s = sample->time_s;
    ++result.exchanges;
    last = *sample;
    record(targets ? *targets : last.joint_rad);
    return true;
  }

  // keeps the `!!!` lines await_reply skipped (errors on other tags), forgets the rest
  void note_ignored_errors() {
    for (const std::string& line : client.skipped()) {
      const auto reply = parse_urbi_reply(line);
      if (reply && reply->kind == UrbiReplyKind::kError &&
          result.ignored_robot_errors.size() < kMaxIgnoredErrors) {
        result.ignored_robot_errors.push_back(
            !line.empty() && line.back() == '\r' ? line.substr(0, line.size() - 1) : line);
      }
    }
    client.clear_skipped();
  }

  // the heartbeat that the watchdog waits for ("" without a watchdog)
  std::string heartbeat() const {
    return o.watchdog_s > 0.0 ? format_urbi_heartbeat(kUrbiHeartbeat) + " " : "";
  }

  // appends the newest sample to the telemetry (one frame per robot timestamp)
  void record(const Joints& targets) {
    auto& frames = result.telemetry.frames;
    const double t = last.time_s - first_time_s;
    if (!frames.empty() && t <= frames.back().time_s) return;
    TelemetryFrame f;
    f.time_s = t;
    f.joint_rad = last.joint_rad;
    f.duty = last.duty;
    f.accel_m_s2 = last.accel_m_s2;
    f.target_rad = targets;
    f.paw_contact = last.paws;
    f.ir_chest_m = last.ir_chest_m;
    f.ir_near_m = last.ir_near_m;
    f.ir_far_m = last.ir_far_m;
    frames.push_back(f);
  }

  SensorReadings readings() const {
    SensorReadings r;
    r.time_s = last.time_s;
    r.joint_rad = last.joint_rad;
    r.pwm_duty = last.duty;
    r.accel_m_s2 = last.accel_m_s2;
    r.paw_switch = last.paws;
    r.ir_chest_m = last.ir_chest_m;
    r.ir_head_near_m = last.ir_near_m;
    r.ir_head_far_m = last.ir_far_m;
    r.box_bearing_rad = last.box_bearing_rad;
    return r;
  }

  // sends `motors off` and a read after it; reconnects once if the connection was lost
  void send_stop(bool connection_lost) {
    if (connection_lost) {
      client.close();
      const LinkResult c = client.connect(o.host, o.port, std::min(o.connect_timeout_s, 1.0));
      if (!c.ok()) return;
    }
    std::string tag = "stop";
    tag += std::to_string(next_tag++);
    const std::string line =
        "; " + format_urbi_motors(false) + " " + format_urbi_read(tag, {{"accelZ", "val"}}) + "\n";
    if (!client.send(line, o.reply_timeout_s).ok()) return;
    result.stop_sent = true;
    UrbiReply reply;
    result.stop_acknowledged = client.await_reply(tag, reply, o.reply_timeout_s).ok();
    if (result.stop_acknowledged && !o.battery_device.empty()) {
      std::string error;
      if (auto level = read_battery(error)) result.battery_end = *level;
    }
  }

  // the battery's charge [0, 1], or empty with `error` set
  std::optional<double> read_battery(std::string& error) {
    const std::string tag = "bat" + std::to_string(next_tag++);
    const std::string line = format_urbi_read(tag, {{o.battery_device, "val"}}) + "\n";
    LinkResult r = client.send(line, o.reply_timeout_s);
    UrbiReply reply;
    if (r.ok()) r = client.await_reply(tag, reply, o.reply_timeout_s);
    note_ignored_errors();
    if (!r.ok()) {
      error = std::string(link_status_name(r.status)) + ": " + r.message;
      return std::nullopt;
    }
    auto values = parse_urbi_number_list(reply.text, &error);
    if (!values || values->size() != 1 || (*values)[0] < 0.0 || (*values)[0] > 1.0) {
      if (error.empty())
        error = o.battery_device + ".val = " + reply.text + ", expected a charge in [0, 1]";
      return std::nullopt;
    }
    return (*values)[0];
  }

  const RobotTrialOptions& o;
  SampleLayout layout;
  UrbiClient client;
  RobotTrialResult result;
  Clock::time_point wall_start = Clock::now();
  Clock::time_point last_send{};
  long next_tag = 0;
  double latency_sum_s = 0.0;
  Sample last;
  Joints last_sent{};  // the targets of the last frame sent (the posture before the first)
  double previous_time_s = 0.0;  // robot clock of the reading before the last [s]
  bool gliding = false;          // the joint-speed limit is catching the targets up
  double first_time_s = 0.0;
  bool connected = false;
  bool motors_on_sent = false;
};

UrbiTrialRobot::UrbiTrialRobot(const RobotTrialOptions& options) {
  check_options(options);
  link_ = std::make_unique<Link>(options);
}

UrbiTrialRobot::~UrbiTrialRobot() = default;

std::optional<SensorReadings> UrbiTrialRobot::start(RobotFault& fault) {
  Link& l = *link_;
  l.wall_start = Clock::now();
  const LinkResult c = l.client.connect(l.o.host, l.o.port, l.o.connect_timeout_s);
  if (!c.ok()) {
    fault = {"connect: " + c.message, true, false};
    return std::nullopt;
  }
  l.connected = true;
  // the watchdog, then the posture before the motors are powered
  const std::string watchdog =
      l.o.watchdog_s > 0.0
          ? l.heartbeat() + format_urbi_watchdog(kUrbiWatchdogTag, kUrbiHeartbeat, l.o.watchdog_s) +
                " "
          : "";
  if (!l.exchange(std::nullopt, watchdog, fault)) {
    stop(fault.connection_lost);
    return std::nullopt;
  }
  l.last_sent = l.last.joint_rad;
  l.previous_time_s = l.last.time_s;
  if (!l.o.battery_device.empty()) {
    std::string error;
    l.result.battery_start = l.read_battery(error);
    if (!l.result.battery_start) {
      fault = {"battery: " + error + " (give --no-battery if the robot has no " +
                   l.o.battery_device + " device)",
               false, false};
      stop(false);
      return std::nullopt;
    }
    if (*l.result.battery_start < l.o.min_battery) {
      fault = {"battery at " + format_urbi_number(*l.result.battery_start) + ", below the " +
                   format_urbi_number(l.o.min_battery) + " a trial needs: charge it first",
               false, false};
      stop(false);
      return std::nullopt;
    }
  }
  return l.readings();
}

std::optional<SensorReadings> UrbiTrialRobot::apply_frame(const FrameCommand& command,
                                                          RobotFault& fault) {
  Link& l = *link_;
  if (l.wall_elapsed_s() > l.o.trial_time_limit_s) {
    fault = {
        "the trial exceeded its wall-clock limit of " + seconds_text(l.o.trial_time_limit_s) + " s",
        false, false};
    return std::nullopt;
  }
  l.pace();
  const std::string prefix =
      l.heartbeat() + (l.motors_on_sent ? "" : format_urbi_motors(true) + " ");
  l.motors_on_sent = true;
  // the joint-speed limit on catching up: after the robot's clock jumped by more than a frame
  // (a stall), and until the targets have caught up, no target moves more than one frame's
  // worth from the last one sent
  Joints targets = command.targets;
  const bool stalled = l.last.time_s - l.previous_time_s > 1.5 * kJointFrameS;
  l.previous_time_s = l.last.time_s;
  if (stalled || l.gliding) {
    const double step_rad = l.o.max_joint_speed_rad_s * kJointFrameS;
    l.gliding = false;
    for (int j = 0; j < wear::kServoCount; ++j) {
      const double delta = targets[j] - l.last_sent[j];
      if (std::abs(delta) > step_rad) {
        targets[j] = l.last_sent[j] + std::copysign(step_rad, delta);
        l.gliding = true;
      }
    }
    if (l.gliding) ++l.result.speed_limited_frames;
  }
  l.last_sent = targets;
  if (!l.exchange(targets, prefix, fault)) return std::nullopt;
  return l.readings();
}

void UrbiTrialRobot::stop(bool connection_lost) {
  if (link_->connected) link_->send_stop(connection_lost);
}

void UrbiTrialRobot::disarm_watchdog() {
  Link& l = *link_;
  if (!l.connected || l.o.watchdog_s <= 0.0) return;
  l.client.send(std::string("stop ") + kUrbiWatchdogTag + ";\n", l.o.reply_timeout_s);
}

RobotTrialResult UrbiTrialRobot::take_result() {
  Link& l = *link_;
  RobotTrialResult& r = l.result;
  r.robot_time_s = l.last.time_s - l.first_time_s;
  r.wall_time_s = l.wall_elapsed_s();
  if (r.robot_time_s > 0.0) r.frame_rate_hz = static_cast<double>(r.frames) / r.robot_time_s;
  if (r.wall_time_s > 0.0) r.wall_frame_rate_hz = static_cast<double>(r.frames) / r.wall_time_s;
  if (r.exchanges > 0) r.mean_reply_latency_s = l.latency_sum_s / static_cast<double>(r.exchanges);
  l.client.close();
  return std::move(r);
}

RobotTrialResult run_robot_trial(const GaitGenes& genes, const RobotTrialOptions& options,
                                 const std::atomic<bool>& stop_requested) {
  validate_protocol(options.protocol);
  UrbiTrialRobot robot(options);
  const ProtocolResult run = run_protocol(options.protocol, genes, robot, &stop_requested);
  if (run.end == TrialEndReason::kCompleted) {
    if (options.motors_off_at_end) {
      robot.stop(false);
    } else {
      robot.disarm_watchdog();
    }
  }
  RobotTrialResult result = robot.take_result();
  result.status = run.end == TrialEndReason::kCompleted ? TrialStatus::kOk
                  : run.end == TrialEndReason::kFell    ? TrialStatus::kFell
                                                        : TrialStatus::kAborted;
  result.abort_reason = run.reason;
  result.lap_times_s = run.lap_times_s;
  result.lap_distances_m = run.lap_distances_m;
  result.standing_chest_m = run.standing_chest_m;
  result.lap_flags = run.lap_flags;
  result.speed_cm_s = run.speed_cm_s;
  result.unreachable_frames = run.unreachable_frames;
  result.events = run.events;
  return result;
}

LapLogRow robot_trial_row(const RobotTrialResult& result, const GaitGenes& genes,
                          const std::string& trial_id, int generation,
                          const TrialProtocol& protocol, const std::string& telemetry,
                          const std::vector<double>& floor_marks_m) {
  LapLogRow row;
  row.robot = "ERS-7";
  row.trial_id = trial_id;
  row.generation = generation;
  row.laps = static_cast<int>(result.lap_times_s.size());
  row.lap_distance_m = lap_distance_m(protocol.course, 1);
  row.protocol = logged_protocol(protocol);
  row.speed_cm_s = result.speed_cm_s;
  row.lap_distances_m = result.lap_distances_m;
  row.distance_source = kDistanceFromGeometry;
  row.battery_start = result.battery_start;
  row.battery_end = result.battery_end;
  if (!floor_marks_m.empty()) {
    if (static_cast<int>(floor_marks_m.size()) < row.laps) {
      throw std::invalid_argument("floor marks: " + std::to_string(floor_marks_m.size()) +
                                  " distances for " + std::to_string(row.laps) +
                                  " completed laps (expected one per lap)");
    }
    for (double d : floor_marks_m) {
      if (!(std::isfinite(d) && d > 0.0)) {
        throw std::invalid_argument("floor marks: distance " + format_urbi_number(d) +
                                    " m (expected > 0 m)");
      }
    }
    row.lap_distances_m.assign(floor_marks_m.begin(), floor_marks_m.begin() + row.laps);
    row.distance_source = kDistanceFromFloorMarks;
    if (row.speed_cm_s) row.speed_cm_s = speed_cm_s(row.lap_distances_m, result.lap_times_s);
  }
  if (!row.lap_distances_m.empty()) {
    double sum_m = 0.0;
    for (double d : row.lap_distances_m) sum_m += d;
    row.lap_distance_m = sum_m / static_cast<double>(row.lap_distances_m.size());
  }
  for (int g = 0; g < kLapLogGeneCount; ++g) row.genes[g] = genes.value(g);
  row.status = result.status;
  row.abort_reason = result.abort_reason;
  row.lap_times_s = result.lap_times_s;
  row.telemetry = telemetry;
  return row;
}

}  // namespace wearlab::aibo
