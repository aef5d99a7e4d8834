// wearlab validate: replays a lap log in the simulator and reports how far it is from the log.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include <sys/wait.h>
#include <nlohmann/json.hpp>

#include "aibo/sim/simulated_robot.h"
#include "aibo/validation/lap_log.h"
#include "aibo/validation/validation.h"
#include "cli/command_core.h"
#include "cli/commands.h"
#include "study/output_files.h"
#include "study/shell_command.h"

namespace wearlab::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPython = "/usr/bin/python3";

struct ValidateOptions {
  std::string log_file;
  std::string params_file;
  std::string out_dir = "wearlab-out/validation";
  std::string urdf;
  std::string servos;
  std::string lap_distance = "nominal";
  int jobs = 0;
  bool json = false;
  bool no_figure = false;
};

// a number for a CSV cell or a JSON value: empty / null when NaN
std::string cell(double v) {
  return std::isnan(v) ? "" : study::format_number(v);
}
nlohmann::json json_number(double v) {
  return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v);
}

std::string validation_csv(const aibo::ValidationReport& report) {
  std::ostringstream out;
  out << "trial_id,line,generation,status,laps,lap_distance_m,replayed,note,real_speed_cm_s,"
         "sim_speed_cm_s,error_cm_s,abs_error_cm_s,sim_laps_completed,sim_end_reason,"
         "telemetry_frames";
  for (std::string_view j : wear::kServoNames) out << "," << j << "_rms_error_rad";
  out << "\n";
  for (const aibo::TrialReplay& t : report.trials) {
    out << study::csv_field(t.trial_id) << "," << t.line << "," << t.generation << ","
        << aibo::to_string(t.status) << "," << t.laps << ","
        << study::format_number(t.lap_distance_m) << "," << (t.replayed ? 1 : 0) << ","
        << study::csv_field(t.note) << ","
        << (t.real_speed_cm_s ? study::format_number(*t.real_speed_cm_s) : "") << ",";
    if (t.replayed) {
      out << study::format_number(t.sim_speed_cm_s) << "," << study::format_number(t.error_cm_s)
          << "," << study::format_number(std::abs(t.error_cm_s)) << "," << t.sim_laps_completed
          << "," << t.sim_end_reason;
    } else {
      out << ",,,,";
    }
    out << "," << (t.joints ? std::to_string(t.joints->frames) : "");
    for (int j = 0; j < wear::kServoCount; ++j) {
      out << "," << (t.joints ? cell(t.joints->rms_error_rad[j]) : "");
    }
    out << "\n";
  }
  return out.str();
}

std::string summary_csv(const aibo::ValidationReport& report, const std::string& log_file) {
  const aibo::SpeedErrorStats& s = report.stats;
  std::ostringstream out;
  const auto params = aibo::simulator_param_entries(report.params);
  out << "log,trials,trials_compared,mae_cm_s,bias_cm_s,rmse_cm_s,spearman";
  for (const aibo::SimulatorParamEntry& e : params) out << "," << e.key;
  out << ",lap_distance\n"
      << study::csv_field(log_file) << "," << report.trials.size() << "," << s.count << ","
      << cell(s.mae_cm_s) << "," << cell(s.bias_cm_s) << "," << cell(s.rmse_cm_s) << ","
      << cell(s.spearman);
  for (const aibo::SimulatorParamEntry& e : params) out << "," << study::format_number(e.value);
  out << "," << aibo::to_string(report.lap_distance) << "\n";
  return out.str();
}

