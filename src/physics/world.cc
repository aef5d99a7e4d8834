#include "physics/world.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <Eigen/Eigenvalues>

#include "physics/heading_friction_solver.h"
#include "physics/joint_limit_constraint.h"
#include "physics/rotor_constraint.h"

namespace wearlab::physics {
namespace {

btVector3 to_bt(const Eigen::Vector3d& v) {
  return btVector3(v.x(), v.y(), v.z());
}

Eigen::Vector3d to_eigen(const btVector3& v) {
  return Eigen::Vector3d(v.x(), v.y(), v.z());
}

// body b of the multibody (0: the base, b > 0: link b - 1): its world frame, which sits at its
// centre of mass on its principal axes, its mass [kg] and principal inertia [kg·m²]
struct BodyInertia {
  btTransform frame;
  double mass_kg = 0.0;
  btVector3 inertia_kg_m2;
};

BodyInertia body_inertia(const btMultiBody& mb, int b) {
  if (b == 0) return {mb.getBaseWorldTransform(), mb.getBaseMass(), mb.getBaseInertia()};
  return {mb.getLink(b - 1).m_cachedWorldTransform, mb.getLinkMass(b - 1),
          mb.getLinkInertia(b - 1)};
}

// the whole multibody's mass [kg] and first moment of mass about the world origin [kg·m]
struct MassMoment {
  double mass_kg = 0.0;
  Eigen::Vector3d moment_kg_m = Eigen::Vector3d::Zero();
};

MassMoment mass_moment(const btMultiBody& mb) {
  MassMoment m;
  for (int b = 0; b <= mb.getNumLinks(); ++b) {
    const BodyInertia body = body_inertia(mb, b);
    m.mass_kg += body.mass_kg;
    m.moment_kg_m += body.mass_kg * to_eigen(body.frame.getOrigin());
  }
  return m;
}

btQuaternion to_bt(const Eigen::Quaterniond& q) {
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

btTransform to_bt(const Eigen::Isometry3d& pose) {
  return btTransform(to_bt(Eigen::Quaterniond(pose.linear())),
                     to_bt(Eigen::Vector3d(pose.translation())));
}

Eigen::Isometry3d to_eigen(const btTransform& pose) {
  const btQuaternion q = pose.getRotation();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  out.translation() = to_eigen(pose.getOrigin());
  return out;
}

// a link collider whose self-collision test reads the world's table of allowed body pairs
class TableCollider final : public btMultiBodyLinkCollider {
 public:
  TableCollider(btMultiBody* multi_body, int bullet_link, const std::vector<std::uint8_t>* allowed,
                int num_bodies)
      : btMultiBodyLinkCollider(multi_body, bullet_link),
        allowed_(allowed),
        num_bodies_(num_bodies) {}

  bool checkCollideWithOverride(const btCollisionObject* other_object) const override {
    const btMultiBodyLinkCollider* other = btMultiBodyLinkCollider::upcast(other_object);
    if (other == nullptr || other->m_multiBody != m_multiBody) return true;
    return (*allowed_)[static_cast<std::size_t>((m_link + 1) * num_bodies_ + other->m_link + 1)] !=
           0;
  }

 private:
  const std::vector<std::uint8_t>* allowed_;
  int num_bodies_;
};

// deepest penetration [m] (negative) between two colliders, 0 when they do not overlap
class OverlapCallback final : public btCollisionWorld::ContactResultCallback {
 public:
  bool needsCollision(btBroadphaseProxy*) const override { return true; }
  btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper*, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    deepest_m = std::min(deepest_m, static_cast<double>(point.getDistance()));
    return 0;
  }
  double deepest_m = 0.0;
};

// a length [m] in millimetres with one decimal
std::string format_mm(double length_m) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f", 1000.0 * length_m);
  return text;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("world settings: " + what);
}

}  // namespace

std::string_view world_warning_name(WorldWarning warning) {
  switch (warning) {
    case WorldWarning::kNonFiniteTorque:
      return "non_finite_torque";
    case WorldWarning::kNonFiniteJoint:
      return "non_finite_joint";
    case WorldWarning::kNonFiniteBase:
      return "non_finite_base";
  }
  return "unknown";
}

std::int64_t WorldWarnings::total() const {
  std::int64_t total = 0;
  for (const WarningStats& stats : stats_) total += stats.count;
  return total;
}

void WorldWarnings::raise(WorldWarning warning, int joint, std::int64_t step) {
  WarningStats& stats = stats_[static_cast<std::size_t>(warning)];
  if (stats.count == 0) {
    stats.first_joint = joint;
    stats.first_step = step;
  }
  ++stats.count;
}

struct World::Impl {
  Impl(const RobotModel& robot, const WorldSettings& world_settings)
      : model(&robot),
        settings(world_settings),
        collision_config(pool_sizes()),
        dispatcher(&collision_config),
        solver(make_solver(world_settings.friction_rows)),
        dynamics(&dispatcher, &broadphase, solver.get(), &collision_config) {}

  ~Impl() {
    for (std::size_t j = 0; j < rotors.size(); ++j) {
      if (armature[j] > 0.0) dynamics.removeMultiBodyConstraint(rotors[j].get());
    }
    for (auto& limit : limits) dynamics.removeMultiBodyConstraint(limit.get());
    for (std::size_t j = 0; j < friction_motors.size(); ++j) {
      if (friction[j] > 0.0) dynamics.removeMultiBodyConstraint(friction_motors[j].get());
    }
    for (auto& collider : colliders) {
      if (collider) dynamics.removeCollisionObject(collider.get());
    }
    if (multi_body) dynamics.removeMultiBody(multi_body.get());
    dynamics.removeCollisionObject(&ground);
  }

