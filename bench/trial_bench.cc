// The two-lap trial of thesis-gen002 on one core: simulated physics steps per CPU second, the
// real-time factor (simulated time over CPU time), and how the trial's CPU time splits between
// the physics, the servo model and the walk engine. Loading the robot (URDF and meshes) is
// outside the timed loop: a study loads it once.
//
//   cmake --build build --target trial_bench && build/bench/trial_bench
//
// The split (BM_TrialSplit) times a traced trial's protocol loop as a whole, then replays its
// parts alone on the same recorded inputs (bench/trial_replay.h): the protocol with its walk
// engines, run again on the recorded sensor readings (walk_share: every decision and
// WalkEngine::advance of the trial, no physics), and the servo model as the trial feeds it
// (torque limits, servo law and ServoBank::sample every physics step, ServoBank::advance every
// joint frame; the samples and advances alone are servo_bank_share). Physics is the rest of the
// trial: Bullet's step plus the simulated robot's own bookkeeping (health check, sensors,
// accounts, trace). As a check on that remainder, the same targets are also replayed on Bullet
// alone, in the trial's world settings (rotor rows included) with the trial's PID law and no
// motor model (bullet_replay_share), and the trial's per-frame health check and paw-contact
// reads are timed on that world (checks_share).

#include <benchmark/benchmark.h>

#include <filesystem>

#include "aibo/sim/simulated_robot.h"
#include "aibo/sim/trial.h"
#include "trial_replay.h"
#include "wear/servo_bank.h"

namespace {

using namespace wearlab;

const std::filesystem::path kRobotDir =
    std::filesystem::path(WEARLAB_DATA_DIR) / "robots" / "aibo_ers7";

// one iteration = one complete two-lap trial (stand, lap, settle, turn, lap, settle) with a
// fresh bank
void BM_TwoLapTrialThesisGen002(benchmark::State& state) {
  const aibo::SimulatedRobotModel robot(kRobotDir / "aibo_ers7.urdf", kRobotDir / "servos.toml");
  const aibo::GaitGenes genes = aibo::gait_preset("thesis-gen002");
  const double dt = robot.world_settings(1.0).time_step_s;
  double sim_s = 0.0;
  double speed_cm_s = 0.0;
  for (auto _ : state) {
    wear::ServoBank bank(robot.servo_table());
    const aibo::TrialResult r =
        aibo::run_trial(robot, genes, aibo::TrialProtocol{}, aibo::TrialConditions{}, bank);
    sim_s += r.sim_time_s;
    speed_cm_s = r.speed_cm_s;
    benchmark::DoNotOptimize(r.energy_j);
  }
  state.counters["steps_per_s"] = benchmark::Counter(sim_s / dt, benchmark::Counter::kIsRate);
  state.counters["x_real_time"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["sim_s"] = sim_s / static_cast<double>(state.iterations());
  state.counters["speed_cm_s"] = speed_cm_s;
}
BENCHMARK(BM_TwoLapTrialThesisGen002)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// one iteration = one traced trial and the replays of its parts; shares of the trial's CPU
// time, and each part's CPU time per physics step [µs]
void BM_TrialSplit(benchmark::State& state) {
  const aibo::SimulatedRobotModel robot(kRobotDir / "aibo_ers7.urdf", kRobotDir / "servos.toml");
  const aibo::GaitGenes genes = aibo::gait_preset("thesis-gen002");
  double trial_s = 0.0;
  double walk_s = 0.0;
  double servo_s = 0.0;
  double bank_s = 0.0;
  double bullet_s = 0.0;
  double checks_s = 0.0;
  long steps = 0;
  int laps = 0;
  for (auto _ : state) {
    const bench::RecordedTrial trial = bench::record_trial(robot, genes);
    trial_s += trial.cpu_s;
    walk_s += bench::walk_replay_cpu_s(trial);
    const bench::ServoModelCpu servo = bench::servo_model_replay_cpu_s(robot, trial);
    servo_s += servo.law_s + servo.bank_s;
    bank_s += servo.bank_s;
    const bench::ReplayOutcome bullet = bench::replay_on_bullet(robot, trial);
    bullet_s += bullet.cpu_s;
    checks_s += bullet.bookkeeping_cpu_s;
    steps += trial.steps();
    laps = trial.laps_completed;
  }
  const double per_step_us = 1e6 / static_cast<double>(steps);
  state.counters["physics_share"] = (trial_s - walk_s - servo_s) / trial_s;
  state.counters["servo_share"] = servo_s / trial_s;
  state.counters["servo_bank_share"] = bank_s / trial_s;
  state.counters["walk_share"] = walk_s / trial_s;
  state.counters["bullet_replay_share"] = bullet_s / trial_s;
  state.counters["checks_share"] = checks_s / trial_s;
  state.counters["trial_us_per_step"] = trial_s * per_step_us;
  state.counters["physics_us_per_step"] = (trial_s - walk_s - servo_s) * per_step_us;
  state.counters["servo_us_per_step"] = servo_s * per_step_us;
  state.counters["walk_us_per_step"] = walk_s * per_step_us;
  state.counters["trial_steps_per_s"] = static_cast<double>(steps) / trial_s;
  state.counters["laps"] = laps;
}
BENCHMARK(BM_TrialSplit)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
