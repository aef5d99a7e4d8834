#include "aibo/sim/course_scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>

#include "aibo/walk/leg_kinematics.h"

namespace wearlab::aibo {
namespace {

// sensor poses in their links (aibo-ers7.md §1.2) and ranges (§2) [m]
const Eigen::Vector3d kChestIrInBodyM(kChestIrForwardM, 0.0, -kChestIrBelowM);
const Eigen::Vector3d kHeadIrInHeadM(0.08106, 0.0, 0.0);
constexpr double kChestMinM = 0.1;
constexpr double kChestMaxM = 0.9;
constexpr double kHeadNearMinM = 0.05;
constexpr double kHeadNearMaxM = 0.5;
constexpr double kHeadFarMinM = 0.2;
constexpr double kHeadFarMaxM = 1.5;

}  // namespace

struct CourseScene::Impl {
  explicit Impl(const Course& c)
      : course(c),
        dispatcher(&configuration),
        world(&dispatcher, &broadphase, &configuration),
        shape(btVector3(btScalar(0.5 * c.box_length_m), btScalar(0.5 * c.box_width_m),
                        btScalar(0.5 * c.box_height_m))) {
    // facing sides at x = -start_gap (first box, behind the start) and box_gap - start_gap
    const double half_length = 0.5 * c.box_length_m;
    faces_x[0] = -c.start_gap_m;
    faces_x[1] = c.box_gap_m - c.start_gap_m;
    const std::array<double, 2> centre_x = {faces_x[0] - half_length, faces_x[1] + half_length};
    for (int b = 0; b < 2; ++b) {
      boxes[b].setCollisionShape(&shape);
      boxes[b].setWorldTransform(
          btTransform(btQuaternion::getIdentity(),
                      btVector3(btScalar(centre_x[b]), 0, btScalar(0.5 * c.box_height_m))));
      world.addCollisionObject(&boxes[b]);
    }
    world.updateAabbs();
  }
  ~Impl() {
    for (auto& box : boxes) world.removeCollisionObject(&box);
  }

  Course course;
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  btCollisionWorld world;
  btBoxShape shape;
  std::array<btCollisionObject, 2> boxes;
  std::array<double, 2> faces_x{};
};

CourseScene::CourseScene(const Course& course) {
  validate_course(course);
  impl_ = std::make_unique<Impl>(course);
}

CourseScene::~CourseScene() = default;
CourseScene::CourseScene(CourseScene&&) noexcept = default;
CourseScene& CourseScene::operator=(CourseScene&&) noexcept = default;

const Course& CourseScene::course() const {
  return impl_->course;
}

double CourseScene::ray_distance_m(const Eigen::Vector3d& origin_m,
                                   const Eigen::Vector3d& direction, double max_m) const {
  const Eigen::Vector3d to = origin_m + max_m * direction.normalized();
  const btVector3 from_bt(btScalar(origin_m.x()), btScalar(origin_m.y()), btScalar(origin_m.z()));
  const btVector3 to_bt(btScalar(to.x()), btScalar(to.y()), btScalar(to.z()));
  btCollisionWorld::ClosestRayResultCallback hit(from_bt, to_bt);
  impl_->world.rayTest(from_bt, to_bt, hit);
  if (!hit.hasHit()) return std::numeric_limits<double>::infinity();
  return static_cast<double>(hit.m_closestHitFraction) * max_m;
}

Eigen::Vector2d CourseScene::box_ahead_m(const Eigen::Vector2d& position_m,
                                         double heading_rad) const {
  Eigen::Vector2d best(impl_->faces_x[1], 0.0);
  double best_bearing = std::numeric_limits<double>::infinity();
  for (double face_x : impl_->faces_x) {
    const Eigen::Vector2d face(face_x, 0.0);
    const Eigen::Vector2d d = face - position_m;
    const double bearing = std::abs(wrap_angle(std::atan2(d.y(), d.x()) - heading_rad));
    if (bearing < best_bearing) {
      best_bearing = bearing;
      best = face;
    }
  }
  return best;
}

InfraredReadings read_infrared(const CourseScene& scene, const Eigen::Isometry3d& body_pose,
                               const Eigen::Isometry3d& head_pose) {
  // a horizontal ray along the link's heading (the body pitches ~9° nose-down standing: along
  // its axis the chest ray would meet the floor ~0.6 m ahead, which the range data do not show)
  const auto ray = [&](const Eigen::Isometry3d& pose, const Eigen::Vector3d& offset_m,
                       double max_m) {
    const Eigen::Vector3d forward = pose.linear().col(0);
    const Eigen::Vector3d heading(forward.x(), forward.y(), 0.0);
    return scene.ray_distance_m(pose * offset_m, heading.normalized(), max_m);
  };
  InfraredReadings r;
  r.chest_m = std::clamp(ray(body_pose, kChestIrInBodyM, kChestMaxM), kChestMinM, kChestMaxM);
  const double head_m = ray(head_pose, kHeadIrInHeadM, kHeadFarMaxM);
  r.head_near_m = std::clamp(head_m, kHeadNearMinM, kHeadNearMaxM);
  r.head_far_m = std::clamp(head_m, kHeadFarMinM, kHeadFarMaxM);
  return r;
}

}  // namespace wearlab::aibo
