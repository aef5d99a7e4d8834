#pragma once
/// A two-lap trial recorded once and taken apart for the benchmarks: the joint targets it
/// commanded every physics step (the trial's own linear interpolation between 8 ms joint
/// frames), its start pose, and replays of its three parts alone on the CPU clock of the
/// calling thread: the walk engine, the servo model, and the Bullet world driven by plain PD
/// servos towards the same targets.

#include <array>
#include <vector>

#include "aibo/walk/gait_genes.h"
#include "aibo/sim/simulated_robot.h"
#include "aibo/sim/trial.h"
#include "physics/world.h"

namespace wearlab::bench {

/// CPU time of the calling thread [s].
double thread_cpu_s();

/// One trial, run in full with a trace, and what a replay needs of it.
struct RecordedTrial {
  aibo::GeneVector walked_genes{};           ///< the genes as walked (clamped, timing factor on)
  aibo::TrialProtocol protocol;              ///< the protocol it ran
  physics::InitialState start;               ///< the stand start (physics joint order)
  std::array<double, 12> stand_rad{};        ///< stand-pose targets, URBI order [rad]
  std::vector<aibo::TraceFrame> trace;       ///< every joint frame of the trial
  int steps_per_frame = 0;                   ///< physics steps per joint frame
  double time_step_s = 0.0;                  ///< physics step [s]
  aibo::TrialResult result;                  ///< what the trial reported
  double cpu_s = 0.0;                        ///< CPU time of the traced trial alone [s]

  /// Physics steps of the trial.
  long steps() const { return static_cast<long>(trace.size()) * steps_per_frame; }
  /// Target of servo `servo` (URBI order) at step `k` (1 .. steps_per_frame) of frame
  /// `frame`: the trial's linear interpolation from the previous frame's target [rad].
  double target_rad(long frame, int k, int servo) const;
};

/// Runs `genes` through the nominal trial (default protocol and conditions, a fresh servo
/// bank) with a trace, timing it.
RecordedTrial record_trial(const aibo::SimulatedRobotModel& robot, const aibo::GaitGenes& genes);

/// What a physics replay of a recorded trial did.
struct ReplayOutcome {
  long steps = 0;             ///< physics steps taken
  double cpu_s = 0.0;         ///< CPU time of the stepping loop [s]
  double distance_m = 0.0;    ///< forward travel of the body, start to end [m]
  double end_height_m = 0.0;  ///< height of the body origin at the end [m]
  double contacts_per_step = 0.0;  ///< mean contact points with the floor per step (MuJoCo only)
  /// CPU time of the trial's per-frame checks on the same world: health (falls, blow-ups) and
  /// the four paw contacts of the trace (Bullet only) [s]
  double bookkeeping_cpu_s = 0.0;
};

/// The recorded targets replayed on a fresh Bullet world of the trial's settings, each joint
/// driven by a plain PD servo (the robot's kp and kd, the URDF effort limit, no velocity
/// target, no motor model, no gear friction). After the stepping loop, the trial's per-frame
/// health check and paw-contact reads are run once per frame of the trial and timed.
ReplayOutcome replay_on_bullet(const aibo::SimulatedRobotModel& robot, const RecordedTrial& trial);

/// CPU time of the walk engine producing the trial's walking frames, each steering turn taken
/// from the recorded heading as the trial does [s].
double walk_replay_cpu_s(const RecordedTrial& trial);

/// CPU time of the servo model's two parts over a trial [s].
struct ServoModelCpu {
  double law_s = 0.0;   ///< available-torque limits and servo law, every step and servo [s]
  double bank_s = 0.0;  ///< the bank's advance (CVODE), every joint frame [s]
};

/// The servo model over the trial, fed the trial's recorded joint states: every physics step
/// the available-torque limits and the servo law of each of the twelve servos (limits of the
/// fresh bank), then every joint frame's bank advance with the resulting motor torques.
ServoModelCpu servo_model_replay_cpu_s(const aibo::SimulatedRobotModel& robot,
                                       const RecordedTrial& trial);

}  // namespace wearlab::bench
