// wearlab calibrate: fits simulator parameters to a lap log's speeds and writes the params file.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "aibo/sim/simulated_robot.h"
#include "aibo/validation/calibration.h"
#include "aibo/validation/lap_log.h"
#include "cli/command_core.h"
#include "cli/commands.h"
#include "study/output_files.h"

namespace wearlab::cli {
namespace {

namespace fs = std::filesystem;

// the names of the first `count` parameters of the default bounds, comma-separated
std::string parameter_list(int count) {
  std::string list;
  for (int k = 0; k < count; ++k) {
    if (k > 0) list += ",";
    list += aibo::parameter_name(
        aibo::default_calibration_bounds()[static_cast<std::size_t>(k)].parameter);
  }
  return list;
}

// the names of the parameters fitted by default
std::string default_free_list() {
  return parameter_list(aibo::kDefaultFreeCount);
}

struct CalibrateOptions {
  std::string log_file;
  std::string out_file;
  std::string params_file;
  std::string free = default_free_list();
  std::string learner = "cmaes";
  std::string urdf;
  std::string servos;
  std::string lap_distance = "nominal";
  int budget = 40;
  std::uint64_t seed = 1;
  int jobs = 0;
  bool loo = false;
  bool json = false;
};

nlohmann::json json_number(double v) {
  return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v);
}

nlohmann::json stats_json(const aibo::SpeedErrorStats& s) {
  return {{"trials", s.count},
          {"mae_cm_s", json_number(s.mae_cm_s)},
          {"bias_cm_s", json_number(s.bias_cm_s)},
          {"rmse_cm_s", json_number(s.rmse_cm_s)},
          {"spearman", json_number(s.spearman)}};
}

// a whole-field number of a --free bound
double bound_value(const std::string& text, const std::string& item) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw std::invalid_argument("--free '" + item + "': bound '" + text +
                                "' is not a number (expected name=lower:upper)");
  }
  return v;
}

// "--free a,b=lo:hi" → the named parameters, with their default bounds or the ones given
std::vector<aibo::ParameterBounds> free_parameters(const std::string& list) {
  std::vector<aibo::ParameterBounds> free;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) {
    if (item.empty()) continue;
    const std::size_t eq = item.find('=');
    const aibo::CalibratedParameter p = aibo::parse_calibrated_parameter(item.substr(0, eq));
    aibo::ParameterBounds b = aibo::default_calibration_bounds()[static_cast<std::size_t>(p)];
    if (eq != std::string::npos) {
      const std::string range = item.substr(eq + 1);
      const std::size_t colon = range.find(':');
      if (colon == std::string::npos) {
        throw std::invalid_argument("--free '" + item + "': expected name=lower:upper");
      }
      b.lower = bound_value(range.substr(0, colon), item);
      b.upper = bound_value(range.substr(colon + 1), item);
    }
    free.push_back(b);
  }
  if (free.empty())
    throw std::invalid_argument("--free '" + list + "': expected at least one parameter name");
  return free;
}

std::string params_text(const aibo::SimulatorParams& p) {
  std::ostringstream out;
  out << std::setprecision(4);
  for (const aibo::SimulatorParamEntry& e : aibo::simulator_param_entries(p))
    out << (e.key == "paw_friction" ? "" : ", ") << e.key << " " << e.value;
  return out.str();
}

std::string stats_text(const aibo::SpeedErrorStats& s) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << "MAE " << s.mae_cm_s << " cm/s, bias "
      << std::showpos << s.bias_cm_s << std::noshowpos << " cm/s, RMSE " << s.rmse_cm_s
      << " cm/s, Spearman " << std::setprecision(3) << s.spearman << " (" << s.count << " trials)";
  return out.str();
}

std::string file_comment(const CalibrateOptions& o, const aibo::CalibrationSettings& settings,
                         const aibo::CalibrationResult& fit,
                         const std::optional<aibo::LeaveOneOutResult>& loo) {
  std::ostringstream c;
  c << "simulator parameters fitted by wearlab calibrate (docs/calibration.md)\n"
    << "log: " << o.log_file << " (lap distance " << aibo::to_string(settings.lap_distance) << ")\n"
    << "learner " << settings.learner << ", budget " << settings.budget << ", seed "
    << settings.seed << "\nfree:";
  for (const aibo::ParameterBounds& b : settings.free) {
    c << " " << aibo::parameter_name(b.parameter) << " [" << b.lower << ", " << b.upper << "]";
  }
  c << "\nstart: " << stats_text(fit.start_fit) << "\nfit:   " << stats_text(fit.fit) << "\n";
  if (loo) c << "leave-one-out: " << stats_text(loo->stats) << "\n";
  return c.str();
}

