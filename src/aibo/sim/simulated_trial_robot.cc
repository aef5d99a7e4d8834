#include "aibo/sim/simulated_trial_robot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "aibo/walk/leg_kinematics.h"
#include "wear/motor.h"
#include "wear/units.h"

namespace wearlab::aibo {
namespace {

// the robot stands still once this long after being set down: the stance sag counts from here [s]
constexpr double kSettledAfterS = 0.5;
// a fall goes on this long after it is detected, so that its impacts load the servos [s]
constexpr double kFallSettleS = 1.0;

}  // namespace

SimulatedTrialRobot::SimulatedTrialRobot(const SimulatedRobotModel& robot, const WalkEngine& engine,
                                         const TrialConditions& conditions, const Course& course,
                                         wear::ServoBank& servos, WearFeedback wear_feedback,
                                         std::vector<TraceFrame>* trace)
    : robot_(robot),
      servos_(servos),
      trace_(trace),
      scene_(course),
      world_(robot.robot(), robot.world_settings(conditions.friction_scale),
             stand_start(robot, engine, conditions)),
      health_(robot.robot(), robot.health_limits()),
      commanded_height_m_(engine.parameters().body_height_m),
      commanded_pitch_rad_(engine.parameters().body_pitch_rad),
      pd_(robot.make_servos()),
      head_link_(robot.robot().find_link("head")) {
  steps_per_frame_ =
      physics_steps_per_frame(engine.options().frame_s, world_.settings().time_step_s, "trial");
  // joint servos; wear grows backlash and friction
  const bool worn = wear_feedback == WearFeedback::kOn;
  for (int s = 0; s < wear::kServoCount; ++s) {
    joint_[s] = robot.joint_of_servo(s);
    const wear::ServoParams& params = servos.table().params(s);
    friction_nm_[s] = worn ? servos.friction_nm(s) - params.friction_new_nm : 0.0;
    pd_[s].set_backlash_rad(worn ? servos.backlash_rad(s) : params.backlash_new_rad);
    account_.energy_before_j[s] = servos.servo(s).electrical_energy_j;
    account_.winding_peak_k[s] = servos.servo(s).winding_k;
    account_.housing_peak_k[s] = servos.servo(s).housing_k;
  }
  last_targets_ = engine.stand_frame().targets.as_array();
}

std::optional<SensorReadings> SimulatedTrialRobot::start(RobotFault&) {
  return readings();
}

std::optional<SensorReadings> SimulatedTrialRobot::apply_frame(const FrameCommand& command,
                                                               RobotFault& fault) {
  double energy_before_j = 0.0;
  for (int s = 0; s < wear::kServoCount; ++s)
    energy_before_j += servos_.servo(s).electrical_energy_j;
  const Eigen::Vector3d velocity_before = world_.base_linear_velocity_m_s();

  step_frame_with_servos(last_targets_, command.targets);
  last_targets_ = command.targets;
  frame_acceleration_m_s2_ = (world_.base_linear_velocity_m_s() - velocity_before) /
                             (steps_per_frame_ * world_.settings().time_step_s);

  double energy_after_j = 0.0;
  for (int s = 0; s < wear::kServoCount; ++s)
    energy_after_j += servos_.servo(s).electrical_energy_j;
  account_frame();
  record_frame(command, energy_after_j - energy_before_j);

  const physics::HealthReport report = health_.check(world_);
  if (report.status == physics::HealthStatus::kNotFinite ||
      report.status == physics::HealthStatus::kRunaway) {
    fault = {"the physics produced non-finite or runaway motion", false, true};
    return std::nullopt;
  }
  SensorReadings r = readings();
  r.fallen = !report.ok();
  fallen_ = r.fallen;
  return r;
}

void SimulatedTrialRobot::stop(bool) {
  if (!fallen_) return;
  const double frame_s = steps_per_frame_ * world_.settings().time_step_s;
  const int frames = static_cast<int>(std::lround(kFallSettleS / frame_s));
  for (int k = 0; k < frames; ++k) {
    step_frame_with_servos(last_targets_, last_targets_);
    account_frame();
    const physics::HealthStatus status = health_.check(world_).status;
    if (status == physics::HealthStatus::kNotFinite || status == physics::HealthStatus::kRunaway) {
      break;
    }
  }
}

void SimulatedTrialRobot::step_frame_with_servos(const LegJoints& from, const LegJoints& to) {
  const double dt = world_.settings().time_step_s;
  const double frame_s = steps_per_frame_ * dt;
  const double inverse_steps = 1.0 / steps_per_frame_;
  const double torque_scale = robot_.params().torque_scale;
  interval_torque_.fill(0.0);
  interval_peak_.fill(0.0);
  speed_peak_.fill(0.0);
  frame_limited_steps_.fill(0);
  frame_ground_.fill(GroundImpulse{});
  const std::span<const double> q = world_.joint_positions();
  const std::span<const double> qd = world_.joint_velocities();
  for (int k = 1; k <= steps_per_frame_; ++k) {
    // joint servos limited by what each motor can deliver at its speed and temperature
    const double fraction = k * inverse_steps;
    for (int s = 0; s < wear::kServoCount; ++s) {
      const int j = joint_[s];
      const wear::TorqueLimits limits = servos_.torque_limits(s, qd[j]);
      const ServoCommand command = command_servo(pd_[s], limits, torque_scale, friction_nm_[s],
                                                 from[s] + fraction * (to[s] - from[s]),
                                                 (to[s] - from[s]) / frame_s, q[j], qd[j]);
      frame_limited_steps_[s] += command.limited ? 1 : 0;
      world_.set_joint_torque(j, command.joint_nm);
      step_motor_nm_[s] = command.motor_nm;
      // the motor's torque over this step, at the speed it starts the step with
      interval_torque_[s] += command.motor_nm * inverse_steps;
      interval_peak_[s] = std::max(interval_peak_[s], std::abs(command.motor_nm));
      account_.mechanical_work_j += std::abs(command.motor_nm * qd[j]) * dt;
      duty_[s] = servo_duty(command.motor_nm, torque_scale * limits.drive_nm);
    }
    world_.step();
    if (trace_ != nullptr) accumulate_ground_impulse(dt);
    // the servo model at the physics rate
    sample_servo_step(servos_, world_, joint_, step_motor_nm_);
    for (int s = 0; s < wear::kServoCount; ++s) {
      speed_peak_[s] = std::max(speed_peak_[s], std::abs(qd[joint_[s]]));
    }
  }
  // the servo model over this joint frame, from its physics-step samples
  servos_.advance(frame_s);
}

// this step's normal and friction impulses of the ground per paw and on the other links, with
// the normal impulse's moment
void SimulatedTrialRobot::accumulate_ground_impulse(double dt_s) {
  const std::span<const std::uint8_t> contacts = world_.ground_contacts();
  for (int link = 0; link < static_cast<int>(contacts.size()); ++link) {
    if (contacts[static_cast<std::size_t>(link)] == 0) continue;
    const int leg = robot_.leg_of_paw_link(link);
    const int slot = leg >= 0 ? leg : kLegCount;  // kLegCount: the other links' slot
    const double impulse_n_s = world_.link_ground_normal_force_n(link) * dt_s;
    frame_ground_[slot].impulse_n_s += impulse_n_s;
    frame_ground_[slot].moment_n_s_m += impulse_n_s * world_.link_ground_pressure_centre_m(link);
    frame_ground_[slot].friction_n_s += world_.link_ground_friction_force_n(link) * dt_s;
  }
}

// the servos' peaks and the smallest holding torque after a frame
void SimulatedTrialRobot::account_frame() {
  account_.servo_steps += long{wear::kServoCount} * steps_per_frame_;
  for (int steps : frame_limited_steps_) account_.limited_steps += steps;
  for (int s = 0; s < wear::kServoCount; ++s) {
    account_.winding_peak_k[s] = std::max(account_.winding_peak_k[s], servos_.servo(s).winding_k);
    account_.housing_peak_k[s] = std::max(account_.housing_peak_k[s], servos_.servo(s).housing_k);
    account_.peak_torque_nm[s] = std::max(account_.peak_torque_nm[s], interval_peak_[s]);
    account_.available_torque_min_nm =
        std::min(account_.available_torque_min_nm,
                 robot_.params().torque_scale * servos_.available_torque_nm(s, 0.0));
  }
}

// the frame's plausibility record and, if asked, its trace row
void SimulatedTrialRobot::record_frame(const FrameCommand& command, double energy_j) {
  const Eigen::Vector3d pos = world_.base_position_m();
  PlausibilityFrame p;
  p.walking = command.phase == TrialPhase::kWalk || command.phase == TrialPhase::kTurn;
  p.standing = command.phase == TrialPhase::kStand && world_.time_s() >= kSettledAfterS;
  p.intended_stance = command.in_stance;
  for (int leg = 0; leg < 4; ++leg) {
    p.paw_contact[leg] = world_.link_in_ground_contact(robot_.paw_link(leg));
    const Eigen::Isometry3d paw = world_.link_pose(robot_.paw_link(leg));
    p.paw_clearance_m[leg] = paw.translation().z() - paw_radius_m();
    if (!plausibility_.empty())
      p.paw_contact_travel_m[leg] =
          contact_point_travel_m(last_paw_pose_[leg], paw, paw_radius_m());
    last_paw_pose_[leg] = paw;
  }
  const std::span<const std::uint8_t> contacts = world_.ground_contacts();
  for (int link = 0; link < static_cast<int>(contacts.size()); ++link) {
    if (contacts[static_cast<std::size_t>(link)] == 0) continue;
    const double force_n = world_.link_ground_normal_force_n(link);
    p.ground_normal_force_n += force_n;
    if (robot_.leg_of_paw_link(link) >= 0) continue;
    p.non_paw_contact = true;
    p.non_paw_normal_force_n += force_n;
  }
  for (int s = 0; s < wear::kServoCount; ++s) {
    p.joint_speed_peak_rad_s[s] = speed_peak_[s];
    p.no_load_speed_rad_s[s] =
        wear::no_load_speed_rad_s(servos_.table().params(s), servos_.servo(s).winding_k);
  }
  p.servo_steps = wear::kServoCount * steps_per_frame_;
  for (int steps : frame_limited_steps_) p.torque_limited_steps += steps;
  p.body_height_m = pos.z();
  p.commanded_height_m = commanded_height_m_;
  p.base_xy_m[0] = pos.x();
  p.base_xy_m[1] = pos.y();
  p.electrical_energy_j = energy_j;
  if (!plausibility_.empty()) {
    account_.walked_m += std::hypot(pos.x() - plausibility_.back().base_xy_m[0],
                                    pos.y() - plausibility_.back().base_xy_m[1]);
  }
  plausibility_.push_back(p);
  if (trace_ != nullptr) trace_->push_back(trace_row(command, p));
}

// the frame's trace row, after its plausibility record `p`
TraceFrame SimulatedTrialRobot::trace_row(const FrameCommand& command,
                                          const PlausibilityFrame& p) const {
  const Eigen::Vector3d pos = world_.base_position_m();
  const std::span<const double> q = world_.joint_positions();
  TraceFrame f;
  f.time_s = world_.time_s();
  const Eigen::Quaterniond o = world_.base_orientation();
  f.base_pose = {pos.x(), pos.y(), pos.z(), o.x(), o.y(), o.z(), o.w()};
  for (int s = 0; s < wear::kServoCount; ++s) {
    f.joint_rad[s] = q[joint_[s]];
    f.target_rad[s] = command.targets[s];
    f.joint_speed_rad_s[s] = world_.joint_velocities()[joint_[s]];
    f.torque_nm[s] = interval_torque_[s];
    f.winding_c[s] = servos_.servo(s).winding_k - wear::kZeroCelsiusK;
    f.life_used[s] = servos_.life_used(s);
    f.torque_limited_share[s] = double(frame_limited_steps_[s]) / double(steps_per_frame_);
  }
  f.paw_contact = p.paw_contact;
  f.paw_stance = p.intended_stance;
  for (int leg = 0; leg < 4; ++leg) {
    const Eigen::Vector3d paw = last_paw_pose_[leg].translation();  // this frame's, set above
    f.paw_position_m[leg] = {paw.x(), paw.y(), paw.z()};
    f.paw_normal_force_n[leg] = world_.link_ground_normal_force_n(robot_.paw_link(leg));
    const bool held = p.paw_contact[leg] && plausibility_.size() >= 2 &&
                      plausibility_[plausibility_.size() - 2].paw_contact[leg];
    f.paw_slip_m[leg] = held ? p.paw_contact_travel_m[leg] : 0.0;
  }
  const Eigen::Vector3d com = world_.centre_of_mass_m();
  f.com_m = {com.x(), com.y(), com.z()};
  for (int slot = 0; slot <= kLegCount; ++slot) {
    const GroundImpulse& g = frame_ground_[slot];
    const Eigen::Vector3d centre = g.impulse_n_s > 0.0
                                       ? Eigen::Vector3d(g.moment_n_s_m / g.impulse_n_s)
                                       : Eigen::Vector3d::Zero();
    f.ground_impulse_n_s[slot] = g.impulse_n_s;
    f.ground_pressure_centre_m[slot] = {centre.x(), centre.y()};
    f.ground_friction_n_s[slot] = {g.friction_n_s.x(), g.friction_n_s.y()};
  }
  const Eigen::Vector3d velocity = world_.linear_momentum_kg_m_s() / robot_.robot().total_mass_kg();
  f.com_velocity_m_s = {velocity.x(), velocity.y(), velocity.z()};
  const Eigen::Vector3d spin = world_.angular_momentum_kg_m2_s();
  f.angular_momentum_kg_m2_s = {spin.x(), spin.y(), spin.z()};
  f.commanded_height_m = commanded_height_m_;
  f.commanded_pitch_rad = commanded_pitch_rad_;
  f.phase = command.phase;
  return f;
}

SensorReadings SimulatedTrialRobot::readings() const {
  SensorReadings r;
  r.time_s = world_.time_s();
  const std::span<const double> q = world_.joint_positions();
  for (int s = 0; s < wear::kServoCount; ++s) {
    r.joint_rad[s] = q[joint_[s]];
    r.pwm_duty[s] = duty_[s];
  }
  // accelerometer: specific force over the last frame, in the body frame
  const Eigen::Matrix3d body_to_world = world_.base_rotation();
  const Eigen::Vector3d specific =
      body_to_world.transpose() * (frame_acceleration_m_s2_ - world_.settings().gravity_m_s2);
  r.accel_m_s2 = {specific.x(), specific.y(), specific.z()};
  for (int leg = 0; leg < 4; ++leg)
    r.paw_switch[leg] = world_.link_in_ground_contact(robot_.paw_link(leg));

  const Eigen::Isometry3d body = world_.link_pose(robot_.body_link());
  const InfraredReadings ir = read_infrared(scene_, body, world_.link_pose(head_link_));
  r.ir_chest_m = ir.chest_m;
  r.ir_head_near_m = ir.head_near_m;
  r.ir_head_far_m = ir.head_far_m;

  // the box ahead as the robot's colour recognition would see it
  const Eigen::Vector3d forward = body.linear().col(0);
  const double heading = std::atan2(forward.y(), forward.x());
  const Eigen::Vector2d position = body.translation().head<2>();
  const Eigen::Vector2d to_box = scene_.box_ahead_m(position, heading) - position;
  r.box_bearing_rad = wrap_angle(std::atan2(to_box.y(), to_box.x()) - heading);
  return r;
}

}  // namespace wearlab::aibo
