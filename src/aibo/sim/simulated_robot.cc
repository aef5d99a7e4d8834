#include "aibo/sim/simulated_robot.h"

#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>

namespace wearlab::aibo {
namespace {

constexpr std::array<const char*, 4> kPawLinks = {"pawLF", "pawRF", "pawLH", "pawRH"};
constexpr double kPi = 3.14159265358979323846;

// the parameters a params file may set, and the values it accepts
struct SimulatorParamField {
  const char* key;
  double SimulatorParams::*member;
  double lower, upper;
};
constexpr std::array<SimulatorParamField, 4> kSimulatorParamFields = {{
    {"paw_friction", &SimulatorParams::paw_friction, 0.05, 3.0},
    {"servo_stiffness_scale", &SimulatorParams::servo_stiffness_scale, 0.1, 10.0},
    {"torque_scale", &SimulatorParams::torque_scale, 0.1, 10.0},
    {"gait_timing_factor", &SimulatorParams::gait_timing_factor, 0.5, 2.0},
}};

int require_link(const physics::RobotModel& robot, const char* name) {
  const int index = robot.find_link(name);
  if (index < 0) {
    throw std::invalid_argument(robot.source_file().string() + ": link '" + name +
                                "' missing (the ERS-7 model needs body, head and pawLF..pawRH)");
  }
  return index;
}

// the ERS-7's Sony PID gains (aibo-ers7.md §2: P = 0x1C for J1/J3, 0x14 for J2; D = 0x01 for
// all) carry no SI unit, so the SI gains are chosen (docs/simulated-robot.md, "Servo gains"):
// kp = 30 N·m/rad on J1/J3 bends a stance joint carrying 0.5 N·m (1.6 kg on two legs at a
// 70 mm lever) by 17 mrad, a stiff position servo; J2 is scaled by Sony's P ratio 20/28.
// kd = 0.05 N·m·s/rad keeps the explicit 1 kHz loop stable for the lightest joint mode, a
// swinging front leg's knee with about 6e-5 kg·m² of effective inertia: the semi-implicit
// Euler bound kp·dt²/I + 2·kd·dt/I < 4 gives 0.5 + 1.7 (kd = 0.10 gives 4.0, the bound, and
// the knees chatter at 100 rad/s in swing). A stiffness scale s multiplies kp by s and kd by
// sqrt(s), keeping the damping ratio.
ServoGains ers7_gains(double scale) {
  ServoGains g;
  const double kp = 30.0 * scale;
  const double kd = 0.05 * std::sqrt(scale);
  g.kp_nm_rad = {kp, kp * 20.0 / 28.0, kp};
  g.kd_nm_s_rad = {kd, kd, kd};
  return g;
}

}  // namespace

SimulatorParamRange simulator_param_range(std::string_view key) {
  for (const auto& f : kSimulatorParamFields) {
    if (key == f.key) return {f.lower, f.upper};
  }
  throw std::invalid_argument("simulator parameter '" + std::string(key) +
                              "' unknown (expected paw_friction, servo_stiffness_scale, "
                              "torque_scale or gait_timing_factor)");
}

SimulatorParams load_simulator_params(const std::filesystem::path& path) {
  toml::table root;
  try {
    root = toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << path.string() << ":" << e.source().begin.line << ": " << e.description();
    throw std::invalid_argument(msg.str());
  } catch (const std::exception& e) {
    throw std::invalid_argument(path.string() + ": cannot read simulator parameters: " + e.what());
  }
  SimulatorParams params;
  for (const auto& [key, node] : root) {
    if (key.str() != "simulator") {
      throw std::invalid_argument(path.string() + ":" + std::to_string(node.source().begin.line) +
                                  ": key '" + std::string(key.str()) +
                                  "': unknown table (expected [simulator])");
    }
  }
  const auto* table = root["simulator"].as_table();
  if (table == nullptr) throw std::invalid_argument(path.string() + ": missing [simulator] table");
  for (const auto& [key, node] : *table) {
    const std::string name(key.str());
    const std::string where = path.string() + ":" + std::to_string(node.source().begin.line) +
                              ": key 'simulator." + name + "'";
    const SimulatorParamField* field = nullptr;
    for (const auto& f : kSimulatorParamFields) {
      if (name == f.key) field = &f;
    }
    if (field == nullptr) {
      throw std::invalid_argument(where + ": unknown key (expected paw_friction, "
                                  "servo_stiffness_scale, torque_scale or gait_timing_factor)");
    }
    const auto value = node.value<double>();
    if (!value) throw std::invalid_argument(where + ": expected a number");
    if (!(*value >= field->lower && *value <= field->upper)) {
      std::ostringstream msg;
      msg << where << ": value " << *value << " out of range (expected " << field->lower << " to "
          << field->upper << ")";
      throw std::invalid_argument(msg.str());
    }
    params.*(field->member) = *value;
  }
  return params;
}

std::string simulator_params_toml(const SimulatorParams& params, const std::string& comment) {
  std::ostringstream out;
  out << std::setprecision(17);
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  out << "[simulator]\n"
      << "paw_friction = " << params.paw_friction << "\n"
      << "servo_stiffness_scale = " << params.servo_stiffness_scale << "\n"
      << "torque_scale = " << params.torque_scale << "\n"
      << "gait_timing_factor = " << params.gait_timing_factor << "\n";
  return out.str();
}

SimulatedRobotModel::SimulatedRobotModel(const std::filesystem::path& urdf,
                                         const std::filesystem::path& servos_toml,
                                         const SimulatorParams& params)
    : robot_(physics::load_robot_model(urdf)),
      servo_table_(wear::load_servo_table(servos_toml)),
      params_(params),
      gains_(ers7_gains(params.servo_stiffness_scale)) {
  for (int servo = 0; servo < wear::kServoCount; ++servo) {
    joint_of_servo_[servo] = robot_.actuated_index(wear::kServoNames[servo]);
  }
  for (int leg = 0; leg < 4; ++leg) paw_links_[leg] = require_link(robot_, kPawLinks[leg]);
  body_link_ = require_link(robot_, "body");
  require_link(robot_, "head");

  health_limits_.forbidden_contact_links = {"body", "head"};
  health_limits_.max_roll_rad = 60.0 * kPi / 180.0;
  health_limits_.max_pitch_rad = 60.0 * kPi / 180.0;
  health_limits_.max_base_speed_m_s = 10.0;
  health_limits_.max_base_angular_speed_rad_s = 100.0;
  health_limits_.max_joint_speed = 100.0;
}

std::vector<physics::PdServo> SimulatedRobotModel::make_servos() const {
  std::vector<physics::PdServo> servos;
  servos.reserve(wear::kServoCount);
  for (int s = 0; s < wear::kServoCount; ++s) {
    const int type = static_cast<int>(servo_table_.joint_type(s));
    servos.push_back(physics::PdServo::for_joint(robot_.actuated_joint(joint_of_servo_[s]),
                                                 gains_.kp_nm_rad[type], gains_.kd_nm_s_rad[type]));
  }
  return servos;
}

physics::WorldSettings SimulatedRobotModel::world_settings(double friction_scale) const {
  physics::WorldSettings settings;
  settings.ground_friction = params_.paw_friction * friction_scale;
  // the legs cannot meet within the genes' safe box (paws at or outward of their hips, front and
  // hind paws at least 95 mm apart), and a fall ends the trial: no leg-leg contacts to test for
  settings.self_collision = physics::SelfCollision::kOff;
  // Bullet's default of 10 iterations: the trot's contacts converge, and the physics default of
  // 20 costs 8 % more instructions per trial (docs/simulated-robot.md, "Speed")
  settings.solver_iterations = 10;
  return settings;
}

}  // namespace wearlab::aibo