  // one robot needs far fewer manifolds and algorithms than Bullet's default pools of 4096,
  // and zeroing those pools dominates building a world
  static btDefaultCollisionConstructionInfo pool_sizes() {
    btDefaultCollisionConstructionInfo info;
    info.m_defaultMaxPersistentManifoldPoolSize = 256;
    info.m_defaultMaxCollisionAlgorithmPoolSize = 256;
    return info;
  }

  // Bullet's solver, or one whose friction rows turn with the robot (WorldSettings::friction_rows)
  static std::unique_ptr<btMultiBodyConstraintSolver> make_solver(FrictionRows rows) {
    if (rows == FrictionRows::kHeading) return std::make_unique<HeadingFrictionSolver>();
    return std::make_unique<btMultiBodyConstraintSolver>();
  }

  // building, in order (build lists the stages)
  void build(const InitialState& initial);
  void configure_solver_and_ground();
  std::vector<Eigen::Vector3d> compute_bullet_frames();
  void create_multi_body(const std::vector<Eigen::Vector3d>& principal_moments_kg_m2);
  void set_initial_state(const InitialState& initial);
  void allow_collision_pairs();
  void create_colliders();
  void add_collider(int body, std::unique_ptr<btCompoundShape> compound);
  void exclude_overlapping_pairs();
  void create_joint_constraints();
  void allocate_step_arrays();
  // after every step: sensing and the finiteness warnings
  void refresh();
  bool finite() const {
    return warnings_raised[WorldWarning::kNonFiniteJoint].count == 0 &&
           warnings_raised[WorldWarning::kNonFiniteBase].count == 0;
  }

  const RobotModel* model;
  WorldSettings settings;

  // bullet machinery, declared in construction order
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  btMultiBodyDynamicsWorld dynamics;

  // the ground and the robot
  btStaticPlaneShape ground_shape{btVector3(0, 0, 1), 0};
  btCollisionObject ground;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::unique_ptr<btMultiBody> multi_body;
  std::vector<std::unique_ptr<TableCollider>> colliders;  // per body, may be null
  std::vector<std::unique_ptr<JointLimitConstraint>> limits;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> friction_motors;  // per actuated joint
  std::vector<std::unique_ptr<RotorConstraint>> rotors;                 // per actuated joint
  std::vector<std::uint8_t> allowed_pairs;                              // bodies x bodies
  std::vector<std::string> warnings;
  std::vector<std::pair<std::string, std::string>> overlapping;

  // per body: pose of bullet's frame (centre of mass, principal axes) in the body frame,
  // and which link each compound child belongs to
  std::vector<Eigen::Isometry3d> body_to_bullet;
  std::vector<std::vector<int>> child_link;
  // per link: pose in its body's bullet frame
  std::vector<Eigen::Isometry3d> link_in_bullet;

  // per actuated joint
  std::vector<int> bullet_link;
  std::vector<double> torque;
  std::vector<double> applied;
  std::vector<double> armature;  // [kg·m²], 0: no rotor
  std::vector<double> friction;
  std::vector<double> q;
  std::vector<double> qd;

  // per link contact state
  std::vector<std::uint8_t> contact;
  std::vector<double> normal_force_n;
  std::vector<Eigen::Vector3d> normal_force_moment_n_m;  // Σ normal force × contact point
  std::vector<Eigen::Vector3d> friction_force_n;         // Σ friction force, world frame

  // scratch for kinematics and energy
  btAlignedObjectArray<btQuaternion> scratch_rotation;
  btAlignedObjectArray<btVector3> scratch_origin;
  mutable btAlignedObjectArray<btVector3> scratch_omega;
  mutable btAlignedObjectArray<btVector3> scratch_velocity;

  std::int64_t steps = 0;
  WorldWarnings warnings_raised;
};

void World::Impl::build(const InitialState& initial) {
  configure_solver_and_ground();
  create_multi_body(compute_bullet_frames());
  set_initial_state(initial);
  allow_collision_pairs();
  create_colliders();
  if (settings.self_collision != SelfCollision::kOff && settings.exclude_overlapping_pairs) {
    exclude_overlapping_pairs();
  }
  multi_body->forwardKinematics(scratch_rotation, scratch_origin);
  multi_body->updateCollisionObjectWorldTransforms(scratch_rotation, scratch_origin);
  create_joint_constraints();
  allocate_step_arrays();
  refresh();
}

// solver and collision settings (docs/physics.md), and the ground plane
void World::Impl::configure_solver_and_ground() {
  btContactSolverInfo& info = dynamics.getSolverInfo();
  info.m_numIterations = settings.solver_iterations;
  info.m_erp = settings.joint_limit_erp;
  info.m_erp2 = settings.contact_erp;
  info.m_globalCfm = 0;
  info.m_leastSquaresResidualThreshold = settings.solver_residual_threshold;
  info.m_solverMode = SOLVER_USE_WARMSTARTING | SOLVER_SIMD | SOLVER_USE_2_FRICTION_DIRECTIONS;
  dynamics.getDispatchInfo().m_deterministicOverlappingPairs = true;
  dynamics.setGravity(to_bt(settings.gravity_m_s2));
  collision_config.setPlaneConvexMultipointIterations(3, 3);

  ground.setCollisionShape(&ground_shape);
  ground.setFriction(settings.ground_friction);
  ground.setRestitution(settings.restitution);
  dynamics.addCollisionObject(&ground, btBroadphaseProxy::StaticFilter,
                              btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
}

// bullet frames: centre of mass and principal axes of every body; returns the principal
// moments of inertia [kg·m²] of each body
std::vector<Eigen::Vector3d> World::Impl::compute_bullet_frames() {
  const auto& bodies = model->bodies();
  body_to_bullet.resize(bodies.size());
  std::vector<Eigen::Vector3d> principal(bodies.size(), Eigen::Vector3d::Zero());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
    if (bodies[b].mass_kg > 0.0) {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver_3(bodies[b].inertia_kg_m2);
      // the loader checked every moving body's tensor finite and positive definite
      if (solver_3.info() != Eigen::Success) {
        throw std::logic_error("World: the inertia tensor of body " + std::to_string(b) +
                               " has no eigendecomposition");
      }
      Eigen::Matrix3d axes = solver_3.eigenvectors();
      if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
      frame.linear() = axes;
      frame.translation() = bodies[b].com_m;
      principal[b] = solver_3.eigenvalues();
    }
    body_to_bullet[b] = frame;
  }
  return principal;
}

