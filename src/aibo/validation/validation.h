#pragma once
/// Validation of the simulator against logged laps (docs/calibration.md, "Validation"): every
/// trial of a lap log is walked again in the simulator under the protocol of its row (the row's
/// laps, lap distances and logged protocol settings, the rest of TrialProtocol at its defaults)
/// with the row's genes, in
/// nominal conditions (no noise, no start error) on a new robot (fresh servos, no wear), and
/// the simulated speed, computed by the row's own rule, is set against the logged one. Where the
/// row links telemetry, the logged joint angles are set against the simulated ones, aligned by time
/// since the start of the trial.
///
/// Which rows are compared: those logged `ok` (they carry a speed over every lap). A `fell` or
/// `aborted` row is listed with the reason it was not replayed and counts in no statistic.
/// A simulated trial that falls, blows up or times out keeps its speed (0 cm/s when it did not
/// finish its laps): it is a disagreement of the simulator, and counts as one.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "aibo/sim/simulated_robot.h"
#include "aibo/sim/trial.h"
#include "aibo/validation/lap_log.h"

namespace wearlab::aibo {

/// The files a simulated robot is built from; a replay under other simulator parameters builds
/// a new SimulatedRobotModel from them.
struct RobotFiles {
  std::filesystem::path urdf;         ///< robot URDF (robots/aibo_ers7/aibo_ers7.urdf)
  std::filesystem::path servos_toml;  ///< servo table (robots/aibo_ers7/servos.toml)
};

/// Agreement of simulated with real speeds over n trials (error = simulated − real).
struct SpeedErrorStats {
  int count = 0;           ///< trials compared (n)
  double mae_cm_s = 0.0;   ///< mean |error| [cm/s]; NaN when n = 0
  double bias_cm_s = 0.0;  ///< mean error (> 0: the simulator is too fast) [cm/s]; NaN when n = 0
  double rmse_cm_s = 0.0;  ///< sqrt(mean error²) [cm/s]; NaN when n = 0
  double spearman = 0.0;   ///< Spearman's rank correlation of real and simulated speed [-];
                           ///< NaN when n < 2 or either side has all values equal
};

/// Ranks 1..n of `values` in ascending order, tied values sharing the mean of the ranks they
/// span (midranks: {3, 1, 3} → {2.5, 1, 2.5}). Throws std::invalid_argument for a NaN.
std::vector<double> midranks(std::span<const double> values);

/// Spearman's rank correlation: Pearson's correlation of the midranks of `x` and `y` (equal
/// sizes). NaN when fewer than two pairs or when either side is constant. Throws
/// std::invalid_argument for unequal sizes or a NaN.
double spearman_correlation(std::span<const double> x, std::span<const double> y);

/// MAE, bias, RMSE and Spearman's correlation of `simulated_cm_s` against `real_cm_s` (equal
/// sizes, finite values; std::invalid_argument otherwise).
SpeedErrorStats speed_error_stats(std::span<const double> real_cm_s,
                                  std::span<const double> simulated_cm_s);

/// Per-joint agreement of logged with simulated joint angles.
struct JointAngleComparison {
  wear::PerServo<double> rms_error_rad{};  ///< RMS of (simulated − logged)
                                           ///< per joint, URBI order [rad];
                                           ///< NaN when `frames` is 0
  int frames = 0;          ///< telemetry frames inside the simulated trace's time span
  int frames_outside = 0;  ///< telemetry frames before the first or after the last simulated
                           ///< frame (the simulated trial ended earlier), not compared
};

/// Compares each telemetry frame with the simulated joint angles linearly interpolated at its
/// time (both clocks start at the start of the trial). Throws std::invalid_argument when the
/// trace is not in increasing time order.
JointAngleComparison compare_joint_angles(const Telemetry& logged,
                                          const std::vector<TraceFrame>& simulated);

/// What a row's `lap_distance_m` is when the row has no per-lap distances (format version 1,
/// e.g. the thesis's log): docs/calibration.md, "Which distance a thesis lap is".
enum class LapDistanceReading {
  /// The nominal distance the row's speed was computed with; the laps were walked on the
  /// thesis's course (Course's defaults: boxes 2.2 m apart, stops 25 cm before them), which is
  /// shorter. The replay walks that course and computes its speed by the row's own rule,
  /// 100 · laps · lap_distance_m / Σ lap times.
  kNominal,
  /// The distance each lap really walked; the replay walks a course scaled so that its laps
  /// average it (course_for_mean_lap_distance: 1.8 m gives laps of 1.880 and 1.720 m), and its
  /// speed is Σ walked lap distances / Σ lap times.
  kWalked,
};

/// "nominal" or "walked".
std::string_view to_string(LapDistanceReading reading);
/// The reading named `text` ("nominal" or "walked"); throws std::invalid_argument naming the
/// bad text and the two names.
LapDistanceReading parse_lap_distance_reading(std::string_view text);

/// The protocol a row is replayed under: TrialProtocol's defaults with the row's laps and the
/// row's logged protocol settings (format version 3: box and start gaps, turn rate, turn
/// efficiency, steering trim), on the course whose first lap is the row's logged lap 1 (format
/// version 2 and later, per-lap distances), or else as `reading` says. Throws
/// std::invalid_argument (naming the row's line) when laps < 1 or the settings cannot make a
/// trial.
TrialProtocol replay_protocol(const LapLogRow& row,
                              LapDistanceReading reading = LapDistanceReading::kNominal);

/// The replay's speed [cm/s], computed as the row's was: Σ lap distances / Σ lap times of the
/// laps `result` completed, with the distances the trial walked, or with the row's
/// `lap_distance_m` per lap for a version-1 row read as kNominal (0 when no lap completed).
double replay_speed_cm_s(const LapLogRow& row, const TrialResult& result,
                         LapDistanceReading reading = LapDistanceReading::kNominal);

/// Whether a row is replayed and compared (its status is `ok`); otherwise `why_not`, if given,
/// receives the reason.
bool is_replayable(const LapLogRow& row, std::string* why_not = nullptr);

/// One logged trial set against its replay.
struct TrialReplay {
  std::string trial_id;
  int line = 0;                           ///< line of the row in the log
  int generation = 0;                     ///< logged learner generation
  TrialStatus status = TrialStatus::kOk;  ///< logged status
  int laps = 0;                           ///< logged laps
  double lap_distance_m = 0.0;            ///< logged lap length [m]
  bool replayed = false;                  ///< false: `note` says why the row was not compared
  std::string note;                       ///< empty when replayed
  std::optional<double> real_speed_cm_s;  ///< logged speed [cm/s]
  double sim_speed_cm_s = 0.0;            ///< simulated speed [cm/s] (when replayed)
  double error_cm_s = 0.0;     ///< sim_speed_cm_s − real_speed_cm_s [cm/s] (when replayed)
  int sim_laps_completed = 0;  ///< laps the simulated robot completed
  std::string sim_end_reason;  ///< run_trial's end reason ("completed", "fell", ...)
  std::optional<JointAngleComparison> joints;  ///< when the row links telemetry
};

/// A whole log against the simulator.
struct ValidationReport {
  SimulatorParams params;  ///< simulator parameters of the replay
  LapDistanceReading lap_distance = LapDistanceReading::kNominal;  ///< how version-1 rows were read
  std::vector<TrialReplay> trials;  ///< one per log row, in file order
  SpeedErrorStats stats;            ///< over the replayed rows
};

/// Replays one row on `robot` (a row that is not replayable gives replayed = false). Reads
/// the row's telemetry when `log` links it (std::invalid_argument for a malformed file).
TrialReplay replay_row(const SimulatedRobotModel& robot, const LapLog& log, const LapLogRow& row,
                       LapDistanceReading reading = LapDistanceReading::kNominal);

/// Replays every row of `log` on `robot`, on up to `jobs` threads (the result does not
/// depend on `jobs`), and computes the statistics.
ValidationReport validate_lap_log(const SimulatedRobotModel& robot, const LapLog& log, int jobs = 1,
                                  LapDistanceReading reading = LapDistanceReading::kNominal);

/// Simulated speeds [cm/s] of rows `rows` (indices into log.rows, each replayable) on `robot`,
/// without telemetry, on up to `jobs` threads; in the order of `rows`.
std::vector<double> replay_speeds(const SimulatedRobotModel& robot, const LapLog& log,
                                  std::span<const int> rows, int jobs = 1,
                                  LapDistanceReading reading = LapDistanceReading::kNominal);

}  // namespace wearlab::aibo
