#include "aibo/validation/calibration.h"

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

#include "aibo/walk/gait_genes.h"
#include "wear/servo_bank.h"

namespace wearlab::aibo {
namespace {

namespace fs = std::filesystem;

const fs::path kRobotDir = fs::path(WEARLAB_DATA_DIR) / "robots" / "aibo_ers7";
const RobotFiles kFiles{kRobotDir / "aibo_ers7.urdf", kRobotDir / "servos.toml"};

// the short protocol of the tests: one lap of 0.8 m (about a quarter of a full trial's cost)
constexpr int kShortLaps = 1;
constexpr double kShortLapM = 0.8;

fs::path test_dir(const std::string& name) {
  const fs::path dir = fs::path(WEARLAB_TEST_TMP) / "calibration" / name;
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

// a log of the given presets whose speeds and lap times are the simulator's own, with `truth`
LapLog simulated_log(const std::vector<std::string>& presets, const SimulatorParams& truth,
                     const fs::path& path) {
  const SimulatedRobotModel robot(kFiles.urdf, kFiles.servos_toml, truth);
  LapLog log;
  log.lap_columns = kShortLaps;
  for (const std::string& preset : presets) {
    LapLogRow row;
    row.robot = "ERS-7";
    row.trial_id = preset;
    row.laps = kShortLaps;
    row.lap_distance_m = kShortLapM;
    const GaitGenes genes = gait_preset(preset);
    for (int g = 0; g < kGeneCount; ++g) row.genes[static_cast<std::size_t>(g)] = genes.value(g);
    wear::ServoBank bank(robot.servo_table());
    const TrialResult r = run_trial(robot, genes, replay_protocol(row, LapDistanceReading::kWalked),
                                    TrialConditions{}, bank);
    EXPECT_EQ(trial_end_reason_name(r.end_reason), "completed") << preset;
    row.speed_cm_s = r.speed_cm_s;
    row.lap_times_s = r.lap_times_s;
    row.lap_distances_m = r.lap_distances_m;  // as the driver logs them (format version 2)
    row.distance_source = std::string(kDistanceFromGeometry);
    log.rows.push_back(row);
  }
  write_lap_log(path, log);
  return read_lap_log(path);
}

// Every parameter's name reads back to it; an unknown name is refused with the valid names.
TEST(Calibration, ParameterNamesRoundTripAndUnknownNamesAreRefused) {
  for (const ParameterBounds& b : default_calibration_bounds()) {
    EXPECT_EQ(parse_calibrated_parameter(parameter_name(b.parameter)), b.parameter);
    EXPECT_LT(b.lower, b.upper);
  }
  try {
    parse_calibrated_parameter("carpet_colour");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("carpet_colour"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("gait_timing_factor"), std::string::npos) << e.what();
  }
  SimulatorParams p = with_parameter({}, CalibratedParameter::kTorqueScale, 0.7);
  EXPECT_EQ(p.torque_scale, 0.7);
  EXPECT_EQ(parameter_value(p, CalibratedParameter::kTorqueScale), 0.7);
  EXPECT_EQ(p.paw_friction, SimulatorParams{}.paw_friction);
  // every parameter is the params-file field of its name: setting it moves that field alone
  const auto defaults_entries = simulator_param_entries({});
  for (const ParameterBounds& b : default_calibration_bounds()) {
    const SimulatorParams moved = with_parameter({}, b.parameter, b.upper);
    EXPECT_EQ(parameter_value(moved, b.parameter), b.upper);
    const auto entries = simulator_param_entries(moved);
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const bool is_it = entries[k].key == parameter_name(b.parameter);
      EXPECT_EQ(entries[k].value, is_it ? b.upper : defaults_entries[k].value) << entries[k].key;
    }
  }
  // by default the first five are fitted, not the pad's stiffness or the integral scale
  const CalibrationSettings defaults;
  ASSERT_EQ(defaults.free.size(), 5u);
  EXPECT_EQ(defaults.free.back().parameter, CalibratedParameter::kMotorSpeedScale);
}

// Settings the params file could not hold (bounds outside its accepted range), a parameter
// given twice or an empty budget are refused, naming the parameter or setting.
TEST(Calibration, SettingsRefuseWhatTheParamsFileCouldNotHold) {
  CalibrationSettings s;
  s.free = {{CalibratedParameter::kGaitTimingFactor, 0.4, 1.2}};  // the file accepts 0.5 .. 2
  try {
    s.validate();
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gait_timing_factor"), std::string::npos) << e.what();
  }
  s.free = {{CalibratedParameter::kTorqueScale, 0.8, 1.2},
            {CalibratedParameter::kTorqueScale, 0.9, 1.1}};
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s.free = {{CalibratedParameter::kTorqueScale, 0.8, 1.2}};
  s.budget = 0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s.budget = 1;
  EXPECT_NO_THROW(s.validate());
}

// A log made by the simulator with known parameters (paw friction 0.9, torque scale 0.85) for
// the four thesis gaits is calibrated back to torque scale 0.85 ± 0.08, friction given. Why
// 0.08: around 0.85 the short trial's speed rises by about 17–23 cm/s per unit of torque scale
// but jitters by up to about 1.6 cm/s between neighbouring values (chaotic contacts; a 0.02 grid
// over 0.6–1.4 when this test was written), so one gait pins the scale to about 1.6 / 20 = 0.08
// and four gaits, whose jitters are independent, to about half that; the search's own
// imprecision at a budget of 20 takes the rest. The fitted speeds must reproduce the log to
// within that jitter.
TEST(Calibration, RecoversTorqueScaleOfSimulatedLog) {
  const fs::path dir = test_dir("recover");
  SimulatorParams truth;
  truth.paw_friction = 0.9;
  truth.torque_scale = 0.85;
  const LapLog log = simulated_log(
      {"thesis-gen002", "thesis-gen047", "thesis-gen050", "thesis-gen095"}, truth, dir / "log.csv");

  CalibrationSettings s;
  s.free = {{CalibratedParameter::kTorqueScale, 0.6, 1.4}};
  s.start.paw_friction = 0.9;  // known; the torque scale starts at its default 1.0
  s.budget = 20;
  s.seed = 1;
  s.jobs = 2;
  const CalibrationResult r = calibrate(kFiles, log, s);
  std::ostringstream history;
  for (const CalibrationEvaluation& e : r.history)
    history << e.params.torque_scale << ": " << e.loss_cm2_s2 << "\n";
  EXPECT_NEAR(r.params.torque_scale, 0.85, 0.08) << history.str();
  EXPECT_EQ(r.params.paw_friction, 0.9);
  EXPECT_EQ(r.params.gait_timing_factor, 1.0);
  EXPECT_LT(r.fit.rmse_cm_s, 1.6) << history.str();
  EXPECT_LT(r.loss_cm2_s2, r.history.front().loss_cm2_s2);
  EXPECT_EQ(r.history.size(), 20u);
}

// The first evaluation is the starting point, the result is the best evaluation, and the same
// seed gives the same history whether one thread or two replay the trials.
TEST(Calibration, StartsAtStartAndIsReproducibleWhateverTheThreadCount) {
  const fs::path dir = test_dir("reproducible");
  const LapLog log =
      simulated_log({"thesis-gen002", "thesis-gen047"}, SimulatorParams{}, dir / "log.csv");
  CalibrationSettings s;
  s.free = {{CalibratedParameter::kTorqueScale, 0.6, 1.4},
            {CalibratedParameter::kPawFriction, 0.4, 1.4}};
  s.start.torque_scale = 1.7;  // outside the box: clamped to 1.4
  s.budget = 3;
  s.seed = 7;
  s.jobs = 1;
  const CalibrationResult one = calibrate(kFiles, log, s);
  s.jobs = 2;
  const CalibrationResult two = calibrate(kFiles, log, s);
  ASSERT_EQ(one.history.size(), 3u);
  ASSERT_EQ(two.history.size(), 3u);
  EXPECT_EQ(one.history.front().params.torque_scale, 1.4);
  EXPECT_EQ(one.history.front().params.paw_friction, SimulatorParams{}.paw_friction);
  double best = one.history.front().loss_cm2_s2;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(one.history[i].params.torque_scale, two.history[i].params.torque_scale) << i;
    EXPECT_EQ(one.history[i].params.paw_friction, two.history[i].params.paw_friction) << i;
    EXPECT_EQ(one.history[i].loss_cm2_s2, two.history[i].loss_cm2_s2) << i;
    best = std::min(best, one.history[i].loss_cm2_s2);
  }
  EXPECT_EQ(one.loss_cm2_s2, best);
  EXPECT_EQ(one.trial_ids, (std::vector<std::string>{"thesis-gen002", "thesis-gen047"}));
}

// Leave-one-out predicts every row with parameters fitted on the other rows only: each
// prediction is the replay of the held-out row with those parameters, and each fold's loss is
// the squared error summed over the other rows alone.
TEST(Calibration, LeaveOneOutPredictsEachRowWithParamsFittedWithoutIt) {
  const fs::path dir = test_dir("loo");
  const LapLog log = simulated_log({"thesis-gen002", "thesis-gen047", "thesis-gen095"},
                                   SimulatorParams{}, dir / "log.csv");
  CalibrationSettings s;
  s.free = {{CalibratedParameter::kTorqueScale, 0.6, 1.4}};
  s.start.torque_scale = 0.7;
  s.budget = 2;
  s.jobs = 2;
  const LeaveOneOutResult loo = leave_one_out(kFiles, log, s);
  ASSERT_EQ(loo.predictions.size(), 3u);
  std::vector<double> real, predicted;
  for (std::size_t k = 0; k < 3; ++k) {
    const LeaveOneOutPrediction& p = loo.predictions[k];
    EXPECT_EQ(p.row, static_cast<int>(k));
    EXPECT_EQ(p.real_speed_cm_s, *log.rows[k].speed_cm_s);
    const SimulatedRobotModel robot(kFiles.urdf, kFiles.servos_toml, p.params);
    std::vector<int> others;
    for (int i = 0; i < 3; ++i) {
      if (i != static_cast<int>(k)) others.push_back(i);
    }
    const std::vector<int> held = {static_cast<int>(k)};
    EXPECT_EQ(replay_speeds(robot, log, held).front(), p.predicted_speed_cm_s) << k;
    const std::vector<double> sim = replay_speeds(robot, log, others, 2);
    double loss = 0.0;
    for (std::size_t i = 0; i < others.size(); ++i) {
      const double e = sim[i] - *log.rows[static_cast<std::size_t>(others[i])].speed_cm_s;
      loss += e * e;
    }
    EXPECT_DOUBLE_EQ(p.fit_loss_cm2_s2, loss) << k;
    EXPECT_DOUBLE_EQ(p.error_cm_s, p.predicted_speed_cm_s - p.real_speed_cm_s);
    real.push_back(p.real_speed_cm_s);
    predicted.push_back(p.predicted_speed_cm_s);
  }
  EXPECT_DOUBLE_EQ(loo.stats.mae_cm_s, speed_error_stats(real, predicted).mae_cm_s);
}

// `wearlab calibrate` writes a params file that load_simulator_params reads back to the
// reported parameters, and exits with code 2 on a malformed log.
TEST(CalibrateCommand, WritesParamsFileThatLoadsBackAndRefusesMalformedLog) {
  const fs::path dir = test_dir("command");
  simulated_log({"thesis-gen002"}, SimulatorParams{}, dir / "log.csv");
  const std::string command =
      std::string(WEARLAB_BINARY) + " calibrate --log '" + (dir / "log.csv").string() +
      "' --out '" + (dir / "cal.toml").string() +
      "' --free torque_scale=0.7:1.3 --budget 2 --seed 3 --jobs 1 --json > '" +
      (dir / "out.json").string() + "' 2> '" + (dir / "err.txt").string() + "'";
  int raw = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  ASSERT_EQ(WEXITSTATUS(raw), 0) << read_text(dir / "err.txt");
  const nlohmann::json j = nlohmann::json::parse(read_text(dir / "out.json"));
  const SimulatorParams loaded = load_simulator_params(dir / "cal.toml");
  EXPECT_EQ(loaded.torque_scale, j["params"]["torque_scale"].get<double>());
  EXPECT_EQ(loaded.paw_friction, SimulatorParams{}.paw_friction);
  EXPECT_TRUE(j.contains("mae_cm_s"));
  EXPECT_EQ(j["trials"].size(), 1u);

  std::string text = read_text(dir / "log.csv");
  text.replace(text.find("ERS-7,thesis-gen002,0,1,"), 24, "ERS-7,thesis-gen002,0,one,");
  std::ofstream(dir / "bad.csv") << text;
  raw = std::system((std::string(WEARLAB_BINARY) + " calibrate --log '" +
                     (dir / "bad.csv").string() + "' --out '" + (dir / "bad.toml").string() +
                     "' 2> '" + (dir / "bad_err.txt").string() + "'")
                        .c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 2);
  const std::string err = read_text(dir / "bad_err.txt");
  EXPECT_NE(err.find("bad.csv:2:"), std::string::npos) << err;
  EXPECT_NE(err.find("column 5 (laps)"), std::string::npos) << err;  // after format_version
  EXPECT_FALSE(fs::exists(dir / "bad.toml"));
}

}  // namespace
}  // namespace wearlab::aibo