// the multibody: base, then one link per further body
void World::Impl::create_multi_body(const std::vector<Eigen::Vector3d>& principal_moments_kg_m2) {
  const auto& bodies = model->bodies();
  const auto& joints = model->joints();
  const int num_bodies = static_cast<int>(bodies.size());
  const auto& principal = principal_moments_kg_m2;
  multi_body = std::make_unique<btMultiBody>(num_bodies - 1, bodies[0].mass_kg, to_bt(principal[0]),
                                             /*fixedBase=*/model->fixed_base(),
                                             /*canSleep=*/false);
  btMultiBody& mb = *multi_body;
  for (int b = 1; b < num_bodies; ++b) {
    const RigidBody& body = bodies[b];
    const Joint& joint = joints[body.joint];
    const Eigen::Isometry3d& parent_frame = body_to_bullet[body.parent_body];
    const Eigen::Isometry3d& child_frame = body_to_bullet[b];
    const Eigen::Matrix3d parent_to_child =
        (parent_frame.linear().transpose() * body.joint_in_parent.linear() * child_frame.linear())
            .transpose();
    const btQuaternion rotation = to_bt(Eigen::Quaterniond(parent_to_child));
    const btVector3 axis = to_bt(Eigen::Vector3d(child_frame.linear().transpose() * joint.axis));
    const btVector3 parent_com_to_pivot =
        to_bt(Eigen::Vector3d(parent_frame.linear().transpose() *
                              (body.joint_in_parent.translation() - parent_frame.translation())));
    const btVector3 pivot_to_com =
        to_bt(Eigen::Vector3d(child_frame.linear().transpose() * child_frame.translation()));
    if (joint.type == JointType::kPrismatic) {
      mb.setupPrismatic(b - 1, body.mass_kg, to_bt(principal[b]), body.parent_body - 1, rotation,
                        axis, parent_com_to_pivot, pivot_to_com,
                        /*disableParentCollision=*/true);
    } else {
      mb.setupRevolute(b - 1, body.mass_kg, to_bt(principal[b]), body.parent_body - 1, rotation,
                       axis, parent_com_to_pivot, pivot_to_com, /*disableParentCollision=*/true);
    }
  }
  mb.finalizeMultiDof();
  mb.setLinearDamping(0);
  mb.setAngularDamping(0);
  mb.setMaxCoordinateVelocity(settings.max_joint_speed);
  mb.setHasSelfCollision(settings.self_collision != SelfCollision::kOff);
  mb.setCanSleep(false);
}

// initial pose and velocities; the multibody joins the world
void World::Impl::set_initial_state(const InitialState& initial) {
  btMultiBody& mb = *multi_body;
  const Eigen::Isometry3d root_pose =
      Eigen::Translation3d(initial.base_position_m) * initial.base_orientation.normalized();
  const Eigen::Isometry3d base_pose = root_pose * body_to_bullet[0];
  mb.setBaseWorldTransform(to_bt(base_pose));
  if (!model->fixed_base()) {
    const Eigen::Vector3d omega = initial.base_angular_velocity_rad_s;
    const Eigen::Vector3d com_velocity =
        initial.base_linear_velocity_m_s +
        omega.cross(base_pose.translation() - root_pose.translation());
    mb.setBaseVel(to_bt(com_velocity));
    mb.setBaseOmega(to_bt(omega));
  }
  const int num_actuated = model->num_actuated();
  bullet_link.resize(num_actuated);
  for (int j = 0; j < num_actuated; ++j) {
    const Joint& joint = model->actuated_joint(j);
    bullet_link[j] = model->links()[joint.child_link].body - 1;
    if (!initial.joint_positions.empty()) {
      mb.setJointPos(bullet_link[j], initial.joint_positions[j]);
    }
    if (!initial.joint_velocities.empty()) {
      mb.setJointVel(bullet_link[j], initial.joint_velocities[j]);
    }
  }
  dynamics.addMultiBody(&mb);
}

// which body pairs may collide: the self-collision mode, less the excluded pairs
void World::Impl::allow_collision_pairs() {
  const auto& bodies = model->bodies();
  const auto& links = model->links();
  const int num_bodies = static_cast<int>(bodies.size());
  allowed_pairs.assign(static_cast<std::size_t>(num_bodies * num_bodies), 0);
  auto is_ancestor = [&](int ancestor, int body) {
    for (int b = bodies[body].parent_body; b >= 0; b = bodies[b].parent_body) {
      if (b == ancestor) return true;
    }
    return false;
  };
  for (int a = 0; a < num_bodies; ++a) {
    for (int b = 0; b < num_bodies; ++b) {
      bool allowed = a != b;
      switch (settings.self_collision) {
        case SelfCollision::kOff:
          allowed = false;
          break;
        case SelfCollision::kNonAdjacent:
          allowed = allowed && bodies[a].parent_body != b && bodies[b].parent_body != a;
          break;
        case SelfCollision::kUnrelated:
          allowed = allowed && !is_ancestor(a, b) && !is_ancestor(b, a);
          break;
      }
      allowed_pairs[static_cast<std::size_t>(a * num_bodies + b)] = allowed ? 1 : 0;
    }
  }
  for (const auto& [first, second] : settings.excluded_collision_pairs) {
    const int a = links[model->link_index(first)].body;
    const int b = links[model->link_index(second)].body;
    allowed_pairs[static_cast<std::size_t>(a * num_bodies + b)] = 0;
    allowed_pairs[static_cast<std::size_t>(b * num_bodies + a)] = 0;
  }
}

