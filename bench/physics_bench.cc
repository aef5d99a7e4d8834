// Physics steps per second of a small legged multibody (tests/physics/data/quadruped.urdf:
// 13 bodies, 12 revolute joints, 4 paw spheres) trotting in place on PD servos at 1 kHz, on one
// core; and the cost of building a fresh world.

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include "physics/pd_servo.h"
#include "physics/robot_model.h"
#include "physics/world.h"

namespace {

using namespace wearlab::physics;

std::filesystem::path quadruped_urdf() {
  return std::filesystem::path(WEARLAB_DATA_DIR) / "tests" / "physics" / "data" / "quadruped.urdf";
}

// per leg roll, pitch, knee [rad]: standing, pitch swung by `swing_rad` and the knee bent by
// `lift_rad`, diagonal pairs in opposite phase
void trot_pose(double swing_rad, double lift_rad, std::vector<double>& q) {
  for (int leg = 0; leg < 4; ++leg) {
    const double sign = (leg == 0 || leg == 3) ? 1.0 : -1.0;
    q[3 * leg + 0] = 0.0;
    q[3 * leg + 1] = 0.5 + sign * swing_rad;
    q[3 * leg + 2] = -1.0 - (sign > 0 ? lift_rad : 0.0);
  }
}

World make_world(const RobotModel& model, SelfCollision self_collision) {
  std::vector<double> q(12);
  trot_pose(0.0, 0.0, q);
  return World(model, WorldSettings{.self_collision = self_collision},
               InitialState{.base_position_m = {0, 0, 0.045 + 0.16 * std::cos(0.5) + 0.014},
                            .joint_positions = q});
}

// one benchmark iteration = servos + one physics step of 1 ms (2 Hz trot in place)
void BM_QuadrupedTrotStep(benchmark::State& state) {
  const RobotModel model = load_robot_model(quadruped_urdf());
  const auto self_collision = static_cast<SelfCollision>(state.range(0));
  World world = make_world(model, self_collision);
  std::vector<PdServo> servos;
  for (int j = 0; j < model.num_actuated(); ++j) {
    servos.push_back(PdServo::for_joint(model.actuated_joint(j), 10.0, 0.05));
  }
  std::vector<double> targets(12);
  std::vector<double> torques(12);
  for (auto _ : state) {
    const double phase = 2.0 * std::numbers::pi * 2.0 * world.time_s();
    trot_pose(0.15 * std::sin(phase), 0.3 * std::max(0.0, std::cos(phase)), targets);
    const auto q = world.joint_positions();
    const auto qd = world.joint_velocities();
    for (std::size_t j = 0; j < servos.size(); ++j) {
      torques[j] = servos[j].torque_nm(targets[j], 0.0, q[j], qd[j]);
    }
    world.set_joint_torques(torques);
    world.step();
  }
  benchmark::DoNotOptimize(world.base_position_m());
  const double dt_s = world.settings().time_step_s;
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["real_time_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * dt_s, benchmark::Counter::kIsRate);
  state.counters["healthy"] = world.state_finite() && world.base_position_m().z() > 0.1 ? 1 : 0;
}
BENCHMARK(BM_QuadrupedTrotStep)
    ->Arg(static_cast<int>(SelfCollision::kNonAdjacent))
    ->Arg(static_cast<int>(SelfCollision::kOff))
    ->ArgName("self_collision");

// building a fresh world for a trial (the model is loaded once)
void BM_BuildWorld(benchmark::State& state) {
  const RobotModel model = load_robot_model(quadruped_urdf());
  for (auto _ : state) {
    World world = make_world(model, SelfCollision::kNonAdjacent);
    benchmark::DoNotOptimize(world.step_count());
  }
}
BENCHMARK(BM_BuildWorld)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
