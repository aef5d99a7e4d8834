#pragma once
/// One trial of the thesis's protocol on an ERS-7 over URBI (thesis §3.3.1; aibo-ers7.md §4.1):
/// power the motors, blend from the measured posture to the walk's stand pose, then walk the
/// laps with wearlab's own walk engine, streaming joint targets and reading joint angles, PWM
/// duties, accelerometers, paw switches and IR distances once per frame. A lap ends when the
/// chest IR reads below 25 cm (the box at the end point); between laps the robot stops,
/// turns on the spot with the walk engine's steering and sets off again.
///
/// Timing is the robot's: every reply carries the robot's clock, lap times are differences of
/// those timestamps, and the walk engine is stepped to keep up with it (several 8 ms frames
/// per exchange when the link is slower than the frame; only the newest is sent). The loopback
/// robot in lock-step mode advances one frame per exchange, so a trial there is exact and
/// fast; a real robot runs on its own clock and the driver paces its frames at 8 ms.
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
#include <optional>
#include <string>
#include <vector>

#include "aibo/walk/gait_genes.h"
#include "aibo/validation/lap_log.h"
#include "aibo/urbi/urbi_protocol.h"
#include "aibo/walk/walk_engine.h"

namespace wearlab::aibo {

/// The protocol and link settings of a trial on a robot.
struct RobotTrialOptions {
  std::string host = "127.0.0.1";     ///< the robot's numeric IP address
  int port = kUrbiPort;               ///< URBI port
  int laps = 2;                       ///< laps to walk (thesis §3.3.1: two)
  double lap_distance_m = 1.8;        ///< walking distance of one lap (thesis §3.3.1) [m]
  double box_distance_m = 0.25;       ///< chest IR reading that marks the end point (thesis
                                      ///< §3.3.1: "25 centimetres from each box") [m]
  int box_confirm_frames = 3;         ///< consecutive readings below box_distance_m needed
  double min_lap_s = 1.0;             ///< IR readings in a lap's first seconds are ignored [s]
  double stand_blend_s = 1.0;         ///< blend from the measured posture to the stand pose [s]
  double stand_s = 1.5;               ///< whole stand phase before the first lap (>= blend) [s]
  double stop_blend_s = 0.3;          ///< blend from walking to the stand pose at a lap's end [s]
  double settle_s = 0.3;              ///< standing still after that blend [s]
  double turn_rad_per_cycle = 0.35;   ///< steering while turning on the spot, + = left
                                      ///< [rad per trot cycle]
  double turn_angle_rad = 3.14159265358979323846;  ///< heading change between laps [rad]
  double turn_efficiency = 1.0;       ///< achieved / commanded yaw of the robot's turn (calibrate
                                      ///< on the carpet) [-]
  double steering_trim_rad_per_cycle = 0.0;  ///< steering while walking a lap, to cancel a
                                             ///< robot's drift [rad per trot cycle]
  double lap_time_limit_s = 30.0;     ///< a lap without the box for this long aborts [s]
  double turn_time_limit_s = 20.0;    ///< a turn longer than this aborts [s]
  double fall_tilt_rad = 1.0;         ///< accelerometer direction this far from the standing
                                      ///< reference counts as tilted [rad]
  double fall_hold_s = 0.25;          ///< tilted this long (robot time) is a fall [s]
  double connect_timeout_s = 3.0;     ///< [s]
  double reply_timeout_s = 0.5;       ///< every send and every reply [s]
  double pace_s = kJointFrameS;       ///< least wall time between two frames; 0 = send as soon
                                      ///< as the reply is in (lock-step robots) [s]
  double trial_time_limit_s = 300.0;  ///< wall-clock bound on the whole trial [s]
  bool motors_off_at_end = true;      ///< send `motors off` after a completed trial
  std::string pwm_attribute = "PWM";  ///< URBI attribute read for the PWM duty (UNCONFIRMED name,
                                      ///< docs/real-robot.md)
  WalkOptions walk;                   ///< walk-engine settings
};

/// A step of the protocol, on the robot's clock.
struct RobotTrialEvent {
  double time_s = 0.0;  ///< since the first reply [s] (the telemetry's clock)
  std::string what;     ///< "stand", "lap 1", "box", "settle", "turn", "lap 2", ..., "done"
};

/// Everything a trial on a robot reports.
struct RobotTrialResult {
  TrialStatus status = TrialStatus::kAborted;  ///< ok, fell or aborted
  std::string abort_reason;           ///< why it ended early (empty when ok)
  std::vector<double> lap_times_s;    ///< each completed lap, robot clock [s]
  std::optional<double> speed_cm_s;   ///< laps × lap distance / Σ lap times (when ok) [cm/s]
  long frames = 0;                    ///< joint frames sent
  long exchanges = 0;                 ///< replies received
  double robot_time_s = 0.0;          ///< robot clock from the first reply to the last [s]
  double wall_time_s = 0.0;           ///< wall clock from connect to the end [s]
  double frame_rate_hz = 0.0;         ///< achieved frames per second of robot time [Hz]
  double wall_frame_rate_hz = 0.0;    ///< frames per second of wall time [Hz]
  double mean_reply_latency_s = 0.0;  ///< mean send-to-reply wall time [s]
  bool stop_sent = false;             ///< `motors off` was written to the robot
  bool stop_acknowledged = false;     ///< the robot answered the read sent after it
  long unreachable_frames = 0;        ///< walk frames with a paw target out of reach
  std::vector<RobotTrialEvent> events;  ///< the protocol's steps, in order
  Telemetry telemetry;                ///< every reply: targets, angles, duties, accel, paws, IR
};

/// Runs one trial of `genes` on the robot at `options.host`. Throws std::invalid_argument for
/// options or genes that cannot make a trial (before connecting); every failure after that is
/// reported in the result. `stop_requested` is polled once per frame.
RobotTrialResult run_robot_trial(const GaitGenes& genes, const RobotTrialOptions& options,
                                 const std::atomic<bool>& stop_requested);

/// The lap-log row of a trial: `trial_id`, `generation`, the genes and the result; `telemetry`
/// is the telemetry file's path relative to the log's folder (empty if none was written).
LapLogRow robot_trial_row(const RobotTrialResult& result, const GaitGenes& genes,
                          const std::string& trial_id, int generation, double lap_distance_m,
                          const std::string& telemetry);

}  // namespace wearlab::aibo
