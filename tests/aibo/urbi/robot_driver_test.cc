#include "aibo/urbi/robot_driver.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "aibo/urbi/urbi_server.h"

#include "aibo/sim/live_simulation.h"
#include "aibo/sim/simulated_robot.h"
#include "aibo/sim/simulated_trial_robot.h"
#include "wear/servo_bank.h"

namespace wearlab::aibo {
namespace {

constexpr double kFrameS = 0.008;

// A scripted robot on a track: its servos follow their targets exactly, its chest IR sees a
// box during given windows of its clock, it may tip over at a given time, and it may press
// the operator's stop at a given time. Its clock counts whole 8 ms frames.
class TrackRobot final : public UrbiRobotBackend {
 public:
  void set_joint_target(int joint, double target_rad) override { targets_[joint] = target_rad; }
  void set_motors(bool on) override { motors.push_back(on); }
  void advance(double dt_s) override {
    frames_ += std::lround(dt_s / kFrameS);
    if (stop_flag != nullptr && time_s() >= stop_at_s) *stop_flag = true;
  }
  SensorReadings sensors() const override {
    SensorReadings s;
    s.time_s = time_s();
    s.joint_rad = targets_;
    s.pwm_duty.fill(pwm_duty);
    s.accel_m_s2 = time_s() >= fall_at_s ? std::array<double, 3>{9.81, 0.0, 0.0}
                                         : std::array<double, 3>{0.0, 0.0, 9.81};
    s.paw_switch = {true, true, true, true};
    s.ir_chest_m = 0.9;
    for (const auto& [from_s, to_s] : box_windows) {
      if (time_s() >= from_s - 1e-9 && time_s() < to_s) s.ir_chest_m = 0.2;
    }
    return s;
  }
  double time_s() const { return static_cast<double>(frames_) * kFrameS; }

  std::vector<std::pair<double, double>> box_windows;  // chest IR sees a box [s]
  double fall_at_s = 1e9;                              // tips onto its side [s]
  double pwm_duty = 0.1;
  std::atomic<bool>* stop_flag = nullptr;  // pressed at stop_at_s
  double stop_at_s = 1e9;
  std::vector<bool> motors;

