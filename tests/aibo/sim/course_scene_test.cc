#include "aibo/sim/course_scene.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace wearlab::aibo {
namespace {

// Bullet's ray test finds each box's facing side where the course geometry puts it.
TEST(CourseScene, RaysHitFacingSidesAtCourseDistances) {
  const CourseScene scene{Course{}};
  const Eigen::Vector3d origin(0.0, 0.0, 0.1);
  // second box: box_gap - start_gap = 2.0 m ahead; first box: start_gap = 0.2 m behind
  EXPECT_NEAR(scene.ray_distance_m(origin, Eigen::Vector3d::UnitX(), 5.0), 2.0, 1e-4);
  EXPECT_NEAR(scene.ray_distance_m(origin, -Eigen::Vector3d::UnitX(), 5.0), 0.2, 1e-4);
  // beside the boxes (width 0.15 m), above them (0.4 m), or short of them: a miss
  EXPECT_TRUE(std::isinf(scene.ray_distance_m({0.0, 0.1, 0.1}, Eigen::Vector3d::UnitX(), 5.0)));
  EXPECT_TRUE(std::isinf(scene.ray_distance_m({0.0, 0.0, 0.45}, Eigen::Vector3d::UnitX(), 5.0)));
  EXPECT_TRUE(std::isinf(scene.ray_distance_m(origin, Eigen::Vector3d::UnitX(), 1.5)));
  // a ray at 45° from 0.1 m before the second box's face hits it after 0.1·√2 m
  const Eigen::Vector3d slanted = Eigen::Vector3d(1.0, 0.0, 1.0).normalized();
  EXPECT_NEAR(scene.ray_distance_m({1.9, 0.0, 0.1}, slanted, 1.0), 0.1 * std::numbers::sqrt2, 1e-4);
}

// The box ahead is the one in the robot's heading.
TEST(CourseScene, BoxAheadFollowsHeading) {
  const CourseScene scene{Course{}};
  EXPECT_NEAR(scene.box_ahead_m({0.5, 0.0}, 0.1).x(), 2.0, 1e-12);
  EXPECT_NEAR(scene.box_ahead_m({0.5, 0.0}, std::numbers::pi - 0.1).x(), -0.2, 1e-12);
}

// The chest sensor sits 109.136 mm ahead of the body origin: its reading is the face
// distance less that offset, clipped to 0.1–0.9 m; the head reads its near/far ranges.
TEST(CourseScene, ChestInfraredReadsFromItsSensorPose) {
  const CourseScene scene{Course{}};
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.translation() = Eigen::Vector3d(1.5, 0.0, 0.1);
  const Eigen::Isometry3d head = body;
  const InfraredReadings near_box = read_infrared(scene, body, head);
  EXPECT_NEAR(near_box.chest_m, 0.5 - kChestIrForwardM, 1e-4);
  EXPECT_NEAR(near_box.head_near_m, 0.5 - 0.08106, 1e-4);  // the head IR 81.06 mm ahead
  body.translation().x() = 0.0;
  const InfraredReadings far = read_infrared(scene, body, body);
  EXPECT_DOUBLE_EQ(far.chest_m, 0.9);
  EXPECT_DOUBLE_EQ(far.head_far_m, 1.5);
}

}  // namespace
}  // namespace wearlab::aibo