namespace {

// the Bullet shape of one collision geometry; boxes, cylinders and hulls get `margin_m`
std::unique_ptr<btCollisionShape> make_collision_shape(const Geometry& geometry, double margin_m) {
  std::unique_ptr<btCollisionShape> shape;
  switch (geometry.type) {
    case GeometryType::kSphere:
      shape = std::make_unique<btSphereShape>(geometry.radius_m);
      break;
    case GeometryType::kBox:
      shape = std::make_unique<btBoxShape>(to_bt(Eigen::Vector3d(0.5 * geometry.box_size_m)));
      shape->setMargin(margin_m);
      break;
    case GeometryType::kCylinder:
      shape = std::make_unique<btCylinderShapeZ>(
          btVector3(geometry.radius_m, geometry.radius_m, 0.5 * geometry.length_m));
      shape->setMargin(margin_m);
      break;
    case GeometryType::kMesh: {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const Eigen::Vector3d& v : geometry.hull_vertices_m)
        hull->addPoint(to_bt(v), /*recalculateLocalAabb=*/false);
      hull->recalcLocalAabb();
      hull->setMargin(margin_m);
      shape = std::move(hull);
      break;
    }
  }
  return shape;
}

}  // namespace

// colliders: one compound per body holding the collision shapes of all its links
void World::Impl::create_colliders() {
  const auto& bodies = model->bodies();
  const auto& links = model->links();
  const int num_bodies = static_cast<int>(bodies.size());
  link_in_bullet.resize(links.size());
  for (std::size_t l = 0; l < links.size(); ++l) {
    link_in_bullet[l] = body_to_bullet[links[l].body].inverse() * links[l].pose_in_body;
  }
  colliders.resize(bodies.size());
  child_link.resize(bodies.size());
  for (int b = 0; b < num_bodies; ++b) {
    auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false);
    for (int l : bodies[b].links) {
      for (const Geometry& geometry : links[l].collisions) {
        std::unique_ptr<btCollisionShape> shape =
            make_collision_shape(geometry, settings.collision_margin_m);
        compound->addChildShape(to_bt(Eigen::Isometry3d(link_in_bullet[l] * geometry.origin)),
                                shape.get());
        child_link[b].push_back(l);
        shapes.push_back(std::move(shape));
      }
    }
    if (compound->getNumChildShapes() == 0) continue;
    add_collider(b, std::move(compound));
  }
}

