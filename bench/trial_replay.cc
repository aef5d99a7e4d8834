#include "trial_replay.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "aibo/sim/simulated_trial_robot.h"
#include "aibo/walk/walk_engine.h"
#include "physics/health.h"
#include "wear/servo_bank.h"

namespace wearlab::bench {
namespace {

// the genes the trial walks: clamped to the safe range, the calibrated timing factor applied
aibo::GeneVector walked_genes(const aibo::SimulatedRobotModel& robot,
                              const aibo::GaitGenes& genes) {
  aibo::GeneVector values = aibo::clamp_to_safe_range(genes).genes.values();
  values[aibo::gene_index(aibo::Gene::kStepsPerSecond)] *= robot.params().gait_timing_factor;
  return values;
}

// a robot passed through, its readings kept
class RecordingRobot final : public aibo::TrialRobot {
 public:
  RecordingRobot(aibo::TrialRobot& robot, std::vector<aibo::SensorReadings>& readings)
      : robot_(robot), readings_(readings) {}
  std::optional<aibo::SensorReadings> start(aibo::RobotFault& fault) override {
    return keep(robot_.start(fault));
  }
  std::optional<aibo::SensorReadings> apply_frame(const aibo::FrameCommand& command,
                                                  aibo::RobotFault& fault) override {
    return keep(robot_.apply_frame(command, fault));
  }
  void stop(bool connection_lost) override { robot_.stop(connection_lost); }

 private:
  std::optional<aibo::SensorReadings> keep(std::optional<aibo::SensorReadings> r) {
    if (r) readings_.push_back(*r);
    return r;
  }
  aibo::TrialRobot& robot_;
  std::vector<aibo::SensorReadings>& readings_;
};

// recorded readings answered in order, whatever the command: no physics
class ReplayRobot final : public aibo::TrialRobot {
 public:
  explicit ReplayRobot(const std::vector<aibo::SensorReadings>& readings) : readings_(readings) {}
  std::optional<aibo::SensorReadings> start(aibo::RobotFault& fault) override {
    return next(fault);
  }
  std::optional<aibo::SensorReadings> apply_frame(const aibo::FrameCommand& command,
                                                  aibo::RobotFault& fault) override {
    benchmark::DoNotOptimize(command.targets[0]);
    return next(fault);
  }
  void stop(bool) override {}

