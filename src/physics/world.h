#pragma once
/// The simulation state of one robot on a flat ground: a Bullet btMultiBodyDynamicsWorld
/// (Featherstone, double precision) built from a `RobotModel`, stepped at a fixed time step,
/// with joint torques in and joint, base, link and contact sensing out.

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "physics/robot_model.h"

namespace wearlab::physics {

/// Which pairs of links of the robot collide with each other (every link collides with the
/// ground). Links joined by fixed joints form one body and never collide among themselves.
enum class SelfCollision {
  /// No link collides with another link of the robot.
  kOff,
  /// Bodies collide unless one is the other's parent (adjacent across a movable joint).
  kNonAdjacent,
  /// Bodies collide only when neither is an ancestor of the other, e.g. one leg with another
  /// but never a leg with the trunk it hangs from.
  kUnrelated,
};

/// How a contact's two friction rows lie in its tangent plane.
enum class FrictionRows {
  kWorldAxes,  ///< Bullet's: along the world's axes (btPlaneSpace1 of the normal), whatever the
               ///< robot's heading
  kHeading,    ///< along the robot's heading and across it (HeadingFrictionSolver): the same
               ///< friction at every heading
};

/// Settings of a `World`; docs/physics.md gives the reason for every default.
struct WorldSettings {
  /// Fixed time step [s]; every `World::step` advances exactly this much.
  double time_step_s = 0.001;
  /// Gravity [m/s²] (3).
  Eigen::Vector3d gravity_m_s2 = Eigen::Vector3d(0.0, 0.0, -9.81);
  /// Coulomb friction coefficient of the ground; a contact's coefficient is this times the
  /// link's (Bullet's product rule).
  double ground_friction = 0.8;
  /// Friction coefficient of links whose URDF gives no `<contact><lateral_friction>`.
  double default_link_friction = 1.0;
  /// Restitution of the ground and of every link (0: contacts do not bounce).
  double restitution = 0.0;
  /// Most iterations of Bullet's projected Gauss-Seidel constraint solver per step.
  int solver_iterations = 20;
  /// The solver stops early once an iteration's sum of squared impulse changes falls below
  /// this [(N·s)²]; 0 always runs every iteration.
  double solver_residual_threshold = 1e-12;
  /// Error reduction parameter of contacts: the fraction of a penetration removed per step.
  double contact_erp = 0.2;
  /// How each contact's friction rows lie: along the robot's heading, so that the physics is
  /// the same at every heading, or Bullet's world axes (docs/physics.md, "Friction rows").
  FrictionRows friction_rows = FrictionRows::kHeading;
  /// Normal stiffness of every link–ground contact [N/m] (> 0), or 0 for Bullet's rigid contact
  /// with `contact_erp`; a compliant contact (a paw pad on carpet) then follows
  /// erp = dt·k/(dt·k + d), cfm = 1/(dt·k + d) (physics-performance.md §3.5).
  double contact_stiffness_n_m = 0.0;
  /// Normal damping of every link–ground contact [N·s/m] (>= 0), used with the stiffness.
  double contact_damping_n_s_m = 0.0;
  /// Error reduction parameter of joint limits: the fraction of a limit violation removed per
  /// step.
  double joint_limit_erp = 0.2;
  /// Collision margin of boxes, cylinders and convex hulls [m] (spheres use their radius).
  double collision_margin_m = 0.001;
  /// Bullet's clamp on every joint speed [rad/s] or [m/s]; keep it above the joint limits.
  double max_joint_speed = 100.0;
  /// Which link pairs of the robot collide.
  SelfCollision self_collision = SelfCollision::kNonAdjacent;
  /// With self-collision on, also never let two bodies collide whose collision shapes already
  /// overlap at the URDF's reference pose (every joint at 0), as MuJoCo's and Drake's filters
  /// do: such a pair (a trunk hull around the upper legs) would otherwise push the robot apart.
  /// The pairs are listed in `World::warnings()`.
  bool exclude_overlapping_pairs = true;
  /// Further link pairs (by URDF link name) that never collide with each other.
  std::vector<std::pair<std::string, std::string>> excluded_collision_pairs{};
  /// Reflected rotor inertia N²·J_rotor of each actuated joint [kg·m²] (num_actuated, actuated
  /// order; 0: no rotor), or empty for none; see `World::set_joint_armature`.
  std::vector<double> joint_armature_kg_m2{};
  /// Largest torque each joint's gear passes to its link [N·m] (num_actuated, > 0), or empty
  /// for no limit; used where `joint_armature_kg_m2` is positive.
  std::vector<double> joint_gear_torque_limit_nm{};
};

/// The state a `World` starts from.
struct InitialState {
  /// Position of the root link frame in the world [m] (3).
  Eigen::Vector3d base_position_m = Eigen::Vector3d::Zero();
  /// Orientation of the root link frame in the world.
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();
  /// Velocity of the root link frame's origin, world frame [m/s] (3); floating base only.
  Eigen::Vector3d base_linear_velocity_m_s = Eigen::Vector3d::Zero();
  /// Angular velocity of the root link, world frame [rad/s] (3); floating base only.
  Eigen::Vector3d base_angular_velocity_rad_s = Eigen::Vector3d::Zero();
  /// Joint positions [rad] or [m] (num_actuated, actuated order), or empty for all zero.
  std::vector<double> joint_positions{};
  /// Joint velocities [rad/s] or [m/s] (num_actuated, actuated order), or empty for all zero.
  std::vector<double> joint_velocities{};
};

/// Numerical trouble a `World` detects while stepping (MuJoCo's mjtWarning). A warning is data
/// on the world: the run goes on, and the caller (a trial, a test) decides what it means.
enum class WorldWarning {
  /// A joint torque [N·m] or force [N] applied in a step was not finite (NaN or ±inf), as set
  /// by `set_joint_torque(s)`; first joint: that torque's joint.
  kNonFiniteTorque,
  /// A joint position or velocity became non-finite; first joint: the first such joint in
  /// actuated order. From then on `step` stops calling Bullet and only advances the clock.
  kNonFiniteJoint,
  /// The base position or velocity became non-finite (same consequence); first joint: -1.
  kNonFiniteBase,
};

/// Number of `WorldWarning` kinds.
inline constexpr int kWorldWarningCount = 3;

/// Name of a warning kind, e.g. "non_finite_joint".
std::string_view world_warning_name(WorldWarning warning);

/// How often one kind of warning was raised, and where first (MuJoCo's mjWarningStat).
struct WarningStats {
  /// Steps in which the warning was raised.
  std::int64_t count = 0;
  /// Actuated-order index of the joint first concerned, or -1 (none yet, or the base).
  int first_joint = -1;
  /// `World::step_count()` when the warning was first raised, or -1 (never).
  std::int64_t first_step = -1;
};

/// The step warnings of a `World`: one `WarningStats` per `WorldWarning` kind.
class WorldWarnings {
 public:
  /// The statistics of kind `warning`.
  const WarningStats& operator[](WorldWarning warning) const {
    return stats_[static_cast<std::size_t>(warning)];
  }
  /// Warnings raised over all kinds.
  std::int64_t total() const;
  /// True when any warning was raised.
  bool any() const { return total() > 0; }
  /// Counts one warning of kind `warning` about joint `joint` (or -1) at step `step`.
  void raise(WorldWarning warning, int joint, std::int64_t step);

