#pragma once
/// What the trial viewer draws besides the trace: the robot's links and joints from its URDF
/// (visual geometry; meshes shared between links) and the course's boxes and stop gates, as the
/// JSON object the page's script reads.

#include <nlohmann/json.hpp>

#include "aibo/protocol/course.h"
#include "physics/robot_model.h"

namespace wearlab::view {

/// Mesh vertex coordinates in the scene JSON are integers in this unit [m] (0.01 mm).
inline constexpr double kMeshUnitM = 1e-5;

/// The robot as the viewer draws it: `links` (name, visuals: box `size`, sphere `r`, cylinder
/// `r` and `l` along z, or `mesh` index; each with `xyz` [m] and `quat` x, y, z, w in the link
/// frame), `joints` (name, `type`, `parent` and `child` link indices, `xyz`, `quat`, `axis`),
/// `root` (link index) and `meshes` (`v`: vertex coordinates in kMeshUnitM, flat; `t`:
/// triangle indices, flat). `robot` must have been loaded with visual meshes.
nlohmann::json robot_scene_json(const physics::RobotModel& robot);

/// The course in the trace's world frame (course.h): `boxes` (`centre`, `size` [m]) and `gates`
/// (`x` [m]: where the body origin stops facing each box, `half_width` [m]).
nlohmann::json course_scene_json(const aibo::Course& course);

}  // namespace wearlab::view
