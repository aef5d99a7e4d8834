#include "aibo/validation/validation.h"

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "aibo/protocol/course.h"
#include "aibo/walk/gait_genes.h"
#include "wear/servo_bank.h"

namespace wearlab::aibo {
namespace {

namespace fs = std::filesystem;

const fs::path kThesisLaps = fs::path(WEARLAB_DATA_DIR) / "data" / "thesis" / "thesis_laps.csv";
const fs::path kRobotDir = fs::path(WEARLAB_DATA_DIR) / "robots" / "aibo_ers7";

fs::path test_dir(const std::string& name) {
  const fs::path dir = fs::path(WEARLAB_TEST_TMP) / "validation" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// runs the wearlab binary with `args`; returns its exit code, stdout into `out`
int run_wearlab(const std::string& args, const fs::path& out, const fs::path& err) {
  const std::string command = std::string(WEARLAB_BINARY) + " " + args + " > '" + out.string() +
                              "' 2> '" + err.string() + "'";
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

// a row of a rich log for the gait `preset`, walked over `laps` laps of `lap_distance_m`
LapLogRow row_for(const std::string& preset, const std::string& trial_id, int laps,
                  double lap_distance_m) {
  LapLogRow row;
  row.robot = "ERS-7";
  row.trial_id = trial_id;
  row.laps = laps;
  row.lap_distance_m = lap_distance_m;
  const GaitGenes genes = gait_preset(preset);
  for (int g = 0; g < kGeneCount; ++g) row.genes[static_cast<std::size_t>(g)] = genes.value(g);
  return row;
}

// the short protocol of the tests: one lap of 0.6 m (a fraction of a full trial's cost)
constexpr int kShortLaps = 1;
constexpr double kShortLapM = 0.6;

// Midranks give tied values the mean of the ranks they span (hand-computed).
TEST(Validation, MidranksAverageTiedRanks) {
  const std::vector<double> values = {3.0, 1.0, 3.0, 2.0, 3.0};
  const std::vector<double> ranks = midranks(values);
  // sorted: 1 (rank 1), 2 (rank 2), 3, 3, 3 (ranks 3, 4, 5 → 4 each)
  EXPECT_EQ(ranks, (std::vector<double>{4.0, 1.0, 4.0, 2.0, 4.0}));
}

// Spearman's correlation with a tie equals the Pearson correlation of the midranks computed by
// hand: x ranks {1..5}, y = {2, 1, 4, 4, 5} ranks {2, 1, 3.5, 3.5, 5}; Σdxdy = 8.5, Σdx² = 10,
// Σdy² = 9.5.
TEST(Validation, SpearmanWithTiesMatchesHandComputedExample) {
  const std::vector<double> x = {10.0, 20.0, 30.0, 40.0, 50.0};
  const std::vector<double> y = {2.0, 1.0, 4.0, 4.0, 5.0};
  EXPECT_NEAR(spearman_correlation(x, y), 8.5 / std::sqrt(10.0 * 9.5), 1e-15);
  const std::vector<double> reversed = {5.0, 4.0, 3.0, 2.0, 1.0};
  EXPECT_NEAR(spearman_correlation(x, reversed), -1.0, 1e-15);
}

// Spearman's correlation is undefined (NaN) for fewer than two pairs or a constant side.
TEST(Validation, SpearmanIsNaNWhenUndefined) {
  const std::vector<double> one = {1.0};
  EXPECT_TRUE(std::isnan(spearman_correlation(one, one)));
  const std::vector<double> x = {1.0, 2.0, 3.0};
  const std::vector<double> flat = {7.0, 7.0, 7.0};
  EXPECT_TRUE(std::isnan(spearman_correlation(x, flat)));
  const std::vector<double> short_y = {1.0, 2.0};
  EXPECT_THROW(spearman_correlation(x, short_y), std::invalid_argument);
}

// MAE, bias, RMSE and Spearman of a four-trial example computed by hand: errors {+1, -1, +2,
// -1}; real ranks {1, 2, 3, 4}, simulated ranks {1.5, 1.5, 4, 3}: Σdxdy = 3.5, Σdx² = 5,
// Σdy² = 4.5.
TEST(Validation, ErrorStatsMatchHandComputedExample) {
  const std::vector<double> real = {30.0, 32.0, 34.0, 36.0};
  const std::vector<double> sim = {31.0, 31.0, 36.0, 35.0};
  const SpeedErrorStats s = speed_error_stats(real, sim);
  EXPECT_EQ(s.count, 4);
  EXPECT_DOUBLE_EQ(s.mae_cm_s, 1.25);
  EXPECT_DOUBLE_EQ(s.bias_cm_s, 0.25);
  EXPECT_DOUBLE_EQ(s.rmse_cm_s, std::sqrt(7.0 / 4.0));
  EXPECT_NEAR(s.spearman, 3.5 / std::sqrt(5.0 * 4.5), 1e-15);
  const SpeedErrorStats none = speed_error_stats({}, {});
  EXPECT_EQ(none.count, 0);
  EXPECT_TRUE(std::isnan(none.mae_cm_s));
}

// Joint angles that move linearly in time are interpolated exactly between trace frames, so the
// RMS error of logged angles offset by a constant per joint is that offset; frames after the
// trace are counted as outside.
TEST(Validation, JointAngleErrorOfConstantOffsetIsThatOffset) {
  std::vector<TraceFrame> trace;
  for (int k = 1; k <= 50; ++k) {
    TraceFrame f;
    f.time_s = 0.008 * k;
    for (int j = 0; j < wear::kServoCount; ++j) f.joint_rad[j] = (0.1 + 0.05 * j) * f.time_s - 0.2;
    trace.push_back(f);
  }
  Telemetry logged;
  for (int k = 1; k <= 30; ++k) {
    TelemetryFrame f;
    f.time_s = 0.013 * k;  // between trace frames; the last ones after 0.4 s are outside
    for (int j = 0; j < wear::kServoCount; ++j)
      f.joint_rad[j] = (0.1 + 0.05 * j) * f.time_s - 0.2 - 0.01 * (j + 1);
    logged.frames.push_back(f);
  }
  const JointAngleComparison c = compare_joint_angles(logged, trace);
  EXPECT_EQ(c.frames, 30);  // 0.013 * 30 = 0.39 s, inside [0.008, 0.4]
  EXPECT_EQ(c.frames_outside, 0);
  for (int j = 0; j < wear::kServoCount; ++j)
    EXPECT_NEAR(c.rms_error_rad[j], 0.01 * (j + 1), 1e-12) << j;

  TelemetryFrame late = logged.frames.back();
  late.time_s = 0.5;
  logged.frames.push_back(late);
  EXPECT_EQ(compare_joint_angles(logged, trace).frames_outside, 1);
}

// The shipped thesis laps replay as four trials carrying their logged speeds, each error being
// simulated minus logged speed, and the log's statistics are those of the four pairs.
TEST(Validation, ThesisLapsReplayAsFourTrialsWithLoggedSpeeds) {
  const LapLog log = read_lap_log(kThesisLaps);
  const SimulatedRobotModel robot(kRobotDir / "aibo_ers7.urdf", kRobotDir / "servos.toml");
  const ValidationReport report = validate_lap_log(robot, log, 2);
  ASSERT_EQ(report.trials.size(), 4u);
  const std::vector<std::string> ids = {"thesis-gen002", "thesis-gen047", "thesis-gen050",
                                        "thesis-gen095"};
  const std::vector<double> logged = {36.05, 32.65, 35.45, 33.35};  // thesis Table 4.3
  std::vector<double> sim;
  for (std::size_t i = 0; i < 4; ++i) {
    const TrialReplay& t = report.trials[i];
    EXPECT_EQ(t.trial_id, ids[i]);
    EXPECT_TRUE(t.replayed);
    ASSERT_TRUE(t.real_speed_cm_s.has_value());
    EXPECT_DOUBLE_EQ(*t.real_speed_cm_s, logged[i]);
    EXPECT_DOUBLE_EQ(t.error_cm_s, t.sim_speed_cm_s - logged[i]);
    EXPECT_EQ(t.laps, 2);
    EXPECT_FALSE(t.joints.has_value());
    sim.push_back(t.sim_speed_cm_s);
  }
  const SpeedErrorStats expected = speed_error_stats(logged, sim);
  EXPECT_EQ(report.stats.count, 4);
  EXPECT_DOUBLE_EQ(report.stats.mae_cm_s, expected.mae_cm_s);
  EXPECT_DOUBLE_EQ(report.stats.rmse_cm_s, expected.rmse_cm_s);
}

// A log written from the simulator's own trial (speed, lap times, and its trace as telemetry)
// validates with zero speed error and zero joint-angle error: the replay is the same trial and
// the time alignment matches frame to frame. A fell row is listed, not replayed.
TEST(Validation, SimulatorAgreesWithItsOwnLogAndTelemetry) {
  const fs::path dir = test_dir("self");
  const SimulatedRobotModel robot(kRobotDir / "aibo_ers7.urdf", kRobotDir / "servos.toml");
  LapLogRow row = row_for("thesis-gen002", "self-1", kShortLaps, kShortLapM);
  wear::ServoBank bank(robot.servo_table());
  std::vector<TraceFrame> trace;
  const TrialResult result = run_trial(robot, gait_preset("thesis-gen002"),
                                       replay_protocol(row, LapDistanceReading::kWalked),
                                       TrialConditions{}, bank, WearFeedback::kOn, &trace);
  ASSERT_EQ(trial_end_reason_name(result.end_reason), "completed");
  Telemetry telemetry;
  for (const TraceFrame& f : trace) {
    TelemetryFrame t;
    t.time_s = f.time_s;
    t.joint_rad = f.joint_rad;
    telemetry.frames.push_back(t);
  }
  fs::create_directories(dir / "telemetry");
  write_telemetry(dir / "telemetry" / "self-1.csv", telemetry);
  row.speed_cm_s = result.speed_cm_s;
  row.lap_times_s = result.lap_times_s;
  row.telemetry = "telemetry/self-1.csv";
  LapLogRow fell = row_for("thesis-gen047", "fell-1", 0, kShortLapM);
  fell.status = TrialStatus::kFell;
  LapLog log;
  log.lap_columns = 1;
  log.rows = {row, fell};
  write_lap_log(dir / "log.csv", log);

  const LapLog read = read_lap_log(dir / "log.csv");
  const ValidationReport report = validate_lap_log(robot, read, 1, LapDistanceReading::kWalked);
  ASSERT_EQ(report.trials.size(), 2u);
  const TrialReplay& t = report.trials[0];
  ASSERT_TRUE(t.replayed);
  EXPECT_NEAR(t.error_cm_s, 0.0, 1e-9 * result.speed_cm_s);
  ASSERT_TRUE(t.joints.has_value());
  EXPECT_EQ(t.joints->frames, static_cast<int>(trace.size()));
  EXPECT_EQ(t.joints->frames_outside, 0);
  for (double e : t.joints->rms_error_rad) EXPECT_NEAR(e, 0.0, 1e-12);
  EXPECT_FALSE(report.trials[1].replayed);
  EXPECT_EQ(report.trials[1].status, TrialStatus::kFell);
  EXPECT_EQ(t.status, TrialStatus::kOk);
  EXPECT_NE(report.trials[1].note.find("fell"), std::string::npos) << report.trials[1].note;
  EXPECT_EQ(report.stats.count, 1);
}

// `wearlab validate` on a corrupted thesis log exits with code 2 and names the file, the line
// and the column of the bad field.
TEST(ValidateCommand, MalformedLogExitsWithCodeTwoNamingLineAndColumn) {
  const fs::path dir = test_dir("malformed");
  std::string text = read_text(kThesisLaps);
  const std::size_t at = text.find("13.314");  // g10 of thesis-gen050, line 4
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 6, "13.3x4");
  std::ofstream(dir / "bad.csv") << text;
  const int code = run_wearlab("validate --log '" + (dir / "bad.csv").string() + "' --out '" +
                                   (dir / "out").string() + "' --no-figure",
                               dir / "stdout.txt", dir / "stderr.txt");
  EXPECT_EQ(code, 2);
  const std::string err = read_text(dir / "stderr.txt");
  EXPECT_NE(err.find("bad.csv:4:"), std::string::npos) << err;
  EXPECT_NE(err.find("column 16 (g10)"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "out" / "validation.csv"));
}

// `wearlab validate --json` reports the statistics and per-trial rows, and validation.csv holds
// one row per logged trial with the logged and simulated speeds (column names with units).
TEST(ValidateCommand, WritesCsvAndJsonWithStatistics) {
  const fs::path dir = test_dir("command");
  LapLogRow a = row_for("thesis-gen002", "a", kShortLaps, kShortLapM);
  a.speed_cm_s = 30.0;
  a.lap_times_s = {100.0 * kShortLapM / 30.0};
  LapLogRow b = row_for("thesis-gen095", "b", kShortLaps, kShortLapM);
  b.speed_cm_s = 25.0;
  b.lap_times_s = {100.0 * kShortLapM / 25.0};
  LapLog log;
  log.lap_columns = 1;
  log.rows = {a, b};
  write_lap_log(dir / "log.csv", log);
  const int code = run_wearlab("validate --log '" + (dir / "log.csv").string() + "' --out '" +
                                   (dir / "out").string() +
                                   "' --no-figure --jobs 2 --json "
                                   "--lap-distance walked",
                               dir / "stdout.json", dir / "stderr.txt");
  ASSERT_EQ(code, 0) << read_text(dir / "stderr.txt");
  const nlohmann::json j = nlohmann::json::parse(read_text(dir / "stdout.json"));
  ASSERT_EQ(j["trials"].size(), 2u);
  EXPECT_EQ(j["trials"][0]["trial_id"], "a");
  EXPECT_DOUBLE_EQ(j["trials"][1]["real_speed_cm_s"].get<double>(), 25.0);
  const double sa = j["trials"][0]["sim_speed_cm_s"].get<double>();
  const double sb = j["trials"][1]["sim_speed_cm_s"].get<double>();
  const std::vector<double> real = {30.0, 25.0};
  const std::vector<double> sim = {sa, sb};
  const SpeedErrorStats s = speed_error_stats(real, sim);
  EXPECT_DOUBLE_EQ(j["mae_cm_s"].get<double>(), s.mae_cm_s);
  EXPECT_DOUBLE_EQ(j["bias_cm_s"].get<double>(), s.bias_cm_s);
  EXPECT_DOUBLE_EQ(j["rmse_cm_s"].get<double>(), s.rmse_cm_s);
  EXPECT_TRUE(j.contains("spearman"));
  EXPECT_EQ(j["lap_distance"], "walked");

  std::ifstream csv(dir / "out" / "validation.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].rfind("trial_id,line,generation,status,laps,lap_distance_m,replayed,note,"
                           "real_speed_cm_s,sim_speed_cm_s,error_cm_s,",
                           0),
            0u)
      << lines[0];
  EXPECT_EQ(lines[1].rfind("a,2,0,ok,1,0.6,1,,30,", 0), 0u) << lines[1];
  const std::string summary = read_text(dir / "out" / "validation_summary.csv");
  EXPECT_NE(
      summary.find(",motor_speed_scale,contact_stiffness_n_m,servo_integral_scale,lap_distance\n"),
      std::string::npos)
      << summary;
  EXPECT_NE(summary.find(",walked\n"), std::string::npos) << summary;
}

// A version-1 row read as nominal is replayed on the thesis's course (boxes 2.2 m apart: laps
// of 1.641 m and then about 1.48 m), and its speed is the row's rule on the replay's lap times:
// 100 · laps · lap_distance_m / Σ lap times (hand-computed: 2 · 1.8 m over 6 s + 6.5 s is
// 28.8 cm/s). Read as walked, the course is scaled to the row's distance and the speed is the
// trial's own; a version-2 row is replayed on its logged first lap whatever the reading.
TEST(Validation, NominalReadingWalksTheThesisCourseAndTimesLapsByTheRowsDistance) {
  LapLogRow v1 = row_for("thesis-gen002", "v1", 2, 1.8);
  EXPECT_DOUBLE_EQ(replay_protocol(v1, LapDistanceReading::kNominal).course.box_gap_m, 2.2);
  EXPECT_NEAR(lap_distance_m(replay_protocol(v1, LapDistanceReading::kNominal).course, 1), 1.640864,
              1e-6);
  const Course walked = replay_protocol(v1, LapDistanceReading::kWalked).course;
  EXPECT_NEAR(0.5 * (lap_distance_m(walked, 1) + lap_distance_m(walked, 2)), 1.8, 1e-12);

  TrialResult result;
  result.lap_times_s = {6.0, 6.5};
  result.lap_distances_m = {1.640864, 1.481728};
  result.speed_cm_s = 100.0 * (1.640864 + 1.481728) / 12.5;
  EXPECT_DOUBLE_EQ(replay_speed_cm_s(v1, result, LapDistanceReading::kNominal), 28.8);
  EXPECT_DOUBLE_EQ(replay_speed_cm_s(v1, result, LapDistanceReading::kWalked), result.speed_cm_s);
  TrialResult none;
  EXPECT_EQ(replay_speed_cm_s(v1, none, LapDistanceReading::kNominal), 0.0);

  LapLogRow v2 = v1;
  v2.lap_distances_m = {1.62, 1.5};
  v2.distance_source = kDistanceFromFloorMarks;
  for (LapDistanceReading reading : {LapDistanceReading::kNominal, LapDistanceReading::kWalked}) {
    EXPECT_NEAR(lap_distance_m(replay_protocol(v2, reading).course, 1), 1.62, 1e-12);
    EXPECT_DOUBLE_EQ(replay_speed_cm_s(v2, result, reading), result.speed_cm_s);
  }
}

// A version-4 row is replayed under the protocol settings it logged: its gaps, turn rate,
// turn efficiency, steering trim and vision. Its course keeps the logged start gap and meets the
// logged first lap: from geometry, the logged box gap (2.0 - 0.3 - 0.25 - 0.109136 = 1.340864 m);
// from floor marks of 1.30 m, a box gap of 1.30 + 0.3 + 0.359136 m (by hand). Settings that
// leave no lap to walk are refused, naming the row.
TEST(Validation, ReplayWalksTheRowsLoggedProtocol) {
  LapLogRow row = row_for("thesis-gen002", "v4", 2, 1.320432);
  row.protocol = LoggedProtocol{2.0, 0.3, 0.35, 0.8, -0.01, false};
  row.lap_distances_m = {1.340864, 1.3};
  row.distance_source = kDistanceFromGeometry;
  const TrialProtocol p = replay_protocol(row);
  EXPECT_NEAR(p.course.box_gap_m, 2.0, 1e-12);
  EXPECT_EQ(p.course.start_gap_m, 0.3);
  EXPECT_EQ(p.turn_rad_per_cycle, 0.35);
  EXPECT_EQ(p.turn_efficiency, 0.8);
  EXPECT_EQ(p.steering_trim_rad_per_cycle, -0.01);
  EXPECT_FALSE(p.vision);
  EXPECT_EQ(p.laps, 2);
  // what a version-2 row of the same trial would have walked: the defaults
  LapLogRow v2 = row;
  v2.protocol.reset();
  EXPECT_EQ(replay_protocol(v2).turn_rad_per_cycle, TrialProtocol{}.turn_rad_per_cycle);
  EXPECT_EQ(replay_protocol(v2).course.start_gap_m, Course{}.start_gap_m);
  EXPECT_TRUE(replay_protocol(v2).vision);

  LapLogRow marked = row;
  marked.lap_distances_m = {1.30, 1.25};
  marked.distance_source = kDistanceFromFloorMarks;
  const Course course = replay_protocol(marked).course;
  EXPECT_NEAR(course.box_gap_m, 1.30 + 0.3 + 0.25 + 0.109136, 1e-12);
  EXPECT_NEAR(lap_distance_m(course, 1), 1.30, 1e-12);

  LapLogRow cramped = row_for("thesis-gen002", "cramped", 2, 1.8);
  cramped.line = 7;
  cramped.protocol = LoggedProtocol{0.5, 0.3, 0.2, 1.0, 0.0};
  try {
    replay_protocol(cramped);
    FAIL() << "a 0.5 m course was replayed";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("lap log line 7: trial 'cramped' cannot be replayed"), std::string::npos)
        << what;
  }
}

// The readings' names read back to them; another name is refused, naming it and the two names.
TEST(Validation, LapDistanceReadingNamesRoundTripAndUnknownNamesAreRefused) {
  for (LapDistanceReading reading : {LapDistanceReading::kNominal, LapDistanceReading::kWalked}) {
    EXPECT_EQ(parse_lap_distance_reading(to_string(reading)), reading);
  }
  try {
    parse_lap_distance_reading("measured");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'measured'"), std::string::npos) << what;
    EXPECT_NE(what.find("nominal or walked"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace wearlab::aibo