 private:
  std::array<WarningStats, kWorldWarningCount> stats_{};
};

/// One robot on a ground plane (z = 0, normal +z), simulated by Bullet.
///
/// The robot's base floats unless the URDF root is `world`. Bullet's default multibody damping
/// is off, each joint's position limits are enforced by a btMultiBodyJointLimitConstraint, and
/// a movable joint given a Coulomb friction (`set_joint_friction`) carries an implicit friction
/// constraint. Stepping calls `stepSimulation(dt, 0)`: exactly one internal step.
/// A fresh World built from the same model, settings and initial state, fed the same torques,
/// gives bitwise the same trajectory in the same binary.
///
/// The `RobotModel` must outlive the World. Joint arrays are in `RobotModel::actuated_joints()`
/// order; link indices are `RobotModel::links()` indices. Stepping and sensing do not allocate
/// once Bullet's internal arrays have grown to their working size. Numerical trouble is counted
/// in `step_warnings()`; once the state is not finite, `step` stops calling Bullet and only
/// advances the clock, and `state_finite()` says so.
///
/// Example:
/// @code
///   const RobotModel model = load_robot_model("robot.urdf");
///   World world(model, WorldSettings{}, InitialState{.base_position_m = {0, 0, 0.3}});
///   for (int k = 0; k < 1000; ++k) {
///     world.set_joint_torques(torques);  // held until changed; re-applied every step
///     world.step();
///   }
/// @endcode
class World {
 public:
  /// Builds the Bullet world.
  /// @throws std::invalid_argument for settings out of range, initial joint arrays of the wrong
  ///   size or positions outside the joint limits, non-finite initial values, or unknown link
  ///   names in `excluded_collision_pairs`.
  World(const RobotModel& model, const WorldSettings& settings = {},
        const InitialState& initial = {});
  ~World();
  World(World&& other) noexcept;
  World& operator=(World&& other) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// The model this world was built from.
  const RobotModel& model() const;
  /// The settings this world was built with.
  const WorldSettings& settings() const;
  /// What building the world changed on its own, each a sentence: the body pairs excluded
  /// from self-collision because they overlap at the reference pose
  /// (`WorldSettings::exclude_overlapping_pairs`), naming both bodies' head links and the depth.
  const std::vector<std::string>& warnings() const;
  /// The body pairs excluded because they overlap at the reference pose, as pairs of the
  /// bodies' head link names (index order).
  const std::vector<std::pair<std::string, std::string>>& overlapping_pairs() const;

