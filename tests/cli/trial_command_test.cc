// `wearlab trial` end to end: the simulated trial walks the protocol options it is given, the
// same options with the same defaults as the real robot's driver, and bad values exit with 2.
#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "aibo/protocol/course.h"
#include "aibo/protocol/trial_protocol.h"
#include "cli_test_support.h"
#include "view/trace_table.h"

namespace {

using wearlab::cli::testing::expect_protocol_defaults;
using wearlab::cli::testing::run_wearlab;

const std::filesystem::path kScratch = std::filesystem::path(WEARLAB_TEST_TMP) / "trial_command";

// `wearlab trial --json` with `arguments`: its JSON, or a failed expectation with the output
nlohmann::json trial(const std::string& arguments) {
  const auto r = run_wearlab("trial --json " + arguments, kScratch);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return r.exit_code == 0 ? nlohmann::json::parse(r.output) : nlohmann::json{};
}

// every protocol option defaults to TrialProtocol's value, as `aibo trial`'s do
TEST(TrialCommand, ProtocolOptionsDefaultToTheTrialProtocol) {
  const auto r = run_wearlab("trial --help", kScratch);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_protocol_defaults(r.output);
}

// one lap on a 1.8 m box gap: the lap is the gap less the 0.2 m start gap, the 0.25 m stop
// reading and the chest sensor's 109.136 mm ahead of the body origin
TEST(TrialCommand, OneLapOnAShorterCourseWalksTheCoursesDistance) {
  const nlohmann::json j = trial("--laps 1 --box-gap-m 1.8");
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["end_reason"], "completed");
  ASSERT_EQ(j["lap_times_s"].size(), 1u);
  ASSERT_EQ(j["lap_distances_m"].size(), 1u);
  EXPECT_NEAR(j["lap_distances_m"][0].get<double>(), 1.8 - 0.2 - 0.25 - 0.109136, 1e-12);
}

// the half turn between laps takes pi / (rate x cycle frequency) of commanded steering: 6.41 s
// at 0.2 rad per cycle and 3.66 s at 0.35 for thesis-gen002's 2.451 Hz, 2.75 s less (the turn
// ends when the box is centred, so within a second of that)
TEST(TrialCommand, AFasterTurnRateShortensTheTrialByTheTurnsTime) {
  const nlohmann::json slow = trial("--turn-rad-per-cycle 0.2");
  const nlohmann::json fast = trial("--turn-rad-per-cycle 0.35");
  ASSERT_FALSE(slow.is_null());
  ASSERT_FALSE(fast.is_null());
  const double saved_s = slow["sim_time_s"].get<double>() - fast["sim_time_s"].get<double>();
  EXPECT_NEAR(saved_s, 3.14159265 / 2.451 * (1 / 0.2 - 1 / 0.35), 1.0);
}

// the frames of a `--trace` CSV in the protocol's turn phase (its `phase` column reads 3)
long turn_frames(const std::filesystem::path& trace_csv) {
  const std::vector<double>& phase = wearlab::view::read_trace_table(trace_csv).column("phase");
  return std::count(phase.begin(), phase.end(), 3.0);
}

// --no-vision walks the protocol blind, as the driver's flag does: the half turn ends by dead
// reckoning, pi / (0.2 rad per cycle x 2.451 Hz) = 6.409 s of full-rate steering plus half the
// 1 s start ramp, 6.909 s (by hand; within two frames), where the seeing robot turns until the
// far box is centred
TEST(TrialCommand, NoVisionTurnsByDeadReckoning) {
  std::filesystem::create_directories(kScratch);
  const std::filesystem::path blind_csv = kScratch / "blind_trace.csv";
  const std::filesystem::path seeing_csv = kScratch / "seeing_trace.csv";
  const nlohmann::json blind = trial("--no-vision --trace " + blind_csv.string());
  const nlohmann::json seeing = trial("--trace " + seeing_csv.string());
  ASSERT_FALSE(blind.is_null());
  ASSERT_FALSE(seeing.is_null());
  EXPECT_NEAR(0.008 * turn_frames(blind_csv), 3.14159265 / (0.2 * 2.451) + 0.5, 0.016);
  EXPECT_NE(turn_frames(seeing_csv), turn_frames(blind_csv));
  EXPECT_GT(turn_frames(seeing_csv), 0);
}

// a turn that never turns and no laps are refused with the value and what was expected
TEST(TrialCommand, BadProtocolValuesExitWithTwo) {
  const auto turn = run_wearlab("trial --turn-rad-per-cycle 0", kScratch);
  EXPECT_EQ(turn.exit_code, 2);
  EXPECT_NE(turn.output.find("turn_rad_per_cycle = 0 (expected finite, non-zero)"),
            std::string::npos)
      << turn.output;
  const auto laps = run_wearlab("trial --laps 0", kScratch);
  EXPECT_EQ(laps.exit_code, 2);
  EXPECT_NE(laps.output.find("laps must be >= 1, got 0"), std::string::npos) << laps.output;
}

// half the physics step walks the same course: one lap at 0.5 ms keeps its speed within 1 cm/s
// of the 1 ms step's (0.3 cm/s measured, docs/fidelity.md); a step that does not divide the
// 8 ms joint frame is refused with both durations
TEST(TrialCommand, TimeStepOptionWalksTheTrialAtThatStep) {
  const nlohmann::json fine = trial("--laps 1 --time-step-s 0.0005");
  const nlohmann::json shipped = trial("--laps 1");
  ASSERT_FALSE(fine.is_null());
  ASSERT_FALSE(shipped.is_null());
  EXPECT_EQ(fine["end_reason"], "completed");
  EXPECT_NEAR(fine["speed_cm_s"].get<double>(), shipped["speed_cm_s"].get<double>(), 1.0);
  EXPECT_NE(fine["speed_cm_s"], shipped["speed_cm_s"]);
  const auto bad = run_wearlab("trial --time-step-s 0.003", kScratch);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("joint frame of 0.008 s must be a whole number of physics steps of "
                            "0.003 s"),
            std::string::npos)
      << bad.output;
}

}  // namespace
