#pragma once
/// Calibration of the simulator to logged laps (docs/calibration.md): a few SimulatorParams
/// that are uncertain on the real robot, each searched within documented bounds, are fitted to
/// the logged speeds by minimising the sum of squared speed errors
///
///     loss(θ) = Σ_i (v_sim,i(θ) − v_real,i)²   [cm²/s²]
///
/// over the log's replayable rows (validation.h: status `ok`, each replayed in nominal
/// conditions under its own protocol). The search is one of wearlab's own learners (CMA-ES by
/// default) through deal::make_learner, told −loss; its first candidate is the starting
/// parameter set, so the fit is never worse than the start. A calibration is a pure function
/// of (robot files, log, settings): the seed fixes every draw, and the thread count changes
/// nothing but the time taken.
///
/// Leave-one-out: for each replayable row, calibrate on the others and predict that row's
/// speed with the parameters found; the errors of these predictions measure how the
/// calibration generalises to a gait it has not seen.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aibo/sim/simulated_robot.h"
#include "aibo/validation/lap_log.h"
#include "aibo/validation/validation.h"
#include "deal/settings_reader.h"

namespace wearlab::aibo {

/// A simulator parameter the calibration may fit: a field of SimulatorParams, numbered in
/// params-file order (`simulator_param_entries`).
enum class CalibratedParameter {
  kPawFriction,          ///< SimulatorParams::paw_friction [-]
  kServoStiffnessScale,  ///< SimulatorParams::servo_stiffness_scale [-]
  kTorqueScale,          ///< SimulatorParams::torque_scale [-]
  kGaitTimingFactor,     ///< SimulatorParams::gait_timing_factor [-]
  kMotorSpeedScale,      ///< SimulatorParams::motor_speed_scale [-]
  kContactStiffness,     ///< SimulatorParams::contact_stiffness_n_m [N/m]
  kServoIntegralScale,   ///< SimulatorParams::servo_integral_scale [-]
};

/// Number of CalibratedParameter values.
inline constexpr int kCalibratedParameterCount = 7;

/// The field name: "paw_friction", "servo_stiffness_scale", "torque_scale",
/// "gait_timing_factor", "motor_speed_scale", "contact_stiffness_n_m", "servo_integral_scale"
/// (as in the params TOML).
std::string_view parameter_name(CalibratedParameter parameter);

/// The parameter named `name` (a field name as above); throws std::invalid_argument naming
/// `name` and the valid names.
CalibratedParameter parse_calibrated_parameter(std::string_view name);

/// The value of `parameter` in `params`.
double parameter_value(const SimulatorParams& params, CalibratedParameter parameter);

/// `params` with `parameter` set to `value`.
SimulatorParams with_parameter(SimulatorParams params, CalibratedParameter parameter, double value);

/// A fitted parameter and the interval it is searched in.
struct ParameterBounds {
  CalibratedParameter parameter = CalibratedParameter::kGaitTimingFactor;
  double lower = 0.0;  ///< in the parameter's unit
  double upper = 0.0;  ///< in the parameter's unit, > lower
};

/// The default search box, one entry per CalibratedParameter in enum order (docs/calibration.md
/// gives the reasoning): paw_friction [0.4, 1.4], servo_stiffness_scale [0.5, 2.0],
/// torque_scale [0.6, 1.4], gait_timing_factor [0.8, 1.4], motor_speed_scale [0.46, 1.15] (the
/// no-load speed's prior, 3.8-9.5 rad/s, on the default servo table's 8.25 rad/s),
/// contact_stiffness_n_m [2000, 20000] N/m (the pad's band), servo_integral_scale [0.25, 2.0]
/// (integral times of 0.05-0.4 s).
const std::array<ParameterBounds, kCalibratedParameterCount>& default_calibration_bounds();

/// How many of `default_calibration_bounds()`, from the first, are fitted unless told
/// otherwise (`CalibrationSettings::free`, `wearlab calibrate --free`): paw_friction to
/// motor_speed_scale. The pad's stiffness and the integral scale are fitted only on request.
inline constexpr int kDefaultFreeCount = 5;

struct CalibrationEvaluation;

/// What to fit and how.
struct CalibrationSettings {
  /// The free parameters and their bounds (each parameter at most once, bounds inside the
  /// range load_simulator_params accepts); the others keep their values from `start`.
  std::vector<ParameterBounds> free{default_calibration_bounds().begin(),
                                    default_calibration_bounds().begin() + kDefaultFreeCount};
  SimulatorParams start;                ///< the first candidate (free values clamped into bounds)
                                        ///< and the values of the fixed parameters
  int budget = 40;                      ///< parameter sets evaluated, the start included (>= 1);
                                        ///< each costs one trial per replayable row
  std::uint64_t seed = 1;               ///< the learner's seed
  std::string learner = "cmaes";        ///< a deal::make_learner name (not "deal", which needs a
                                        ///< history)
  deal::SettingsList learner_settings;  ///< the learner's settings (e.g. {"sigma0", 0.3})
  int jobs = 1;                         ///< threads replaying the trials of one parameter set
  /// What the distance of a log row without per-lap distances is (validation.h).
  LapDistanceReading lap_distance = LapDistanceReading::kNominal;
  /// Called after each evaluation with its index (0-based) and outcome (progress reports);
  /// may be empty.
  std::function<void(int, const CalibrationEvaluation&)> on_evaluation;

