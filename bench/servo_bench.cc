// Cost of the 12-servo bank at the 8 ms control rate: one advance() of all servos per
// iteration, with gait-like inputs (every interval's inputs differ, so every servo's
// integrator restarts each interval, the case of a walking trial).
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include <benchmark/benchmark.h>

#include "wear/servo_bank.h"

namespace {

using wearlab::wear::kServoCount;
using Inputs = std::array<double, kServoCount>;

constexpr double kIntervalS = 0.008;
constexpr double kPi = std::numbers::pi;

wearlab::wear::ServoTable shipped_table() {
  return wearlab::wear::load_servo_table(std::string(WEARLAB_DATA_DIR) +
                                         "/robots/aibo_ers7/servos.toml");
}

// a 2 Hz trot-like load: each servo its own phase, amplitude and offset
void gait_inputs(double t_s, double scale, Inputs& torque, Inputs& speed) {
  for (int i = 0; i < kServoCount; ++i) {
    const double phase = 2.0 * kPi * 2.0 * t_s + 0.5 * i;
    torque[i] = scale * ((0.25 + 0.03 * i) * std::sin(phase) + 0.1 * (i % 3));
    speed[i] = (2.0 + 0.1 * i) * std::cos(phase);
  }
}

// the CPU column is the cost of one 8 ms interval of all twelve servos; cpu_s_per_sim_s is
// that cost per simulated second (125 intervals)
void report(benchmark::State& state, const wearlab::wear::ServoBank& bank, long intervals) {
  const auto stats = bank.stats();
  state.counters["cpu_s_per_sim_s"] =
      benchmark::Counter(static_cast<double>(intervals) * kIntervalS,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["steps_per_servo_interval"] =
      static_cast<double>(stats.steps) / (static_cast<double>(intervals) * kServoCount);
}

// walking: the load of a trial
void BM_BankAdvanceWalking(benchmark::State& state) {
  wearlab::wear::ServoBank bank(shipped_table());
  Inputs torque;
  Inputs speed;
  long k = 0;
  for (auto _ : state) {
    gait_inputs(static_cast<double>(k) * kIntervalS, 1.0, torque, speed);
    bank.advance(kIntervalS, torque, speed);
    ++k;
  }
  report(state, bank, k);
}
BENCHMARK(BM_BankAdvanceWalking);

// a heavy load: torques 4× the walk's, so that windings heat fast and derating engages
void BM_BankAdvanceHeavy(benchmark::State& state) {
  wearlab::wear::ServoBank bank(shipped_table());
  Inputs torque;
  Inputs speed;
  long k = 0;
  for (auto _ : state) {
    gait_inputs(static_cast<double>(k) * kIntervalS, 4.0, torque, speed);
    bank.advance(kIntervalS, torque, speed);
    ++k;
  }
  report(state, bank, k);
}
BENCHMARK(BM_BankAdvanceHeavy);

// the physics asks for all twelve available torques each 1 ms step
void BM_AvailableTorqueAllServos(benchmark::State& state) {
  wearlab::wear::ServoBank bank(shipped_table());
  double speed = 0.0;
  for (auto _ : state) {
    double sum = 0.0;
    for (int i = 0; i < kServoCount; ++i) sum += bank.available_torque_nm(i, speed + 0.1 * i);
    benchmark::DoNotOptimize(sum);
    speed = std::fmod(speed + 0.37, 4.0);
  }
}
BENCHMARK(BM_AvailableTorqueAllServos);

// a rest between trials: 60 s at zero load in one call
void BM_BankRest60s(benchmark::State& state) {
  wearlab::wear::ServoBank bank(shipped_table());
  Inputs torque;
  Inputs speed;
  for (auto _ : state) {
    state.PauseTiming();
    for (int k = 0; k < 250; ++k) {
      gait_inputs(k * kIntervalS, 1.0, torque, speed);
      bank.advance(kIntervalS, torque, speed);
    }
    state.ResumeTiming();
    bank.rest(60.0);
  }
}
BENCHMARK(BM_BankRest60s);

}  // namespace

BENCHMARK_MAIN();