// the calibration's settings from the command line (validated)
aibo::CalibrationSettings calibration_settings(const CalibrateOptions& o) {
  aibo::CalibrationSettings settings;
  settings.free = free_parameters(o.free);
  if (!o.params_file.empty()) settings.start = aibo::load_simulator_params(o.params_file);
  settings.budget = o.budget;
  settings.seed = o.seed;
  settings.learner = o.learner;
  settings.lap_distance = aibo::parse_lap_distance_reading(o.lap_distance);
  settings.jobs =
      o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  settings.validate();
  return settings;
}

// rows that are not fitted are named, never dropped silently
void report_unfitted_rows(const CalibrateOptions& o, const aibo::LapLog& log) {
  for (const aibo::LapLogRow& row : log.rows) {
    std::string why;
    if (!aibo::is_replayable(row, &why)) {
      std::cerr << "wearlab calibrate: " << o.log_file << ":" << row.line << ": trial '"
                << row.trial_id << "' not fitted (" << why << ")\n";
    }
  }
}

nlohmann::json leave_one_out_json(const aibo::LeaveOneOutResult& loo) {
  nlohmann::json predictions = nlohmann::json::array();
  for (const aibo::LeaveOneOutPrediction& p : loo.predictions) {
    predictions.push_back({{"trial_id", p.trial_id},
                           {"real_speed_cm_s", p.real_speed_cm_s},
                           {"predicted_speed_cm_s", p.predicted_speed_cm_s},
                           {"error_cm_s", p.error_cm_s},
                           {"params", simulator_params_json(p.params)},
                           {"fit_loss_cm2_s2", p.fit_loss_cm2_s2}});
  }
  nlohmann::json l = stats_json(loo.stats);
  l["predictions"] = predictions;
  return l;
}

// the --json result
nlohmann::json calibration_json(const CalibrateOptions& o,
                                const aibo::CalibrationSettings& settings,
                                const aibo::CalibrationResult& fit,
                                const std::optional<aibo::LeaveOneOutResult>& loo) {
  nlohmann::json trials = nlohmann::json::array();
  for (std::size_t k = 0; k < fit.rows.size(); ++k) {
    trials.push_back({{"trial_id", fit.trial_ids[k]},
                      {"real_speed_cm_s", fit.real_speed_cm_s[k]},
                      {"start_speed_cm_s", fit.history.front().sim_speed_cm_s[k]},
                      {"fitted_speed_cm_s", fit.fitted_speed_cm_s[k]},
                      {"error_cm_s", fit.fitted_speed_cm_s[k] - fit.real_speed_cm_s[k]}});
  }
  nlohmann::json free = nlohmann::json::array();
  for (const aibo::ParameterBounds& b : settings.free) {
    free.push_back({{"name", std::string(aibo::parameter_name(b.parameter))},
                    {"lower", b.lower},
                    {"upper", b.upper}});
  }
  nlohmann::json out = {{"log", o.log_file},
                        {"out", o.out_file},
                        {"learner", settings.learner},
                        {"budget", settings.budget},
                        {"seed", settings.seed},
                        {"free", free},
                        {"params", simulator_params_json(fit.params)},
                        {"loss_cm2_s2", fit.loss_cm2_s2},
                        {"mae_cm_s", json_number(fit.fit.mae_cm_s)},
                        {"fit", stats_json(fit.fit)},
                        {"start_fit", stats_json(fit.start_fit)},
                        {"trials", trials}};
  if (loo) out["leave_one_out"] = leave_one_out_json(*loo);
  return out;
}

// the text result: a table of the trials, the fit and the leave-one-out predictions
void print_calibration(const CalibrateOptions& o, const aibo::CalibrationResult& fit,
                       const std::optional<aibo::LeaveOneOutResult>& loo) {
  std::cout << std::fixed << std::setprecision(2);
  std::cout << std::left << std::setw(18) << "trial_id" << std::right << std::setw(16)
            << "real_speed_cm_s" << std::setw(17) << "start_speed_cm_s" << std::setw(18)
            << "fitted_speed_cm_s" << std::setw(12) << "error_cm_s"
            << "\n";
  for (std::size_t k = 0; k < fit.rows.size(); ++k) {
    std::cout << std::left << std::setw(18) << fit.trial_ids[k] << std::right << std::setw(16)
              << fit.real_speed_cm_s[k] << std::setw(17) << fit.history.front().sim_speed_cm_s[k]
              << std::setw(18) << fit.fitted_speed_cm_s[k] << std::setw(12) << std::showpos
              << fit.fitted_speed_cm_s[k] - fit.real_speed_cm_s[k] << std::noshowpos << "\n";
  }
  std::cout << "start: " << stats_text(fit.start_fit) << "\n"
            << "fit:   " << stats_text(fit.fit) << "\n"
            << "fitted parameters: " << params_text(fit.params) << "\n";
  if (loo) {
    std::cout << "leave-one-out (calibrated without the trial, then predicted):\n";
    for (const aibo::LeaveOneOutPrediction& p : loo->predictions) {
      std::cout << "  " << std::left << std::setw(18) << p.trial_id << std::right << "real "
                << std::setw(7) << p.real_speed_cm_s << "  predicted " << std::setw(7)
                << p.predicted_speed_cm_s << "  error " << std::showpos << std::setw(7)
                << p.error_cm_s << std::noshowpos << "  (" << params_text(p.params) << ")\n";
    }
    std::cout << "leave-one-out: " << stats_text(loo->stats) << "\n";
  }
  std::cout << "wrote " << o.out_file << "\n";
}