 private:
  wear::PerServo<double> targets_{};
  long frames_ = 0;
};

// Runs a server on its own thread for the life of the object.
class Running {
 public:
  Running(UrbiRobotBackend& robot, const UrbiServerOptions& options)
      : server(robot, options), thread([this] { server.serve(stop); }) {}
  ~Running() {
    stop = true;
    thread.join();
  }
  std::atomic<bool> stop{false};
  UrbiServer server;
  std::thread thread;
};

// Options for a fast trial against a lock-step robot on this machine.
RobotTrialOptions loopback_options(int port) {
  RobotTrialOptions o;
  o.host = "127.0.0.1";
  o.port = port;
  o.pace_s = 0.0;
  o.reply_timeout_s = 2.0;
  o.trial_time_limit_s = 60.0;
  return o;
}

double event_time(const RobotTrialResult& r, const std::string& what, int occurrence = 1) {
  for (const auto& e : r.events) {
    if (e.what == what && --occurrence == 0) return e.time_s;
  }
  ADD_FAILURE() << "no event '" << what << "'";
  return 0.0;
}

const GaitGenes& genes() {
  static const GaitGenes g = gait_preset("thesis-gen002");
  return g;
}

// Laps are timed on the robot's clock to the first box reading; the turn lasts until 180° of yaw.
TEST(RobotDriver, TimesLapsOnRobotClockAndTurnsHalfCircle) {
  TrackRobot robot;
  robot.box_windows = {{5.0, 5.5}, {20.0, 1e9}};
  Running running(robot, {});
  RobotTrialOptions o = loopback_options(running.server.port());
  o.protocol.walk.start_ramp_s = 0.0;               // full stride and turn from the first frame
  o.protocol.walk.turn_slew_rad_per_cycle_s = 1e4;  // the turn command applies at once
  std::atomic<bool> stop{false};
  const RobotTrialResult r = run_robot_trial(genes(), o, stop);

  ASSERT_EQ(r.status, TrialStatus::kOk) << r.abort_reason;
  ASSERT_EQ(r.lap_times_s.size(), 2u);
  // the stand phase ends at the first reply 1.5 s after the first one: frame 188 (1.504 s)
  EXPECT_NEAR(event_time(r, "lap 1"), 1.504, 1e-9);
  EXPECT_NEAR(r.lap_times_s[0], 5.0 - 1.504, 1e-9);
  EXPECT_NEAR(r.lap_times_s[1], 20.0 - event_time(r, "lap 2"), 1e-9);
  // each lap scored by its distance from the course geometry (1.641 m, then 1.482 m and the
  // 5 cm that the standing chest reading, 20 cm, lies inside the 25 cm stop)
  const Course course;
  ASSERT_EQ(r.standing_chest_m.size(), 1u);
  EXPECT_NEAR(r.standing_chest_m[0], 0.2, 1e-12);
  EXPECT_NEAR(*r.speed_cm_s,
              100.0 * (lap_distance_m(course, 1) + lap_distance_m(course, 2) + 0.05) /
                  (r.lap_times_s[0] + r.lap_times_s[1]),
              1e-9);
  // yaw per frame = turn × frame / period; the turn ends on the frame reaching π
  const double yaw_per_frame =
      TrialProtocol{}.turn_rad_per_cycle * kFrameS * genes().cycle_frequency_hz();
  const double turn_frames = std::ceil(std::numbers::pi / yaw_per_frame);
  EXPECT_NEAR(event_time(r, "settle", 2) - event_time(r, "turn"), turn_frames * kFrameS, 1e-9);
  // lock-step: one exchange per 8 ms of robot time, every reply in the telemetry
  EXPECT_NEAR(r.frame_rate_hz, 125.0, 1e-9);
  EXPECT_EQ(static_cast<long>(r.telemetry.frames.size()), r.exchanges);
  EXPECT_EQ(r.exchanges, r.frames + 1);
  EXPECT_TRUE(r.stop_sent);
  EXPECT_TRUE(r.stop_acknowledged);
  EXPECT_EQ(robot.motors, (std::vector<bool>{true, false}));
}

// The walk streamed to the robot is the walk engine's, frame for frame.
TEST(RobotDriver, StreamsWalkEngineTargets) {
  TrackRobot robot;
  robot.box_windows = {{4.0, 1e9}};
  Running running(robot, {});
  RobotTrialOptions o = loopback_options(running.server.port());
  o.protocol.laps = 1;
  std::atomic<bool> stop{false};
  const RobotTrialResult r = run_robot_trial(genes(), o, stop);
  ASSERT_EQ(r.status, TrialStatus::kOk) << r.abort_reason;

  // the engine run by hand from the lap's start
  const WalkEngine engine(genes(), o.protocol.walk);
  WalkState state = engine.initial_state();
  const double lap_start_s = event_time(r, "lap 1");
  int checked = 0;
  for (const TelemetryFrame& f : r.telemetry.frames) {
    if (f.time_s <= lap_start_s + 1e-9 || f.time_s > event_time(r, "box") + 1e-9) continue;
    const auto expected = engine.advance(state, 0.0).targets.as_array();
    for (int j = 0; j < wear::kServoCount; ++j)
      ASSERT_NEAR(f.target_rad[j], expected[j], 1e-9) << j;
    // the servos follow exactly, and angles travel in degrees with 6 decimals
    for (int j = 0; j < wear::kServoCount; ++j) ASSERT_NEAR(f.joint_rad[j], expected[j], 1e-6) << j;
    ++checked;
  }
  EXPECT_EQ(checked, std::lround((4.0 - lap_start_s) / kFrameS));
}

// A fall (the accelerometer turned 90° from standing) ends the trial as fell, motors off.
TEST(RobotDriver, FallEndsTrialAndPowersDown) {
  TrackRobot robot;
  robot.fall_at_s = 3.0;
  Running running(robot, {});
  std::atomic<bool> stop{false};
  const RobotTrialResult r =
      run_robot_trial(genes(), loopback_options(running.server.port()), stop);
  EXPECT_EQ(r.status, TrialStatus::kFell);
  EXPECT_NE(r.abort_reason.find("fell in lap 1"), std::string::npos) << r.abort_reason;
  EXPECT_TRUE(r.lap_times_s.empty());
  EXPECT_FALSE(r.speed_cm_s);
  // tilted from 3.0 s; a fall once tilted for fall_hold_s = 0.25 s
  EXPECT_NEAR(r.telemetry.frames.back().time_s, 3.256, 1e-9);  // first frame >= 3.25 s
  EXPECT_TRUE(r.stop_acknowledged);
  EXPECT_EQ(robot.motors.back(), false);
}

// The operator's stop (Ctrl-C) aborts at the next frame and powers the robot down.
TEST(RobotDriver, OperatorStopAborts) {
  TrackRobot robot;
  std::atomic<bool> stop{false};
  robot.stop_flag = &stop;
  robot.stop_at_s = 2.0;
  Running running(robot, {});
  const RobotTrialResult r =
      run_robot_trial(genes(), loopback_options(running.server.port()), stop);
  EXPECT_EQ(r.status, TrialStatus::kAborted);
  EXPECT_EQ(r.abort_reason, "interrupted by the operator");
  EXPECT_NEAR(r.telemetry.frames.back().time_s, 2.0, 1e-9);
  EXPECT_TRUE(r.stop_acknowledged);
  EXPECT_EQ(robot.motors.back(), false);
}

// A connection dropped mid-lap aborts with the data so far; the driver reconnects to stop.
TEST(RobotDriver, DroppedConnectionAbortsAndReconnectsToStop) {
  TrackRobot robot;
  UrbiServerOptions server_options;
  server_options.faults.drop_after_frames = 300;  // lap 1 starts at frame 188
  Running running(robot, server_options);
  std::atomic<bool> stop{false};
  const RobotTrialResult r =
      run_robot_trial(genes(), loopback_options(running.server.port()), stop);
  EXPECT_EQ(r.status, TrialStatus::kAborted);
  EXPECT_EQ(r.abort_reason.rfind("closed:", 0), 0u) << r.abort_reason;
  EXPECT_EQ(r.telemetry.frames.size(), 301u);  // the first read and 300 frames
  EXPECT_TRUE(r.stop_sent);
  EXPECT_TRUE(r.stop_acknowledged);
  EXPECT_EQ(running.server.stats().connections, 2);
  EXPECT_EQ(robot.motors, (std::vector<bool>{true, false}));
}

// Replies delayed past the timeout abort the trial; the stop still reaches the robot.
TEST(RobotDriver, DelayedRepliesTimeOutAndStop) {
  TrackRobot robot;
  UrbiServerOptions server_options;
  server_options.faults.reply_delay_s = 1.0;
  server_options.faults.delay_after_frames = 300;
  Running running(robot, server_options);
  RobotTrialOptions o = loopback_options(running.server.port());
  o.reply_timeout_s = 0.2;
  std::atomic<bool> stop{false};
  const RobotTrialResult r = run_robot_trial(genes(), o, stop);
  EXPECT_EQ(r.status, TrialStatus::kAborted);
  EXPECT_EQ(r.abort_reason.rfind("timeout:", 0), 0u) << r.abort_reason;
  EXPECT_EQ(r.telemetry.frames.size(), 301u);
  EXPECT_TRUE(r.stop_sent);
  EXPECT_FALSE(r.stop_acknowledged);  // its answer is delayed too
  EXPECT_EQ(running.server.stats().motors_off_commands, 1);
}

// Garbage from the robot aborts the trial, naming the line; the stop is still sent.
TEST(RobotDriver, GarbageReplyAbortsAndStops) {
  TrackRobot robot;
  UrbiServerOptions server_options;
  server_options.faults.garbage_after_frames = 300;
  Running running(robot, server_options);
  std::atomic<bool> stop{false};
  const RobotTrialResult r =
      run_robot_trial(genes(), loopback_options(running.server.port()), stop);
  EXPECT_EQ(r.status, TrialStatus::kAborted);
  EXPECT_EQ(r.abort_reason.rfind("malformed: URBI reply \"", 0), 0u) << r.abort_reason;
  EXPECT_NE(r.abort_reason.find("line noise"), std::string::npos) << r.abort_reason;
  EXPECT_EQ(r.telemetry.frames.size(), 301u);
  EXPECT_TRUE(r.stop_sent);
  EXPECT_EQ(running.server.stats().motors_off_commands, 1);
  EXPECT_EQ(robot.motors.back(), false);
}

// A reading outside its device's range is a malformed reply that names the device.
TEST(RobotDriver, ImplausibleReadingAborts) {
  TrackRobot robot;
  robot.pwm_duty = 3.0;
  Running running(robot, {});
  std::atomic<bool> stop{false};
  RobotTrialOptions o = loopback_options(running.server.port());
  o.read_pwm = true;
  const RobotTrialResult r = run_robot_trial(genes(), o, stop);
  EXPECT_EQ(r.status, TrialStatus::kAborted);
  EXPECT_NE(r.abort_reason.find("legLF1.PWM = 3.000000, expected a duty in [-1, 1]"),
            std::string::npos)
      << r.abort_reason;
  EXPECT_TRUE(r.stop_sent);
}

// PWM is not read unless asked for: a robot that has no PWM attribute walks the trial, and the
// duties are logged as 0.
TEST(RobotDriver, PwmIsNotReadByDefault) {
  TrackRobot robot;
  robot.box_windows = {{4.0, 1e9}};
  UrbiServerOptions server;
  server.pwm_attribute = "noSuchAttribute";  // a read of legLF1.PWM answers !!!
  Running running(robot, server);
  RobotTrialOptions o = loopback_options(running.server.port());
  o.protocol.laps = 1;
  std::atomic<bool> stop{false};
  const RobotTrialResult r = run_robot_trial(genes(), o, stop);
  ASSERT_EQ(r.status, TrialStatus::kOk) << r.abort_reason;
  ASSERT_FALSE(r.telemetry.frames.empty());
  for (double d : r.telemetry.frames.back().duty) EXPECT_EQ(d, 0.0);
  o.read_pwm = true;
  const RobotTrialResult asked = run_robot_trial(genes(), o, stop);
  EXPECT_EQ(asked.status, TrialStatus::kAborted);
  EXPECT_NE(asked.abort_reason.find("legLF1.PWM"), std::string::npos) << asked.abort_reason;
}

// The battery is read at connect and at the stop; below the threshold the trial ends before
// the motors are powered.
TEST(RobotDriver, LowBatteryAbortsBeforeMotorsOn) {
  TrackRobot robot;
  robot.box_windows = {{4.0, 1e9}};
  UrbiServerOptions server;
  server.battery_level = 0.15;
  Running running(robot, server);
  std::atomic<bool> stop{false};
  RobotTrialOptions o = loopback_options(running.server.port());
  o.protocol.laps = 1;
  const RobotTrialResult low = run_robot_trial(genes(), o, stop);
  EXPECT_EQ(low.status, TrialStatus::kAborted);
  EXPECT_NE(low.abort_reason.find("battery at 0.150000, below the 0.200000"), std::string::npos)
      << low.abort_reason;
  EXPECT_EQ(running.server.stats().motors_on_commands, 0);
  EXPECT_EQ(low.battery_start, 0.15);
  o.min_battery = 0.1;
  const RobotTrialResult ok = run_robot_trial(genes(), o, stop);
  ASSERT_EQ(ok.status, TrialStatus::kOk) << ok.abort_reason;
  EXPECT_EQ(ok.battery_start, 0.15);
  EXPECT_EQ(ok.battery_end, 0.15);
}

// A lap that ends the moment the chest may look (a box seen from the lap's start) is flagged,
// and so is one whose speed is implausible; the trial itself completes.
TEST(RobotDriver, DoubtfulLapsAreFlagged) {
  TrackRobot robot;
  robot.box_windows = {{0.0, 1e9}};  // a box from the start: the lap ends at min_lap_s = 1 s
  Running running(robot, {});
  RobotTrialOptions o = loopback_options(running.server.port());
  o.protocol.laps = 1;
  std::atomic<bool> stop{false};
  const RobotTrialResult r = run_robot_trial(genes(), o, stop);
  ASSERT_EQ(r.status, TrialStatus::kOk) << r.abort_reason;
  ASSERT_EQ(r.lap_flags.size(), 1u);
  EXPECT_NE(r.lap_flags[0].find("ended at its minimum time (1.000 s)"), std::string::npos)
      << r.lap_flags[0];
  TrackRobot fast;
  fast.box_windows = {{4.0, 1e9}};
  Running fast_running(fast, {});
  RobotTrialOptions f = loopback_options(fast_running.server.port());
  f.protocol.laps = 1;
  f.protocol.plausible_max_cm_s = 50.0;  // 1.641 m in 2.496 s is 65.7 cm/s
  const RobotTrialResult q = run_robot_trial(genes(), f, stop);
  ASSERT_EQ(q.status, TrialStatus::kOk) << q.abort_reason;
  EXPECT_NE(q.lap_flags[0].find("implausible speed 65.7 cm/s (expected 2 to 50)"),
            std::string::npos)
      << q.lap_flags[0];
}

// A lap that never reaches a box ends at its time limit.
TEST(RobotDriver, LapWithoutBoxHitsTimeLimit) {
  TrackRobot robot;
  Running running(robot, {});
  RobotTrialOptions o = loopback_options(running.server.port());
  o.protocol.lap_time_limit_s = 2.0;
  std::atomic<bool> stop{false};
  const RobotTrialResult r = run_robot_trial(genes(), o, stop);
  EXPECT_EQ(r.status, TrialStatus::kAborted);
  EXPECT_EQ(r.abort_reason, "lap 1: no box within 2 s");
  EXPECT_EQ(robot.motors.back(), false);
}

// No robot at the address: aborted at once, nothing to stop.
TEST(RobotDriver, UnreachableRobotAbortsWithoutStop) {
  int port = 0;
  {
    TrackRobot robot;
    UrbiServer gone(robot, {});
    port = gone.port();
  }
  std::atomic<bool> stop{false};
  const RobotTrialResult r = run_robot_trial(genes(), loopback_options(port), stop);
  EXPECT_EQ(r.status, TrialStatus::kAborted);
  EXPECT_EQ(r.abort_reason.rfind("connect: ", 0), 0u) << r.abort_reason;
  EXPECT_FALSE(r.stop_sent);
  EXPECT_EQ(r.exchanges, 0);
}

// Options that cannot make a trial are refused before connecting.
TEST(RobotDriver, RejectsBadOptions) {
  std::atomic<bool> stop{false};
  RobotTrialOptions o;
  o.protocol.laps = 0;
  EXPECT_THROW(run_robot_trial(genes(), o, stop), std::invalid_argument);
  o = {};
  o.reply_timeout_s = 0.0;
  EXPECT_THROW(run_robot_trial(genes(), o, stop), std::invalid_argument);
  o = {};
  o.protocol.stand_s = 0.5;  // shorter than its blend
  EXPECT_THROW(run_robot_trial(genes(), o, stop), std::invalid_argument);
  o = {};
  o.host = "aibo.example";  // a name: its lookup could not be bounded by a timeout
  EXPECT_THROW(run_robot_trial(genes(), o, stop), std::invalid_argument);
}

// A row logs each lap's geometric distance, or the operator's floor marks instead, with the
// speed recomputed from the marks: 1.6 + 1.5 m in 6 + 6 s is 25.833... cm/s. It logs the
// protocol settings the trial was walked with, and a trial that completed no lap the course's
// first lap, 2.2 - 0.3 - 0.25 - 0.109136 m from a start 0.3 m before the box.
TEST(RobotDriver, TrialRowLogsGeometryOrFloorMarks) {
  RobotTrialResult r;
  r.status = TrialStatus::kOk;
  r.lap_times_s = {6.0, 6.0};
  r.lap_distances_m = {1.640864, 1.53};
  r.speed_cm_s = speed_cm_s(r.lap_distances_m, r.lap_times_s);
  TrialProtocol protocol;
  protocol.course.start_gap_m = 0.3;
  protocol.turn_rad_per_cycle = 0.35;
  protocol.turn_efficiency = 0.8;
  protocol.steering_trim_rad_per_cycle = -0.01;
  protocol.vision = false;
  const LapLogRow geometry = robot_trial_row(r, genes(), "g", 0, protocol, "");
  EXPECT_EQ(geometry.distance_source, "geometry");
  EXPECT_EQ(geometry.lap_distances_m, r.lap_distances_m);
  EXPECT_NEAR(geometry.lap_distance_m, (1.640864 + 1.53) / 2.0, 1e-12);
  ASSERT_TRUE(geometry.protocol);
  EXPECT_EQ(*geometry.protocol, (LoggedProtocol{2.2, 0.3, 0.35, 0.8, -0.01, false}));
  RobotTrialResult none;
  none.status = TrialStatus::kAborted;
  none.abort_reason = "operator interrupt";
  const LapLogRow aborted = robot_trial_row(none, genes(), "a", 0, protocol, "");
  EXPECT_NEAR(aborted.lap_distance_m, 2.2 - 0.3 - 0.25 - 0.109136, 1e-12);
  const LapLogRow marks = robot_trial_row(r, genes(), "m", 0, TrialProtocol{}, "", {1.6, 1.5});
  EXPECT_EQ(marks.distance_source, "floor-marks");
  EXPECT_EQ(marks.lap_distances_m, (std::vector<double>{1.6, 1.5}));
  EXPECT_NEAR(marks.lap_distance_m, 1.55, 1e-12);
  EXPECT_NEAR(*marks.speed_cm_s, 310.0 / 12.0, 1e-9);
  validate_lap_log_row(marks, 2, "marks");
  EXPECT_THROW(robot_trial_row(r, genes(), "m", 0, TrialProtocol{}, "", {1.6}),
               std::invalid_argument);
  EXPECT_THROW(robot_trial_row(r, genes(), "m", 0, TrialProtocol{}, "", {1.6, -1.0}),
               std::invalid_argument);
}

// ---- paced, wall-clock tests: the path a real robot takes -------------------------------

// Options for a paced trial (8 ms frames) against a wall-clock robot on this machine.
RobotTrialOptions paced_options(int port) {
  RobotTrialOptions o;
  o.host = "127.0.0.1";
  o.port = port;
  o.reply_timeout_s = 0.5;
  o.trial_time_limit_s = 20.0;
  o.protocol.laps = 1;
  return o;
}

UrbiServerOptions wall_clock() {
  UrbiServerOptions s;
  s.clock = UrbiClockMode::kWallClock;
  return s;
}

// Waits up to `limit_s` for the loopback robot's motors to be `on`; the wall time it took [s].
double wait_for_motors(const UrbiServer& server, bool on, double limit_s) {
  const auto from = std::chrono::steady_clock::now();
  const auto elapsed_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - from).count();
  };
  while (server.stats().motors_on != on && elapsed_s() < limit_s) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return elapsed_s();
}

