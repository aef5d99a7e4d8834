#pragma once
/// Fall and blow-up detection as data: a check of a `World`'s state that returns a status and
/// never throws or stops the run.

#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace wearlab::physics {

class RobotModel;
class World;

/// Outcome of a health check, most severe first.
enum class HealthStatus {
  /// Nothing wrong.
  kOk,
  /// A position or velocity is NaN or infinite.
  kNotFinite,
  /// A speed exceeds its runaway limit (the simulation is blowing up).
  kRunaway,
  /// A link that must not touch the ground does (e.g. the trunk or head: a fall).
  kForbiddenContact,
  /// The base rolled or pitched beyond its limit (a fall).
  kTiltExceeded,
};

/// Name of a status, e.g. "forbidden_contact".
std::string_view health_status_name(HealthStatus status);

/// What the monitor watches, with limits.
struct HealthLimits {
  /// URDF names of the links that must never touch the ground.
  std::vector<std::string> forbidden_contact_links{};
  /// Largest |roll| of the base [rad].
  double max_roll_rad = std::numeric_limits<double>::infinity();
  /// Largest |pitch| of the base [rad].
  double max_pitch_rad = std::numeric_limits<double>::infinity();
  /// Largest speed of the base's root-link origin [m/s].
  double max_base_speed_m_s = 100.0;
  /// Largest angular speed of the base [rad/s].
  double max_base_angular_speed_rad_s = 1000.0;
  /// Largest |q̇| of any joint [rad/s] or [m/s].
  double max_joint_speed = 1000.0;
};

/// Result of one check.
struct HealthReport {
  /// The most severe problem found.
  HealthStatus status = HealthStatus::kOk;
  /// For kForbiddenContact: index in `RobotModel::links()` of the link on the ground; for
  /// kRunaway of a joint: its position in `actuated_joints()`; for kTiltExceeded: 0 roll,
  /// 1 pitch; otherwise -1.
  int index = -1;
  /// The offending value: roll or pitch [rad], a speed [m/s], [rad/s]; 0 otherwise.
  double value = 0.0;
  /// True when status is kOk.
  bool ok() const { return status == HealthStatus::kOk; }
};

/// Checks a world against limits; the link names are resolved once, at construction.
class HealthMonitor {
 public:
  /// @throws std::invalid_argument when a link name is unknown to `model` or a limit is not
  ///   positive.
  HealthMonitor(const RobotModel& model, HealthLimits limits);

  /// The limits this monitor checks.
  const HealthLimits& limits() const { return limits_; }

  /// Checks, in order of severity: finiteness, runaway speeds, forbidden ground contacts, roll
  /// and pitch. Never throws; does not allocate.
  HealthReport check(const World& world) const;

  /// A sentence describing a report, naming the link or joint, e.g. "link 'head' touches the
  /// ground".
  std::string describe(const HealthReport& report) const;

 private:
  const RobotModel* model_;
  HealthLimits limits_;
  std::vector<int> forbidden_links_;
};

/// One-off check, equivalent to `HealthMonitor(world.model(), limits).check(world)`.
/// @throws std::invalid_argument for unknown link names (never for the state).
HealthReport check_health(const World& world, const HealthLimits& limits);

}  // namespace wearlab::physics