// what the calibration is doing, for its progress lines
enum class CalibrationStage { kFit, kLeaveOneOut };

const char* calibration_stage_name(CalibrationStage stage) {
  return stage == CalibrationStage::kFit ? "fit" : "leave-one-out";
}

// `wearlab calibrate`: fits (and with --loo cross-validates) the parameters, reporting each
// evaluation on stderr, and writes the params file
void run_calibrate(const CalibrateOptions& o, CommandStatus& status) {
  if (o.jobs < 0)
    throw std::invalid_argument("--jobs " + std::to_string(o.jobs) + ": expected >= 1");
  const aibo::LapLog log = aibo::read_lap_log(o.log_file);
  aibo::CalibrationSettings settings = calibration_settings(o);
  const aibo::RobotFiles files{
      o.urdf.empty() ? default_robot_dir() / "aibo_ers7.urdf" : fs::path(o.urdf),
      o.servos.empty() ? default_robot_dir() / "servos.toml" : fs::path(o.servos)};
  report_unfitted_rows(o, log);

  // progress on stderr; a leave-one-out fold is a whole calibration of `budget` evaluations
  CalibrationStage stage = CalibrationStage::kFit;
  int folds_done = 0;
  const int folds = static_cast<int>(aibo::calibration_rows(log).size());
  settings.on_evaluation = [&, budget = settings.budget](int i,
                                                         const aibo::CalibrationEvaluation& e) {
    std::cerr << "wearlab calibrate: " << calibration_stage_name(stage);
    if (stage != CalibrationStage::kFit) std::cerr << " fold " << folds_done + 1 << "/" << folds;
    std::cerr << ": evaluation " << i + 1 << "/" << budget << ": loss " << std::fixed
              << std::setprecision(3) << e.loss_cm2_s2 << " cm^2/s^2 (" << params_text(e.params)
              << ")\n";
    if (stage != CalibrationStage::kFit && i + 1 == budget) ++folds_done;
  };
  const aibo::CalibrationResult fit = aibo::calibrate(files, log, settings);
  std::optional<aibo::LeaveOneOutResult> loo;
  if (o.loo) {
    stage = CalibrationStage::kLeaveOneOut;
    loo = aibo::leave_one_out(files, log, settings);
  }
  study::write_file_atomically(
      o.out_file, aibo::simulator_params_toml(fit.params, file_comment(o, settings, fit, loo)));

  if (o.json) {
    std::cout << calibration_json(o, settings, fit, loo).dump(2) << "\n";
  } else {
    print_calibration(o, fit, loo);
  }
  status.exit_code = 0;
}

}  // namespace

void add_calibrate_command(CLI::App& root, CommandStatus& status) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* cmd =
      root.add_subcommand("calibrate", "fit simulator parameters to a lap log's speeds");
  cmd->add_option("--log", o->log_file, "lap log (minimal or rich CSV, docs/lap-log-format.md)")
      ->required();
  cmd->add_option("--out", o->out_file, "params file to write (TOML; what --params takes)")
      ->required();
  cmd->add_option("--budget", o->budget,
                  "parameter sets to evaluate, each one trial per logged trial (default 40)");
  cmd->add_option("--seed", o->seed, "the learner's seed (default 1)");
  cmd->add_flag("--loo", o->loo,
                "also the leave-one-out error: calibrate without each trial, then predict it");
  cmd->add_option("--free", o->free,
                  "comma-separated parameters to fit, each `name` (default bounds) or "
                  "`name=lower:upper`, of " +
                      parameter_list(aibo::kCalibratedParameterCount) +
                      " (default: " + default_free_list() + ")");
  cmd->add_option("--params", o->params_file,
                  "starting values, and values of the parameters not fitted (TOML)");
  cmd->add_option("--learner", o->learner, "the learner searching the parameters (default cmaes)");
  cmd->add_option("--urdf", o->urdf, "robot URDF (default: robots/aibo_ers7/aibo_ers7.urdf)");
  cmd->add_option("--servos", o->servos, "servo table (default: robots/aibo_ers7/servos.toml)");
  cmd->add_option(
      "--lap-distance", o->lap_distance,
      "a log row without per-lap distances: its lap_distance_m is `nominal` (default) or "
      "`walked` (as `wearlab validate --lap-distance`)");
  cmd->add_option("--jobs", o->jobs,
                  "threads replaying the trials of one parameter set (default: all cores)");
  cmd->add_flag("--json", o->json, "machine-readable result on stdout");
  cmd->callback([o, &status] { run_calibrate(*o, status); });
}

}  // namespace wearlab::cli