  /// Sets every joint's torque [N·m] or force [N] (num_actuated); held and re-applied at every
  /// step until changed.
  /// @throws std::invalid_argument when the size is not num_actuated.
  void set_joint_torques(std::span<const double> torques);
  /// Sets joint `joint`'s torque [N·m] or force [N]; held until changed.
  void set_joint_torque(int joint, double torque);
  /// Sets joint `joint`'s Coulomb friction [N·m] or [N] (>= 0): an implicit constraint that
  /// resists motion with at most this torque and holds the joint still under smaller loads.
  /// @throws std::invalid_argument when negative or not finite.
  void set_joint_friction(int joint, double friction);
  /// Joint `joint`'s Coulomb friction [N·m] or [N].
  double joint_friction(int joint) const;
  /// Couples joint `joint` rigidly to a geared motor's rotor of reflected inertia
  /// `armature_kg_m2` = N²·J_rotor [kg·m²] (> 0; 0 removes the rotor). From then on the joint's
  /// torque (`set_joint_torque`) drives rotor and link together through an implicit row of the
  /// constraint solver (physics/rotor_constraint.h), and the gear passes at most
  /// `gear_torque_limit_nm` [N·m] (> 0, may be +inf) to the link.
  /// @throws std::invalid_argument when a value is negative, zero or not finite.
  void set_joint_armature(int joint, double armature_kg_m2, double gear_torque_limit_nm);
  /// Joint `joint`'s reflected rotor inertia [kg·m²] (0: none).
  double joint_armature(int joint) const;
  /// Torque [N·m] or force [N] the drive passed to joint `joint`'s link in the last step: the
  /// gear torque when a rotor is coupled (motor torque less the rotor's inertial torque),
  /// otherwise the applied torque.
  double joint_drive_torque(int joint) const;