// Paced at 8 ms against a robot on the wall clock, the trial keeps up (about 125 frames per
// second of robot time), times its lap on the robot's clock to the box that appears at 2.5 s
// of robot time, and ends with the motors off.
TEST(RobotDriverPaced, PacedTrialKeepsUpWithWallClockRobot) {
  TrackRobot robot;
  robot.box_windows = {{2.5, 1e9}};
  Running running(robot, wall_clock());
  std::atomic<bool> stop{false};
  const RobotTrialResult r = run_robot_trial(genes(), paced_options(running.server.port()), stop);
  ASSERT_EQ(r.status, TrialStatus::kOk) << r.abort_reason;
  EXPECT_NEAR(r.lap_times_s[0], 2.5 - event_time(r, "lap 1"), 0.03);
  EXPECT_NEAR(r.frame_rate_hz, 125.0, 15.0);
  EXPECT_NEAR(r.wall_frame_rate_hz, 125.0, 15.0);
  EXPECT_TRUE(r.stop_acknowledged);
  EXPECT_FALSE(running.server.stats().motors_on);
}

// Kill the driver: a driver process SIGKILLed mid-trial sends nothing more, and the watchdog
// it loaded turns the loopback robot's motors off within 1.5 s, every time.
TEST(RobotDriverPaced, KilledDriverLeavesMotorsOffWithinWatchdog) {
  TrackRobot robot;  // never sees a box: the trial is mid-lap when it is killed
  Running running(robot, wall_clock());
  for (int attempt = 0; attempt < 3; ++attempt) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      std::atomic<bool> stop{false};
      run_robot_trial(genes(), paced_options(running.server.port()), stop);
      ::_exit(0);
    }
    ASSERT_LT(wait_for_motors(running.server, true, 5.0), 5.0) << "attempt " << attempt;
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);
    EXPECT_TRUE(running.server.stats().motors_on);  // the driver had no time to stop
    EXPECT_LT(wait_for_motors(running.server, false, 3.0), 1.5) << "attempt " << attempt;
  }
  EXPECT_EQ(running.server.stats().watchdog_stops, 3);
}

