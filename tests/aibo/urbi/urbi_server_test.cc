#include "aibo/urbi/urbi_server.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <numbers>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "aibo/urbi/urbi_client.h"

namespace wearlab::aibo {
namespace {

// A robot that records what it is told and reports fixed sensor values.
class RecordingRobot final : public UrbiRobotBackend {
 public:
  void set_joint_target(int joint, double target_rad) override { targets[joint] = target_rad; }
  void set_motors(bool on) override { motors.push_back(on); }
  void advance(double dt_s) override {
    advanced_s += dt_s;
    ++advances;
  }
  SensorReadings sensors() const override { return readings; }

  wear::PerServo<double> targets{};
  std::vector<bool> motors;
  double advanced_s = 0.0;
  long advances = 0;
  SensorReadings readings;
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

// Connects and swallows the greeting.
UrbiClient connect_to(const Running& running) {
  UrbiClient client;
  EXPECT_TRUE(client.connect("127.0.0.1", running.server.port(), 2.0).ok());
  std::string greeting;
  EXPECT_TRUE(client.read_line(greeting, 2.0).ok());
  EXPECT_EQ(parse_urbi_reply(greeting).value().kind, UrbiReplyKind::kSystem) << greeting;
  return client;
}

// Sends `line` and waits for the reply tagged `tag`.
LinkResult ask(UrbiClient& client, const std::string& line, const std::string& tag,
               UrbiReply& reply, double timeout_s = 2.0) {
  LinkResult r = client.send(line + "\n", 2.0);
  if (!r.ok()) return r;
  return client.await_reply(tag, reply, timeout_s);
}

// In lock-step, each joint frame is applied and simulated for exactly one 8 ms frame.
TEST(UrbiServer, LockStepAppliesOneFramePerAssignment) {
  RecordingRobot robot;
  {
    Running running(robot, {});
    UrbiClient client = connect_to(running);
    wear::PerServo<double> targets{};
    targets[4] = std::numbers::pi / 3.0;
    UrbiReply reply;
    for (int k = 1; k <= 3; ++k) {
      const std::string tag = "t" + std::to_string(k);
      ASSERT_TRUE(
          ask(client,
              format_urbi_joint_targets(targets) + " " + format_urbi_read(tag, {{"accelZ", "val"}}),
              tag, reply)
              .ok());
      EXPECT_EQ(reply.timestamp_ms, 8 * k);
    }
    EXPECT_EQ(running.server.stats().frames, 3);
  }
  EXPECT_EQ(robot.advances, 3);
  EXPECT_DOUBLE_EQ(robot.advanced_s, 3 * 0.008);
  EXPECT_NEAR(robot.targets[4], std::numbers::pi / 3.0, 1e-8);
}

// Reads report each device in URBI's units: degrees, duty, m/s², 0/1, centimetres.
TEST(UrbiServer, ReadsSensorsInUrbiUnits) {
  RecordingRobot robot;
  robot.readings.joint_rad[2] = std::numbers::pi / 4.0;
  robot.readings.pwm_duty[2] = -0.25;
  robot.readings.accel_m_s2 = {0.5, -1.0, 9.81};
  robot.readings.paw_switch = {true, false, true, false};
  robot.readings.ir_chest_m = 0.42;
  robot.readings.ir_head_near_m = 0.3;
  robot.readings.ir_head_far_m = 1.2;
  Running running(robot, {});
  UrbiClient client = connect_to(running);
  UrbiReply reply;
  ASSERT_TRUE(ask(client,
                  format_urbi_read("r", {{"legLF3", "val"},
                                         {"legLF3", "PWM"},
                                         {"accelZ", "val"},
                                         {"pawLH", "val"},
                                         {"pawRF", "val"},
                                         {"distanceChest", "val"},
                                         {"distanceNear", "val"},
                                         {"distance", "val"}}),
                  "r", reply)
                  .ok());
  const auto values = parse_urbi_number_list(reply.text).value();
  const std::vector<double> expected = {45.0, -0.25, 9.81, 1.0, 0.0, 42.0, 30.0, 120.0};
  ASSERT_EQ(values.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_NEAR(values[k], expected[k], 1e-6);
  ASSERT_TRUE(ask(client, "one: distanceChest.val;", "one", reply).ok());
  EXPECT_EQ(reply.text, "42.000000");
}

// Motor power commands reach the robot in order.
TEST(UrbiServer, MotorCommandsReachRobot) {
  RecordingRobot robot;
  {
    Running running(robot, {});
    UrbiClient client = connect_to(running);
    UrbiReply reply;
    ASSERT_TRUE(ask(client, "motors on; motors off; stopall; ack: accelX.val;", "ack", reply).ok());
    EXPECT_EQ(running.server.stats().motors_off_commands, 1);
    EXPECT_FALSE(running.server.stats().motors_on);
  }
  EXPECT_EQ(robot.motors, (std::vector<bool>{true, false}));
}

// An unknown device and a line that is not URBI are answered with error messages.
TEST(UrbiServer, BadCommandsGetErrorReplies) {
  RecordingRobot robot;
  Running running(robot, {});
  UrbiClient client = connect_to(running);
  UrbiReply reply;
  LinkResult r = ask(client, "e1: legXX9.val;", "e1", reply);
  EXPECT_EQ(r.status, LinkStatus::kRobotError);
  EXPECT_EQ(reply.tag, "e1");
  EXPECT_NE(reply.text.find("legXX9.val"), std::string::npos) << reply.text;
  // errors on untagged statements come tagged notag
  r = ask(client, "neck.val = 3;", "notag", reply);
  EXPECT_EQ(r.status, LinkStatus::kRobotError);
  EXPECT_NE(reply.text.find("neck.val"), std::string::npos) << reply.text;
  r = ask(client, "this is not urbi", "notag", reply);
  EXPECT_EQ(r.status, LinkStatus::kRobotError);
  EXPECT_NE(reply.text.find("URBI command \"this is not urbi\""), std::string::npos) << reply.text;
  EXPECT_EQ(running.server.stats().error_replies, 3);
  EXPECT_EQ(running.server.stats().frames, 0);
}

// The watchdog script: while heartbeats arrive the motors stay on; 0.2 s after the last one the
// loopback robot turns them off by itself and says why; `stop` ends a watchdog.
TEST(UrbiServer, WatchdogTurnsMotorsOffWhenHeartbeatStops) {
  RecordingRobot robot;
  UrbiServerOptions options;
  std::mutex events_mutex;
  std::vector<std::string> events;
  options.on_motor_event = [&](const std::string& e) {
    std::lock_guard<std::mutex> lock(events_mutex);
    events.push_back(e);
  };
  Running running(robot, options);
  UrbiClient client = connect_to(running);
  UrbiReply reply;
  ASSERT_TRUE(ask(client,
                  "b = time(); dog: at (time() - b > 200) motors off; motors on; "
                  "r: accelZ.val;",
                  "r", reply)
                  .ok());
  for (int k = 0; k < 8; ++k) {  // 0.4 s of heartbeats every 50 ms
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ASSERT_TRUE(ask(client, "b = time(); r: accelZ.val;", "r", reply).ok());
  }
  EXPECT_TRUE(running.server.stats().motors_on);
  const auto silent = std::chrono::steady_clock::now();
  while (running.server.stats().motors_on &&
         std::chrono::steady_clock::now() - silent < std::chrono::seconds(2)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const double off_after_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - silent).count();
  EXPECT_FALSE(running.server.stats().motors_on);
  EXPECT_GT(off_after_s, 0.15);
  EXPECT_LT(off_after_s, 0.3);
  EXPECT_EQ(running.server.stats().watchdog_stops, 1);
  {
    std::lock_guard<std::mutex> lock(events_mutex);
    EXPECT_EQ(events, (std::vector<std::string>{"motors on (command)", "motors off (watchdog)"}));
  }
  // stopped, the watchdog leaves powered motors alone
  ASSERT_TRUE(ask(client, "stop dog; motors on; r: accelZ.val;", "r", reply).ok());
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  EXPECT_TRUE(running.server.stats().motors_on);
}

// The drop fault closes a connection at the frame after the limit; a new connection works.
TEST(UrbiServer, DropFaultClosesConnectionAfterFrames) {
  RecordingRobot robot;
  UrbiServerOptions options;
  options.faults.drop_after_frames = 2;
  {
    Running running(robot, options);
    UrbiClient client = connect_to(running);
    const std::string frame = format_urbi_joint_targets({});
    UrbiReply reply;
    EXPECT_TRUE(ask(client, frame + " a: accelX.val;", "a", reply).ok());
    EXPECT_TRUE(ask(client, frame + " b: accelX.val;", "b", reply).ok());
    EXPECT_EQ(ask(client, frame + " c: accelX.val;", "c", reply).status, LinkStatus::kClosed);
    UrbiClient again = connect_to(running);
    EXPECT_TRUE(ask(again, "motors off; d: accelX.val;", "d", reply).ok());
    EXPECT_EQ(running.server.stats().dropped, 1);
    EXPECT_EQ(running.server.stats().connections, 2);
  }
  EXPECT_EQ(robot.advances, 2);
  EXPECT_EQ(robot.motors, (std::vector<bool>{false}));
}

// Past its frame count the delay fault holds replies: a short wait times out, a long one gets it.
TEST(UrbiServer, DelayFaultHoldsRepliesAfterFrames) {
  RecordingRobot robot;
  UrbiServerOptions options;
  options.faults.reply_delay_s = 0.2;
  options.faults.delay_after_frames = 1;
  Running running(robot, options);
  UrbiClient client = connect_to(running);
  const std::string frame = format_urbi_joint_targets({});
  UrbiReply reply;
  EXPECT_TRUE(ask(client, frame + " a: accelX.val;", "a", reply, 0.1).ok());
  EXPECT_EQ(ask(client, frame + " b: accelX.val;", "b", reply, 0.02).status, LinkStatus::kTimeout);
  EXPECT_TRUE(client.await_reply("b", reply, 2.0).ok());
  EXPECT_EQ(reply.timestamp_ms, 16);
}

// The garbage fault answers with a line that is not URBI once the frame count is reached.
TEST(UrbiServer, GarbageFaultSendsMalformedLines) {
  RecordingRobot robot;
  UrbiServerOptions options;
  options.faults.garbage_after_frames = 1;
  Running running(robot, options);
  UrbiClient client = connect_to(running);
  const std::string frame = format_urbi_joint_targets({});
  UrbiReply reply;
  EXPECT_TRUE(ask(client, frame + " a: accelX.val;", "a", reply).ok());
  const LinkResult r = ask(client, frame + " b: accelX.val;", "b", reply);
  EXPECT_EQ(r.status, LinkStatus::kMalformed);
  EXPECT_NE(r.message.find("line noise"), std::string::npos) << r.message;
  EXPECT_EQ(running.server.stats().garbage_lines, 1);
}

// In wall-clock mode the robot's time runs on without any frame being sent.
TEST(UrbiServer, WallClockAdvancesWithoutFrames) {
  RecordingRobot robot;
  UrbiServerOptions options;
  options.clock = UrbiClockMode::kWallClock;
  Running running(robot, options);
  UrbiClient client = connect_to(running);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  UrbiReply reply;
  ASSERT_TRUE(ask(client, "a: accelX.val;", "a", reply).ok());
  EXPECT_GT(reply.timestamp_ms, 0);
  EXPECT_EQ(reply.timestamp_ms % 8, 0);
  EXPECT_EQ(running.server.stats().frames, 0);
}

// Only numeric bind addresses are accepted; the default listens on the loopback address.
TEST(UrbiServer, BindsLoopbackByDefaultAndRefusesNames) {
  RecordingRobot robot;
  UrbiServerOptions options;
  options.bind_address = "localhost";
  EXPECT_THROW(UrbiServer(robot, options), std::invalid_argument);
  options.bind_address = "127.0.0.1";
  options.port = 70000;
  EXPECT_THROW(UrbiServer(robot, options), std::invalid_argument);
  EXPECT_EQ(UrbiServerOptions{}.bind_address, "127.0.0.1");
  UrbiServer server(robot, {});
  EXPECT_GT(server.port(), 0);
}

}  // namespace
}  // namespace wearlab::aibo
