#pragma once
/// Lap logs: one row per physical trial of the two-lap protocol, as measured on a real ERS-7
/// (or on the loopback robot). Two layouts, both plain CSV with a header line, documented in
/// docs/lap-log-format.md:
///  - minimal: exactly ../shared/data/thesis_laps.csv — robot, trial_id, generation, laps,
///    lap_distance_m, speed_cm_s, g01..g20;
///  - rich (what the driver writes): format_version (4), the minimal columns, then status,
///    abort_reason, lap1_s..lapK_s (one time per lap), lap1_m..lapK_m (one distance per lap),
///    distance_source, the protocol settings the trial was walked with (box_gap_m,
///    start_gap_m, turn_rad_per_cycle, turn_efficiency, steering_trim_rad_per_cycle, vision),
///    the battery and telemetry (a per-trial CSV of frames, by a path relative to the log's
///    folder). Rich logs of version 3 (no vision column: read as walked with vision), of
///    version 2 (no protocol settings) and of version 1 (no format_version, no per-lap
///    distances) are still read.
/// Columns are found by name, in any order. A malformed log throws std::invalid_argument whose
/// message starts `<file>:<line>:` and names the column (number and name), the bad text and
/// what was expected; no row or column is skipped or ignored.

#include <array>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "aibo/protocol/trial_protocol.h"
#include "aibo/walk/leg_kinematics.h"
#include "wear/servo_layout.h"

namespace wearlab::aibo {

/// The rich format's version, written in every row's format_version column (version 1, the
/// rich format before per-lap distances, had no such column; version 2 had no protocol
/// settings; version 3 had them without `vision`).
inline constexpr int kLapLogFormatVersion = 4;

/// The protocol settings a logged trial was walked with (format versions 3 and 4): the options
/// of `wearlab aibo trial` that shape a trial besides its laps, so that `wearlab validate`
/// replays the trial under them (docs/lap-log-format.md, "Protocol settings").
struct LoggedProtocol {
  double box_gap_m = 0.0;           ///< between the boxes' facing sides [m] (> 0)
  double start_gap_m = 0.0;         ///< first box to the body origin at the start [m] (>= 0)
  double turn_rad_per_cycle = 0.0;  ///< steering of the turn on the spot [rad per trot cycle]
                                    ///< (finite, non-zero)
  double turn_efficiency = 0.0;     ///< achieved / commanded yaw the turn reckoned with [-] (> 0)
  double steering_trim_rad_per_cycle = 0.0;  ///< steering while walking a lap [rad per cycle]
  bool vision = true;  ///< the laps and the turn used the box's bearing (TrialProtocol::vision;
                       ///< logged 1 or 0 from version 4, true for a version-3 row)