// A link that stalls (every reply held 0.1 s from frame 300 on, while the robot's clock runs)
// makes each exchange a catch-up of about 13 frames: from the first stall on, no sent target
// moves more than 8.7 rad/s x 8 ms from the one before; a walk without a stall is never held
// back.
TEST(RobotDriverPaced, CatchUpAfterStallIsSpeedLimited) {
  TrackRobot robot;
  robot.box_windows = {{3.5, 1e9}};
  UrbiServerOptions s = wall_clock();
  s.faults.reply_delay_s = 0.1;
  s.faults.delay_after_frames = 300;
  Running running(robot, s);
  std::atomic<bool> stop{false};
  const RobotTrialResult r = run_robot_trial(genes(), paced_options(running.server.port()), stop);
  ASSERT_EQ(r.status, TrialStatus::kOk) << r.abort_reason;
  EXPECT_GT(r.speed_limited_frames, 0);
  const double step_rad = 8.7 * 0.008;
  const auto& frames = r.telemetry.frames;
  std::size_t jump = 0;  // the first reply held by the fault: the clock jumped 0.1 s
  for (std::size_t k = 1; k < frames.size() && jump == 0; ++k) {
    if (frames[k].time_s - frames[k - 1].time_s > 0.05) jump = k;
  }
  ASSERT_GT(jump, 0u);
  // the driver sees the jump in reply `jump` and limits every frame it sends after it
  for (std::size_t k = jump + 1; k < frames.size(); ++k) {
    for (int j = 0; j < wear::kServoCount; ++j) {
      ASSERT_LE(std::abs(frames[k].target_rad[j] - frames[k - 1].target_rad[j]), step_rad + 1e-9)
          << "frame " << k << " joint " << j;
    }
  }
  // a lock-step walk (one frame per exchange) is never held back
  TrackRobot steady;
  steady.box_windows = {{4.0, 1e9}};
  Running steady_running(steady, {});
  RobotTrialOptions o = loopback_options(steady_running.server.port());
  o.protocol.laps = 1;
  const RobotTrialResult u = run_robot_trial(genes(), o, stop);
  ASSERT_EQ(u.status, TrialStatus::kOk) << u.abort_reason;
  EXPECT_EQ(u.speed_limited_frames, 0);
}

