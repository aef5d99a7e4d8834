#pragma once
/// The thesis's trial (§3.3.1), written once for every robot: stand, then laps between the two
/// boxes. Each lap starts from a standstill with the walk engine's start ramp and ends when the
/// chest infrared sensor reads the box ahead below the stop distance for a few frames; the
/// robot then blends back to its stand pose, stands, turns on the spot by half a turn and sets
/// off again. The lap time runs on the robot's clock from the lap's first frame to the first
/// of the confirming box readings; each lap's distance comes from the course geometry
/// (course.h) and, for a lap after a turn, from the chest reading while the robot stood before
/// that turn (the median of the settle's standing frames: what the robot coasted past the stop
/// reading is walked again in the next lap); the trial's speed is the distance of its laps
/// over their time.
///
/// On a robot that sees the boxes (a reading of this trial carried the box's bearing: the
/// simulated robot, and the real one with its colour recognition) the turn is closed loop: dead
/// reckoning (the walk engine's commanded heading change times the turn efficiency) only says
/// when half the turn is done, and the turn goes on until the box ahead is centred within
/// turn_aim_tolerance_rad (bounded by turn_time_limit_s), so a turn that slips on the carpet
/// ends aimed at the box, as it does on the real robot. A robot that has seen no box turns by
/// dead reckoning alone, to the turn angle. On a seeing robot the laps steer toward the box; on
/// one that does not, by the steering trim alone. With `vision` off the protocol ignores every
/// bearing a robot reads, so a robot that sees walks as a blind one (the real driver's
/// `--no-vision`, and its replay).
///
/// The walk engine is stepped to keep up with the robot's clock: one frame per exchange when
/// the robot advances one frame per exchange (the simulation, a lock-step loopback robot),
/// several when the link is slower than the frame (only the newest is sent).
///
/// Example:
///   TrialProtocol protocol;                       // two laps of the thesis's course
///   SimulatedTrialRobot robot(...);               // or UrbiTrialRobot
///   ProtocolResult r = run_protocol(protocol, gait_preset("thesis-gen002"), robot);

#include <atomic>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aibo/protocol/course.h"
#include "aibo/protocol/trial_robot.h"
#include "aibo/walk/gait_genes.h"
#include "aibo/walk/walk_engine.h"

