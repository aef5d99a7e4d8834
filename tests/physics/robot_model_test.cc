#include "physics/robot_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "physics_test_support.h"

namespace wearlab::physics {
namespace {

using testing::data_path;
using testing::write_temp;

// message of the std::invalid_argument `load_robot_model(path)` throws, or "" when none
std::string load_error(const std::filesystem::path& path) {
  try {
    load_robot_model(path);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

// a URDF with one body link and one joint to `child_text` (a link), for error tests
std::string robot_with(const std::string& body_inertial, const std::string& rest) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"bad\">\n  <link name=\"body\">\n" + body_inertial +
         "  </link>\n" + rest + "</robot>\n";
}

const std::string kGoodInertial =
    "    <inertial><mass value=\"1\"/>"
    "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial>\n";

// the arm loads with its two joints in URDF order, their limits, and its masses
TEST(RobotModel, LoadsJointsLimitsAndMasses) {
  const RobotModel model = load_robot_model(data_path("two_link_arm.urdf"));
  EXPECT_EQ(model.name(), "two_link_arm");
  EXPECT_TRUE(model.fixed_base());
  ASSERT_EQ(model.num_actuated(), 2);
  const Joint& shoulder = model.actuated_joint(0);
  const Joint& elbow = model.actuated_joint(1);
  EXPECT_EQ(shoulder.name, "shoulder");
  EXPECT_EQ(elbow.name, "elbow");
  EXPECT_EQ(shoulder.type, JointType::kRevolute);
  EXPECT_DOUBLE_EQ(shoulder.lower, -1.5);
  EXPECT_DOUBLE_EQ(shoulder.upper, 1.5);
  EXPECT_DOUBLE_EQ(shoulder.effort_limit, 10.0);
  EXPECT_DOUBLE_EQ(shoulder.velocity_limit, 5.0);
  EXPECT_DOUBLE_EQ(elbow.lower, -2.0);
  EXPECT_DOUBLE_EQ(elbow.velocity_limit, 8.0);
  EXPECT_DOUBLE_EQ(elbow.damping, 0.01);
  EXPECT_DOUBLE_EQ(elbow.friction, 0.02);
  EXPECT_EQ(model.actuated_index("elbow"), 1);
  EXPECT_THROW(model.actuated_index("tool"), std::invalid_argument);
  EXPECT_THROW(model.link_index("nose"), std::invalid_argument);
  EXPECT_NEAR(model.total_mass_kg(), 3.0 + 0.8 + 0.5 + 0.1, 1e-12);
  EXPECT_NEAR(model.links()[model.link_index("forearm")].mass_kg, 0.5, 1e-15);
}

// fixed joints merge: world+stand, upper arm, forearm+tip; merged mass and centre of mass add up
TEST(RobotModel, FixedJointsMergeIntoParentBody) {
  const RobotModel model = load_robot_model(data_path("two_link_arm.urdf"));
  ASSERT_EQ(model.bodies().size(), 3u);
  const Link& tip = model.links()[model.link_index("tip")];
  const Link& forearm = model.links()[model.link_index("forearm")];
  EXPECT_EQ(tip.body, forearm.body);
  EXPECT_EQ(model.links()[model.link_index("stand")].body, 0);
  EXPECT_NEAR((tip.pose_in_body.translation() - Eigen::Vector3d(0.25, 0, 0)).norm(), 0.0, 1e-15);
  const RigidBody& body = model.bodies()[static_cast<std::size_t>(forearm.body)];
  EXPECT_NEAR(body.mass_kg, 0.6, 1e-15);
  EXPECT_NEAR(body.com_m.x(), (0.5 * 0.125 + 0.1 * 0.25) / 0.6, 1e-15);
  // parallel axis: izz = 0.0028 + 0.00001 + 0.5 d1^2 + 0.1 d2^2
  const double d1 = body.com_m.x() - 0.125;
  const double d2 = 0.25 - body.com_m.x();
  EXPECT_NEAR(body.inertia_kg_m2(2, 2), 0.0028 + 0.00001 + 0.5 * d1 * d1 + 0.1 * d2 * d2, 1e-15);
}

// the quadruped has 12 actuated joints, 13 bodies, the documented mass, and PD inertias
TEST(RobotModel, QuadrupedInertiasArePositiveDefinite) {
  const RobotModel model = load_robot_model(data_path("quadruped.urdf"));
  EXPECT_EQ(model.num_actuated(), 12);
  EXPECT_EQ(model.bodies().size(), 13u);
  EXPECT_FALSE(model.fixed_base());
  EXPECT_NEAR(model.total_mass_kg(), 1.2 + 0.2 + 4 * (0.05 + 0.1 + 0.06 + 0.01), 1e-12);
  for (const Link& link : model.links()) {
    ASSERT_GT(link.mass_kg, 0.0) << link.name;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(link.inertia_kg_m2);
    EXPECT_GT(solver.eigenvalues().minCoeff(), 0.0) << link.name;
  }
  EXPECT_EQ(model.links()[model.link_index("lf_paw")].lateral_friction, 1.0);
}

// an inertial origin with rpy rotates the tensor into the link frame: I_link = R I R^T
TEST(RobotModel, InertialOriginRotatesTensor) {
  const RobotModel model = load_robot_model(data_path("pendulum.urdf"));
  const Link& arm = model.links()[model.link_index("arm")];
  const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  Eigen::Matrix3d inertia;
  inertia << 0.02, 0.001, 0.002, 0.001, 0.03, -0.001, 0.002, -0.001, 0.025;
  EXPECT_NEAR((arm.inertia_kg_m2 - rotation * inertia * rotation.transpose()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((arm.com_m - Eigen::Vector3d(0, 0, -0.5)).norm(), 0.0, 1e-15);
  EXPECT_EQ(model.actuated_joint(0).type, JointType::kContinuous);
  EXPECT_TRUE(std::isinf(model.actuated_joint(0).upper));
}

// a package:// visual mesh is found under the ancestor folder of that name, and a collision
// mesh becomes the 8-corner hull of the scaled cube
TEST(RobotModel, MeshGeometryResolvesAndBecomesHull) {
  const RobotModel model =
      load_robot_model(data_path("mesh_box.urdf"), LoadOptions{.load_visual_meshes = true});
  const Link& cube = model.links()[0];
  ASSERT_EQ(cube.visuals.size(), 1u);
  ASSERT_EQ(cube.collisions.size(), 1u);
  EXPECT_EQ(std::filesystem::weakly_canonical(cube.visuals[0].mesh_file),
            std::filesystem::weakly_canonical(data_path("meshes/cube.obj")));
  EXPECT_EQ(cube.visuals[0].mesh.triangles.size(), 12u);
  ASSERT_EQ(cube.collisions[0].hull_vertices_m.size(), 8u);
  for (const Eigen::Vector3d& v : cube.collisions[0].hull_vertices_m) {
    EXPECT_NEAR(v.cwiseAbs().maxCoeff(), 0.05, 1e-8);  // single-precision assimp
  }
}

// malformed XML names the file and the line
TEST(RobotModel, BadXmlNamesFileAndLine) {
  const auto path = write_temp("bad_xml.urdf", "<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n");
  const std::string error = load_error(path);
  EXPECT_NE(error.find("bad_xml.urdf:"), std::string::npos) << error;
  EXPECT_NE(error.find("XML error"), std::string::npos) << error;
}

// an <inertial> without <mass> names the file and the link
TEST(RobotModel, MissingMassNamesLink) {
  const auto path = write_temp(
      "no_mass.urdf",
      robot_with("    <inertial><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" "
                 "izz=\"1\"/></inertial>\n",
                 ""));
  const std::string error = load_error(path);
  EXPECT_NE(error.find("no_mass.urdf:4"), std::string::npos) << error;
  EXPECT_NE(error.find("link 'body'"), std::string::npos) << error;
  EXPECT_NE(error.find("<mass"), std::string::npos) << error;
}

// a negative mass names the link and says what was expected
TEST(RobotModel, NegativeMassNamesLink) {
  const auto path = write_temp(
      "negative_mass.urdf",
      robot_with("    <inertial><mass value=\"-2\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" "
                 "iyz=\"0\" izz=\"1\"/></inertial>\n",
                 ""));
  const std::string error = load_error(path);
  EXPECT_NE(error.find("negative_mass.urdf:3"), std::string::npos) << error;
  EXPECT_NE(error.find("link 'body'"), std::string::npos) << error;
  EXPECT_NE(error.find("-2"), std::string::npos) << error;
  EXPECT_NE(error.find(">= 0"), std::string::npos) << error;
}

// an inertia tensor with a negative principal moment, or one violating the triangle
// inequality, names the link
TEST(RobotModel, NonPositiveDefiniteInertiaNamesLink) {
  const auto indefinite = write_temp(
      "indefinite.urdf",
      robot_with("    <inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0.02\" ixz=\"0\" "
                 "iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial>\n",
                 ""));
  std::string error = load_error(indefinite);
  EXPECT_NE(error.find("indefinite.urdf:3"), std::string::npos) << error;
  EXPECT_NE(error.find("link 'body'"), std::string::npos) << error;
  EXPECT_NE(error.find("positive definite"), std::string::npos) << error;
  const auto unphysical = write_temp(
      "unphysical.urdf",
      robot_with("    <inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" "
                 "iyy=\"0.01\" iyz=\"0\" izz=\"0.05\"/></inertial>\n",
                 ""));
  error = load_error(unphysical);
  EXPECT_NE(error.find("triangle inequality"), std::string::npos) << error;
}

// a collision mesh that does not exist names the link, the mesh and the file
TEST(RobotModel, MissingMeshNamesLinkAndMesh) {
  const auto path = write_temp(
      "missing_mesh.urdf",
      robot_with(kGoodInertial + "    <collision><geometry><mesh filename=\"nowhere/leg.stl\"/>"
                                 "</geometry></collision>\n",
                 ""));
  const std::string error = load_error(path);
  EXPECT_NE(error.find("missing_mesh.urdf:5"), std::string::npos) << error;
  EXPECT_NE(error.find("link 'body'"), std::string::npos) << error;
  EXPECT_NE(error.find("nowhere/leg.stl"), std::string::npos) << error;
  EXPECT_NE(error.find("not found"), std::string::npos) << error;
}

// a visual mesh that assimp cannot read is an error too when visual meshes are loaded
TEST(RobotModel, BadVisualMeshNamesLink) {
  const auto path = write_temp(
      "bad_visual.urdf",
      robot_with(kGoodInertial + "    <visual><geometry><mesh filename=\"" +
                     data_path("meshes/garbage.stl").string() + "\"/></geometry></visual>\n",
                 ""));
  std::string error;
  try {
    load_robot_model(path, LoadOptions{.load_visual_meshes = true});
  } catch (const std::invalid_argument& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("bad_visual.urdf:5"), std::string::npos) << error;
  EXPECT_NE(error.find("<visual> mesh"), std::string::npos) << error;
  EXPECT_NE(error.find("garbage.stl"), std::string::npos) << error;
}

// joint errors name the joint: lower above upper, a missing limit, an undefined link, and an
// unsupported type
TEST(RobotModel, JointErrorsNameTheJoint) {
  const std::string child = "  <link name=\"leg\">\n" + kGoodInertial + "  </link>\n";
  auto joint = [&](const std::string& type, const std::string& inner) {
    return child + "  <joint name=\"hip\" type=\"" + type +
           "\">\n    <parent link=\"body\"/><child link=\"leg\"/>\n" + inner + "  </joint>\n";
  };
  std::string error = load_error(write_temp(
      "inverted_limit.urdf",
      robot_with(kGoodInertial,
                 joint("revolute", "    <limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/>\n"))));
  EXPECT_NE(error.find("inverted_limit.urdf:"), std::string::npos) << error;
  EXPECT_NE(error.find("joint 'hip'"), std::string::npos) << error;
  EXPECT_NE(error.find("lower <= upper"), std::string::npos) << error;

  error = load_error(write_temp("no_limit.urdf", robot_with(kGoodInertial, joint("revolute", ""))));
  EXPECT_NE(error.find("joint 'hip'"), std::string::npos) << error;
  EXPECT_NE(error.find("<limit"), std::string::npos) << error;

  error = load_error(write_temp(
      "zero_velocity.urdf",
      robot_with(kGoodInertial,
                 joint("revolute", "    <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"0\"/>\n"))));
  EXPECT_NE(error.find("joint 'hip'"), std::string::npos) << error;
  EXPECT_NE(error.find("velocity"), std::string::npos) << error;

  error = load_error(write_temp(
      "floating.urdf", robot_with(kGoodInertial, joint("floating", ""))));
  EXPECT_NE(error.find("joint 'hip'"), std::string::npos) << error;
  EXPECT_NE(error.find("not supported"), std::string::npos) << error;

  error = load_error(write_temp(
      "undefined_parent.urdf",
      robot_with(kGoodInertial, child + "  <joint name=\"hip\" type=\"fixed\">\n    <parent "
                                        "link=\"torso\"/><child link=\"leg\"/>\n  </joint>\n")));
  EXPECT_NE(error.find("joint 'hip'"), std::string::npos) << error;
  EXPECT_NE(error.find("'torso'"), std::string::npos) << error;
}

// a link moved by a joint but without mass is rejected, naming the joint
TEST(RobotModel, MasslessMovingLinkNamesJoint) {
  const std::string rest =
      "  <link name=\"leg\"/>\n  <joint name=\"hip\" type=\"continuous\">\n    <parent "
      "link=\"body\"/><child link=\"leg\"/>\n  </joint>\n";
  const std::string error = load_error(write_temp("massless.urdf", robot_with(kGoodInertial, rest)));
  EXPECT_NE(error.find("massless.urdf:7"), std::string::npos) << error;
  EXPECT_NE(error.find("joint 'hip'"), std::string::npos) << error;
  EXPECT_NE(error.find("mass"), std::string::npos) << error;
}

// links merged through a fixed joint may not ask for different friction coefficients
TEST(RobotModel, ConflictingFrictionOfMergedLinksIsRejected) {
  const std::string rest =
      "  <link name=\"paw\"><contact><lateral_friction value=\"0.9\"/></contact></link>\n"
      "  <joint name=\"mount\" type=\"fixed\">\n    <parent link=\"body\"/><child link=\"paw\"/>\n"
      "  </joint>\n";
  const std::string body = kGoodInertial + "    <contact><lateral_friction value=\"0.3\"/></contact>\n";
  const std::string error = load_error(write_temp("friction.urdf", robot_with(body, rest)));
  EXPECT_NE(error.find("link 'paw'"), std::string::npos) << error;
  EXPECT_NE(error.find("'body'"), std::string::npos) << error;
}

}  // namespace
}  // namespace wearlab::physics