// Faults in paced mode: a dropped connection, replies held past the timeout, and garbage each
// end the trial as aborted with the motors off (the driver's stop, or the watchdog).
TEST(RobotDriverPaced, EveryFaultEndsWithMotorsOff) {
  std::vector<UrbiFaults> faults(3);
  faults[0].drop_after_frames = 150;
  faults[1].reply_delay_s = 0.8;
  faults[1].delay_after_frames = 150;
  faults[2].garbage_after_frames = 150;
  for (std::size_t k = 0; k < faults.size(); ++k) {
    TrackRobot robot;
    UrbiServerOptions s = wall_clock();
    s.faults = faults[k];
    Running running(robot, s);
    std::atomic<bool> stop{false};
    const RobotTrialResult r = run_robot_trial(genes(), paced_options(running.server.port()), stop);
    EXPECT_EQ(r.status, TrialStatus::kAborted) << "fault " << k;
    EXPECT_LT(wait_for_motors(running.server, false, 3.0), 1.5) << "fault " << k;
  }
}

// A trial's row and telemetry go through the lap-log writer and read back as they were.
TEST(RobotDriver, TrialRowAndTelemetryRoundTripThroughLapLog) {
  TrackRobot robot;
  robot.box_windows = {{4.0, 4.5}, {14.0, 1e9}};
  std::atomic<bool> stop{false};
  RobotTrialResult ok;
  RobotTrialResult aborted;
  {
    Running running(robot, {});
    ok = run_robot_trial(genes(), loopback_options(running.server.port()), stop);
    RobotTrialOptions short_lap = loopback_options(running.server.port());
    short_lap.protocol.lap_time_limit_s = 1.0;
    robot.box_windows.clear();
    aborted = run_robot_trial(genes(), short_lap, stop);
  }
  ASSERT_EQ(ok.status, TrialStatus::kOk) << ok.abort_reason;
  ASSERT_EQ(aborted.status, TrialStatus::kAborted);

  const std::filesystem::path dir = std::filesystem::path(WEARLAB_TEST_TMP) / "robot_driver";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "telemetry");
  write_telemetry(dir / "telemetry" / "t1.csv", ok.telemetry);
  {
    LapLogAppender log(dir / "laps.csv", 2);
    log.append(robot_trial_row(ok, genes(), "t1", 2, TrialProtocol{}, "telemetry/t1.csv"));
    log.append(robot_trial_row(aborted, genes(), "t2", 2, TrialProtocol{}, ""));
  }
  const LapLog log = read_lap_log(dir / "laps.csv");
  ASSERT_EQ(log.rows.size(), 2u);
  const LapLogRow& row = log.find("t1");
  EXPECT_EQ(row.status, TrialStatus::kOk);
  EXPECT_EQ(row.laps, 2);
  ASSERT_EQ(row.lap_times_s.size(), 2u);
  EXPECT_NEAR(row.lap_times_s[0], ok.lap_times_s[0], 1e-6);
  EXPECT_NEAR(*row.speed_cm_s, *ok.speed_cm_s, 1e-6);
  EXPECT_DOUBLE_EQ(row.genes[8], genes().value(8));
  ASSERT_TRUE(row.protocol);
  EXPECT_EQ(*row.protocol, (LoggedProtocol{2.2, 0.2, 0.2, 1.0, 0.0, true}));  // TrialProtocol's
  const LapLogRow& bad = log.find("t2");
  EXPECT_EQ(bad.status, TrialStatus::kAborted);
  EXPECT_EQ(bad.abort_reason, "lap 1: no box within 1 s");
  EXPECT_EQ(bad.laps, 0);
  const Telemetry t = read_telemetry(log.telemetry_path(row));
  EXPECT_EQ(t.frames.size(), ok.telemetry.frames.size());
  EXPECT_NEAR(t.frames.back().ir_chest_m, ok.telemetry.frames.back().ir_chest_m, 1e-9);
}