namespace wearlab::aibo {

/// The protocol's settings (the same for the simulated and the real robot).
struct TrialProtocol {
  int laps = 2;                      ///< laps to walk (thesis §3.3.1: two)
  Course course;                     ///< the boxes and the stop distance
  int box_confirm_frames = 3;        ///< consecutive chest readings below the stop distance
  double min_lap_s = 1.0;            ///< chest readings in a lap's first seconds are ignored [s]
  double stand_blend_s = 1.0;        ///< blend from the measured posture to the stand pose [s]
  double stand_s = 1.5;              ///< whole stand phase before the first lap (>= blend) [s]
  double stop_blend_s = 0.3;         ///< blend from walking to the stand pose at a lap's end [s]
  double settle_s = 0.3;             ///< standing still after that blend [s]
  double turn_rad_per_cycle = 0.20;  ///< steering while turning on the spot, + = left
                                     ///< [rad per trot cycle]
  double turn_angle_rad = std::numbers::pi;  ///< heading change between laps [rad]
  double turn_efficiency = 1.0;          ///< achieved / commanded yaw of the turn (calibrate on the
                                         ///< carpet) [-]
  double turn_aim_tolerance_rad = 0.05;  ///< a seeing robot's turn ends with the box this
                                         ///< close to its heading [rad]
  double steering_trim_rad_per_cycle = 0.0;  ///< steering while walking a lap [rad per cycle]
  double steering_gain = 1.5;        ///< steering per rad of box bearing (seeing robots) [-]
  bool vision = true;                ///< steer the laps and aim the turn by the box's bearing
                                     ///< when the robot reads one (false: by the steering trim
                                     ///< and dead reckoning alone)
  double lap_time_limit_s = 30.0;    ///< a lap without the box for this long ends the trial [s]
  double turn_time_limit_s = 20.0;   ///< a turn longer than this ends the trial [s]
  double fall_tilt_rad = 1.0;        ///< accelerometer this far from its standing direction
                                     ///< counts as tilted [rad]
  double fall_hold_s = 0.25;         ///< tilted this long (robot time) is a fall [s]
  double plausible_min_cm_s = 2.0;   ///< a lap slower than this is flagged [cm/s]
  double plausible_max_cm_s = 60.0;  ///< a lap faster than this is flagged (the thesis's best
                                     ///< gaits walk about 36 cm/s) [cm/s]
  WalkOptions walk;                  ///< walk-engine settings
};

/// Throws std::invalid_argument naming the setting for settings that cannot make a trial.
void validate_protocol(const TrialProtocol& protocol);

/// How a trial (a run of the protocol, on either robot) ended.
enum class TrialEndReason {
  kCompleted,    ///< every lap walked and timed
  kFell,         ///< the robot fell (tilt held, or the robot reported it)
  kTimeout,      ///< a lap or a turn exceeded its time limit
  kBlewUp,       ///< the simulated robot's physics produced NaN or runaway motion
  kRobotFault,   ///< another fault of the robot (link, malformed reply)
  kInterrupted,  ///< the caller's stop flag
  kBadReading,   ///< a reading the protocol cannot use (the accelerometer read zero)
};

/// "completed", "fell", "timeout", "blew-up", "robot-fault", "interrupted" or "bad-reading":
/// the name in traces, CSV and JSON.
std::string_view trial_end_reason_name(TrialEndReason reason);

/// The end reason named `name` (one of trial_end_reason_name's); throws std::invalid_argument
/// naming the bad value and the known ones.
TrialEndReason parse_trial_end_reason(std::string_view name);

/// A step of the protocol, on the robot's clock.
struct ProtocolEvent {
  double time_s = 0.0;  ///< since the first reading [s]
  std::string what;     ///< "stand", "lap 1", "box", "settle", "turn", "lap 2", ..., "done"
};

/// What a run of the protocol reports.
struct ProtocolResult {
  TrialEndReason end = TrialEndReason::kRobotFault;
  std::string reason;                    ///< why it ended early (empty when completed)
  RobotFault fault;                      ///< the robot's fault (end == kRobotFault)
  std::vector<double> lap_times_s;       ///< each completed lap, robot clock [s]
  std::vector<double> lap_distances_m;   ///< each completed lap's distance (course geometry and
                                         ///< the standing chest reading before it) [m]
  std::vector<double> standing_chest_m;  ///< chest reading standing before each turn [m]
  /// Per completed lap: why its timing is doubtful, or empty. A lap that ended within a frame
  /// of min_lap_s (the chest saw something the moment it was allowed to look: a foot, the box
  /// it left) or whose speed lies outside [plausible_min_cm_s, plausible_max_cm_s].
  std::vector<std::string> lap_flags;
  std::optional<double> speed_cm_s;   ///< Σ lap distances / Σ lap times (when completed) [cm/s]
  int end_lap = 0;                    ///< lap (1-based) walked when the run ended; 0 outside
  long frames = 0;                    ///< joint frames sent
  long unreachable_frames = 0;        ///< walk frames with a paw target out of reach
  double robot_time_s = 0.0;          ///< robot clock from the first reading to the last [s]
  std::vector<ProtocolEvent> events;  ///< the protocol's steps, in order
};

/// The speed of laps [cm/s]: their total distance [m] over their total time [s] (0 without
/// time), as the lap log records it (docs/lap-log-format.md).
double speed_cm_s(const std::vector<double>& lap_distances_m,
                  const std::vector<double>& lap_times_s);

/// Walks `genes` through `protocol` on `robot`, stopping the robot (motors off) after a fall or
/// a fault it can still be reached after; a completed run leaves the motors to the caller.
/// `stop_requested` (may be null) is polled once per frame. Throws std::invalid_argument for
/// settings or genes that cannot make a trial, before the robot moves.
ProtocolResult run_protocol(const TrialProtocol& protocol, const GaitGenes& genes,
                            TrialRobot& robot, const std::atomic<bool>* stop_requested = nullptr);

}  // namespace wearlab::aibo
