#include "physics/health.h"

#include <cmath>
#include <stdexcept>

#include "physics/world.h"

namespace wearlab::physics {

std::string_view health_status_name(HealthStatus status) {
  switch (status) {
    case HealthStatus::kOk:
      return "ok";
    case HealthStatus::kNotFinite:
      return "not_finite";
    case HealthStatus::kRunaway:
      return "runaway";
    case HealthStatus::kForbiddenContact:
      return "forbidden_contact";
    case HealthStatus::kTiltExceeded:
      return "tilt_exceeded";
  }
  return "unknown";
}

HealthMonitor::HealthMonitor(const RobotModel& model, HealthLimits limits)
    : model_(&model), limits_(std::move(limits)) {
  for (const std::string& name : limits_.forbidden_contact_links) {
    forbidden_links_.push_back(model.link_index(name));
  }
  auto require_positive = [](double value, const char* what) {
    if (!(value > 0.0)) {
      throw std::invalid_argument(std::string("health limits: ") + what + " = " +
                                  std::to_string(value) + "; expected > 0");
    }
  };
  require_positive(limits_.max_roll_rad, "max_roll_rad");
  require_positive(limits_.max_pitch_rad, "max_pitch_rad");
  require_positive(limits_.max_base_speed_m_s, "max_base_speed_m_s");
  require_positive(limits_.max_base_angular_speed_rad_s, "max_base_angular_speed_rad_s");
  require_positive(limits_.max_joint_speed, "max_joint_speed");
}

HealthReport HealthMonitor::check(const World& world) const {
  if (!world.state_finite()) return {HealthStatus::kNotFinite, -1, 0.0};

  // runaway speeds
  const double base_speed = world.base_linear_velocity_m_s().norm();
  if (base_speed > limits_.max_base_speed_m_s) return {HealthStatus::kRunaway, -1, base_speed};
  const double spin = world.base_angular_velocity_rad_s().norm();
  if (spin > limits_.max_base_angular_speed_rad_s) return {HealthStatus::kRunaway, -1, spin};
  const auto velocities = world.joint_velocities();
  for (std::size_t j = 0; j < velocities.size(); ++j) {
    if (std::abs(velocities[j]) > limits_.max_joint_speed) {
      return {HealthStatus::kRunaway, static_cast<int>(j), std::abs(velocities[j])};
    }
  }

  // links that must stay off the ground
  for (int link : forbidden_links_) {
    if (world.link_in_ground_contact(link)) return {HealthStatus::kForbiddenContact, link, 0.0};
  }

  // roll and pitch
  const Eigen::Vector3d rpy = world.base_rpy_rad();
  if (std::abs(rpy[0]) > limits_.max_roll_rad) return {HealthStatus::kTiltExceeded, 0, rpy[0]};
  if (std::abs(rpy[1]) > limits_.max_pitch_rad) return {HealthStatus::kTiltExceeded, 1, rpy[1]};
  return {};
}

std::string HealthMonitor::describe(const HealthReport& report) const {
  switch (report.status) {
    case HealthStatus::kOk:
      return "ok";
    case HealthStatus::kNotFinite:
      return "the simulation state is not finite";
    case HealthStatus::kRunaway:
      if (report.index >= 0) {
        return "joint '" + model_->actuated_joint(report.index).name + "' runs away at " +
               std::to_string(report.value);
      }
      return "the base runs away at " + std::to_string(report.value);
    case HealthStatus::kForbiddenContact:
      return "link '" + model_->links().at(static_cast<std::size_t>(report.index)).name +
             "' touches the ground";
    case HealthStatus::kTiltExceeded:
      return std::string(report.index == 0 ? "roll " : "pitch ") + std::to_string(report.value) +
             " rad exceeds its limit";
  }
  return "unknown";
}

HealthReport check_health(const World& world, const HealthLimits& limits) {
  return HealthMonitor(world.model(), limits).check(world);
}

}  // namespace wearlab::physics