// the collider of body `body` with its compound shape, its contact properties and filters
void World::Impl::add_collider(int body, std::unique_ptr<btCompoundShape> compound) {
  btMultiBody& mb = *multi_body;
  const int num_bodies = static_cast<int>(model->bodies().size());
  const int b = body;
  auto collider = std::make_unique<TableCollider>(&mb, b - 1, &allowed_pairs, num_bodies);
  collider->setCollisionShape(compound.get());
  shapes.push_back(std::move(compound));
  collider->setFriction(
      model->bodies()[b].lateral_friction.value_or(settings.default_link_friction));
  collider->setRestitution(settings.restitution);
  if (settings.contact_stiffness_n_m > 0.0) {
    collider->setContactStiffnessAndDamping(settings.contact_stiffness_n_m,
                                            settings.contact_damping_n_s_m);
  }
  collider->setActivationState(DISABLE_DEACTIVATION);
  const bool is_static = model->fixed_base() && b == 0;
  if (b == 0) {
    mb.setBaseCollider(collider.get());
  } else {
    mb.getLink(b - 1).m_collider = collider.get();
  }
  if (is_static) {
    dynamics.addCollisionObject(collider.get(), btBroadphaseProxy::StaticFilter,
                                btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  } else {
    // without self-collision a link only meets the ground: no broadphase pairs among links
    const int mask = settings.self_collision == SelfCollision::kOff
                         ? static_cast<int>(btBroadphaseProxy::StaticFilter)
                         : static_cast<int>(btBroadphaseProxy::AllFilter);
    dynamics.addCollisionObject(collider.get(), btBroadphaseProxy::DefaultFilter, mask);
  }
  colliders[b] = std::move(collider);
}

// joint limits and joint friction (in the world only while positive), and room for rotors
void World::Impl::create_joint_constraints() {
  btMultiBody& mb = *multi_body;
  const int num_actuated = model->num_actuated();
  friction_motors.resize(num_actuated);
  for (int j = 0; j < num_actuated; ++j) {
    const Joint& joint = model->actuated_joint(j);
    if (joint.type != JointType::kContinuous) {
      limits.push_back(
          std::make_unique<JointLimitConstraint>(&mb, bullet_link[j], joint.lower, joint.upper));
      dynamics.addMultiBodyConstraint(limits.back().get());
    }
    friction_motors[j] = std::make_unique<btMultiBodyJointMotor>(
        &mb, bullet_link[j], /*desiredVelocity=*/0.0, /*maxMotorImpulse=*/0.0);
  }
  rotors.resize(num_actuated);
  armature.assign(num_actuated, 0.0);
}

// per-step arrays
void World::Impl::allocate_step_arrays() {
  const int num_actuated = model->num_actuated();
  const std::size_t num_links = model->links().size();
  const int num_bodies = static_cast<int>(model->bodies().size());
  torque.assign(num_actuated, 0.0);
  applied.assign(num_actuated, 0.0);
  friction.assign(num_actuated, 0.0);
  q.assign(num_actuated, 0.0);
  qd.assign(num_actuated, 0.0);
  contact.assign(num_links, 0);
  normal_force_n.assign(num_links, 0.0);
  normal_force_moment_n_m.assign(num_links, Eigen::Vector3d::Zero());
  friction_force_n.assign(num_links, Eigen::Vector3d::Zero());
  scratch_omega.resize(num_bodies);
  scratch_velocity.resize(num_bodies);
}

void World::Impl::exclude_overlapping_pairs() {
  btMultiBody& mb = *multi_body;
  const auto& bodies = model->bodies();
  const auto& links = model->links();
  const int num_bodies = static_cast<int>(bodies.size());

  // the reference pose: every joint at 0, then back to the initial positions
  std::vector<double> initial_q(static_cast<std::size_t>(mb.getNumLinks()));
  for (int i = 0; i < mb.getNumLinks(); ++i) {
    initial_q[static_cast<std::size_t>(i)] = mb.getJointPos(i);
    mb.setJointPos(i, 0.0);
  }
  mb.forwardKinematics(scratch_rotation, scratch_origin);
  mb.updateCollisionObjectWorldTransforms(scratch_rotation, scratch_origin);
  for (int a = 0; a < num_bodies; ++a) {
    for (int b = a + 1; b < num_bodies; ++b) {
      if (!colliders[a] || !colliders[b] ||
          allowed_pairs[static_cast<std::size_t>(a * num_bodies + b)] == 0) {
        continue;
      }
      OverlapCallback overlap;
      dynamics.contactPairTest(colliders[a].get(), colliders[b].get(), overlap);
      if (!(overlap.deepest_m < 0.0)) continue;
      allowed_pairs[static_cast<std::size_t>(a * num_bodies + b)] = 0;
      allowed_pairs[static_cast<std::size_t>(b * num_bodies + a)] = 0;
      const std::string& first = links[bodies[a].head_link].name;
      const std::string& second = links[bodies[b].head_link].name;
      overlapping.emplace_back(first, second);
      warnings.push_back("the bodies of links '" + first + "' and '" + second +
                         "' overlap at the reference pose by " + format_mm(-overlap.deepest_m) +
                         " mm; their collision is filtered out");
    }
  }
  for (int i = 0; i < mb.getNumLinks(); ++i)
    mb.setJointPos(i, initial_q[static_cast<std::size_t>(i)]);
}

void World::Impl::refresh() {
  btMultiBody& mb = *multi_body;
  const double dt = settings.time_step_s;

  // joints, and the cached world transform of every link; a non-finite state is a warning
  int bad_joint = -1;
  for (std::size_t j = 0; j < q.size(); ++j) {
    q[j] = mb.getJointPos(bullet_link[j]);
    qd[j] = mb.getJointVel(bullet_link[j]);
    if (bad_joint < 0 && !(std::isfinite(q[j]) && std::isfinite(qd[j]))) {
      bad_joint = static_cast<int>(j);
    }
  }
  const btVector3 base = mb.getBasePos();
  const btVector3 v = mb.getBaseVel();
  const btVector3 w = mb.getBaseOmega();
  bool base_finite = true;
  for (int i = 0; i < 3; ++i) {
    base_finite =
        base_finite && std::isfinite(base[i]) && std::isfinite(v[i]) && std::isfinite(w[i]);
  }
  if (bad_joint >= 0) warnings_raised.raise(WorldWarning::kNonFiniteJoint, bad_joint, steps);
  if (!base_finite) warnings_raised.raise(WorldWarning::kNonFiniteBase, -1, steps);
  if (bad_joint >= 0 || !base_finite) return;
  mb.forwardKinematics(scratch_rotation, scratch_origin);

  // ground contacts per link: points that pushed, or that touch
  std::fill(contact.begin(), contact.end(), 0);
  std::fill(normal_force_n.begin(), normal_force_n.end(), 0.0);
  std::fill(normal_force_moment_n_m.begin(), normal_force_moment_n_m.end(),
            Eigen::Vector3d::Zero());
  std::fill(friction_force_n.begin(), friction_force_n.end(), Eigen::Vector3d::Zero());
  const int num_manifolds = dispatcher.getNumManifolds();
  for (int m = 0; m < num_manifolds; ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const bool ground_first = manifold->getBody0() == &ground;
    if (!ground_first && manifold->getBody1() != &ground) continue;
    const auto* collider =
        btMultiBodyLinkCollider::upcast(ground_first ? manifold->getBody1() : manifold->getBody0());
    if (collider == nullptr || collider->m_multiBody != &mb) continue;
    const std::vector<int>& owners = child_link[static_cast<std::size_t>(collider->m_link + 1)];
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      if (!(point.m_appliedImpulse > 0.0 || point.getDistance() <= 0.0)) continue;
      const int child = ground_first ? point.m_index1 : point.m_index0;
      const int link = owners.size() == 1 ? owners[0]
                       : (child >= 0 && child < static_cast<int>(owners.size()))
                           ? owners[static_cast<std::size_t>(child)]
                           : owners[0];
      contact[static_cast<std::size_t>(link)] = 1;
      const double force_n = point.m_appliedImpulse / dt;
      normal_force_n[static_cast<std::size_t>(link)] += force_n;
      const btVector3& on_ground =
          ground_first ? point.getPositionWorldOnA() : point.getPositionWorldOnB();
      normal_force_moment_n_m[static_cast<std::size_t>(link)] += force_n * to_eigen(on_ground);
      // the solver's two friction rows act on the robot along the lateral directions when the
      // ground is body A; their impulses' signs follow the point's normal, which points from
      // the ground to the link when the ground is body B
      const double sign = ground_first ? -1.0 : 1.0;
      friction_force_n[static_cast<std::size_t>(link)] +=
          sign *
          (point.m_appliedImpulseLateral1 * to_eigen(point.m_lateralFrictionDir1) +
           point.m_appliedImpulseLateral2 * to_eigen(point.m_lateralFrictionDir2)) /
          dt;
    }
  }
}