  bool operator==(const LoggedProtocol&) const = default;
};

/// The settings of `protocol` that a lap log records.
LoggedProtocol logged_protocol(const TrialProtocol& protocol);

/// Puts the logged settings into `protocol`, leaving its other settings as they are.
void apply_logged_protocol(const LoggedProtocol& logged, TrialProtocol& protocol);

/// The protocol columns of format version 4, in the order they are written (the fields of
/// LoggedProtocol); version 3 has all but the last, `vision`.
inline constexpr std::array<const char*, 6> kLapLogProtocolColumns = {"box_gap_m",
                                                                      "start_gap_m",
                                                                      "turn_rad_per_cycle",
                                                                      "turn_efficiency",
                                                                      "steering_trim_rad_per_cycle",
                                                                      "vision"};

/// Where a logged lap distance came from (the distance_source column).
inline constexpr const char* kDistanceFromGeometry = "geometry";       ///< course.h, per lap
inline constexpr const char* kDistanceFromFloorMarks = "floor-marks";  ///< measured on the floor

/// Genes per gait in a lap log (g01..g20, the thesis's walk; units as in the thesis's table).
inline constexpr int kLapLogGeneCount = 20;

/// How a logged trial ended.
enum class TrialStatus {
  kOk,       ///< every lap walked and timed
  kFell,     ///< the robot fell; `laps` counts the laps completed before the fall
  kAborted,  ///< stopped by the driver or the operator; `abort_reason` says why
};

/// "ok", "fell" or "aborted".
std::string to_string(TrialStatus status);

/// Inverse of `to_string`; throws std::invalid_argument for any other text.
TrialStatus parse_trial_status(const std::string& text);

/// Which layout a log was read in.
enum class LapLogFormat {
  kMinimal,  ///< the thesis's columns only
  kRich,     ///< with status, abort_reason, per-lap times and telemetry
};

/// One logged trial.
struct LapLogRow {
  std::string robot;                 ///< robot model, e.g. "ERS-7"
  std::string trial_id;              ///< unique within a log
  int generation = 0;                ///< learner generation the gait came from (>= 0)
  int laps = 0;                      ///< laps completed (>= 1 when status is kOk)
  double lap_distance_m = 0.0;       ///< length of one lap [m] (> 0)
  std::optional<double> speed_cm_s;  ///< measured speed [cm/s]; always set when status is
                                     ///< kOk, may be absent for a fall or an abort
  std::array<double, kLapLogGeneCount> genes{};  ///< g01..g20
  TrialStatus status = TrialStatus::kOk;         ///< kOk in the minimal format
  std::string abort_reason;             ///< why the trial ended early: required when status is
                                        ///< kAborted, optional for kFell, empty for kOk
  std::vector<double> lap_times_s;      ///< time of each completed lap [s]: size `laps` in the rich
                                        ///< format, empty in the minimal one
  std::vector<double> lap_distances_m;  ///< distance of each completed lap [m]: size `laps` in
                                        ///< format version 2, empty before; their mean is
                                        ///< lap_distance_m
  std::string distance_source;          ///< kDistanceFromGeometry or kDistanceFromFloorMarks when
                                        ///< lap_distances_m is given, else empty
  std::optional<LoggedProtocol> protocol;  ///< the settings it was walked with (format versions
                                           ///< 3 and 4); empty when not recorded
  std::optional<double> battery_start;     ///< the robot's charge left at connect [0, 1] (format
                                           ///< version 2, optional columns; empty when not read)
  std::optional<double> battery_end;       ///< the charge left at the stop [0, 1]
  std::string telemetry;  ///< telemetry CSV path relative to the log's folder; empty if none
  int line = 0;           ///< line in the file it was read from (0 when built in memory)
};

/// A whole lap log, immutable once read.
struct LapLog {
  std::filesystem::path path;  ///< file it was read from (empty when built in memory)
  LapLogFormat format = LapLogFormat::kRich;  ///< layout it was read in
  int lap_columns = 0;  ///< number of lapK_s columns (0 in the minimal format)
  int format_version = kLapLogFormatVersion;  ///< rich format version it was read in (1: no
                                              ///< format_version column; 2: no protocol
                                              ///< columns; 3: no vision column)
  std::vector<LapLogRow> rows;                ///< in file order

  /// The row with this trial id; throws std::invalid_argument naming the log and the id.
  const LapLogRow& find(const std::string& trial_id) const;

