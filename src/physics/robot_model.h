#pragma once
/// The immutable description of a robot loaded from a URDF file: links with their inertia and
/// geometry, joints with their limits, and the rigid bodies that remain once fixed joints are
/// merged. Nothing here changes after `load_robot_model` returns; the simulation state lives in
/// `World`.

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "physics/mesh_loader.h"

namespace wearlab::physics {

/// URDF joint types the loader accepts (`floating` and `planar` are rejected).
enum class JointType { kRevolute, kContinuous, kPrismatic, kFixed };

/// The URDF name of a joint type: "revolute", "continuous", "prismatic" or "fixed".
const char* joint_type_name(JointType type);

/// URDF geometry types.
enum class GeometryType { kSphere, kBox, kCylinder, kMesh };

/// One `<visual>` or `<collision>` element of a link.
struct Geometry {
  /// Which primitive, or a mesh.
  GeometryType type = GeometryType::kSphere;
  /// Pose of the geometry frame in its link frame (URDF `<origin>`), [m] and rotation.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  /// Sphere or cylinder radius [m].
  double radius_m = 0.0;
  /// Cylinder length along the geometry frame's z axis [m].
  double length_m = 0.0;
  /// Box full extents along x, y, z [m] (3).
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();
  /// Mesh file as resolved on disk (mesh only).
  std::filesystem::path mesh_file;
  /// Mesh as loaded and scaled, in the geometry frame (mesh only).
  Mesh mesh;
  /// Convex hull vertices of `mesh` [m], in the geometry frame (collision meshes only; this is
  /// what collides), simplified to `LoadOptions::hull_vertex_budget`.
  std::vector<Eigen::Vector3d> hull_vertices_m;
  /// Vertices of the exact convex hull before simplification (collision meshes only).
  int exact_hull_vertex_count = 0;
};

/// One URDF `<link>`.
struct Link {
  /// URDF name.
  std::string name;
  /// Index into `RobotModel::joints()` of the joint whose child this link is; -1 for the root.
  int parent_joint = -1;
  /// Indices into `RobotModel::joints()` of the joints whose parent this link is, URDF order.
  std::vector<int> child_joints;
  /// Mass [kg] (0 when the link has no `<inertial>`).
  double mass_kg = 0.0;
  /// Centre of mass in the link frame [m] (3).
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();
  /// Inertia about the centre of mass, in link-frame axes [kg·m²] (3 x 3, symmetric).
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();
  /// Collision geometry, URDF order.
  std::vector<Geometry> collisions;
  /// Visual geometry, URDF order. Visual meshes are loaded only with
  /// `LoadOptions::load_visual_meshes`; otherwise `mesh` stays empty and only `mesh_file` is set.
  std::vector<Geometry> visuals;
  /// Coulomb friction coefficient of this link's colliders from the Bullet-style URDF extension
  /// `<contact><lateral_friction value="..."/></contact>`; empty when not given.
  std::optional<double> lateral_friction;
  /// Index into `RobotModel::bodies()` of the rigid body this link belongs to.
  int body = -1;
  /// Pose of this link's frame in the frame of its body's head link.
  Eigen::Isometry3d pose_in_body = Eigen::Isometry3d::Identity();
  /// Line of the `<link>` element in the URDF file.
  int line = 0;
};

/// One URDF `<joint>`.
struct Joint {
  /// URDF name.
  std::string name;
  /// Joint type.
  JointType type = JointType::kFixed;
  /// Index into `RobotModel::links()` of the parent link.
  int parent_link = -1;
  /// Index into `RobotModel::links()` of the child link.
  int child_link = -1;
  /// Pose of the child link frame in the parent link frame at q = 0 (URDF `<origin>`).
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  /// Unit joint axis in the child link frame (URDF `<axis>`, default x) (3).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  /// Lower position limit [rad] or [m]; -inf for continuous and fixed joints.
  double lower = -std::numeric_limits<double>::infinity();
  /// Upper position limit [rad] or [m]; +inf for continuous and fixed joints.
  double upper = std::numeric_limits<double>::infinity();
  /// Speed limit [rad/s] or [m/s] (URDF `<limit velocity>`); +inf when not given.
  double velocity_limit = std::numeric_limits<double>::infinity();
  /// Effort limit [N·m] or [N] (URDF `<limit effort>`); +inf when not given.
  double effort_limit = std::numeric_limits<double>::infinity();
  /// URDF `<dynamics damping>` [N·m·s/rad] or [N·s/m]; stored, not applied by `World`.
  double damping = 0.0;
  /// URDF `<dynamics friction>` [N·m] or [N]; stored, not applied by `World` (see
  /// `World::set_joint_friction`).
  double friction = 0.0;
  /// Position in `RobotModel::actuated_joints()`; -1 for fixed joints.
  int actuated_index = -1;
  /// Line of the `<joint>` element in the URDF file.
  int line = 0;
};

/// One rigid body of the simulation: a link together with every link fixed to it. Bodies are
/// ordered parents first; body 0 is the base (the URDF root).
struct RigidBody {
  /// Index into `RobotModel::links()` of the link that heads the body (the root, or the child
  /// of the movable joint); the body frame is this link's frame.
  int head_link = -1;
  /// Indices into `RobotModel::links()` of every link merged into the body, head first.
  std::vector<int> links;
  /// Index of the parent body; -1 for the base.
  int parent_body = -1;
  /// Index into `RobotModel::joints()` of the movable joint to the parent; -1 for the base.
  int joint = -1;
  /// Pose of that joint's frame in the parent body's frame at q = 0.
  Eigen::Isometry3d joint_in_parent = Eigen::Isometry3d::Identity();
  /// Total mass of the merged links [kg].
  double mass_kg = 0.0;
  /// Centre of mass in the body frame [m] (3).
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();
  /// Inertia about the centre of mass, in body-frame axes [kg·m²] (3 x 3).
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();
  /// Coulomb friction coefficient of the body's colliders (from its links' `<contact>`); empty
  /// when none of its links gives one.
  std::optional<double> lateral_friction;
};

/// How `load_robot_model` reads a URDF file beyond what the file says.
struct LoadOptions {
  /// Folders searched first, in order, for `package://NAME/rest` mesh names: `DIR/NAME/rest`,
  /// or `DIR/rest` when DIR itself is called NAME (the ROS_PACKAGE_PATH convention; see
  /// `split_package_path`). Not searched recursively.
  std::vector<std::filesystem::path> package_paths{};
  /// Load visual meshes (for something that draws them). When false they are not read: a
  /// missing visual mesh file is then a warning, not an error (the physics never uses it).
  /// When true, a missing or unreadable visual mesh is an error, as for collision meshes.
  bool load_visual_meshes = false;
  /// Largest number of vertices a collision hull keeps; a hull with more is replaced by
  /// Bullet's btShapeHull of it (support vertices in 42 directions, so at most 42 vertices).
  /// 0 keeps every vertex of the exact hull. Must be 0 or at least 42.
  int hull_vertex_budget = 64;
  /// Repair placeholder bodies instead of rejecting them: a body (a link with every link fixed
  /// to it) whose inertia is invalid, or that moves with no mass, and whose mass is below
  /// `placeholder_mass_fraction` of the robot's total, gets mass max(m, 1e-4·M_total) and an
  /// isotropic inertia max(trace(I)/3, 0.4·m·(0.01 m)²) (a 1 cm solid sphere at least); the
  /// added mass is booked on the body's head link, the links' own tensors stay as in the file.
  /// Every repair is reported in `RobotModel::warnings()`. Off: such a body is an error.
  bool repair_placeholder_inertia = false;
  /// Mass fraction of the robot below which a body counts as a placeholder (see above).
  double placeholder_mass_fraction = 1e-3;
};

/// Folders of a ROS_PACKAGE_PATH-style list (separated by ':'; empty entries skipped).
std::vector<std::filesystem::path> split_package_path(std::string_view list);

/// The robot as loaded from URDF. Immutable; build it with `load_robot_model`.
///
/// Fixed joints are merged into their parent: the child's mass and inertia are added to the
/// parent body and its geometry is carried along, so the simulation sees one rigid body per
/// movable joint plus the base. Merged links keep their names, poses and contact reporting.
/// A root link named `world` (the Gazebo convention) fixes the robot to the world; any other
/// root is a floating base.
class RobotModel {
 public:
  /// Robot name (URDF `<robot name>`).
  const std::string& name() const { return name_; }
  /// The URDF file this model was read from.
  const std::filesystem::path& source_file() const { return source_file_; }
  /// Every link, in URDF document order.
  const std::vector<Link>& links() const { return links_; }
  /// Every joint, in URDF document order.
  const std::vector<Joint>& joints() const { return joints_; }
  /// The rigid bodies after merging fixed joints, parents first; body 0 is the base.
  const std::vector<RigidBody>& bodies() const { return bodies_; }
  /// Indices into `joints()` of the movable (revolute, continuous, prismatic) joints in URDF
  /// document order; this order is the order of every per-joint array of `World`.
  const std::vector<int>& actuated_joints() const { return actuated_joints_; }
  /// Number of actuated joints.
  int num_actuated() const { return static_cast<int>(actuated_joints_.size()); }
  /// Index of the root link in `links()`.
  int root_link() const { return root_link_; }
  /// True when the root link is `world`: the base is welded to the world.
  bool fixed_base() const { return fixed_base_; }
  /// Sum of all link masses [kg] (after any placeholder repair).
  double total_mass_kg() const { return total_mass_kg_; }
  /// What the loader found questionable but accepted, each "FILE:LINE: what; why it is
  /// accepted": link inertias that are invalid on their own but harmless once merged,
  /// repaired placeholder inertias, visual meshes not found, joints without position limits
  /// or without effort/velocity limits. Empty for a clean file.
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// Index in `links()` of the link called `name`.
  /// @throws std::invalid_argument naming the robot file when there is no such link.
  int link_index(std::string_view name) const;
  /// Index in `joints()` of the joint called `name`.
  /// @throws std::invalid_argument naming the robot file when there is no such joint.
  int joint_index(std::string_view name) const;
  /// Position in `actuated_joints()` of the movable joint called `name`.
  /// @throws std::invalid_argument when there is no such joint or it is fixed.
  int actuated_index(std::string_view name) const;
  /// Index in `links()` of the link called `name`, or -1.
  int find_link(std::string_view name) const;
  /// Index in `joints()` of the joint called `name`, or -1.
  int find_joint(std::string_view name) const;
  /// The `i`-th actuated joint (`joints()[actuated_joints()[i]]`).
  const Joint& actuated_joint(int i) const { return joints_[actuated_joints_.at(i)]; }