// The simulator as the loopback robot.
class SimulationBackend final : public UrbiRobotBackend {
 public:
  explicit SimulationBackend(LiveSimulation& simulation) : simulation_(simulation) { record(); }
  void set_joint_target(int joint, double target_rad) override {
    simulation_.set_joint_target(joint, target_rad);
  }
  void set_motors(bool on) override { simulation_.set_motors(on); }
  void advance(double dt_s) override {
    simulation_.advance(dt_s);
    record();
  }
  SensorReadings sensors() const override { return simulation_.sensors(); }

  // the body origin's ground-truth position (x, y) at robot time `time_s` [m]
  Eigen::Vector2d position_at(double time_s) const {
    const long frame = std::lround(time_s / kFrameS);
    EXPECT_GE(frame, 0);
    EXPECT_LT(frame, static_cast<long>(positions_.size()));
    return positions_.at(static_cast<std::size_t>(frame));
  }

 private:
  void record() { positions_.push_back(simulation_.body_pose().translation().head<2>()); }
  LiveSimulation& simulation_;
  std::vector<Eigen::Vector2d> positions_;  // one per 8 ms frame, from time 0
};

// End to end on the simulated ERS-7: a lap at 125 Hz, logged with its telemetry. (One lap: the
// dead-reckoned turn on the spot between laps does not yet bring the geared robot back onto
// the course, so a second lap over URBI needs a closed-loop turn.)
TEST(RobotDriver, WalksTrialOnSimulatedRobotAndLogsIt) {
  const std::filesystem::path robot_dir =
      std::filesystem::path(WEARLAB_DATA_DIR) / "robots" / "aibo_ers7";
  const SimulatedRobotModel model(robot_dir / "aibo_ers7.urdf", robot_dir / "servos.toml");
  LiveSimulation simulation(model, Course{}, TrialConditions{});
  SimulationBackend backend(simulation);
  Running running(backend, {});
  std::atomic<bool> stop{false};
  RobotTrialOptions o = loopback_options(running.server.port());
  o.protocol.laps = 1;
  const RobotTrialResult r = run_robot_trial(genes(), o, stop);

  ASSERT_EQ(r.status, TrialStatus::kOk) << r.abort_reason;
  ASSERT_EQ(r.lap_times_s.size(), 1u);
  EXPECT_NEAR(r.frame_rate_hz, 125.0, 1e-9);
  // the lap walks at a plausible trot speed: 1.641 m in 3-10 s
  EXPECT_GT(r.lap_times_s[0], 3.0);
  EXPECT_LT(r.lap_times_s[0], 10.0);
  EXPECT_TRUE(r.stop_acknowledged);

  const std::filesystem::path dir = std::filesystem::path(WEARLAB_TEST_TMP) / "robot_driver_sim";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write_telemetry(dir / "sim1.csv", r.telemetry);
  {
    LapLogAppender log(dir / "laps.csv", 1);
    log.append(robot_trial_row(r, genes(), "sim1", 0, TrialProtocol{}, "sim1.csv"));
  }
  const LapLog log = read_lap_log(dir / "laps.csv");
  ASSERT_EQ(log.rows.size(), 1u);
  EXPECT_EQ(log.rows[0].status, TrialStatus::kOk);
  EXPECT_NEAR(*log.rows[0].speed_cm_s, *r.speed_cm_s, 1e-9 * *r.speed_cm_s);
  EXPECT_EQ(read_telemetry(log.telemetry_path(log.rows[0])).frames.size(),
            r.telemetry.frames.size());
}

