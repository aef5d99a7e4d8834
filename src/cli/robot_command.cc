// wearlab robot check: load any robot's URDF, list what is questionable, and let it stand.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "physics/robot_model.h"
#include "physics/stand_check.h"

namespace wearlab::cli {
namespace {

struct RobotCheckOptions {
  std::string urdf;
  std::vector<std::string> package_paths;
  bool repair_inertia = false;
  int hull_vertex_budget = physics::LoadOptions{}.hull_vertex_budget;
  bool json = false;
};

// a limit as JSON: null when there is none (infinite)
nlohmann::json limit_json(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json to_json(const physics::RobotModel& model, const std::vector<std::string>& warnings,
                       const physics::StandReport& stand) {
  nlohmann::json bodies = nlohmann::json::array();
  for (const physics::RigidBody& body : model.bodies()) {
    std::vector<std::string> links;
    for (int l : body.links) links.push_back(model.links()[l].name);
    bodies.push_back({{"head_link", model.links()[body.head_link].name},
                      {"links", links},
                      {"parent_body", body.parent_body},
                      {"joint", body.joint >= 0 ? nlohmann::json(model.joints()[body.joint].name)
                                                : nlohmann::json(nullptr)},
                      {"mass_kg", body.mass_kg}});
  }
  nlohmann::json joints = nlohmann::json::array();
  for (const physics::Joint& joint : model.joints()) {
    joints.push_back({{"name", joint.name},
                      {"type", physics::joint_type_name(joint.type)},
                      {"parent", model.links()[joint.parent_link].name},
                      {"child", model.links()[joint.child_link].name},
                      {"lower", limit_json(joint.lower)},
                      {"upper", limit_json(joint.upper)},
                      {"effort", limit_json(joint.effort_limit)},
                      {"velocity", limit_json(joint.velocity_limit)}});
  }
  return {{"robot", model.name()},
          {"urdf", model.source_file().string()},
          {"bodies", bodies},
          {"joints", joints},
          {"mass_kg", model.total_mass_kg()},
          {"warnings", warnings},
          {"stand",
           {{"healthy", stand.healthy},
            {"problem", stand.problem},
            {"duration_s", stand.duration_s},
            {"base_height_start_m", stand.base_height_start_m},
            {"base_height_end_m", stand.base_height_end_m}}},
          {"steps_per_s", stand.steps_per_s}};
}

void print_text(const physics::RobotModel& model, const std::vector<std::string>& warnings,
                const physics::StandReport& stand) {
  std::cout << "robot '" << model.name() << "' (" << model.source_file().string()
            << "): " << model.bodies().size() << " bodies, " << model.joints().size() << " joints ("
            << model.num_actuated() << " movable), mass " << std::setprecision(6)
            << model.total_mass_kg() << " kg, " << (model.fixed_base() ? "fixed" : "floating")
            << " base\n";
  std::cout << "bodies:\n";
  for (const physics::RigidBody& body : model.bodies()) {
    std::cout << "  " << model.links()[body.head_link].name << " (" << body.mass_kg << " kg";
    if (body.links.size() > 1) std::cout << ", " << body.links.size() << " links merged";
    std::cout << ")\n";
  }
  std::cout << "joints: name type [lower, upper] effort velocity\n";
  for (const physics::Joint& joint : model.joints()) {
    std::cout << "  " << joint.name << " " << physics::joint_type_name(joint.type);
    if (joint.type != physics::JointType::kFixed) {
      std::cout << " [" << joint.lower << ", " << joint.upper << "] " << joint.effort_limit << " "
                << joint.velocity_limit;
    }
    std::cout << "\n";
  }
  std::cout << "warnings: " << (warnings.empty() ? "none" : std::to_string(warnings.size()))
            << "\n";
  for (const std::string& warning : warnings) std::cout << "  " << warning << "\n";
  std::cout << std::fixed << std::setprecision(4) << "stand: " << stand.duration_s
            << " s of PD at the reference pose: base height " << stand.base_height_start_m << " -> "
            << stand.base_height_end_m << " m, "
            << (stand.healthy ? "healthy" : "unhealthy: " + stand.problem) << "\n";
  std::cout << std::setprecision(0) << "speed: " << stand.steps_per_s << " steps/s\n";
}

}  // namespace

void add_robot_command(CLI::App& root, CommandStatus& status) {
  CLI::App* robot = root.add_subcommand("robot", "inspect a robot description");
  robot->require_subcommand(1);
  auto options = std::make_shared<RobotCheckOptions>();
  CLI::App* cmd = robot->add_subcommand(
      "check", "load a URDF, list its bodies, joints and warnings, and let it stand for 2 s");
  cmd->add_option("urdf", options->urdf, "the robot's URDF file")->required();
  cmd->add_option("--package-path", options->package_paths,
                  "folder holding packages for package:// mesh names (repeatable; searched "
                  "before $ROS_PACKAGE_PATH)");
  cmd->add_flag("--repair-placeholder-inertia", options->repair_inertia,
                "repair invalid inertias of near-massless bodies instead of rejecting them");
  cmd->add_option("--hull-vertex-budget", options->hull_vertex_budget,
                  "simplify collision hulls with more vertices than this (0: never; else >= 42)");
  cmd->add_flag("--json", options->json, "machine-readable result on stdout");
  cmd->callback([options, &status] {
    physics::LoadOptions load;
    for (const std::string& dir : options->package_paths) load.package_paths.emplace_back(dir);
    if (const char* ros = std::getenv("ROS_PACKAGE_PATH")) {
      for (const auto& dir : physics::split_package_path(ros)) load.package_paths.push_back(dir);
    }
    load.repair_placeholder_inertia = options->repair_inertia;
    load.hull_vertex_budget = options->hull_vertex_budget;
    const physics::RobotModel model = physics::load_robot_model(options->urdf, load);
    const physics::StandReport stand = physics::run_stand(model);
    std::vector<std::string> warnings = model.warnings();
    warnings.insert(warnings.end(), stand.world_warnings.begin(), stand.world_warnings.end());
    if (options->json) {
      std::cout << std::setw(2) << to_json(model, warnings, stand) << "\n";
    } else {
      print_text(model, warnings, stand);
    }
    status.exit_code = 0;
  });
}

}  // namespace wearlab::cli