nlohmann::json report_json(const aibo::ValidationReport& report, const std::string& log_file,
                           const std::vector<std::string>& files) {
  nlohmann::json trials = nlohmann::json::array();
  for (const aibo::TrialReplay& t : report.trials) {
    nlohmann::json row = {{"trial_id", t.trial_id},
                          {"line", t.line},
                          {"generation", t.generation},
                          {"status", aibo::to_string(t.status)},
                          {"laps", t.laps},
                          {"lap_distance_m", t.lap_distance_m},
                          {"replayed", t.replayed},
                          {"note", t.note},
                          {"real_speed_cm_s", t.real_speed_cm_s ? nlohmann::json(*t.real_speed_cm_s)
                                                                : nlohmann::json(nullptr)}};
    if (t.replayed) {
      row["sim_speed_cm_s"] = t.sim_speed_cm_s;
      row["error_cm_s"] = t.error_cm_s;
      row["sim_laps_completed"] = t.sim_laps_completed;
      row["sim_end_reason"] = t.sim_end_reason;
    }
    if (t.joints) {
      nlohmann::json joints = nlohmann::json::object();
      for (int j = 0; j < wear::kServoCount; ++j) {
        joints[std::string(wear::kServoNames[j])] = json_number(t.joints->rms_error_rad[j]);
      }
      row["telemetry_frames"] = t.joints->frames;
      row["telemetry_frames_outside"] = t.joints->frames_outside;
      row["joint_rms_error_rad"] = joints;
    }
    trials.push_back(row);
  }
  const aibo::SpeedErrorStats& s = report.stats;
  return {{"log", log_file},
          {"params", simulator_params_json(report.params)},
          {"lap_distance", std::string(aibo::to_string(report.lap_distance))},
          {"trials_compared", s.count},
          {"mae_cm_s", json_number(s.mae_cm_s)},
          {"bias_cm_s", json_number(s.bias_cm_s)},
          {"rmse_cm_s", json_number(s.rmse_cm_s)},
          {"spearman", json_number(s.spearman)},
          {"trials", trials},
          {"files", files}};
}

void print_table(const aibo::ValidationReport& report) {
  std::cout << std::fixed << std::setprecision(2);
  std::cout << std::left << std::setw(18) << "trial_id" << std::right << std::setw(16)
            << "real_speed_cm_s" << std::setw(16) << "sim_speed_cm_s" << std::setw(12)
            << "error_cm_s"
            << "  sim_end   joint_rms_error_rad (mean over joints)\n";
  for (const aibo::TrialReplay& t : report.trials) {
    std::cout << std::left << std::setw(18) << t.trial_id << std::right << std::setw(16);
    if (t.real_speed_cm_s)
      std::cout << *t.real_speed_cm_s;
    else
      std::cout << "-";
    if (!t.replayed) {
      std::cout << "  not replayed: " << t.note << "\n";
      continue;
    }
    std::cout << std::setw(16) << t.sim_speed_cm_s << std::setw(12) << std::showpos << t.error_cm_s
              << std::noshowpos << "  " << std::left << std::setw(10) << t.sim_end_reason
              << std::right;
    if (t.joints && t.joints->frames > 0) {
      double sum = 0.0;
      for (double e : t.joints->rms_error_rad) sum += e;
      std::cout << std::setprecision(4) << sum / wear::kServoCount << " over " << t.joints->frames
                << " frames" << std::setprecision(2);
    } else if (t.joints) {
      std::cout << "no telemetry frame inside the simulated trial";
    } else {
      std::cout << "-";
    }
    std::cout << "\n";
  }
  const aibo::SpeedErrorStats& s = report.stats;
  std::cout << "trials compared: " << s.count << " of " << report.trials.size() << "\n"
            << "MAE " << s.mae_cm_s << " cm/s, bias " << std::showpos << s.bias_cm_s
            << std::noshowpos << " cm/s, RMSE " << s.rmse_cm_s << " cm/s, Spearman "
            << std::setprecision(3) << s.spearman << "\n";
}