// The default loopback trial (vision on, closed-loop turn) completes both laps, and each lap's
// logged distance is what the simulated robot's body origin really walked, from its position
// at the lap's first frame to its position at the first confirming box reading, within 7 mm
// once lap 2 is given back what the turn on the spot moved the body along the course (5 mm
// here), which no chest reading can see.
TEST(RobotDriver, LoopbackLapDistancesMatchCourseGeometry) {
  const std::filesystem::path robot_dir =
      std::filesystem::path(WEARLAB_DATA_DIR) / "robots" / "aibo_ers7";
  const SimulatedRobotModel model(robot_dir / "aibo_ers7.urdf", robot_dir / "servos.toml");
  LiveSimulation simulation(model, Course{}, TrialConditions{});
  SimulationBackend backend(simulation);
  Running running(backend, {});
  RobotTrialOptions o = loopback_options(running.server.port());
  std::atomic<bool> stop{false};
  const RobotTrialResult r = run_robot_trial(genes(), o, stop);
  ASSERT_EQ(r.status, TrialStatus::kOk) << r.abort_reason;
  ASSERT_EQ(r.lap_distances_m.size(), 2u);
  // lap 1: 2.2 - 0.2 - (0.25 + 0.109136), by hand; lap 2 adds what the robot coasted past
  // the stop reading, 0.25 less the chest reading standing before the turn
  EXPECT_NEAR(r.lap_distances_m[0], 1.640864, 1e-12);
  ASSERT_EQ(r.standing_chest_m.size(), 1u);
  EXPECT_NEAR(r.lap_distances_m[1], 1.481728 + 0.25 - r.standing_chest_m[0], 1e-12);
  for (int lap = 1; lap <= 2; ++lap) {
    const double from_s = event_time(r, "lap " + std::to_string(lap));
    const double to_s = event_time(r, "box", lap);
    const Eigen::Vector2d from_m = backend.position_at(from_s);
    const Eigen::Vector2d to_m = backend.position_at(to_s);
    const double walked_m = (to_m - from_m).norm();
    double drift_m = 0.0;  // the body's travel from the turn's start to the lap's, along the lap
    if (lap == 2) {
      const Eigen::Vector2d before_turn_m = backend.position_at(event_time(r, "turn"));
      drift_m = (before_turn_m - from_m).dot((to_m - from_m).normalized());
      EXPECT_LT(std::abs(drift_m), 0.01);
    }
    EXPECT_NEAR(walked_m - drift_m, r.lap_distances_m[lap - 1], 0.007) << "lap " << lap;
  }
}

