#include "physics/stand_check.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "physics/health.h"
#include "physics/pd_servo.h"

namespace wearlab::physics {
namespace {

constexpr double kGravity_m_s2 = 9.81;

// lowest point of a collision geometry in the world [m], its link at `link_pose`
double lowest_z_m(const Geometry& geometry, const Eigen::Isometry3d& link_pose) {
  const Eigen::Isometry3d pose = link_pose * geometry.origin;
  const Eigen::Matrix3d& r = pose.linear();
  const double centre_z = pose.translation().z();
  switch (geometry.type) {
    case GeometryType::kSphere:
      return centre_z - geometry.radius_m;
    case GeometryType::kBox: {
      const Eigen::Vector3d half = 0.5 * geometry.box_size_m;
      return centre_z - (std::abs(r(2, 0)) * half.x() + std::abs(r(2, 1)) * half.y() +
                         std::abs(r(2, 2)) * half.z());
    }
    case GeometryType::kCylinder: {
      const double axis_z = std::abs(r(2, 2));
      return centre_z - (axis_z * 0.5 * geometry.length_m +
                         std::sqrt(std::max(0.0, 1.0 - axis_z * axis_z)) * geometry.radius_m);
    }
    case GeometryType::kMesh: {
      double lowest = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3d& v : geometry.hull_vertices_m)
        lowest = std::min(lowest, (pose * v).z());
      return lowest;
    }
  }
  return centre_z;
}

}  // namespace

StandGains stand_gains(double mass_kg, double height_m, double time_step_s) {
  const double lever_m = std::max(height_m, 0.05);
  StandGains gains;
  gains.stiffness_nm_rad = 20.0 * mass_kg * kGravity_m_s2 * lever_m;
  gains.damping_nm_s_rad = std::sqrt(gains.stiffness_nm_rad * mass_kg) * lever_m;
  gains.armature_kg_m2 = 2.0 * gains.damping_nm_s_rad * time_step_s;
  return gains;
}

StandReport run_stand(const RobotModel& model, const StandOptions& options) {
  if (!(options.duration_s > 0.0) || !(options.clearance_m >= 0.0) ||
      !(options.max_tilt_rad > 0.0)) {
    throw std::invalid_argument("stand options: duration_s, clearance_m, max_tilt_rad = " +
                                std::to_string(options.duration_s) + ", " +
                                std::to_string(options.clearance_m) + ", " +
                                std::to_string(options.max_tilt_rad) + "; expected > 0, >= 0, > 0");
  }
  StandReport report;
  for (int j = 0; j < model.num_actuated(); ++j) {
    const Joint& joint = model.actuated_joint(j);
    report.pose.push_back(std::clamp(0.0, joint.lower, joint.upper));
  }

  // place the robot so that its lowest collision point is `clearance_m` above the floor
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  if (!model.fixed_base()) {
    WorldSettings probe_settings = options.settings;
    probe_settings.self_collision = SelfCollision::kOff;
    const World probe(model, probe_settings, InitialState{.joint_positions = report.pose});
    double lowest_m = std::numeric_limits<double>::infinity();
    for (std::size_t l = 0; l < model.links().size(); ++l) {
      for (const Geometry& geometry : model.links()[l].collisions) {
        lowest_m = std::min(lowest_m, lowest_z_m(geometry, probe.link_pose(static_cast<int>(l))));
      }
    }
    if (std::isfinite(lowest_m)) start.z() = options.clearance_m - lowest_m;
  }

  const int n = model.num_actuated();
  const StandGains gains =
      stand_gains(model.total_mass_kg(), start.z(), options.settings.time_step_s);
  WorldSettings settings = options.settings;
  settings.joint_armature_kg_m2.assign(static_cast<std::size_t>(n), gains.armature_kg_m2);
  settings.joint_gear_torque_limit_nm.clear();
  World world(model, settings,
              InitialState{.base_position_m = start, .joint_positions = report.pose});
  report.world_warnings = world.warnings();

  HealthLimits limits;
  limits.max_roll_rad = options.max_tilt_rad;
  limits.max_pitch_rad = options.max_tilt_rad;
  for (int l : model.bodies()[0].links) {
    if (!model.links()[l].collisions.empty())
      limits.forbidden_contact_links.push_back(model.links()[l].name);
  }
  const HealthMonitor monitor(model, limits);

  std::vector<PdServo> servos;
  for (int j = 0; j < n; ++j) {
    servos.push_back(PdServo::for_joint(model.actuated_joint(j), gains.stiffness_nm_rad,
                                        gains.damping_nm_s_rad));
  }
  report.base_height_start_m = world.base_position_m().z();
  report.steps = static_cast<int>(std::lround(options.duration_s / settings.time_step_s));
  const auto began = std::chrono::steady_clock::now();
  for (int k = 0; k < report.steps; ++k) {
    for (int j = 0; j < n; ++j) {
      world.set_joint_torque(j, servos[static_cast<std::size_t>(j)].torque_nm(
                                    report.pose[static_cast<std::size_t>(j)], 0.0,
                                    world.joint_position(j), world.joint_velocity(j)));
    }
    world.step();
    const HealthReport health = monitor.check(world);
    if (report.healthy && !health.ok()) {
      report.healthy = false;
      report.problem = monitor.describe(health) + " at " + std::to_string(world.time_s()) + " s";
    }
  }
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  report.steps_per_s = elapsed_s > 0.0 ? report.steps / elapsed_s : 0.0;
  report.base_height_end_m = world.base_position_m().z();
  report.duration_s = world.time_s();
  report.step_warnings = world.step_warnings();
  return report;
}

}  // namespace wearlab::physics
