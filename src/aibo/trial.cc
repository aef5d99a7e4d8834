#include "aibo/trial.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <stdexcept>

#include "physics/health.h"

namespace wearlab::aibo {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kZeroCelsiusK = 273.15;
// a fall goes on this long after it is detected, so that its impacts load the servos [s]
constexpr double kFallSettleS = 1.0;

double wrap_angle(double a) { return std::remainder(a, 2.0 * kPi); }

void validate(const TrialProtocol& p) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("trial protocol: ") + what);
  };
  require(p.laps >= 1, "laps must be at least 1");
  require(p.lap_distance_m > 0.0, "lap_distance_m must be positive");
  require(p.run_up_m >= 0.0 && p.between_laps_m >= 0.0, "run-up and between-laps distances must be >= 0");
  require(p.stand_s >= 0.0, "stand_s must be >= 0");
  require(p.lap_time_limit_s > 0.0, "lap_time_limit_s must be positive");
  require(p.beacon_distance_m > 0.0, "beacon_distance_m must be positive");
}

}  // namespace

LapTimer::LapTimer(const TrialProtocol& protocol) {
  validate(protocol);
  double x_m = protocol.run_up_m;
  for (int lap = 0; lap < protocol.laps; ++lap) {
    lap_start_m_.push_back(x_m);
    x_m += protocol.lap_distance_m;
    lap_end_m_.push_back(x_m);
    x_m += protocol.between_laps_m;
  }
}

void LapTimer::start(double t_s) {
  segment_start_s_ = t_s;
  t_prev_s_ = t_s;
}

void LapTimer::update(double t_s, double x_m) {
  // time at which the track position crossed `gate`, interpolated within the last interval
  const auto crossing_s = [&](double gate_m) {
    if (x_m <= x_prev_m_) return t_s;
    return t_prev_s_ + (gate_m - x_prev_m_) / (x_m - x_prev_m_) * (t_s - t_prev_s_);
  };
  if (!done() && !timing_ && x_m >= lap_start_m_[lap_]) {
    timing_ = true;
    lap_start_s_ = crossing_s(lap_start_m_[lap_]);
    segment_start_s_ = t_s;
  }
  if (timing_ && x_m >= lap_end_m_[lap_]) {
    lap_times_s_.push_back(crossing_s(lap_end_m_[lap_]) - lap_start_s_);
    timing_ = false;
    ++lap_;
    segment_start_s_ = t_s;
  }
  t_prev_s_ = t_s;
  x_prev_m_ = x_m;
}

