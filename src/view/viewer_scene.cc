#include "view/viewer_scene.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace wearlab::view {
namespace {

// half the track's width the gates span across [m]
constexpr double kGateHalfWidthM = 0.3;

void put_pose(nlohmann::json& j, const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d p = pose.translation();
  const Eigen::Quaterniond q(pose.rotation());
  j["xyz"] = {p.x(), p.y(), p.z()};
  j["quat"] = {q.x(), q.y(), q.z(), q.w()};
}

nlohmann::json mesh_json(const physics::Mesh& mesh) {
  std::vector<long> v;
  v.reserve(3 * mesh.vertices_m.size());
  for (const Eigen::Vector3d& p : mesh.vertices_m) {
    for (int a = 0; a < 3; ++a) v.push_back(std::lround(p[a] / kMeshUnitM));
  }
  std::vector<std::uint32_t> t;
  t.reserve(3 * mesh.triangles.size());
  for (const auto& tri : mesh.triangles) t.insert(t.end(), tri.begin(), tri.end());
  return {{"v", v}, {"t", t}};
}

}  // namespace

nlohmann::json robot_scene_json(const physics::RobotModel& robot) {
  nlohmann::json meshes = nlohmann::json::array();
  std::vector<const physics::Geometry*> mesh_sources;
  nlohmann::json links = nlohmann::json::array();
  for (const physics::Link& link : robot.links()) {
    nlohmann::json visuals = nlohmann::json::array();
    for (const physics::Geometry& g : link.visuals) {
      nlohmann::json v;
      put_pose(v, g.origin);
      switch (g.type) {
        case physics::GeometryType::kSphere:
          v["r"] = g.radius_m;
          break;
        case physics::GeometryType::kCylinder:
          v["r"] = g.radius_m;
          v["l"] = g.length_m;
          break;
        case physics::GeometryType::kBox:
          v["size"] = {g.box_size_m.x(), g.box_size_m.y(), g.box_size_m.z()};
          break;
        case physics::GeometryType::kMesh: {
          if (g.mesh.vertices_m.empty()) {
            throw std::invalid_argument(robot.source_file().string() + ":" +
                                        std::to_string(link.line) + ": link '" + link.name +
                                        "': visual mesh " + g.mesh_file.string() + " not loaded");
          }
          std::size_t index = 0;
          while (index < mesh_sources.size() &&
                 !(mesh_sources[index]->mesh_file == g.mesh_file &&
                   mesh_sources[index]->mesh.vertices_m == g.mesh.vertices_m)) {
            ++index;
          }
          if (index == mesh_sources.size()) {
            mesh_sources.push_back(&g);
            meshes.push_back(mesh_json(g.mesh));
          }
          v["mesh"] = index;
          break;
        }
      }
      visuals.push_back(v);
    }
    links.push_back({{"name", link.name}, {"visuals", visuals}});
  }
  nlohmann::json joints = nlohmann::json::array();
  for (const physics::Joint& joint : robot.joints()) {
    nlohmann::json j = {{"name", joint.name},
                        {"type", physics::joint_type_name(joint.type)},
                        {"parent", joint.parent_link},
                        {"child", joint.child_link},
                        {"axis", {joint.axis.x(), joint.axis.y(), joint.axis.z()}}};
    put_pose(j, joint.origin);
    joints.push_back(j);
  }
  return {{"name", robot.name()},
          {"root", robot.root_link()},
          {"links", links},
          {"joints", joints},
          {"meshes", meshes}};
}

nlohmann::json course_scene_json(const aibo::Course& course) {
  aibo::validate_course(course);
  const double near_face_x = -course.start_gap_m;
  const double far_face_x = course.box_gap_m - course.start_gap_m;
  const double stop_x = course.stop_distance_m + course.chest_ir_forward_m;
  const nlohmann::json size = {course.box_length_m, course.box_width_m, course.box_height_m};
  nlohmann::json boxes = nlohmann::json::array();
  boxes.push_back(
      {{"centre", {near_face_x - 0.5 * course.box_length_m, 0.0, 0.5 * course.box_height_m}},
       {"size", size}});
  boxes.push_back(
      {{"centre", {far_face_x + 0.5 * course.box_length_m, 0.0, 0.5 * course.box_height_m}},
       {"size", size}});
  nlohmann::json gates = nlohmann::json::array();
  gates.push_back({{"x", near_face_x + stop_x}, {"half_width", kGateHalfWidthM}});
  gates.push_back({{"x", far_face_x - stop_x}, {"half_width", kGateHalfWidthM}});
  return {{"boxes", boxes}, {"gates", gates}};
}

}  // namespace wearlab::view