  /// Throws std::invalid_argument naming the setting and its value when impossible.
  void validate() const;
};

/// One parameter set the search tried.
struct CalibrationEvaluation {
  SimulatorParams params;
  double loss_cm2_s2 = 0.0;            ///< Σ squared speed errors [cm²/s²]
  std::vector<double> sim_speed_cm_s;  ///< per fitted row, in CalibrationResult::rows order
};

/// The outcome of a calibration.
struct CalibrationResult {
  SimulatorParams params;                      ///< the best parameter set found
  double loss_cm2_s2 = 0.0;                    ///< its loss [cm²/s²]
  std::vector<int> rows;                       ///< indices into the log's rows that were fitted
  std::vector<std::string> trial_ids;          ///< their trial ids
  std::vector<double> real_speed_cm_s;         ///< their logged speeds [cm/s]
  std::vector<double> fitted_speed_cm_s;       ///< their simulated speeds with `params` [cm/s]
  SpeedErrorStats fit;                         ///< errors with `params`
  SpeedErrorStats start_fit;                   ///< errors with the starting parameters
  std::vector<CalibrationEvaluation> history;  ///< every evaluation, in order (first: the start)
};

/// Indices of the rows of `log` a calibration fits (the replayable ones, in file order).
std::vector<int> calibration_rows(const LapLog& log);

/// Fits the free parameters to rows `rows` of `log` (each replayable, at least one). Throws
/// std::invalid_argument for bad settings or rows.
CalibrationResult calibrate_rows(const RobotFiles& files, const LapLog& log,
                                 const std::vector<int>& rows, const CalibrationSettings& settings);

/// Fits the free parameters to every replayable row of `log` (at least one, else
/// std::invalid_argument naming the log).
CalibrationResult calibrate(const RobotFiles& files, const LapLog& log,
                            const CalibrationSettings& settings);

/// The prediction of one held-out row.
struct LeaveOneOutPrediction {
  int row = 0;  ///< index into the log's rows
  std::string trial_id;
  double real_speed_cm_s = 0.0;       ///< logged [cm/s]
  double predicted_speed_cm_s = 0.0;  ///< simulated with the parameters fitted without it [cm/s]
  double error_cm_s = 0.0;            ///< predicted − real [cm/s]
  SimulatorParams params;             ///< the parameters fitted without it
  double fit_loss_cm2_s2 = 0.0;       ///< their loss on the other rows [cm²/s²]
};

/// Leave-one-out errors over a log.
struct LeaveOneOutResult {
  std::vector<LeaveOneOutPrediction> predictions;  ///< one per replayable row, file order
  SpeedErrorStats stats;                           ///< of the predictions
};

/// For each replayable row: calibrates on the other replayable rows with `settings` (the
/// seed derived from settings.seed and the held-out trial id) and predicts the held-out row.
/// Needs at least two replayable rows (std::invalid_argument otherwise).
LeaveOneOutResult leave_one_out(const RobotFiles& files, const LapLog& log,
                                const CalibrationSettings& settings);

}  // namespace wearlab::aibo