// One protocol object, two robots: the simulated trial's robot and the loopback robot over
// URBI walk the same steps and stop by the same chest-IR rule, so both log the course's lap
// distance, and their lap times differ only by their servo loops (interpolated targets in the
// simulated trial, step targets over URBI).
TEST(RobotDriver, SameProtocolDrivesSimulatedTrialAndLoopbackRobot) {
  const std::filesystem::path robot_dir =
      std::filesystem::path(WEARLAB_DATA_DIR) / "robots" / "aibo_ers7";
  const SimulatedRobotModel model(robot_dir / "aibo_ers7.urdf", robot_dir / "servos.toml");
  TrialProtocol protocol;
  protocol.laps = 1;

  const WalkEngine engine(genes(), protocol.walk);
  wear::ServoBank bank(model.servo_table());
  SimulatedTrialRobot simulated(model, engine, TrialConditions{}, protocol.course, bank,
                                WearFeedback::kOn);
  const ProtocolResult direct = run_protocol(protocol, genes(), simulated);

  LiveSimulation simulation(model, protocol.course, TrialConditions{});
  SimulationBackend backend(simulation);
  Running running(backend, {});
  RobotTrialOptions o = loopback_options(running.server.port());
  o.protocol = protocol;
  UrbiTrialRobot loopback(o);
  const ProtocolResult over_urbi = run_protocol(protocol, genes(), loopback);
  loopback.stop(false);

  for (const ProtocolResult* r : {&direct, &over_urbi}) {
    ASSERT_EQ(r->end, TrialEndReason::kCompleted) << r->reason;
    ASSERT_EQ(r->lap_distances_m.size(), 1u);
    EXPECT_DOUBLE_EQ(r->lap_distances_m[0], lap_distance_m(protocol.course, 1));
    std::vector<std::string> steps;
    for (const auto& e : r->events) steps.push_back(e.what);
    EXPECT_EQ(steps, (std::vector<std::string>{"stand", "lap 1", "box", "settle", "done"}));
  }
  EXPECT_NEAR(over_urbi.lap_times_s[0] / direct.lap_times_s[0], 1.0, 0.15);
  EXPECT_TRUE(loopback.take_result().stop_acknowledged);
}

}  // namespace
}  // namespace wearlab::aibo