 private:
  std::optional<aibo::SensorReadings> next(aibo::RobotFault& fault) {
    if (next_ >= readings_.size()) {
      fault = {"replay: no recorded reading left", false, false};
      return std::nullopt;
    }
    return readings_[next_++];
  }
  const std::vector<aibo::SensorReadings>& readings_;
  std::size_t next_ = 0;
};

}  // namespace

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double RecordedTrial::target_rad(long frame, int k, int servo) const {
  const double from = frame == 0 ? stand_rad[servo] : trace[frame - 1].target_rad[servo];
  const double to = trace[frame].target_rad[servo];
  return from + (to - from) * k / steps_per_frame;
}

double RecordedTrial::target_rad_s(long frame, int servo) const {
  return (target_rad(frame, steps_per_frame, servo) - target_rad(frame, 0, servo)) /
         (steps_per_frame * time_step_s);
}

RecordedTrial record_trial(const aibo::SimulatedRobotModel& robot, const aibo::GaitGenes& genes) {
  RecordedTrial trial;
  trial.walked_genes = walked_genes(robot, genes);
  const aibo::GaitGenes walk(trial.walked_genes);
  const aibo::WalkEngine engine(walk, trial.protocol.walk);
  const aibo::TrialConditions conditions;
  trial.start = aibo::stand_start(robot, engine, conditions);
  trial.stand_rad = engine.stand_frame().targets.as_array();
  trial.time_step_s = robot.world_settings(1.0).time_step_s;
  trial.steps_per_frame =
      static_cast<int>(std::lround(engine.options().frame_s / trial.time_step_s));

  wear::ServoBank bank(robot.servo_table());
  aibo::SimulatedTrialRobot sim(robot, engine, conditions, trial.protocol.course, bank,
                                aibo::WearFeedback::kOn, &trial.trace);
  RecordingRobot recording(sim, trial.readings);
  const double begin = thread_cpu_s();
  const aibo::ProtocolResult run = aibo::run_protocol(trial.protocol, walk, recording);
  trial.cpu_s = thread_cpu_s() - begin;
  trial.frames = run.frames;
  trial.laps_completed = static_cast<int>(run.lap_times_s.size());
  return trial;
}

ReplayOutcome replay_on_bullet(const aibo::SimulatedRobotModel& robot, const RecordedTrial& trial) {
  physics::World world(robot.robot(), robot.world_settings(1.0), trial.start);
  std::vector<physics::PdServo> pd = robot.make_servos();
  wear::PerServo<int> joint{};
  for (int s = 0; s < wear::kServoCount; ++s) joint[s] = robot.joint_of_servo(s);
  const std::span<const double> q = world.joint_positions();
  const std::span<const double> qd = world.joint_velocities();
  Eigen::Vector3d last_m = world.base_position_m();
  const physics::HealthMonitor health(robot.robot(), robot.health_limits());

  ReplayOutcome out;
  const long frames = static_cast<long>(trial.trace.size());
  const double begin = thread_cpu_s();
  for (long frame = 0; frame < frames; ++frame) {
    for (int k = 1; k <= trial.steps_per_frame; ++k) {
      for (int s = 0; s < wear::kServoCount; ++s) {
        const int j = joint[s];
        world.set_joint_torque(j, pd[s].command_nm(trial.target_rad(frame, k, s),
                                                   trial.target_rad_s(frame, s), q[j], qd[j]));
      }
      world.step();
    }
    const Eigen::Vector3d at_m = world.base_position_m();
    out.distance_m += std::hypot(at_m.x() - last_m.x(), at_m.y() - last_m.y());
    last_m = at_m;
  }
  const double end = thread_cpu_s();
  out.cpu_s = end - begin;

  // the trial's per-frame checks, as many times as the trial has frames, on the final state
  // (timed as one block: the thread clock costs over a microsecond per reading)
  int checks = 0;
  for (long frame = 0; frame < frames; ++frame) {
    checks += health.check(world).ok() ? 1 : 0;
    for (int leg = 0; leg < 4; ++leg) checks += world.link_in_ground_contact(robot.paw_link(leg));
  }
  out.bookkeeping_cpu_s = thread_cpu_s() - end;
  benchmark::DoNotOptimize(checks);
  out.steps = world.step_count();
  out.end_height_m = world.base_position_m().z();
  return out;
}

double walk_replay_cpu_s(const RecordedTrial& trial) {
  ReplayRobot replay(trial.readings);
  const aibo::GaitGenes walk(trial.walked_genes);
  const double begin = thread_cpu_s();
  const aibo::ProtocolResult run = aibo::run_protocol(trial.protocol, walk, replay);
  const double cpu_s = thread_cpu_s() - begin;
  if (run.frames != trial.frames) {
    throw std::runtime_error("walk replay: the protocol sent " + std::to_string(run.frames) +
                             " frames on the recorded readings, the trial " +
                             std::to_string(trial.frames));
  }
  return cpu_s;
}

namespace {

// the servo law of every step on the recorded states, and with `feed_bank` the bank's samples
// and advances as the trial makes them; CPU time of the whole pass [s]
double servo_pass_cpu_s(const aibo::SimulatedRobotModel& robot, const RecordedTrial& trial,
                        bool feed_bank) {
  wear::ServoBank bank(robot.servo_table());
  std::vector<physics::PdServo> pd = robot.make_servos();
  wear::PerServo<double> friction_nm{};
  for (int s = 0; s < wear::kServoCount; ++s) {
    // wear feedback: only what wear adds to the new motor's friction (in its limits already)
    friction_nm[s] = bank.friction_nm(s) - bank.table().params(s).friction_new_nm;
    pd[s].set_backlash_rad(bank.backlash_rad(s));
  }
  const double torque_scale = robot.params().torque_scale;
  const double frame_s = trial.steps_per_frame * trial.time_step_s;
  const long frames = static_cast<long>(trial.trace.size());
  wear::PerServo<double> q = trial.stand_rad;
  wear::PerServo<double> qd{};
  double checksum = 0.0;
  const double begin = thread_cpu_s();
  for (long frame = 0; frame < frames; ++frame) {
    if (frame > 0) {
      q = trial.trace[frame - 1].joint_rad;
      qd = trial.trace[frame - 1].joint_speed_rad_s;
    }
    for (int k = 1; k <= trial.steps_per_frame; ++k) {
      for (int s = 0; s < wear::kServoCount; ++s) {
        const aibo::ServoCommand command = aibo::command_servo(
            pd[s], bank.torque_limits(s, qd[s]), torque_scale, friction_nm[s],
            trial.target_rad(frame, k, s), trial.target_rad_s(frame, s), q[s], qd[s]);
        if (feed_bank) bank.sample(s, command.motor_nm, qd[s]);
        checksum += command.joint_nm;
      }
    }
    if (feed_bank) bank.advance(frame_s);
  }
  const double cpu_s = thread_cpu_s() - begin;
  benchmark::DoNotOptimize(checksum);
  benchmark::DoNotOptimize(bank.life_used_max());
  return cpu_s;
}

}  // namespace

ServoModelCpu servo_model_replay_cpu_s(const aibo::SimulatedRobotModel& robot,
                                       const RecordedTrial& trial) {
  // each pass timed as one block: the thread clock costs over a microsecond per reading
  const double total_s = servo_pass_cpu_s(robot, trial, true);
  ServoModelCpu out;
  out.law_s = servo_pass_cpu_s(robot, trial, false);
  out.bank_s = std::max(total_s - out.law_s, 0.0);
  return out;
}

}  // namespace wearlab::bench
