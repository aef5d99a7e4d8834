#include "trial_replay.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <span>

#include <Eigen/Geometry>

#include "aibo/walk/walk_engine.h"
#include "physics/health.h"
#include "wear/servo_bank.h"

namespace wearlab::bench {
namespace {

constexpr double kPi = 3.14159265358979323846;

// the genes the trial walks: clamped to the safe range, the calibrated timing factor applied
aibo::GeneVector walked_genes(const aibo::SimulatedRobotModel& robot,
                              const aibo::GaitGenes& genes) {
  aibo::GeneVector values = aibo::clamp_to_safe_range(genes).genes.values();
  values[aibo::gene_index(aibo::Gene::kStepsPerSecond)] *= robot.params().gait_timing_factor;
  return values;
}

// heading (yaw) of a trace frame's body [rad]
double yaw_rad(const aibo::TraceFrame& f) {
  const Eigen::Quaterniond q(f.base_pose[6], f.base_pose[3], f.base_pose[4], f.base_pose[5]);
  const Eigen::Matrix3d r = q.toRotationMatrix();
  return std::atan2(r(1, 0), r(0, 0));
}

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

RecordedTrial record_trial(const aibo::SimulatedRobotModel& robot, const aibo::GaitGenes& genes) {
  RecordedTrial trial;
  trial.walked_genes = walked_genes(robot, genes);
  const aibo::WalkEngine engine{aibo::GaitGenes(trial.walked_genes)};
  trial.start = aibo::stand_start(robot, engine, aibo::TrialConditions{});
  trial.stand_rad = engine.stand_frame().targets.as_array();
  trial.time_step_s = robot.world_settings(1.0).time_step_s;
  trial.steps_per_frame =
      static_cast<int>(std::lround(engine.options().frame_s / trial.time_step_s));

  wear::ServoBank bank(robot.servo_table());
  const double begin = thread_cpu_s();
  trial.result = aibo::run_trial(robot, genes, trial.protocol, aibo::TrialConditions{}, bank,
                                 true, &trial.trace);
  trial.cpu_s = thread_cpu_s() - begin;
  return trial;
}

ReplayOutcome replay_on_bullet(const aibo::SimulatedRobotModel& robot, const RecordedTrial& trial) {
  physics::World world(robot.robot(), robot.world_settings(1.0), trial.start);
  std::vector<physics::PdServo> pd = robot.make_servos();
  std::array<int, 12> joint{};
  for (int s = 0; s < 12; ++s) joint[s] = robot.joint_of_servo(s);
  const std::span<const double> q = world.joint_positions();
  const std::span<const double> qd = world.joint_velocities();
  const double x_start_m = world.base_position_m().x();
  const physics::HealthMonitor health(robot.robot(), robot.health_limits());

  ReplayOutcome out;
  const long frames = static_cast<long>(trial.trace.size());
  const double begin = thread_cpu_s();
  for (long frame = 0; frame < frames; ++frame) {
    for (int k = 1; k <= trial.steps_per_frame; ++k) {
      for (int s = 0; s < 12; ++s) {
        const int j = joint[s];
        world.set_joint_torque(j, pd[s].torque_nm(trial.target_rad(frame, k, s), 0.0, q[j], qd[j]));
      }
      world.step();
    }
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
  out.distance_m = world.base_position_m().x() - x_start_m;
  out.end_height_m = world.base_position_m().z();
  return out;
}

double walk_replay_cpu_s(const RecordedTrial& trial) {
  const aibo::WalkEngine engine{aibo::GaitGenes(trial.walked_genes)};
  aibo::WalkState state = engine.initial_state();
  const long stand_frames = std::lround(trial.protocol.stand_s / engine.options().frame_s);
  const double beacon_x_m = trial.protocol.beacon_distance_m;
  double checksum = 0.0;
  const double begin = thread_cpu_s();
  for (long frame = std::max(stand_frames, 1L); frame < static_cast<long>(trial.trace.size());
       ++frame) {
    // the heading at the start of the frame is the one recorded at the end of the last
    const aibo::TraceFrame& last = trial.trace[frame - 1];
    const double bearing = std::atan2(-last.base_pose[1], beacon_x_m - last.base_pose[0]);
    const double error = std::remainder(bearing - yaw_rad(last), 2.0 * kPi);
    const aibo::WalkFrame next =
        engine.advance(state, engine.turn_for_heading_error(error, trial.protocol.steering_gain));
    checksum += next.targets.legs[0].rotator_rad;
  }
  const double cpu_s = thread_cpu_s() - begin;
  benchmark::DoNotOptimize(checksum);
  return cpu_s;
}

ServoModelCpu servo_model_replay_cpu_s(const aibo::SimulatedRobotModel& robot,
                                       const RecordedTrial& trial) {
  wear::ServoBank bank(robot.servo_table());
  std::vector<physics::PdServo> pd = robot.make_servos();
  std::array<double, 12> friction_nm{};
  for (int s = 0; s < 12; ++s) {
    friction_nm[s] = bank.friction_nm(s);
    pd[s].set_backlash_rad(bank.backlash_rad(s));
  }
  const double frame_s = trial.steps_per_frame * trial.time_step_s;
  const long frames = static_cast<long>(trial.trace.size());
  std::vector<std::array<double, 12>> torques(frames);
  std::vector<std::array<double, 12>> peaks(frames);
  std::array<double, 12> q = trial.stand_rad;
  std::array<double, 12> qd{};
  const double inverse_steps = 1.0 / trial.steps_per_frame;
  ServoModelCpu out;

  // the servo law of every step, frame by frame (the torque limits depend on the bank's
  // winding temperatures, which change slowly: taken from the fresh bank here), then the
  // bank's advance of every frame, each timed as one block: the thread clock costs over a
  // microsecond per reading
  const double begin = thread_cpu_s();
  for (long frame = 0; frame < frames; ++frame) {
    if (frame > 0) {
      q = trial.trace[frame - 1].joint_rad;
      qd = trial.trace[frame - 1].joint_speed_rad_s;
    }
    std::array<double, 12>& torque = torques[frame];
    std::array<double, 12>& peak = peaks[frame];
    torque.fill(0.0);
    peak.fill(0.0);
    for (int k = 1; k <= trial.steps_per_frame; ++k) {
      for (int s = 0; s < 12; ++s) {
        const double from = trial.target_rad(frame, 0, s);
        const double to = trial.target_rad(frame, trial.steps_per_frame, s);
        const aibo::ServoCommand command = aibo::servo_command(
            pd[s], bank.torque_limits(s, qd[s]), robot.params().torque_scale, friction_nm[s],
            trial.target_rad(frame, k, s), (to - from) / frame_s, q[s], qd[s]);
        torque[s] += command.motor_nm * inverse_steps;
        peak[s] = std::max(peak[s], std::abs(command.motor_nm));
      }
    }
  }
  const double law_end = thread_cpu_s();
  for (long frame = 0; frame < frames; ++frame) {
    bank.advance(frame_s, torques[frame], trial.trace[frame].joint_speed_rad_s, peaks[frame]);
  }
  out.law_s = law_end - begin;
  out.bank_s = thread_cpu_s() - law_end;
  benchmark::DoNotOptimize(bank.life_used_max());
  return out;
}

}  // namespace wearlab::bench