  /// Advances the simulation by one time step.
  void step();
  /// Simulated time [s] (step count times the time step).
  double time_s() const;
  /// Steps taken.
  std::int64_t step_count() const;
  /// True while every position and velocity is finite: no kNonFiniteJoint or kNonFiniteBase
  /// warning was raised.
  bool state_finite() const;
  /// The numerical warnings raised while stepping (none for a healthy run).
  const WorldWarnings& step_warnings() const;

  /// Joint positions [rad] or [m] after the last step (num_actuated).
  std::span<const double> joint_positions() const;
  /// Joint velocities [rad/s] or [m/s] after the last step (num_actuated).
  std::span<const double> joint_velocities() const;
  /// Torques [N·m] or forces [N] applied to the joints in the last step (num_actuated).
  std::span<const double> applied_torques() const;
  /// Joint `joint`'s position [rad] or [m].
  double joint_position(int joint) const;
  /// Joint `joint`'s velocity [rad/s] or [m/s].
  double joint_velocity(int joint) const;
  /// Torque [N·m] or force [N] that joint `joint`'s friction constraint applied in the last
  /// step (opposes the motion; 0 when friction is 0).
  double joint_friction_torque(int joint) const;

  /// Position of the root link frame, world frame [m] (3).
  Eigen::Vector3d base_position_m() const;
  /// Orientation of the root link frame in the world.
  Eigen::Quaterniond base_orientation() const;
  /// Rotation matrix of the root link frame (columns: its axes in world coordinates).
  Eigen::Matrix3d base_rotation() const;
  /// Roll, pitch, yaw of the root link frame [rad] (3): R = Rz(yaw) Ry(pitch) Rx(roll), as URDF
  /// `rpy`.
  Eigen::Vector3d base_rpy_rad() const;
  /// Velocity of the root link frame's origin, world frame [m/s] (3).
  Eigen::Vector3d base_linear_velocity_m_s() const;
  /// Angular velocity of the base, world frame [rad/s] (3).
  Eigen::Vector3d base_angular_velocity_rad_s() const;

  /// Pose of link `link`'s frame in the world.
  Eigen::Isometry3d link_pose(int link) const;
  /// World position [m] of a point fixed in link `link`, given in the link frame [m] (3).
  Eigen::Vector3d link_point_m(
      int link, const Eigen::Vector3d& point_in_link_m = Eigen::Vector3d::Zero()) const;

  /// True when link `link` touched the ground in the last step (a contact point with a
  /// positive normal impulse or no separation).
  bool link_in_ground_contact(int link) const;
  /// Normal force the ground exerted on link `link` in the last step [N].
  double link_ground_normal_force_n(int link) const;
  /// Where the ground's normal force on link `link` acted in the last step: the mean of its
  /// contact points on the ground, weighted by their normal impulses, world frame [m] (3); the
  /// zero vector when the ground pushed on no point of the link.
  Eigen::Vector3d link_ground_pressure_centre_m(int link) const;
  /// Friction force the ground exerted on link `link` in the last step, world frame [N] (3):
  /// the solver's friction impulses over the step, in the ground's plane.
  Eigen::Vector3d link_ground_friction_force_n(int link) const;
  /// One flag per link (links().size()): 1 when the link touched the ground in the last step.
  std::span<const std::uint8_t> ground_contacts() const;

  /// Centre of mass of the whole robot, world frame [m] (3).
  Eigen::Vector3d centre_of_mass_m() const;
  /// Angular momentum of all bodies about the whole robot's centre of mass, world frame
  /// [kg·m²/s] (3). The rotors' reflected inertia acts in joint space only and carries none.
  Eigen::Vector3d angular_momentum_kg_m2_s() const;
  /// Linear momentum of all bodies, world frame [kg·m/s] (3); over the total mass it is the
  /// centre of mass's velocity.
  Eigen::Vector3d linear_momentum_kg_m_s() const;

  /// Kinetic energy of all bodies and rotors [J].
  double kinetic_energy_j() const;
  /// Gravitational potential energy of all bodies relative to the world origin [J].
  double potential_energy_j() const;
  /// Kinetic plus potential energy [J].
  double mechanical_energy_j() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wearlab::physics
