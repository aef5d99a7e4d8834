#pragma once
/// The loopback robot: a TCP server that speaks the URBI subset of aibo/urbi_protocol.h, so
/// that the real-robot driver can be run end to end without a robot (`wearlab aibo
/// serve-sim`). Behind it is a robot driven frame by frame (UrbiRobotBackend), normally the
/// simulator: LiveSimulation, whose interface UrbiRobotBackend mirrors.
///
/// Clock. In lock-step mode (the default, for tests and for trials faster than real time) the
/// robot's time stands still between commands: every statement that assigns joint targets is
/// one 8 ms joint frame, applied and simulated before the next statement runs, so a reply that
/// follows it in the same line reports the state after that frame. In wall-clock mode the
/// robot is advanced in whole frames to keep up with the wall clock, as a real ERS-7 runs, and
/// targets take effect at the next frame. Reply timestamps are the robot's time in ms.
///
/// Faults (for testing the driver's safety) act on the transport only; the robot behind it is
/// unchanged: drop a connection after N frames, hold replies for X s (after N frames), or
/// answer with garbage after N frames.
///
/// Watchdog. The loopback robot runs the driver's watchdog script as URBI would: a heartbeat
/// statement `name = time()` stores the robot's clock, and `tag: at (time() - name > ms)
/// motors off` turns the motors off each time the heartbeat becomes older than ms (checked at
/// least every 20 ms, on the wall clock: a real robot's clock runs whether or not commands
/// arrive, in lock-step mode too); `stop tag` ends it. Heartbeats and watchdogs belong to the
/// robot, not to a connection, so a watchdog outlives the driver that loaded it.
///
/// It binds 127.0.0.1 unless another address is given, serves any number of connections (all
/// driving the same robot), and never blocks: every wait is a poll() bounded by 20 ms, after
/// which the caller's stop flag is checked.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "aibo/protocol/trial_robot.h"
#include "aibo/urbi/urbi_protocol.h"

namespace wearlab::aibo {

/// A robot the loopback server can drive: joint targets and motor power in, sensors out.
class UrbiRobotBackend {
 public:
  virtual ~UrbiRobotBackend() = default;
  /// Sets the target of leg joint `joint` (URBI order 0..11) [rad].
  virtual void set_joint_target(int joint, double target_rad) = 0;
  /// Powers the leg motors on or off.
  virtual void set_motors(bool on) = 0;
  /// Advances the robot by `dt_s` [s].
  virtual void advance(double dt_s) = 0;
  /// The sensors now.
  virtual SensorReadings sensors() const = 0;
};

/// How the robot's clock runs.
enum class UrbiClockMode {
  kLockStep,   ///< one joint frame per received joint-assignment statement
  kWallClock,  ///< whole frames to keep up with the wall clock
};

/// Transport faults, per connection.
struct UrbiFaults {
  long drop_after_frames = -1;     ///< close a connection when it sends a frame after this many
                                   ///< (< 0: never)
  double reply_delay_s = 0.0;      ///< hold replies this long before sending them [s]
  long delay_after_frames = 0;     ///< the delay holds the replies to lines that arrive after
                                   ///< this many frames
  long garbage_after_frames = -1;  ///< after this many frames, answer every line with a garbage
                                   ///< line instead of its replies (< 0: never)
};

/// Settings of the loopback robot.
struct UrbiServerOptions {
  std::string bind_address = "127.0.0.1";  ///< numeric IPv4/IPv6 address to listen on
  int port = 0;                            ///< TCP port; 0 picks a free one (see port())
  UrbiClockMode clock = UrbiClockMode::kLockStep;
  double frame_s = 0.008;             ///< the ERS-7 joint frame (aibo-ers7.md §2) [s]
  std::string pwm_attribute = "PWM";  ///< attribute that reads a joint's PWM duty
  double battery_level = 0.9;         ///< what `battery.val` reads, the charge in [0, 1]
  UrbiFaults faults;
  /// Called (on the serving thread) at every change of motor power, with what happened and
  /// why: "motors on (command)", "motors off (command)" or "motors off (watchdog)".
  std::function<void(const std::string&)> on_motor_event;
};

/// What the server has seen so far.
struct UrbiServerStats {
  long connections = 0;          ///< connections accepted
  long lines = 0;                ///< command lines received
  long frames = 0;               ///< joint frames applied
  long error_replies = 0;        ///< `!!!` replies sent
  long motors_on_commands = 0;   ///< `motors on` statements executed
  long motors_off_commands = 0;  ///< `motors off` statements executed
  long watchdog_stops = 0;       ///< times a watchdog turned the motors off
  bool motors_on = false;        ///< motor power now
  long dropped = 0;              ///< connections closed by the drop fault
  long garbage_lines = 0;        ///< garbage lines sent by the garbage fault
  double robot_time_s = 0.0;     ///< the robot's clock [s]
};

/// The loopback robot's server. Binds and listens when built; serve() runs it.
class UrbiServer {
 public:
  /// Listens on `options.bind_address`:`options.port`. Throws std::invalid_argument for an
  /// address that is not numeric, a port outside 0..65535, a non-positive frame or negative
  /// delay; std::runtime_error when the socket cannot be bound.
  UrbiServer(UrbiRobotBackend& robot, const UrbiServerOptions& options);
  /// Stops listening.
  ~UrbiServer();
  UrbiServer(const UrbiServer&) = delete;
  UrbiServer& operator=(const UrbiServer&) = delete;

  /// The port it listens on.
  int port() const { return port_; }

  /// Serves until `stop` becomes true (checked at least every 20 ms), then closes every
  /// connection. May be called once.
  void serve(const std::atomic<bool>& stop);

  /// A copy of the statistics (safe to call from another thread while serve() runs).
  UrbiServerStats stats() const;

 private:
  using Clock = std::chrono::steady_clock;
  struct Connection;
  using Connections = std::vector<std::unique_ptr<Connection>>;

  // the stages of one pass of serve()
  void advance_wall_clock(Clock::time_point start, Clock::duration frame);
  Clock::time_point release_due_replies(Connections& connections, Clock::time_point start,
                                        Clock::duration frame);
  void accept_connections(Connections& connections);
  void receive_lines(Connection& c);
  static void send_output(Connection& c);

  // one received line: its statements run in order, their replies queued
  void handle_line(Connection& c, const std::string& line);
  void run_statement(Connection& c, const UrbiStatement& st, std::string& replies);
  void assign_joints(Connection& c, const UrbiStatement& st, const std::string& tag,
                     std::string& replies);
  std::string evaluate_read(const UrbiStatement& st, std::string* error) const;
  void queue_reply(Connection& c, const std::string& text, long frames_before);
  void set_motors(bool on, const char* reason);
  void run_watchdogs();
  std::int64_t timestamp_ms() const;

  UrbiRobotBackend& robot_;
  UrbiServerOptions options_;
  int listen_fd_ = -1;
  int port_ = 0;
  long robot_frames_ = 0;  // frames the robot has been advanced by
  struct Watchdog {
    std::string tag;
    std::string heartbeat;
    double timeout_ms = 0.0;
    bool fired = false;  // its condition held at the last check (it acts on turning true)
  };
  std::map<std::string, std::chrono::steady_clock::time_point> heartbeats_;
  std::vector<Watchdog> watchdogs_;
  mutable std::mutex stats_mutex_;
  UrbiServerStats stats_;
};

}  // namespace wearlab::aibo
