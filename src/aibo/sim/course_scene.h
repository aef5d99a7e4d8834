#pragma once
/// The course's two boxes as Bullet collision objects, for the simulated infrared sensors: a
/// ray from a sensor's pose along its axis, tested against the boxes with Bullet's ray test
/// (btCollisionWorld::rayTest). The boxes stand apart from the robot's physics world: the
/// protocol stops the robot at least the stop distance before a box, so nothing touches them.

#include <memory>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "aibo/protocol/course.h"

namespace wearlab::aibo {

/// The boxes of a course, placed in the course frame of course.h.
class CourseScene {
 public:
  /// Throws std::invalid_argument for an invalid course (validate_course).
  explicit CourseScene(const Course& course);
  ~CourseScene();
  CourseScene(CourseScene&&) noexcept;
  CourseScene& operator=(CourseScene&&) noexcept;
  CourseScene(const CourseScene&) = delete;
  CourseScene& operator=(const CourseScene&) = delete;

  const Course& course() const;

  /// Distance [m] from `origin_m` along the unit `direction` to the nearest box surface, or
  /// +inf when the ray misses both boxes within `max_m` [m].
  double ray_distance_m(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& direction,
                        double max_m) const;

  /// Centre of the facing side of the box that lies ahead of `position_m` (x, y) for a robot
  /// heading `heading_rad` (the box with the smaller bearing) [m].
  Eigen::Vector2d box_ahead_m(const Eigen::Vector2d& position_m, double heading_rad) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The ERS-7's three infrared distance sensors, clipped to their ranges [m].
struct InfraredReadings {
  double chest_m = 0.9;      ///< chest, 0.1–0.9 m
  double head_near_m = 0.5;  ///< head near, 0.05–0.5 m
  double head_far_m = 1.5;   ///< head far, 0.2–1.5 m
};

/// The infrared sensors' readings for the body and head link poses (world frame): horizontal
/// rays from each sensor's position along its link's heading against the course's boxes (nothing in
/// range reads the range's maximum). Poses and ranges: aibo-ers7.md §1.2 [TK-KIN] (chest
/// 109.136 mm ahead, 3.384 mm below the body origin; head IR 81.06 mm ahead of the head-tilt
/// axis) and §2 [SONY-MI7 3.2.5]. That the sensors look along their links' x axes is an
/// assumption (Tekkotsu gives the frames' positions, not their aim), and so is their
/// horizontal aim.
InfraredReadings read_infrared(const CourseScene& scene, const Eigen::Isometry3d& body_pose,
                               const Eigen::Isometry3d& head_pose);

}  // namespace wearlab::aibo