  /// Absolute path of a row's telemetry file (`path`'s folder / `row.telemetry`); empty when
  /// the row has none.
  std::filesystem::path telemetry_path(const LapLogRow& row) const;
};

/// Reads a lap log in either format and checks every row (see docs/lap-log-format.md, "Rules"),
/// including that each telemetry file it names exists. Throws std::invalid_argument naming the
/// file, line and column of the first problem.
LapLog read_lap_log(const std::filesystem::path& path);

/// Checks one row against the rules a reader applies (for a log with `lap_columns` lap-time
/// columns) and throws std::invalid_argument naming `where` and the field. Telemetry files
/// are not looked up.
void validate_lap_log_row(const LapLogRow& row, int lap_columns, const std::string& where);

/// The header line of the rich format (version kLapLogFormatVersion) with `lap_columns`
/// lap-time and lap-distance columns (no newline).
std::string rich_lap_log_header(int lap_columns);

/// Writes `log` in the rich format atomically: to `<path>.tmp`, flushed to disk, then renamed
/// over `path`, so a reader sees the old file or the new one, never half of one. Uses
/// max(log.lap_columns, largest row.laps) lap-time columns. Throws std::invalid_argument for
/// a row breaking the rules (or duplicate trial ids) and std::runtime_error when the file cannot
/// be written. Telemetry files are not looked up (write them first with `write_telemetry`).
void write_lap_log(const std::filesystem::path& path, const LapLog& log);

/// Appends rows to a rich lap log one at a time, each flushed to disk before `append` returns,
/// so an interrupted session keeps every trial logged so far. A new (or empty) file gets the
/// header first; an existing one is read with `read_lap_log` and must have exactly the rich
/// header (version kLapLogFormatVersion) for `lap_columns`, else std::invalid_argument.
class LapLogAppender {
 public:
  /// Opens (or creates) `path` for appending rows with `lap_columns` lap-time columns (>= 1).
  LapLogAppender(const std::filesystem::path& path, int lap_columns);
  ~LapLogAppender();
  LapLogAppender(const LapLogAppender&) = delete;
  LapLogAppender& operator=(const LapLogAppender&) = delete;

  /// Validates `row` (rules as for reading; trial id not yet in the file), writes it and
  /// flushes it to disk. Throws std::invalid_argument for a bad row, std::runtime_error when
  /// the write fails.
  void append(const LapLogRow& row);

  /// The log file.
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int lap_columns_ = 0;
  int fd_ = -1;
  std::set<std::string> trial_ids_;
  int next_line_ = 0;
};

/// One telemetry frame (one 8 ms joint frame of the ERS-7, or as often as the link allowed). The
/// joint arrays are in URBI order (wear::kServoNames: legLF1..3, legRF1..3, legLH1..3,
/// legRH1..3), the paw switches in leg order (kPawNames: pawLF, pawRF, pawLH, pawRH).
struct TelemetryFrame {
  double time_s = 0.0;                  ///< since the start of the trial [s], strictly increasing
  wear::PerServo<double> joint_rad{};   ///< measured joint angles [rad]
  wear::PerServo<double> duty{};        ///< PWM duty in [-1, 1] (OPEN-R pwmDuty / 512)
  std::array<double, 3> accel_m_s2{};   ///< accelerometer x, y, z (URBI accelX/Y/Z) [m/s^2]
  wear::PerServo<double> target_rad{};  ///< commanded angles [rad]; only when
                                        ///< Telemetry::has_targets
  std::array<bool, kLegCount> paw_contact{};  ///< paw switches; only when has_paws
  double ir_near_m = 0.0;   ///< head near IR distance [m]; NaN when not sampled this frame
  double ir_far_m = 0.0;    ///< head far IR distance [m]; NaN when not sampled this frame
  double ir_chest_m = 0.0;  ///< chest IR distance [m]; NaN when not sampled this frame
};

/// A trial's telemetry: which optional column groups are present, and the frames.
struct Telemetry {
  bool has_targets = false;            ///< legXXn_target_rad columns present
  bool has_paws = false;               ///< pawLF..pawRH columns present
  bool has_ir_near = false;            ///< ir_near_m column present (else ir_near_m is NaN)
  bool has_ir_far = false;             ///< ir_far_m column present
  bool has_ir_chest = false;           ///< ir_chest_m column present
  std::vector<TelemetryFrame> frames;  ///< in time order
};

/// Reads a telemetry CSV (docs/lap-log-format.md, "Telemetry"); throws std::invalid_argument
/// naming the file, line and column of the first problem.
Telemetry read_telemetry(const std::filesystem::path& path);

/// Writes telemetry atomically (temporary file, flush, rename), with the columns its flags
/// select. Throws std::invalid_argument for frames breaking the rules, std::runtime_error when
/// the file cannot be written.
void write_telemetry(const std::filesystem::path& path, const Telemetry& telemetry);

}  // namespace wearlab::aibo
