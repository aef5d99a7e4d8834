#include "view/viewer_scene.h"

#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "wear/servo_params.h"

namespace wearlab::view {
namespace {

const std::filesystem::path kUrdf =
    std::filesystem::path(WEARLAB_DATA_DIR) / "robots" / "aibo_ers7" / "aibo_ers7.urdf";

const physics::RobotModel& robot() {
  static const physics::RobotModel model = [] {
    physics::LoadOptions load;
    load.load_visual_meshes = true;
    return physics::load_robot_model(kUrdf, load);
  }();
  return model;
}

// Each of the robot's four OBJ files is embedded once, however many links show it, and every
// mesh visual points at one of them.
TEST(ViewerScene, EachMeshFileIsEmbeddedOnce) {
  const nlohmann::json scene = robot_scene_json(robot());
  EXPECT_EQ(scene["meshes"].size(), 4u);
  int mesh_visuals = 0;
  for (const auto& link : scene["links"]) {
    for (const auto& v : link["visuals"]) {
      if (v.contains("mesh")) {
        ++mesh_visuals;
        EXPECT_LT(v["mesh"].get<std::size_t>(), scene["meshes"].size());
      }
    }
  }
  EXPECT_EQ(mesh_visuals, 1 + 1 + 4 + 4);  // body, head, four upper and four lower legs
}

// Mesh vertices are the loaded ones to within half the 0.01 mm unit, and triangles index them.
TEST(ViewerScene, MeshVerticesRoundTripToTheUnit) {
  const nlohmann::json scene = robot_scene_json(robot());
  const physics::Link& body = robot().links()[robot().link_index("body")];
  const physics::Mesh& mesh = body.visuals.at(0).mesh;
  const nlohmann::json& m =
      scene["meshes"][scene["links"][robot().link_index("body")]["visuals"][0]["mesh"].get<int>()];
  ASSERT_EQ(m["v"].size(), 3 * mesh.vertices_m.size());
  for (std::size_t i = 0; i < mesh.vertices_m.size(); ++i) {
    for (int a = 0; a < 3; ++a) {
      EXPECT_LE(std::abs(m["v"][3 * i + a].get<double>() * kMeshUnitM - mesh.vertices_m[i][a]),
                0.5 * kMeshUnitM + 1e-12);
    }
  }
  EXPECT_EQ(m["t"].size(), 3 * mesh.triangles.size());
}

// Every servo of the trace is a revolute joint of the scene, with its child and parent links.
TEST(ViewerScene, EveryServoIsARevoluteJoint) {
  const nlohmann::json scene = robot_scene_json(robot());
  std::set<std::string> revolute;
  for (const auto& j : scene["joints"]) {
    if (j["type"] == "revolute") revolute.insert(j["name"].get<std::string>());
    EXPECT_GE(j["child"].get<int>(), 0);
    EXPECT_GE(j["parent"].get<int>(), 0);
  }
  for (std::string_view s : wear::kServoNames) EXPECT_TRUE(revolute.count(std::string(s))) << s;
  EXPECT_EQ(scene["links"][scene["root"].get<int>()]["name"], "body");
}

// The gates lie where the body origin stops: lap 1 ends at the far gate, x = lap_distance_m(1)
// (1.640864 m on the thesis's course: 2.2 − 0.2 − 0.25 − 0.109136), and the boxes' facing sides
// are at −start_gap and box_gap − start_gap.
TEST(ViewerScene, GatesLieWhereTheLapsStop) {
  const aibo::Course course;
  const nlohmann::json c = course_scene_json(course);
  ASSERT_EQ(c["gates"].size(), 2u);
  EXPECT_NEAR(c["gates"][1]["x"].get<double>(), 1.640864, 1e-12);
  EXPECT_NEAR(c["gates"][1]["x"].get<double>(), aibo::lap_distance_m(course, 1), 1e-12);
  EXPECT_NEAR(c["gates"][0]["x"].get<double>(), -0.2 + 0.25 + 0.109136, 1e-12);
  EXPECT_NEAR(c["boxes"][0]["centre"][0].get<double>() + 0.5 * course.box_length_m, -0.2, 1e-12);
  EXPECT_NEAR(c["boxes"][1]["centre"][0].get<double>() - 0.5 * course.box_length_m, 2.0, 1e-12);
  aibo::Course bad;
  bad.box_gap_m = -1.0;
  EXPECT_THROW(course_scene_json(bad), std::invalid_argument);
}

}  // namespace
}  // namespace wearlab::view