physics::InitialState stand_start(const SimulatedRobotModel& robot, const WalkEngine& engine,
                                  const TrialConditions& conditions) {
  const WalkParameters& walk = engine.parameters();
  const std::array<double, 12> stand = engine.stand_frame().targets.as_array();
  physics::InitialState initial;
  initial.joint_positions.resize(robot.robot().num_actuated());
  for (int s = 0; s < 12; ++s) initial.joint_positions[robot.joint_of_servo(s)] = stand[s];
  initial.base_position_m = Eigen::Vector3d(0.0, conditions.start_offset_m, walk.body_height_m + 0.002);
  initial.base_orientation = Eigen::AngleAxisd(conditions.start_yaw_rad, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(conditions.start_roll_rad, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(walk.body_pitch_rad, Eigen::Vector3d::UnitY());
  return initial;
}

ServoCommand servo_command(physics::PdServo& pd, const wear::TorqueLimits& limits,
                           double torque_scale, double friction_nm, double target_rad,
                           double target_rad_s, double position_rad, double velocity_rad_s) {
  // drive torque in the direction of motion, brake torque against it
  const double drive_nm = torque_scale * limits.drive_nm;
  const double brake_nm = torque_scale * limits.brake_nm;
  if (velocity_rad_s >= 0.0) {
    pd.set_torque_bounds_nm(-brake_nm, drive_nm);
  } else {
    pd.set_torque_bounds_nm(-drive_nm, brake_nm);
  }
  ServoCommand out;
  out.motor_nm = pd.torque_nm(target_rad, target_rad_s, position_rad, velocity_rad_s);
  out.limited = out.motor_nm <= pd.torque_lower_nm() || out.motor_nm >= pd.torque_upper_nm();

  // gear friction against the motion, proportional to speed below kFrictionSpeedRadS
  const double sliding = std::clamp(velocity_rad_s / kFrictionSpeedRadS, -1.0, 1.0);
  out.joint_nm = out.motor_nm - friction_nm * sliding;
  return out;
}

TrialResult run_trial(const SimulatedRobotModel& robot, const GaitGenes& genes,
                      const TrialProtocol& protocol, const TrialConditions& conditions,
                      wear::ServoBank& servos, bool wear_feedback, std::vector<TraceFrame>* trace) {
  LapTimer laps(protocol);
  TrialResult result;
  const ClampResult clamped = clamp_to_safe_range(genes);
  result.clamped_genes = clamped.clamped_count;

  // the walk, with the calibrated timing factor on the cycle frequency
  GeneVector walk_values = clamped.genes.values();
  walk_values[gene_index(Gene::kStepsPerSecond)] *= robot.params().gait_timing_factor;
  const WalkEngine engine{GaitGenes(walk_values)};
  const WalkFrame stand = engine.stand_frame();

  // a fresh world, the robot in the stand pose just above the ground
  physics::World world(robot.robot(), robot.world_settings(conditions.friction_scale),
                       stand_start(robot, engine, conditions));
  const physics::HealthMonitor health(robot.robot(), robot.health_limits());
  const double dt = world.settings().time_step_s;
  const double frame_s = engine.options().frame_s;
  const int steps_per_frame = static_cast<int>(std::lround(frame_s / dt));
  if (steps_per_frame < 1 || std::abs(steps_per_frame * dt - frame_s) > 1e-12) {
    throw std::invalid_argument("trial: the joint frame must be a whole number of physics steps");
  }

  // joint servos; wear grows backlash and friction
  std::vector<physics::PdServo> pd = robot.make_servos();
  std::array<int, 12> joint{};
  std::array<double, 12> friction_nm{};
  for (int s = 0; s < 12; ++s) {
    joint[s] = robot.joint_of_servo(s);
    const wear::ServoParams& params = servos.table().params(s);
    friction_nm[s] = wear_feedback ? servos.friction_nm(s) : params.friction_new_nm;
    pd[s].set_backlash_rad(wear_feedback ? servos.backlash_rad(s) : params.backlash_new_rad);
  }

  // the servos' state before the trial, for the trial's own account
  const Eigen::Vector2d beacon(protocol.beacon_distance_m, 0.0);
  std::array<double, 12> energy_before{};
  std::array<double, 12> winding_peak_k{};
  std::array<double, 12> housing_peak_k{};
  std::array<double, 12> peak_torque{};
  result.available_torque_min_nm = std::numeric_limits<double>::infinity();
  for (int s = 0; s < 12; ++s) {
    energy_before[s] = servos.servo(s).electrical_energy_j;
    winding_peak_k[s] = servos.servo(s).winding_k;
    housing_peak_k[s] = servos.servo(s).housing_k;
  }

  WalkState walk_state = engine.initial_state();
  std::array<double, 12> from = stand.targets.as_array();
  std::array<double, 12> to = from;
  std::array<double, 12> interval_torque{};
  std::array<double, 12> interval_peak{};
  const double inverse_steps = 1.0 / steps_per_frame;
  long servo_steps = 0;
  long limited_steps = 0;

  const int stand_frames = static_cast<int>(std::lround(protocol.stand_s / frame_s));
  const double x_start = world.base_position_m().x();
  std::string end_reason;
  std::optional<double> fall_ends_s;

  for (long frame = 0; end_reason.empty() || fall_ends_s; ++frame) {
    // the next joint frame: stand, then walk toward the beacon
    from = to;
    if (frame >= stand_frames) {
      if (frame == stand_frames) laps.start(world.time_s());
      const Eigen::Vector3d pos = world.base_position_m();
      const double yaw = world.base_rpy_rad().z();
      const double bearing = std::atan2(beacon.y() - pos.y(), beacon.x() - pos.x());
      const double turn = engine.turn_for_heading_error(wrap_angle(bearing - yaw), protocol.steering_gain);
      const WalkFrame next = engine.advance(walk_state, turn);
      if (next.unreachable_count > 0) ++result.unreachable_targets;
      to = next.targets.as_array();
    }
    interval_torque.fill(0.0);
    interval_peak.fill(0.0);

    const std::span<const double> q = world.joint_positions();
    const std::span<const double> qd = world.joint_velocities();
    for (int k = 1; k <= steps_per_frame; ++k) {
      // joint servos limited by what each motor can deliver at its speed and temperature
      const double fraction = k * inverse_steps;
      for (int s = 0; s < 12; ++s) {
        const int j = joint[s];
        const double target_speed = (to[s] - from[s]) / frame_s;
        const ServoCommand command =
            servo_command(pd[s], servos.torque_limits(s, qd[j]), robot.params().torque_scale,
                          friction_nm[s], from[s] + fraction * (to[s] - from[s]), target_speed,
                          q[j], qd[j]);
        limited_steps += command.limited ? 1 : 0;
        world.set_joint_torque(j, command.joint_nm);
        // the gear train's torque at the physics rate: fatigue, heating, wear
        servos.sample(s, command.motor_nm, qd[j]);
        // the motor's torque over this step, at the speed it starts the step with
        interval_torque[s] += command.motor_nm * inverse_steps;
        interval_peak[s] = std::max(interval_peak[s], std::abs(command.motor_nm));
        result.mechanical_work_j += std::abs(command.motor_nm * qd[j]) * dt;
      }
      servo_steps += 12;
      world.step();
    }

    // the servo model over this joint frame, from its physics-step samples
    servos.advance(frame_s);
    for (int s = 0; s < 12; ++s) {
      winding_peak_k[s] = std::max(winding_peak_k[s], servos.servo(s).winding_k);
      housing_peak_k[s] = std::max(housing_peak_k[s], servos.servo(s).housing_k);
      peak_torque[s] = std::max(peak_torque[s], interval_peak[s]);
      result.available_torque_min_nm =
          std::min(result.available_torque_min_nm,
                   robot.params().torque_scale * servos.available_torque_nm(s, 0.0));
    }

    const double t = world.time_s();
    const Eigen::Vector3d pos = world.base_position_m();
    const double x = pos.x() - x_start;
    if (trace != nullptr) {
      TraceFrame f;
      f.time_s = t;
      const Eigen::Quaterniond orientation = world.base_orientation();
      f.base_pose = {pos.x(), pos.y(), pos.z(), orientation.x(), orientation.y(), orientation.z(),
                     orientation.w()};
      for (int s = 0; s < 12; ++s) {
        f.joint_rad[s] = q[joint[s]];
        f.target_rad[s] = to[s];
        f.joint_speed_rad_s[s] = qd[joint[s]];
        f.torque_nm[s] = interval_torque[s];
        f.winding_c[s] = servos.servo(s).winding_k - kZeroCelsiusK;
      }
      for (int leg = 0; leg < 4; ++leg) f.paw_contact[leg] = world.link_in_ground_contact(robot.paw_link(leg));
      trace->push_back(f);
    }

    // falls and blow-ups end the trial as results; a fall runs on until its impacts are over
    const physics::HealthReport report = health.check(world);
    if (fall_ends_s) {
      const bool numeric = report.status == physics::HealthStatus::kNotFinite ||
                           report.status == physics::HealthStatus::kRunaway;
      if (numeric || t >= *fall_ends_s) break;
      continue;
    }
    if (!report.ok()) {
      const bool numeric = report.status == physics::HealthStatus::kNotFinite ||
                           report.status == physics::HealthStatus::kRunaway;
      result.blew_up = numeric;
      result.fell = !numeric;
      result.fell_in_lap = result.fell && laps.timing() ? laps.lap() + 1 : 0;
      end_reason = numeric ? "blew-up" : "fell";
      if (numeric) break;
      fall_ends_s = t + kFallSettleS;
      continue;
    }

    // lap gates along the track, and the time limit of each segment
    if (frame >= stand_frames) {
      laps.update(t, x);
      if (laps.done()) {
        end_reason = "completed";
      } else if (laps.segment_elapsed_s(t) > protocol.lap_time_limit_s) {
        result.timed_out = true;
        end_reason = "timeout";
      }
    }
  }

  // speeds: the mean of the laps' speeds; a trial that did not finish its laps scores zero
  result.end_reason = end_reason;
  result.sim_time_s = world.time_s();
  const Eigen::Vector3d end = world.base_position_m();
  result.distance_m = end.x() - x_start;
  result.lateral_drift_m = std::abs(end.y());
  result.lap_times_s = laps.lap_times_s();
  result.laps_completed = static_cast<int>(result.lap_times_s.size());
  result.torque_limited_share = servo_steps > 0 ? double(limited_steps) / double(servo_steps) : 0.0;
  if (result.laps_completed == protocol.laps) {
    double measured = 0.0;
    double truth = 0.0;
    for (int i = 0; i < protocol.laps; ++i) {
      const double noise = i < static_cast<int>(conditions.lap_time_noise_s.size())
                               ? conditions.lap_time_noise_s[i] : 0.0;
      const double lap_time = std::max(result.lap_times_s[i] + noise, 1e-3);
      truth += protocol.lap_distance_m / result.lap_times_s[i];
      measured += protocol.lap_distance_m / lap_time;
      result.lap_times_s[i] = lap_time;
    }
    result.speed_cm_s = 100.0 * measured / protocol.laps;
    result.true_speed_cm_s = 100.0 * truth / protocol.laps;
  }

  // the servos' account of the trial
  result.life_used_max_low = servos.life_used_max(wear::Band::kLow);
  result.life_used_max_high = servos.life_used_max(wear::Band::kHigh);
  result.servos.resize(12);
  for (int s = 0; s < 12; ++s) {
    ServoTrialSummary& out = result.servos[s];
    out.joint = std::string(wear::kServoNames[s]);
    out.joint_type = std::string(wear::joint_type_name(robot.servo_table().joint_type(s)));
    out.winding_peak_c = winding_peak_k[s] - kZeroCelsiusK;
    out.housing_peak_c = housing_peak_k[s] - kZeroCelsiusK;
    const wear::ServoState& state = servos.servo(s);
    out.energy_j = state.electrical_energy_j - energy_before[s];
    out.peak_torque_nm = peak_torque[s];
    out.life_gear_wear = state.damage.gear_wear;
    out.life_gear_fatigue = state.damage.gear_fatigue;
    out.life_bearing = state.damage.bearing;
    out.life_brush = state.damage.brush;
    out.life_insulation = state.damage.insulation;
    out.life_used = servos.life_used(s);
    result.energy_j += out.energy_j;
    result.life_used_max = std::max(result.life_used_max, out.life_used);
    result.life_used_sum += out.life_used;
    result.winding_peak_c = std::max(result.winding_peak_c, out.winding_peak_c);
  }
  return result;
}

TrialConditions draw_conditions(const TrialNoise& noise, int laps, deal::Rng& rng) {
  TrialConditions c;
  c.start_yaw_rad = noise.start_yaw_sd_rad * deal::normal(rng);
  c.start_offset_m = noise.start_offset_sd_m * deal::normal(rng);
  c.friction_scale = std::clamp(1.0 + noise.friction_sd_fraction * deal::normal(rng), 0.5, 1.5);
  c.lap_time_noise_s.resize(static_cast<std::size_t>(laps));
  for (double& n : c.lap_time_noise_s) n = noise.lap_time_sd_s * deal::normal(rng);
  return c;
}

void write_trace_csv(const std::filesystem::path& path, const std::vector<TraceFrame>& trace) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::invalid_argument(path.string() + ": cannot write the trace");
  static constexpr std::array<const char*, 12> kJoints = {
      "legLF1", "legLF2", "legLF3", "legRF1", "legRF2", "legRF3",
      "legLH1", "legLH2", "legLH3", "legRH1", "legRH2", "legRH3"};
  out << "time_s,base_x_m,base_y_m,base_z_m,base_qx,base_qy,base_qz,base_qw";
  for (const char* prefix : {"q_rad", "target_rad", "speed_rad_s", "torque_nm", "winding_c"}) {
    for (const char* j : kJoints) out << "," << j << "_" << prefix;
  }
  out << ",paw_LF_contact,paw_RF_contact,paw_LH_contact,paw_RH_contact\n";
  out << std::setprecision(9);
  for (const TraceFrame& f : trace) {
    out << f.time_s;
    for (double v : f.base_pose) out << "," << v;
    for (const auto* block : {&f.joint_rad, &f.target_rad, &f.joint_speed_rad_s, &f.torque_nm, &f.winding_c}) {
      for (double v : *block) out << "," << v;
    }
    for (bool c : f.paw_contact) out << "," << (c ? 1 : 0);
    out << "\n";
  }
  if (!out) throw std::runtime_error(path.string() + ": write failed");
}

}  // namespace wearlab::aibo
