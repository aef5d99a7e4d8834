// The two-lap trial of thesis-gen002 on one core: simulated physics steps per CPU second, the
// real-time factor (simulated time over CPU time), and the share of that CPU time spent in the
// servo bank. The bank's share is measured by replaying the trial's own per-frame torques and
// speeds through a fresh bank and timing its advance calls alone. Loading the robot (URDF and
// meshes) is outside the timed loop: a study loads it once.
//
//   cmake --build build --target trial_bench && build/bench/trial_bench

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <vector>

#include "aibo/simulated_robot.h"
#include "aibo/trial.h"
#include "aibo/walk_engine.h"
#include "wear/servo_bank.h"

namespace {

using namespace wearlab;

const std::filesystem::path kRobotDir = std::filesystem::path(WEARLAB_DATA_DIR) / "robots" / "aibo_ers7";

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// CPU time of feeding a fresh bank the trace as the trial does: eight 1 kHz samples per joint
// frame (torque and speed interpolated between frames, so the rainflow count sees every step)
// and one advance per frame [s]
double bank_replay_cpu_s(const wear::ServoTable& table, const std::vector<aibo::TraceFrame>& trace) {
  wear::ServoBank bank(table);
  constexpr int kSteps = 8;
  const double begin = cpu_seconds();
  for (std::size_t k = 0; k < trace.size(); ++k) {
    const aibo::TraceFrame& f = trace[k];
    const aibo::TraceFrame& prev = trace[k == 0 ? 0 : k - 1];
    for (int j = 1; j <= kSteps; ++j) {
      const double w = static_cast<double>(j) / kSteps;
      for (int s = 0; s < 12; ++s) {
        const double speed =
            prev.joint_speed_rad_s[s] + w * (f.joint_speed_rad_s[s] - prev.joint_speed_rad_s[s]);
        bank.sample(s, prev.torque_nm[s] + w * (f.torque_nm[s] - prev.torque_nm[s]), speed);
      }
    }
    bank.advance(aibo::kJointFrameS);
  }
  benchmark::DoNotOptimize(bank.life_used_max());
  return cpu_seconds() - begin;
}

// one iteration = one complete two-lap trial (stand, run-up, two laps) with a fresh bank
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

  // the bank's share: one more trial timed as a whole, and its frames replayed through a bank
  std::vector<aibo::TraceFrame> trace;
  wear::ServoBank bank(robot.servo_table());
  const double begin = cpu_seconds();
  aibo::run_trial(robot, genes, aibo::TrialProtocol{}, aibo::TrialConditions{}, bank, true, &trace);
  const double trial_cpu_s = cpu_seconds() - begin;
  state.counters["bank_share"] = bank_replay_cpu_s(robot.servo_table(), trace) / trial_cpu_s;
}
BENCHMARK(BM_TwoLapTrialThesisGen002)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// the cost of one trial without the servo bank's account: the same frames, the bank replay
// alone (what the bank costs per trial) [ms]
void BM_ServoBankReplayOfTheTrial(benchmark::State& state) {
  const aibo::SimulatedRobotModel robot(kRobotDir / "aibo_ers7.urdf", kRobotDir / "servos.toml");
  std::vector<aibo::TraceFrame> trace;
  wear::ServoBank bank(robot.servo_table());
  aibo::run_trial(robot, aibo::gait_preset("thesis-gen002"), aibo::TrialProtocol{},
                  aibo::TrialConditions{}, bank, true, &trace);
  for (auto _ : state) benchmark::DoNotOptimize(bank_replay_cpu_s(robot.servo_table(), trace));
  state.counters["frames"] = static_cast<double>(trace.size());
}
BENCHMARK(BM_ServoBankReplayOfTheTrial)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