// draws DIR/validation.{png,svg} with studies/plot_validation.py; false (and a note on
// stderr) when that is not possible
bool draw_figure(const fs::path& dir) {
  if (!fs::exists(kPython)) {
    std::cerr << "wearlab validate: " << kPython << " not found; figure skipped\n";
    return false;
  }
  const fs::path script = data_dir() / "studies" / "plot_validation.py";
  const std::string command = std::string(kPython) + " " + study::shell_quote(script.string()) +
                              " " + study::shell_quote(dir.string()) + " > /dev/null";
  const int raw = std::system(command.c_str());
  const int code = WIFEXITED(raw) ? WEXITSTATUS(raw) : 1;
  if (code != 0) {
    std::cerr << "wearlab validate: plotting failed (exit code " << code
              << "); the CSV is complete\n";
    return false;
  }
  return true;
}

}  // namespace

void add_validate_command(CLI::App& root, CommandStatus& status) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* cmd = root.add_subcommand(
      "validate", "replay a lap log in the simulator and report the speed error");
  cmd->add_option("--log", o->log_file, "lap log (minimal or rich CSV, docs/lap-log-format.md)")
      ->required();
  cmd->add_option("--params", o->params_file,
                  "simulator parameters (TOML, as `wearlab calibrate` writes)");
  cmd->add_option(
      "--out", o->out_dir,
      "output folder for validation.csv and the figure (default: wearlab-out/validation)");
  cmd->add_option("--urdf", o->urdf, "robot URDF (default: robots/aibo_ers7/aibo_ers7.urdf)");
  cmd->add_option("--servos", o->servos, "servo table (default: robots/aibo_ers7/servos.toml)");
  cmd->add_option(
      "--lap-distance", o->lap_distance,
      "a log row without per-lap distances: its lap_distance_m is `nominal` (walked on the "
      "thesis's course, speed by the row's rule; default) or `walked` (course scaled to it)");
  cmd->add_option("--jobs", o->jobs, "threads replaying trials (default: all cores)");
  cmd->add_flag("--no-figure", o->no_figure, "write the CSVs only");
  cmd->add_flag("--json", o->json, "machine-readable result on stdout");
  cmd->callback([o, &status] {
    if (o->jobs < 0)
      throw std::invalid_argument("--jobs " + std::to_string(o->jobs) + ": expected >= 1");
    const aibo::LapDistanceReading reading = aibo::parse_lap_distance_reading(o->lap_distance);
    const aibo::LapLog log = aibo::read_lap_log(o->log_file);
    aibo::SimulatorParams params;
    if (!o->params_file.empty()) params = aibo::load_simulator_params(o->params_file);
    const fs::path urdf =
        o->urdf.empty() ? default_robot_dir() / "aibo_ers7.urdf" : fs::path(o->urdf);
    const fs::path servos =
        o->servos.empty() ? default_robot_dir() / "servos.toml" : fs::path(o->servos);
    const aibo::SimulatedRobotModel robot(urdf, servos, params);
    const int jobs =
        o->jobs > 0 ? o->jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

    std::cerr << "wearlab validate: replaying " << log.rows.size() << " trial(s) of " << o->log_file
              << "\n";
    const aibo::ValidationReport report = aibo::validate_lap_log(robot, log, jobs, reading);

    const fs::path dir(o->out_dir);
    fs::create_directories(dir);
    study::write_file_atomically(dir / "validation.csv", validation_csv(report));
    study::write_file_atomically(dir / "validation_summary.csv", summary_csv(report, o->log_file));
    std::vector<std::string> files = {(dir / "validation.csv").string(),
                                      (dir / "validation_summary.csv").string()};
    if (!o->no_figure && report.stats.count > 0 && draw_figure(dir)) {
      files.push_back((dir / "validation.png").string());
      files.push_back((dir / "validation.svg").string());
    }
    if (o->json) {
      std::cout << report_json(report, o->log_file, files).dump(2) << "\n";
    } else {
      print_table(report);
      for (const std::string& f : files) std::cout << "wrote " << f << "\n";
    }
    status.exit_code = 0;
  });
}

}  // namespace wearlab::cli
