// `wearlab servo`: the servo model alone on a load profile (DESIGN.md, "The command-line
// contract"): a constant torque and speed on one servo, or a CSV of time, joint, torque and
// speed for any of the twelve. Writes the state trajectory as CSV and a summary.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/command_core.h"
#include "cli/commands.h"
#include "wear/load_profile.h"
#include "wear/servo_bank.h"
#include "wear/units.h"

namespace wearlab::cli {

namespace {

struct ServoArgs {
  double torque_nm = 0.0;
  double speed_rad_s = 0.0;
  double duration_s = 0.0;
  std::string profile;
  std::string servos;
  std::string joint = "legLF1";
  double ambient_c = 0.0;
  double sample_s = 0.1;
  std::string out;
  bool json = false;
  // which options were given
  CLI::Option* torque_opt = nullptr;
  CLI::Option* speed_opt = nullptr;
  CLI::Option* duration_opt = nullptr;
  CLI::Option* ambient_opt = nullptr;
};

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

void write_header(std::ostream& out) {
  out << "time_s,servo,joint_type,torque_nm,speed_rad_s,current_a,copper_loss_w,winding_c,"
         "housing_c,available_torque_nm,derating";
  for (const auto name : wear::kMechanismNames) out << ",life_" << name;
  out << ",life_used\n";
}

void write_row(std::ostream& out, double time_s, const wear::ServoBank& bank, int servo) {
  const wear::ServoState& s = bank.servo(servo);
  const wear::ServoReading r = bank.reading(servo);
  out << number(time_s) << "," << wear::kServoNames[servo] << ","
      << wear::joint_type_name(bank.table().joint_type(servo)) << "," << number(r.torque_nm) << ","
      << number(r.speed_rad_s) << "," << number(r.current_a) << "," << number(r.copper_loss_w)
      << "," << number(s.winding_k - wear::kZeroCelsiusK) << ","
      << number(s.housing_k - wear::kZeroCelsiusK) << "," << number(r.available_torque_nm) << ","
      << number(r.derating);
  for (int m = 0; m < wear::kMechanismCount; ++m) {
    out << "," << number(s.damage.of(static_cast<wear::Mechanism>(m)));
  }
  out << "," << number(s.damage.life_used()) << "\n";
}

void run_servo(ServoArgs& args, CommandStatus& status) {
  // which load: exactly one of the constant triple and --profile
  const int constants = static_cast<int>(args.torque_opt->count() > 0) +
                        static_cast<int>(args.speed_opt->count() > 0) +
                        static_cast<int>(args.duration_opt->count() > 0);
  const bool profile = !args.profile.empty();
  if (profile == (constants > 0) || (!profile && constants != 3)) {
    throw std::invalid_argument(
        "servo: expected either --torque-nm, --speed-rad-s and --duration-s together, or "
        "--profile FILE");
  }
  if (!(args.sample_s > 0.0) || !std::isfinite(args.sample_s)) {
    throw std::invalid_argument("--sample-s " + number(args.sample_s) + ": expected a period > 0");
  }

  const std::string servos_path =
      args.servos.empty() ? (default_robot_dir() / "servos.toml").string() : args.servos;
  wear::ServoBank bank(wear::load_servo_table(servos_path));
  if (args.ambient_opt->count() > 0) set_ambient_c(bank, args.ambient_c);

  std::ofstream csv;
  if (!args.out.empty()) {
    csv.open(args.out);
    if (!csv) throw std::invalid_argument("--out " + args.out + ": cannot be written");
    write_header(csv);
  }

  // run the load, writing a row per servo in use after each step
  std::vector<int> used;
  double start_s = 0.0;
  if (profile) {
    const wear::LoadProfile load = wear::read_load_profile(args.profile);
    for (int i = 0; i < wear::kServoCount; ++i) {
      if (load.servo_used[i]) used.push_back(i);
    }
    start_s = load.times_s.front();
    if (csv)
      for (int i : used) write_row(csv, start_s, bank, i);
    for (std::size_t k = 0; k + 1 < load.times_s.size(); ++k) {
      bank.advance(load.times_s[k + 1] - load.times_s[k], load.torque_nm[k], load.speed_rad_s[k]);
      if (csv)
        for (int i : used) write_row(csv, load.times_s[k + 1], bank, i);
    }
  } else {
    const int servo = resolve_joint(args.joint, bank.table());
    used.push_back(servo);
    run_constant_load(bank, servo, args.torque_nm, args.speed_rad_s, args.duration_s, args.sample_s,
                      [&](const wear::ServoBank& b) {
                        if (csv) write_row(csv, b.time_s(), b, servo);
                      });
  }
  if (csv) {
    csv.flush();
    if (!csv) throw std::runtime_error("--out " + args.out + ": write failed");
  }

  const nlohmann::json j = servo_json(bank, used, servos_path, start_s);
  if (args.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "servo model over " << number(bank.time_s()) << " s (" << servos_path << ")\n";
    for (const auto& s : j["servos"]) {
      std::cout << s["servo"].get<std::string>() << " (" << s["joint_type"].get<std::string>()
                << "): winding peak " << number(s["winding_peak_c"].get<double>()) << " °C, energy "
                << number(s["energy_j"].get<double>()) << " J, life used "
                << number(s["life_used"].get<double>()) << "\n";
    }
    std::cout << "winding_peak_c " << number(j["winding_peak_c"].get<double>()) << "\nenergy_j "
              << number(j["energy_j"].get<double>()) << "\nlife_used_max "
              << number(j["life_used_max"].get<double>()) << "\nlife_used_sum "
              << number(j["life_used_sum"].get<double>()) << "\n";
  }
  if (!args.out.empty()) std::cerr << "wearlab servo: wrote " << args.out << "\n";
  status.exit_code = 0;
}

}  // namespace

void add_servo_command(CLI::App& root, CommandStatus& status) {
  auto args = std::make_shared<ServoArgs>();
  CLI::App* cmd = root.add_subcommand(
      "servo", "run the servo motor model alone on a load profile and write its trajectory");
  args->torque_opt =
      cmd->add_option("--torque-nm", args->torque_nm,
                      "constant joint torque [N·m] (with --speed-rad-s, --duration-s)");
  args->speed_opt =
      cmd->add_option("--speed-rad-s", args->speed_rad_s, "constant joint speed [rad/s]");
  args->duration_opt = cmd->add_option("--duration-s", args->duration_s, "duration [s]");
  cmd->add_option("--profile", args->profile,
                  "CSV load profile with columns time_s, joint, torque_nm, speed_rad_s");
  cmd->add_option("--joint", args->joint,
                  "servo of the constant load: legLF1 .. legRH3, or J1/J2/J3 (default legLF1)");
  cmd->add_option("--servos", args->servos,
                  "servo parameter file (default robots/aibo_ers7/servos.toml)");
  args->ambient_opt = cmd->add_option("--ambient-c", args->ambient_c,
                                      "ambient temperature [°C] (default: the servo file's)");
  cmd->add_option("--sample-s", args->sample_s,
                  "output period of the constant load [s] (default 0.1)");
  cmd->add_option("--out", args->out, "write the state trajectory as CSV to this file");
  cmd->add_flag("--json", args->json, "print the summary as JSON on stdout");
  cmd->callback([args, &status]() { run_servo(*args, status); });
}

}  // namespace wearlab::cli