namespace {

// the settings' ranges
void validate_settings(const WorldSettings& settings) {
  require(std::isfinite(settings.time_step_s) && settings.time_step_s > 0.0,
          "time_step_s = " + std::to_string(settings.time_step_s) + "; expected > 0 s");
  require(settings.gravity_m_s2.allFinite(), "gravity_m_s2 is not finite");
  require(std::isfinite(settings.ground_friction) && settings.ground_friction >= 0.0,
          "ground_friction = " + std::to_string(settings.ground_friction) + "; expected >= 0");
  require(std::isfinite(settings.default_link_friction) && settings.default_link_friction >= 0.0,
          "default_link_friction = " + std::to_string(settings.default_link_friction) +
              "; expected >= 0");
  require(settings.restitution >= 0.0 && settings.restitution <= 1.0,
          "restitution = " + std::to_string(settings.restitution) + "; expected in [0, 1]");
  require(settings.solver_residual_threshold >= 0.0,
          "solver_residual_threshold = " + std::to_string(settings.solver_residual_threshold) +
              "; expected >= 0");
  require(settings.solver_iterations >= 1,
          "solver_iterations = " + std::to_string(settings.solver_iterations) + "; expected >= 1");
  require(settings.contact_erp > 0.0 && settings.contact_erp <= 1.0,
          "contact_erp = " + std::to_string(settings.contact_erp) + "; expected in (0, 1]");
  require(std::isfinite(settings.contact_stiffness_n_m) && settings.contact_stiffness_n_m >= 0.0 &&
              std::isfinite(settings.contact_damping_n_s_m) &&
              settings.contact_damping_n_s_m >= 0.0,
          "contact stiffness " + std::to_string(settings.contact_stiffness_n_m) + " N/m, damping " +
              std::to_string(settings.contact_damping_n_s_m) + " N s/m; expected both >= 0");
  require(settings.joint_limit_erp > 0.0 && settings.joint_limit_erp <= 1.0,
          "joint_limit_erp = " + std::to_string(settings.joint_limit_erp) + "; expected in (0, 1]");
  require(
      std::isfinite(settings.collision_margin_m) && settings.collision_margin_m >= 0.0,
      "collision_margin_m = " + std::to_string(settings.collision_margin_m) + "; expected >= 0 m");
  require(settings.max_joint_speed > 0.0,
          "max_joint_speed = " + std::to_string(settings.max_joint_speed) + "; expected > 0");
}

// the initial state's sizes, finiteness and joint limits
void validate_initial_state(const RobotModel& model, const InitialState& initial) {
  const std::size_t n = static_cast<std::size_t>(model.num_actuated());
  auto check_joint_array = [&](const std::vector<double>& values, const std::string& what) {
    if (!values.empty() && values.size() != n) {
      throw std::invalid_argument("initial state: " + what + " has " +
                                  std::to_string(values.size()) + " entries; expected " +
                                  std::to_string(n) + " (one per actuated joint) or none");
    }
    for (double value : values) {
      if (!std::isfinite(value)) {
        throw std::invalid_argument("initial state: " + what + " holds a non-finite value");
      }
    }
  };
  check_joint_array(initial.joint_positions, "joint_positions");
  check_joint_array(initial.joint_velocities, "joint_velocities");
  for (std::size_t j = 0; j < initial.joint_positions.size(); ++j) {
    const Joint& joint = model.actuated_joint(static_cast<int>(j));
    const double position = initial.joint_positions[j];
    if (position < joint.lower || position > joint.upper) {
      throw std::invalid_argument("initial state: joint '" + joint.name + "' position " +
                                  std::to_string(position) + " is outside its limits [" +
                                  std::to_string(joint.lower) + ", " + std::to_string(joint.upper) +
                                  "]");
    }
  }
  if (!initial.base_position_m.allFinite() || !initial.base_orientation.coeffs().allFinite() ||
      !(initial.base_orientation.norm() > 0.0) || !initial.base_linear_velocity_m_s.allFinite() ||
      !initial.base_angular_velocity_rad_s.allFinite()) {
    throw std::invalid_argument(
        "initial state: the base pose or velocity is not finite (or the quaternion is zero)");
  }
}

// one rotor value per actuated joint, or none
void validate_rotor_arrays(const RobotModel& model, const WorldSettings& settings) {
  const std::size_t n = static_cast<std::size_t>(model.num_actuated());
  for (const auto* rotor : {&settings.joint_armature_kg_m2, &settings.joint_gear_torque_limit_nm}) {
    if (!rotor->empty() && rotor->size() != n) {
      throw std::invalid_argument("world settings: a rotor array has " +
                                  std::to_string(rotor->size()) + " entries; expected " +
                                  std::to_string(n) + " (one per actuated joint) or none");
    }
  }
}

}  // namespace

World::World(const RobotModel& model, const WorldSettings& settings, const InitialState& initial) {
  validate_settings(settings);
  validate_initial_state(model, initial);
  validate_rotor_arrays(model, settings);
  impl_ = std::make_unique<Impl>(model, settings);
  impl_->build(initial);
  // rotors of the geared joints
  for (std::size_t j = 0; j < settings.joint_armature_kg_m2.size(); ++j) {
    const double limit_nm = settings.joint_gear_torque_limit_nm.empty()
                                ? std::numeric_limits<double>::infinity()
                                : settings.joint_gear_torque_limit_nm[j];
    if (settings.joint_armature_kg_m2[j] > 0.0) {
      set_joint_armature(static_cast<int>(j), settings.joint_armature_kg_m2[j], limit_nm);
    }
  }
}

