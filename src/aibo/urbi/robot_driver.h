#pragma once
/// One trial of the thesis's protocol on an ERS-7 over URBI (thesis §3.3.1; aibo-ers7.md §4.1):
/// the one trial protocol (protocol/trial_protocol.h) on a UrbiTrialRobot. The robot streams
/// joint targets and reads joint angles, PWM duties, accelerometers, paw switches and IR
/// distances once per frame; the protocol stands, walks each lap until the chest IR reads the
/// box, turns on the spot and walks the next.
///
/// Timing is the robot's: every reply carries the robot's clock, lap times are differences of
/// those timestamps, and the protocol steps the walk engine to keep up with it (several 8 ms
/// frames per exchange when the link is slower than the frame; only the newest is sent). The
/// loopback robot in lock-step mode advances one frame per exchange, so a trial there is exact
/// and fast; a real robot runs on its own clock and the driver paces its frames at 8 ms.
///
/// Safe by construction: a lost connection, a reply timeout, a malformed or error reply, an
/// implausible reading, a lap or turn over its time limit, or the caller's stop flag (set by a
/// Ctrl-C handler) ends the trial as aborted with the reason and the data so far, and the
/// driver then sends `motors off` (reconnecting once if the connection was lost). A fall ends
/// it as fell, also with `motors off`. Every wait is bounded: connect, send and each reply
/// have a timeout, and the whole trial has a wall-clock limit.
///
/// Example:
///   RobotTrialOptions options;
///   options.host = "192.168.0.125";
///   std::atomic<bool> stop{false};   // set from a SIGINT handler
///   RobotTrialResult r = run_robot_trial(gait_preset("thesis-gen002"), options, stop);

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aibo/protocol/trial_protocol.h"
#include "aibo/protocol/trial_robot.h"
#include "aibo/urbi/urbi_protocol.h"
#include "aibo/validation/lap_log.h"
#include "aibo/walk/gait_genes.h"
#include "aibo/walk/walk_engine.h"

