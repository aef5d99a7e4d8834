#pragma once
/// A two-lap trial recorded once and taken apart for the benchmarks: the joint targets it
/// commanded every physics step (the trial's own linear interpolation between 8 ms joint
/// frames), the sensor readings the protocol received, its start pose, and replays of its
/// three parts alone on the CPU clock of the calling thread: the protocol with its walk
/// engine, the servo model, and the Bullet world of the trial's settings driven by the trial's
/// servo law without the motor model towards the same targets.

#include <array>
#include <vector>

#include "aibo/protocol/trial_protocol.h"
#include "aibo/protocol/trial_robot.h"
#include "aibo/sim/simulated_robot.h"
#include "aibo/sim/trial.h"
#include "aibo/walk/gait_genes.h"
#include "physics/world.h"
#include "wear/servo_layout.h"

namespace wearlab::bench {

/// CPU time of the calling thread [s].
double thread_cpu_s();

/// One trial, run in full with a trace, and what a replay needs of it.
struct RecordedTrial {
  aibo::GeneVector walked_genes{};             ///< the genes as walked (clamped, timing factor on)
  aibo::TrialProtocol protocol;                ///< the protocol it ran
  physics::InitialState start;                 ///< the stand start (physics joint order)
  wear::PerServo<double> stand_rad{};          ///< stand-pose targets, URBI order [rad]
  std::vector<aibo::TraceFrame> trace;         ///< every joint frame of the trial
  std::vector<aibo::SensorReadings> readings;  ///< what the robot answered, start then each frame
  long frames = 0;                             ///< joint frames the protocol sent
  int laps_completed = 0;                      ///< laps the protocol timed
  int steps_per_frame = 0;                     ///< physics steps per joint frame
  double time_step_s = 0.0;                    ///< physics step [s]
  double cpu_s = 0.0;                          ///< CPU time of the traced protocol loop [s]

  /// Physics steps of the trial.
  long steps() const { return static_cast<long>(trace.size()) * steps_per_frame; }
  /// Target of servo `servo` (URBI order) at step `k` (1 .. steps_per_frame) of frame
  /// `frame`: the trial's linear interpolation from the previous frame's target [rad].
  double target_rad(long frame, int k, int servo) const;
  /// Speed target of servo `servo` over frame `frame`: the interpolation's slope [rad/s].
  double target_rad_s(long frame, int servo) const;
};

/// Runs `genes` through the nominal trial (default protocol and conditions, a fresh servo
/// bank, wear feedback on) as `aibo::run_trial` does, on a SimulatedTrialRobot whose readings
/// are kept, with a trace, timing the protocol loop (run_trial's summary afterwards is not
/// part of it).
RecordedTrial record_trial(const aibo::SimulatedRobotModel& robot, const aibo::GaitGenes& genes);

/// What a physics replay of a recorded trial did.
struct ReplayOutcome {
  long steps = 0;                  ///< physics steps taken
  double cpu_s = 0.0;              ///< CPU time of the stepping loop [s]
  double distance_m = 0.0;         ///< horizontal path of the body origin, per joint frame [m]
  double end_height_m = 0.0;       ///< height of the body origin at the end [m]
  double contacts_per_step = 0.0;  ///< mean contact points with the floor per step (MuJoCo only)
  /// CPU time of the trial's per-frame checks on the same world: health (falls, blow-ups) and
  /// the four paw contacts of the trace (Bullet only) [s]
  double bookkeeping_cpu_s = 0.0;
};

/// The recorded targets replayed on a fresh Bullet world of the trial's settings
/// (`SimulatedRobotModel::world_settings`, the rotor rows included), each joint driven by the
/// trial's PID law (`PdServo::command_nm` of `make_servos`: position and speed targets, the
/// new motor's stall torque as a fixed bound; no motor model, no backlash, no gear friction).
/// After the stepping loop, the trial's per-frame health check and paw-contact reads are run
/// once per frame of the trial and timed.
ReplayOutcome replay_on_bullet(const aibo::SimulatedRobotModel& robot, const RecordedTrial& trial);

/// CPU time of the protocol without the robot [s]: `run_protocol` run again on the recorded
/// readings, so that it makes the trial's decisions and steps its walk engines exactly as in
/// the trial (steering, lap gates, fall checks and every `WalkEngine::advance`). Throws
/// std::runtime_error when the replay does not send the trial's number of frames.
double walk_replay_cpu_s(const RecordedTrial& trial);

/// CPU time of the servo model's two parts over a trial [s].
struct ServoModelCpu {
  double law_s = 0.0;   ///< available-torque limits and servo law, every step and servo [s]
  double bank_s = 0.0;  ///< the bank's samples (every step) and advances (every frame) [s]
};

/// The servo model over the trial as the trial feeds it, on the recorded joint states (each
/// frame's steps see the state at the end of the frame before): every physics step, for each
/// of the twelve servos, the available-torque limits of the live bank, the servo law and
/// `ServoBank::sample`; every joint frame `ServoBank::advance`. The law alone is timed in a
/// second pass without the bank's samples and advances; the bank's part is the difference.
ServoModelCpu servo_model_replay_cpu_s(const aibo::SimulatedRobotModel& robot,
                                       const RecordedTrial& trial);

}  // namespace wearlab::bench