World::~World() = default;
World::World(World&& other) noexcept = default;
World& World::operator=(World&& other) noexcept = default;

const RobotModel& World::model() const {
  return *impl_->model;
}
const WorldSettings& World::settings() const {
  return impl_->settings;
}
const std::vector<std::string>& World::warnings() const {
  return impl_->warnings;
}
const std::vector<std::pair<std::string, std::string>>& World::overlapping_pairs() const {
  return impl_->overlapping;
}

void World::set_joint_torques(std::span<const double> torques) {
  if (torques.size() != impl_->torque.size()) {
    throw std::invalid_argument("set_joint_torques: " + std::to_string(torques.size()) +
                                " torques; expected " + std::to_string(impl_->torque.size()));
  }
  std::copy(torques.begin(), torques.end(), impl_->torque.begin());
}

void World::set_joint_torque(int joint, double torque) {
  impl_->torque.at(static_cast<std::size_t>(joint)) = torque;
}

void World::set_joint_friction(int joint, double friction) {
  if (!(std::isfinite(friction) && friction >= 0.0)) {
    throw std::invalid_argument("set_joint_friction: friction " + std::to_string(friction) +
                                " for joint " + std::to_string(joint) + "; expected >= 0");
  }
  // the friction constraint is in the world only while the friction is positive
  double& current = impl_->friction.at(static_cast<std::size_t>(joint));
  btMultiBodyJointMotor* motor = impl_->friction_motors[static_cast<std::size_t>(joint)].get();
  if (current == 0.0 && friction > 0.0) impl_->dynamics.addMultiBodyConstraint(motor);
  if (current > 0.0 && friction == 0.0) impl_->dynamics.removeMultiBodyConstraint(motor);
  current = friction;
  motor->setMaxAppliedImpulse(friction * impl_->settings.time_step_s);
}

double World::joint_friction(int joint) const {
  return impl_->friction.at(static_cast<std::size_t>(joint));
}

void World::set_joint_armature(int joint, double armature_kg_m2, double gear_torque_limit_nm) {
  if (!(std::isfinite(armature_kg_m2) && armature_kg_m2 >= 0.0) || !(gear_torque_limit_nm > 0.0)) {
    throw std::invalid_argument("set_joint_armature: armature " + std::to_string(armature_kg_m2) +
                                " kg m2, gear torque limit " +
                                std::to_string(gear_torque_limit_nm) + " for joint " +
                                std::to_string(joint) + "; expected armature >= 0 and limit > 0");
  }
  // the rotor row is in the world only while the armature is positive
  Impl& s = *impl_;
  const auto j = static_cast<std::size_t>(joint);
  double& current = s.armature.at(j);
  if (!s.rotors[j]) {
    s.rotors[j] = std::make_unique<RotorConstraint>(s.multi_body.get(), s.bullet_link[j]);
  }
  if (current == 0.0 && armature_kg_m2 > 0.0) s.dynamics.addMultiBodyConstraint(s.rotors[j].get());
  if (current > 0.0 && armature_kg_m2 == 0.0)
    s.dynamics.removeMultiBodyConstraint(s.rotors[j].get());
  current = armature_kg_m2;
  if (armature_kg_m2 > 0.0) s.rotors[j]->set_rotor(armature_kg_m2, gear_torque_limit_nm);
}

double World::joint_armature(int joint) const {
  return impl_->armature.at(static_cast<std::size_t>(joint));
}

double World::joint_drive_torque(int joint) const {
  const auto j = static_cast<std::size_t>(joint);
  if (impl_->armature.at(j) > 0.0) return impl_->rotors[j]->gear_torque_nm();
  return impl_->applied[j];
}

void World::step() {
  Impl& s = *impl_;
  ++s.steps;
  if (!s.finite()) return;
  btMultiBody& mb = *s.multi_body;
  const double dt = s.settings.time_step_s;
  int bad_torque = -1;
  for (std::size_t j = 0; j < s.torque.size(); ++j) {
    if (bad_torque < 0 && !std::isfinite(s.torque[j])) bad_torque = static_cast<int>(j);
    // a joint with a rotor takes its torque through the rotor row, the others directly
    if (s.armature[j] > 0.0) {
      s.rotors[j]->set_drive(s.torque[j], s.qd[j], dt);
    } else {
      mb.addJointTorque(s.bullet_link[j], s.torque[j]);
    }
    s.applied[j] = s.torque[j];
  }
  if (bad_torque >= 0) s.warnings_raised.raise(WorldWarning::kNonFiniteTorque, bad_torque, s.steps);
  s.dynamics.stepSimulation(dt, 0, dt);
  s.refresh();
}

double World::time_s() const {
  return static_cast<double>(impl_->steps) * impl_->settings.time_step_s;
}
std::int64_t World::step_count() const {
  return impl_->steps;
}
bool World::state_finite() const {
  return impl_->finite();
}
const WorldWarnings& World::step_warnings() const {
  return impl_->warnings_raised;
}

std::span<const double> World::joint_positions() const {
  return impl_->q;
}
std::span<const double> World::joint_velocities() const {
  return impl_->qd;
}
std::span<const double> World::applied_torques() const {
  return impl_->applied;
}
double World::joint_position(int joint) const {
  return impl_->q.at(static_cast<std::size_t>(joint));
}
double World::joint_velocity(int joint) const {
  return impl_->qd.at(static_cast<std::size_t>(joint));
}

double World::joint_friction_torque(int joint) const {
  const auto& motor = impl_->friction_motors.at(static_cast<std::size_t>(joint));
  if (impl_->friction[static_cast<std::size_t>(joint)] == 0.0) return 0.0;
  return motor->getAppliedImpulse(0) / impl_->settings.time_step_s;
}