 private:
  friend RobotModel load_robot_model(const std::filesystem::path& urdf, const LoadOptions& options);
  RobotModel() = default;

  std::string name_;
  std::filesystem::path source_file_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<RigidBody> bodies_;
  std::vector<int> actuated_joints_;
  int root_link_ = -1;
  bool fixed_base_ = false;
  double total_mass_kg_ = 0.0;
  std::vector<std::string> warnings_;
};

/// Reads and validates a URDF file (urdfdom), loading every mesh it names (assimp).
///
/// Mesh file names are resolved relative to the URDF file's folder; `file://` names are taken
/// as absolute paths; `package://NAME/rest` is looked up in `options.package_paths` first,
/// then as `rest` under the first ancestor folder of the URDF file called NAME, then under
/// `ANCESTOR/NAME/` for each ancestor, then relative to the URDF file's folder and its parent.
///
/// Checked, each failing with a message naming file, line and element: well-formed XML; the
/// elements and attributes urdfdom needs; masses >= 0; positive sphere/cylinder/box sizes;
/// unit-normalisable joint axes; lower <= upper, velocity > 0 and effort > 0 for limited
/// joints; every collision mesh readable and spanning a volume (visual meshes too when
/// loaded); no two merged links with different `lateral_friction`. Inertia is checked on
/// the merged bodies: each body's tensor positive definite and satisfying the triangle
/// inequality, and a positive mass on every moving body; every offending body is listed in
/// one error, one line per offending link (`FILE:LINE: ...`), unless repaired as a
/// placeholder (`LoadOptions::repair_placeholder_inertia`).
/// @param[in] urdf  URDF file.
/// @param[in] options  search path, visual meshes, hull budget, inertia repair.
/// @throws std::invalid_argument on any of the above, or for options out of range.
RobotModel load_robot_model(const std::filesystem::path& urdf, const LoadOptions& options = {});

}  // namespace wearlab::physics
