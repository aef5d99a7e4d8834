#include "aibo/validation/calibration.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "deal/learner_factory.h"
#include "deal/random.h"
#include "deal/search_space.h"

namespace wearlab::aibo {
namespace {

constexpr std::array<CalibratedParameter, kCalibratedParameterCount> kParameters = {
    CalibratedParameter::kPawFriction,       CalibratedParameter::kServoStiffnessScale,
    CalibratedParameter::kTorqueScale,       CalibratedParameter::kGaitTimingFactor,
    CalibratedParameter::kMotorSpeedScale,   CalibratedParameter::kContactStiffness,
    CalibratedParameter::kServoIntegralScale};

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// the free parameters of `settings` taken from `genes` on top of the start values
SimulatorParams params_of(const CalibrationSettings& settings, const Eigen::VectorXd& genes) {
  SimulatorParams params = settings.start;
  for (std::size_t k = 0; k < settings.free.size(); ++k) {
    params =
        with_parameter(params, settings.free[k].parameter, genes[static_cast<Eigen::Index>(k)]);
  }
  return params;
}

double squared_error_sum(const std::vector<double>& real, const std::vector<double>& sim) {
  double loss = 0.0;
  for (std::size_t i = 0; i < real.size(); ++i) loss += (sim[i] - real[i]) * (sim[i] - real[i]);
  return loss;
}

}  // namespace

// CalibratedParameter numbers the SimulatorParams fields in params-file order
static_assert(kCalibratedParameterCount == kSimulatorParamCount);

std::string_view parameter_name(CalibratedParameter parameter) {
  return simulator_param_key(static_cast<int>(parameter));
}

CalibratedParameter parse_calibrated_parameter(std::string_view name) {
  for (CalibratedParameter p : kParameters) {
    if (parameter_name(p) == name) return p;
  }
  throw std::invalid_argument("calibration parameter '" + std::string(name) +
                              "': unknown (expected " + simulator_param_names() + ")");
}

double parameter_value(const SimulatorParams& params, CalibratedParameter parameter) {
  return simulator_param(params, static_cast<int>(parameter));
}

SimulatorParams with_parameter(SimulatorParams params, CalibratedParameter parameter,
                               double value) {
  simulator_param(params, static_cast<int>(parameter)) = value;
  return params;
}

const std::array<ParameterBounds, kCalibratedParameterCount>& default_calibration_bounds() {
  // docs/calibration.md, "Parameters and bounds", gives the reason for each interval; the motor
  // speed is searched over its whole prior, a no-load speed of 3.8-9.5 rad/s on the default
  // servo table's 8.25 rad/s; the pad's stiffness over its band, 2-20 kN/m; the integral scale
  // over integral times of 0.05-0.4 s
  static const std::array<ParameterBounds, kCalibratedParameterCount> bounds = {{
      {CalibratedParameter::kPawFriction, 0.4, 1.4},
      {CalibratedParameter::kServoStiffnessScale, 0.5, 2.0},
      {CalibratedParameter::kTorqueScale, 0.6, 1.4},
      {CalibratedParameter::kGaitTimingFactor, 0.8, 1.4},
      {CalibratedParameter::kMotorSpeedScale, 0.46, 1.15},
      {CalibratedParameter::kContactStiffness, 2000.0, 20000.0},
      {CalibratedParameter::kServoIntegralScale, 0.25, 2.0},
  }};
  return bounds;
}

void CalibrationSettings::validate() const {
  if (free.empty())
    throw std::invalid_argument("calibration: no free parameter (expected at least one)");
  for (std::size_t k = 0; k < free.size(); ++k) {
    const ParameterBounds& b = free[k];
    const std::string name(parameter_name(b.parameter));
    for (std::size_t other = 0; other < k; ++other) {
      if (free[other].parameter == b.parameter) {
        throw std::invalid_argument("calibration: parameter " + name +
                                    " given twice (expected each at most once)");
      }
    }
    // every fitted value must be one a params file can hold
    const SimulatorParamRange r = simulator_param_range(name);
    if (!(std::isfinite(b.lower) && std::isfinite(b.upper) && b.lower < b.upper &&
          b.lower >= r.lower && b.upper <= r.upper)) {
      throw std::invalid_argument("calibration: bounds of " + name + " [" + number(b.lower) + ", " +
                                  number(b.upper) + "] (expected lower < upper inside [" +
                                  number(r.lower) + ", " + number(r.upper) + "])");
    }
  }
  if (budget < 1) {
    throw std::invalid_argument("calibration: budget " + std::to_string(budget) +
                                " (expected at least 1 parameter set)");
  }
  if (jobs < 1)
    throw std::invalid_argument("calibration: jobs " + std::to_string(jobs) + " (expected >= 1)");
  if (deal::find_learner_kind(learner) == deal::LearnerKind::kDeal) {
    throw std::invalid_argument(
        "calibration: learner 'deal' needs a gait history (expected another "
        "learner, e.g. cmaes)");
  }
}

std::vector<int> calibration_rows(const LapLog& log) {
  std::vector<int> rows;
  for (std::size_t i = 0; i < log.rows.size(); ++i) {
    if (is_replayable(log.rows[i])) rows.push_back(static_cast<int>(i));
  }
  return rows;
}

CalibrationResult calibrate_rows(const RobotFiles& files, const LapLog& log,
                                 const std::vector<int>& rows,
                                 const CalibrationSettings& settings) {
  settings.validate();
  if (rows.empty()) {
    throw std::invalid_argument(log.path.string() +
                                ": no trial to calibrate on (expected at least one "
                                "row with status ok)");
  }
  CalibrationResult result;
  result.rows = rows;
  for (int i : rows) {
    if (i < 0 || i >= static_cast<int>(log.rows.size())) {
      throw std::invalid_argument("calibration: row index " + std::to_string(i) +
                                  " outside the log's " + std::to_string(log.rows.size()) +
                                  " rows");
    }
    const LapLogRow& row = log.rows[static_cast<std::size_t>(i)];
    std::string why;
    if (!is_replayable(row, &why)) {
      throw std::invalid_argument(log.path.string() + ":" + std::to_string(row.line) + ": trial '" +
                                  row.trial_id + "' cannot be fitted (" + why + ")");
    }
    result.trial_ids.push_back(row.trial_id);
    result.real_speed_cm_s.push_back(*row.speed_cm_s);
  }

  // the learner's box: the free parameters' bounds; its first candidate: the start
  const auto n = static_cast<Eigen::Index>(settings.free.size());
  deal::SearchSpace space;
  space.lower.resize(n);
  space.upper.resize(n);
  space.step.resize(n);
  Eigen::VectorXd start(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const ParameterBounds& b = settings.free[static_cast<std::size_t>(k)];
    space.lower[k] = b.lower;
    space.upper[k] = b.upper;
    space.step[k] = 0.1 * (b.upper - b.lower);
    start[k] = std::clamp(parameter_value(settings.start, b.parameter), b.lower, b.upper);
  }
  std::unique_ptr<deal::Learner> learner = deal::make_learner(
      settings.learner, settings.learner_settings, space, {start}, settings.seed);

  // ask → screen → replay every row → tell −loss, until the budget is spent; a learner
  // rejecting its own candidates may not stall the loop
  const long max_rejections = 100L * settings.budget;
  while (static_cast<int>(result.history.size()) < settings.budget) {
    const deal::Candidate candidate = learner->ask();
    if (!learner->screen(candidate).accepted) {
      if (learner->rejected() > max_rejections) {
        throw std::runtime_error("calibration: learner " + settings.learner + " rejected " +
                                 std::to_string(learner->rejected()) + " candidates in a row");
      }
      continue;
    }
    CalibrationEvaluation e;
    e.params = params_of(settings, candidate.genes);
    const SimulatedRobotModel robot(files.urdf, files.servos_toml, e.params);
    e.sim_speed_cm_s = replay_speeds(robot, log, rows, settings.jobs, settings.lap_distance);
    e.loss_cm2_s2 = squared_error_sum(result.real_speed_cm_s, e.sim_speed_cm_s);
    learner->tell(candidate, -e.loss_cm2_s2);
    if (settings.on_evaluation) settings.on_evaluation(static_cast<int>(result.history.size()), e);
    result.history.push_back(std::move(e));
  }

  // the best evaluation (ties keep the earlier, so the start wins a tie)
  std::size_t best = 0;
  for (std::size_t i = 1; i < result.history.size(); ++i) {
    if (result.history[i].loss_cm2_s2 < result.history[best].loss_cm2_s2) best = i;
  }
  const CalibrationEvaluation& b = result.history[best];
  result.params = b.params;
  result.loss_cm2_s2 = b.loss_cm2_s2;
  result.fitted_speed_cm_s = b.sim_speed_cm_s;
  result.fit = speed_error_stats(result.real_speed_cm_s, b.sim_speed_cm_s);
  result.start_fit =
      speed_error_stats(result.real_speed_cm_s, result.history.front().sim_speed_cm_s);
  return result;
}

CalibrationResult calibrate(const RobotFiles& files, const LapLog& log,
                            const CalibrationSettings& settings) {
  return calibrate_rows(files, log, calibration_rows(log), settings);
}

LeaveOneOutResult leave_one_out(const RobotFiles& files, const LapLog& log,
                                const CalibrationSettings& settings) {
  settings.validate();
  const std::vector<int> rows = calibration_rows(log);
  if (rows.size() < 2) {
    throw std::invalid_argument(
        log.path.string() + ": " + std::to_string(rows.size()) +
        " trial(s) with status ok (expected at least two for leave-one-out)");
  }
  LeaveOneOutResult out;
  std::vector<double> real, predicted;
  for (int held_out : rows) {
    const LapLogRow& row = log.rows[static_cast<std::size_t>(held_out)];
    std::vector<int> others;
    for (int i : rows) {
      if (i != held_out) others.push_back(i);
    }
    CalibrationSettings fold = settings;
    fold.seed = deal::derive_seed(settings.seed, "leave-out:" + row.trial_id);
    const CalibrationResult fit = calibrate_rows(files, log, others, fold);
    const SimulatedRobotModel robot(files.urdf, files.servos_toml, fit.params);
    const std::vector<int> one = {held_out};
    LeaveOneOutPrediction p;
    p.row = held_out;
    p.trial_id = row.trial_id;
    p.real_speed_cm_s = *row.speed_cm_s;
    p.predicted_speed_cm_s = replay_speeds(robot, log, one, 1, settings.lap_distance).front();
    p.error_cm_s = p.predicted_speed_cm_s - p.real_speed_cm_s;
    p.params = fit.params;
    p.fit_loss_cm2_s2 = fit.loss_cm2_s2;
    real.push_back(p.real_speed_cm_s);
    predicted.push_back(p.predicted_speed_cm_s);
    out.predictions.push_back(std::move(p));
  }
  out.stats = speed_error_stats(real, predicted);
  return out;
}

}  // namespace wearlab::aibo