Eigen::Isometry3d World::link_pose(int link) const {
  const Impl& s = *impl_;
  const Link& record = s.model->links().at(static_cast<std::size_t>(link));
  const int bullet = record.body - 1;
  const btTransform frame = bullet < 0 ? s.multi_body->getBaseWorldTransform()
                                       : s.multi_body->getLink(bullet).m_cachedWorldTransform;
  return to_eigen(frame) * s.link_in_bullet[static_cast<std::size_t>(link)];
}

Eigen::Vector3d World::link_point_m(int link, const Eigen::Vector3d& point_in_link_m) const {
  return link_pose(link) * point_in_link_m;
}

Eigen::Vector3d World::base_position_m() const {
  return link_pose(impl_->model->root_link()).translation();
}

Eigen::Matrix3d World::base_rotation() const {
  return link_pose(impl_->model->root_link()).linear();
}

Eigen::Quaterniond World::base_orientation() const {
  return Eigen::Quaterniond(base_rotation());
}

Eigen::Vector3d World::base_rpy_rad() const {
  const Eigen::Matrix3d r = base_rotation();
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return Eigen::Vector3d(roll, pitch, yaw);
}

Eigen::Vector3d World::base_linear_velocity_m_s() const {
  const btMultiBody& mb = *impl_->multi_body;
  const Eigen::Vector3d omega = to_eigen(mb.getBaseOmega());
  return to_eigen(mb.getBaseVel()) + omega.cross(base_position_m() - to_eigen(mb.getBasePos()));
}

Eigen::Vector3d World::base_angular_velocity_rad_s() const {
  return to_eigen(impl_->multi_body->getBaseOmega());
}

bool World::link_in_ground_contact(int link) const {
  return impl_->contact.at(static_cast<std::size_t>(link)) != 0;
}

double World::link_ground_normal_force_n(int link) const {
  return impl_->normal_force_n.at(static_cast<std::size_t>(link));
}

Eigen::Vector3d World::link_ground_pressure_centre_m(int link) const {
  const auto index = static_cast<std::size_t>(link);
  const double force_n = impl_->normal_force_n.at(index);
  if (!(force_n > 0.0)) return Eigen::Vector3d::Zero();
  return impl_->normal_force_moment_n_m[index] / force_n;
}

Eigen::Vector3d World::link_ground_friction_force_n(int link) const {
  return impl_->friction_force_n.at(static_cast<std::size_t>(link));
}

std::span<const std::uint8_t> World::ground_contacts() const {
  return impl_->contact;
}

double World::kinetic_energy_j() const {
  const Impl& s = *impl_;
  const btMultiBody& mb = *s.multi_body;
  mb.compTreeLinkVelocities(&s.scratch_omega[0], &s.scratch_velocity[0]);
  double energy_j = 0.0;
  for (int b = 0; b < s.scratch_omega.size(); ++b) {
    if (b == 0 && s.model->fixed_base()) continue;
    const BodyInertia body = body_inertia(mb, b);
    const btVector3& inertia = body.inertia_kg_m2;
    const btVector3& w = s.scratch_omega[b];
    energy_j += 0.5 * body.mass_kg * s.scratch_velocity[b].length2() +
                0.5 * (inertia.x() * w.x() * w.x() + inertia.y() * w.y() * w.y() +
                       inertia.z() * w.z() * w.z());
  }
  for (std::size_t j = 0; j < s.armature.size(); ++j)
    energy_j += 0.5 * s.armature[j] * s.qd[j] * s.qd[j];
  return energy_j;
}

Eigen::Vector3d World::angular_momentum_kg_m2_s() const {
  const Impl& s = *impl_;
  const btMultiBody& mb = *s.multi_body;
  mb.compTreeLinkVelocities(&s.scratch_omega[0], &s.scratch_velocity[0]);
  const Eigen::Vector3d com_m = centre_of_mass_m();
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
  // each body: its spin (principal inertia times its angular velocity, both in its frame) and
  // the moment of its linear momentum about the centre of mass, in the world frame
  for (int b = 0; b < s.scratch_omega.size(); ++b) {
    const BodyInertia body = body_inertia(mb, b);
    const btMatrix3x3& to_world = body.frame.getBasis();
    const btVector3 spin = to_world * (body.inertia_kg_m2 * s.scratch_omega[b]);
    const Eigen::Vector3d velocity = to_eigen(to_world * s.scratch_velocity[b]);
    momentum +=
        to_eigen(spin) + body.mass_kg * (to_eigen(body.frame.getOrigin()) - com_m).cross(velocity);
  }
  return momentum;
}

Eigen::Vector3d World::linear_momentum_kg_m_s() const {
  const Impl& s = *impl_;
  const btMultiBody& mb = *s.multi_body;
  mb.compTreeLinkVelocities(&s.scratch_omega[0], &s.scratch_velocity[0]);
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
  for (int b = 0; b < s.scratch_velocity.size(); ++b) {
    const BodyInertia body = body_inertia(mb, b);
    momentum += body.mass_kg * to_eigen(body.frame.getBasis() * s.scratch_velocity[b]);
  }
  return momentum;
}

Eigen::Vector3d World::centre_of_mass_m() const {
  const MassMoment m = mass_moment(*impl_->multi_body);
  return m.moment_kg_m / m.mass_kg;
}

double World::potential_energy_j() const {
  return -mass_moment(*impl_->multi_body).moment_kg_m.dot(impl_->settings.gravity_m_s2);
}

double World::mechanical_energy_j() const {
  return kinetic_energy_j() + potential_energy_j();
}

}  // namespace wearlab::physics