namespace wearlab::aibo {

/// The URBI variable the driver's heartbeat sets every frame.
inline constexpr const char* kUrbiHeartbeat = "wearlabBeat";
/// The tag of the watchdog the driver loads on the robot.
inline constexpr const char* kUrbiWatchdogTag = "wearlabDog";

/// The link settings of a trial on a robot, and its protocol.
struct RobotTrialOptions {
  std::string host = "127.0.0.1";      ///< the robot's numeric IP address
  int port = kUrbiPort;                ///< URBI port
  double connect_timeout_s = 3.0;      ///< [s]
  double reply_timeout_s = 0.5;        ///< every send and every reply [s]
  double pace_s = kJointFrameS;        ///< least wall time between two frames; 0 = send as soon
                                       ///< as the reply is in (lock-step robots) [s]
  double trial_time_limit_s = 300.0;   ///< wall-clock bound on the whole trial [s]
  bool motors_off_at_end = true;       ///< send `motors off` after a completed trial
  bool read_pwm = false;               ///< read each joint's PWM duty (the attribute is not in
                                       ///< the ERS-7's URBI device list; 0 duties when off)
  std::string pwm_attribute = "PWM";   ///< URBI attribute read for the PWM duty (UNCONFIRMED name,
                                       ///< docs/real-robot.md)
  double max_joint_speed_rad_s = 8.7;  ///< after a stall (the robot's clock jumped by more than a
                                       ///< frame), sent targets move at most this fast until they
                                       ///< have caught up with the walk: a glide, not a jump
                                       ///< (rUNSWift's leg cap, 500°/s, ers7-actuator.md) [rad/s]
  std::string battery_device = "battery";  ///< URBI device whose .val is the charge left in
                                           ///< [0, 1] (UNCONFIRMED name; empty: not read)
  double min_battery = 0.2;                ///< a charge below this at connect ends the trial before
                                           ///< the motors are powered [-]
  double watchdog_s = 1.0;  ///< the watchdog loaded on the robot at connect turns the
                            ///< motors off when no frame arrived for this long
                            ///< (0: none) [s]
  TrialProtocol protocol;   ///< the trial, as the simulated robot walks it; with
                            ///< `protocol.vision` the driver reads the colour recognition's
                            ///< bearing of the box (kUrbiVisionObject): laps steer toward the
                            ///< box and the turn ends with it centred (closed loop)
};

/// A step of the protocol, on the robot's clock.
using RobotTrialEvent = ProtocolEvent;

/// Everything a trial on a robot reports.
struct RobotTrialResult {
  TrialStatus status = TrialStatus::kAborted;  ///< ok, fell or aborted
  std::string abort_reason;                    ///< why it ended early (empty when ok)
  std::vector<double> lap_times_s;             ///< each completed lap, robot clock [s]
  std::vector<double> lap_distances_m;   ///< each completed lap's distance (course geometry and
                                         ///< the standing chest reading before it) [m]
  std::vector<double> standing_chest_m;  ///< chest reading standing before each turn [m]
  std::vector<std::string> lap_flags;    ///< per lap: why its timing is doubtful, or empty
  std::optional<double> speed_cm_s;      ///< Σ lap distances / Σ lap times (when ok) [cm/s]
  long frames = 0;                       ///< joint frames sent
  long exchanges = 0;                    ///< replies received
  double robot_time_s = 0.0;             ///< robot clock from the first reply to the last [s]
  double wall_time_s = 0.0;              ///< wall clock from connect to the end [s]
  double frame_rate_hz = 0.0;            ///< achieved frames per second of robot time [Hz]
  double wall_frame_rate_hz = 0.0;       ///< frames per second of wall time [Hz]
  double mean_reply_latency_s = 0.0;     ///< mean send-to-reply wall time [s]
  bool stop_sent = false;                ///< `motors off` was written to the robot
  bool stop_acknowledged = false;        ///< the robot answered the read sent after it
  long speed_limited_frames = 0;         ///< frames whose targets the joint-speed limit held back
  std::optional<double> battery_start;   ///< charge at connect [0, 1] (when read)
  std::optional<double> battery_end;     ///< charge at the stop [0, 1] (when read and answered)
  std::vector<std::string> ignored_robot_errors;  ///< `!!!` lines on tags the driver did not
                                                  ///< send (logged, not fatal; at most 64)
  long unreachable_frames = 0;                    ///< walk frames with a paw target out of reach
  std::vector<RobotTrialEvent> events;            ///< the protocol's steps, in order
  Telemetry telemetry;  ///< every reply: targets, angles, duties, accel, paws, IR
};

/// A real or loopback ERS-7 over URBI as the protocol's robot: connects at start(), sends each
/// frame's targets with a tagged read of every sensor (the first with `motors on`) and waits
/// for the reply, paced to `pace_s` of wall time; stop() sends `motors off`, reconnecting once
/// when the link was lost. The record of the link (frames, exchanges, latency, telemetry, the
/// stop) accumulates in a RobotTrialResult that take_result() hands over. With the posture
/// read at start() it loads the watchdog (kUrbiWatchdogTag), and every frame carries the
/// heartbeat (kUrbiHeartbeat): a driver that dies leaves the motors powered for at most
/// watchdog_s. `stop` is sent as `; motors off;`: the `;` ends whatever statement a broken
/// link may have left half-sent.
class UrbiTrialRobot final : public TrialRobot {
 public:
  /// Throws std::invalid_argument for link options that cannot make a trial.
  explicit UrbiTrialRobot(const RobotTrialOptions& options);
  ~UrbiTrialRobot() override;
  UrbiTrialRobot(const UrbiTrialRobot&) = delete;
  UrbiTrialRobot& operator=(const UrbiTrialRobot&) = delete;

  std::optional<SensorReadings> start(RobotFault& fault) override;
  std::optional<SensorReadings> apply_frame(const FrameCommand& command,
                                            RobotFault& fault) override;
  void stop(bool connection_lost) override;

  /// Ends the watchdog on the robot (`stop <tag>`), for a trial that leaves the motors on.
  void disarm_watchdog();

  /// The link's record so far (closes the connection).
  RobotTrialResult take_result();

 private:
  struct Link;
  std::unique_ptr<Link> link_;
};

/// Runs one trial of `genes` on the robot at `options.host`. Throws std::invalid_argument for
/// options or genes that cannot make a trial (before connecting); every failure after that is
/// reported in the result. `stop_requested` is polled once per frame.
RobotTrialResult run_robot_trial(const GaitGenes& genes, const RobotTrialOptions& options,
                                 const std::atomic<bool>& stop_requested);

/// The lap-log row of a trial walked under `protocol`: `trial_id`, `generation`, the genes, the
/// result and the protocol's settings (LoggedProtocol); `telemetry` is the telemetry file's
/// path relative to the log's folder (empty if none was written). Each completed lap's
/// distance is logged: the one the operator measured between floor marks, `floor_marks_m[k]`
/// (source floor-marks; the speed is then recomputed from them), or else the result's, from
/// the course geometry (source geometry). The row's lap distance is their mean (the course's
/// first lap when no lap was completed). Throws std::invalid_argument when floor marks are
/// given but fewer than the completed laps, or not all > 0.
LapLogRow robot_trial_row(const RobotTrialResult& result, const GaitGenes& genes,
                          const std::string& trial_id, int generation,
                          const TrialProtocol& protocol, const std::string& telemetry,
                          const std::vector<double>& floor_marks_m = {});

}  // namespace wearlab::aibo
