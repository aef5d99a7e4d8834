#pragma once
/// A simulated ERS-7 driven frame by frame from outside, as a real robot is driven over its
/// network link: joint targets in, sensor readings out. It backs the loopback robot
/// (`wearlab aibo serve-sim`). The course is the thesis's (§3.3.1): two boxes facing each
/// other across the track, the robot starting at the first end point, facing the
/// second box.

#include <array>
#include <memory>

#include <Eigen/Core>

#include "aibo/sim/simulated_robot.h"
#include "aibo/sim/trial.h"

namespace wearlab::aibo {

/// What the ERS-7's sensors report at one instant (aibo-ers7.md §2).
struct SensorReadings {
  double time_s = 0.0;                     ///< simulated time since start [s]
  std::array<double, 12> joint_rad{};      ///< measured leg joint angles, URBI order [rad]
  std::array<double, 12> pwm_duty{};       ///< servo duty in [-1, 1] (torque / available torque)
  std::array<double, 3> accel_m_s2{};      ///< body accelerometer, body frame, incl. gravity [m/s²]
  std::array<bool, 4> paw_switch{};        ///< paw contact switches LF, RF, LH, RH
  double ir_chest_m = 0.9;                 ///< chest IR distance to what is ahead, clipped 0.1–0.9 [m]
  double ir_head_near_m = 0.5;             ///< head near IR, clipped 0.05–0.5 [m]
  double ir_head_far_m = 1.5;              ///< head far IR, clipped 0.2–1.5 [m]
  bool fallen = false;                     ///< the body lies on the ground
};

/// The simulated course: the two boxes that end each lap. The robot's body-frame origin starts
/// at the first end point, midway across the track, heading at the second box; each end point
/// lies (box_gap_m - end_point_gap_m) / 2 in front of its box's facing side.
struct Course {
  double box_gap_m = 2.2;       ///< distance between the boxes' facing sides [m] (thesis §3.3.1)
  double box_width_m = 0.15;    ///< across the track [m]
  double box_length_m = 0.25;   ///< along the track [m]
  double end_point_gap_m = 1.8; ///< distance between the two end points (a lap) [m] (thesis §3.3.1)
};

/// Distance [m] along the horizontal ray from `origin_m` (x, y on the ground) in the direction
/// `heading_rad` (from the track's x axis) to the nearer facing side or edge of the course's
/// boxes, the course placed as in Course; +inf when the ray misses both boxes.
double course_ray_distance_m(const Course& course, const Eigen::Vector2d& origin_m, double heading_rad);

/// A live simulation: owns its physics world and servo state. The robot starts in the stand pose
/// of the `default` gait preset with its motors on, holding that pose; the servo law is the
/// trial's (`servo_command`) with a step target (target speed 0), and the servo bank advances
/// every 8 ms joint frame.
class LiveSimulation {
 public:
  /// Places the robot in the stand pose at the first end point, facing the second box.
  LiveSimulation(const SimulatedRobotModel& robot, const Course& course,
                 const TrialConditions& conditions);
  ~LiveSimulation();
  LiveSimulation(LiveSimulation&&) noexcept;
  LiveSimulation& operator=(LiveSimulation&&) noexcept;
  LiveSimulation(const LiveSimulation&) = delete;
  LiveSimulation& operator=(const LiveSimulation&) = delete;

  /// Sets the target of one leg joint (URBI order 0..11) [rad]; clamped to the joint's limits.
  /// Throws std::invalid_argument for a joint outside 0..11 or a non-finite target.
  void set_joint_target(int joint, double target_rad);
  /// Powers the leg motors on or off (off: no torque, the robot sags).
  void set_motors(bool on);
  /// Advances the simulation by `dt_s` (a whole number of physics steps); throws
  /// std::invalid_argument otherwise.
  void advance(double dt_s);
  /// The sensors now.
  SensorReadings sensors() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace wearlab::aibo
