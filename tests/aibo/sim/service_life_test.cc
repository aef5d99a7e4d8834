#include "aibo/sim/service_life.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace wearlab::aibo {
namespace {

constexpr int kLow = static_cast<int>(wear::Band::kLow);
constexpr int kNominal = static_cast<int>(wear::Band::kNominal);
constexpr int kHigh = static_cast<int>(wear::Band::kHigh);
constexpr int kGearWear = static_cast<int>(wear::Mechanism::kGearWear);
constexpr int kGearFatigue = static_cast<int>(wear::Mechanism::kGearFatigue);
constexpr int kBearing = static_cast<int>(wear::Mechanism::kBearing);
constexpr int kBrush = static_cast<int>(wear::Mechanism::kBrush);
constexpr int kInsulation = static_cast<int>(wear::Mechanism::kInsulation);

// sets one mechanism's life used before and after the trial in one band
void set(ServoLifeSpan& span, int band, int mechanism, double before, double after) {
  span.before[band][mechanism] = before;
  span.after[band][mechanism] = after;
}

// Two servos walked 1800 s (0.5 h), hand-computed with hours = (1 - D)·0.5 h/ΔD (dyadic
// values, so exact): nominal ends first on servo 1's gear fatigue (0.125·0.5/0.25 = 0.25 h),
// a life already spent gives 0 h, zero and negative rates never end a life.
TEST(ServiceLife, ExtrapolationMatchesHandComputedHours) {
  std::vector<ServoLifeSpan> spans(2);
  set(spans[0], kNominal, kGearWear, 0.25, 0.5);        // 0.5·0.5/0.25 = 1 h
  set(spans[0], kNominal, kBearing, 0.5, 0.75);         // 0.25·0.5/0.25 = 0.5 h
  set(spans[0], kNominal, kInsulation, 0.0, 0.125);     // 0.875·0.5/0.125 = 3.5 h
  set(spans[0], kNominal, kBrush, 0.25, 0.25);          // no rate: never
  set(spans[1], kNominal, kGearFatigue, 0.625, 0.875);  // 0.125·0.5/0.25 = 0.25 h
  set(spans[0], kHigh, kBrush, 0.875, 1.125);           // already past its life: 0 h
  set(spans[0], kHigh, kGearWear, 0.5, 0.75);           // 0.25·0.5/0.25 = 0.5 h
  set(spans[1], kHigh, kInsulation, 0.5, 0.25);         // negative rate: never
  set(spans[0], kLow, kGearWear, 0.125, 0.25);          // 0.75·0.5/0.125 = 3 h

  const ServiceLife life = extrapolate_service_life(spans, 1800.0);
  ASSERT_EQ(life.hours.size(), 2u);
  EXPECT_DOUBLE_EQ(life.hours[0][kNominal][kGearWear], 1.0);
  EXPECT_DOUBLE_EQ(life.hours[0][kNominal][kBearing], 0.5);
  EXPECT_DOUBLE_EQ(life.hours[0][kNominal][kInsulation], 3.5);
  EXPECT_TRUE(std::isinf(life.hours[0][kNominal][kBrush]));
  EXPECT_TRUE(std::isinf(life.hours[0][kNominal][kGearFatigue]));
  EXPECT_DOUBLE_EQ(life.hours[1][kNominal][kGearFatigue], 0.25);
  EXPECT_DOUBLE_EQ(life.hours[0][kHigh][kBrush], 0.0);
  EXPECT_TRUE(std::isinf(life.hours[1][kHigh][kInsulation]));
  EXPECT_DOUBLE_EQ(life.hours[0][kLow][kGearWear], 3.0);

  EXPECT_DOUBLE_EQ(life.first[kNominal].hours, 0.25);
  EXPECT_EQ(life.first[kNominal].servo, 1);
  EXPECT_EQ(life.first[kNominal].mechanism, kGearFatigue);
  EXPECT_DOUBLE_EQ(life.first[kHigh].hours, 0.0);
  EXPECT_EQ(life.first[kHigh].servo, 0);
  EXPECT_EQ(life.first[kHigh].mechanism, kBrush);
  EXPECT_DOUBLE_EQ(life.first[kLow].hours, 3.0);
  EXPECT_EQ(life.first[kLow].servo, 0);
  EXPECT_EQ(life.first[kLow].mechanism, kGearWear);
  // servo 1 uses no life in the low band: none of its mechanisms ever ends
  for (int m = 0; m < wear::kMechanismCount; ++m) {
    EXPECT_TRUE(std::isinf(life.hours[1][kLow][m])) << m;
  }
}

// With no wear at all, no servo ever reaches its end of life, and none is named.
TEST(ServiceLife, NoWearNamesNoFirstEndOfLife) {
  const ServiceLife life = extrapolate_service_life(std::vector<ServoLifeSpan>(3), 10.0);
  for (int b = 0; b < wear::kBandCount; ++b) {
    EXPECT_TRUE(std::isinf(life.first[b].hours)) << b;
    EXPECT_EQ(life.first[b].servo, -1) << b;
    EXPECT_EQ(life.first[b].mechanism, -1) << b;
  }
}

// A negative or non-finite walked time, or no trial at all, is bad input.
TEST(ServiceLife, RejectsBadWalkedTimeAndTrialCount) {
  const std::vector<ServoLifeSpan> spans(1);
  EXPECT_THROW(extrapolate_service_life(spans, -1.0), std::invalid_argument);
  EXPECT_THROW(extrapolate_service_life(spans, std::nan("")), std::invalid_argument);
  const std::filesystem::path dir =
      std::filesystem::path(WEARLAB_DATA_DIR) / "robots" / "aibo_ers7";
  const SimulatedRobotModel robot(dir / "aibo_ers7.urdf", dir / "servos.toml");
  EXPECT_THROW(walk_service_life(robot, gait_preset("thesis-gen002"), 0), std::invalid_argument);
}

// Real-robot anchor (docs/servo-model.md §8): the thesis's gen-2 gait on the shipped ERS-7
// reaches its first end of life after 300-3000 h of continuous walking (the DEAL thesis's
// >100 trials on one robot, Kohl & Stone's, a repair shop's 1-2 years of daily use), with
// the band's most-damage parameters giving fewer hours and its least-damage ones more.
TEST(ServiceLife, ThesisGaitOnShippedRobotLastsHundredsToThousandsOfHours) {
  const std::filesystem::path dir =
      std::filesystem::path(WEARLAB_DATA_DIR) / "robots" / "aibo_ers7";
  const SimulatedRobotModel robot(dir / "aibo_ers7.urdf", dir / "servos.toml");
  const ServiceLifeRun run = walk_service_life(robot, gait_preset("thesis-gen002"), 2);
  EXPECT_EQ(run.trials, 2);
  EXPECT_EQ(trial_end_reason_name(run.last.end_reason), "completed");
  const EndOfLife& nominal = run.life.first[kNominal];
  EXPECT_GE(nominal.hours, 300.0);
  EXPECT_LE(nominal.hours, 3000.0);
  EXPECT_LT(run.life.first[kHigh].hours, nominal.hours);
  EXPECT_GT(run.life.first[kLow].hours, nominal.hours);
  EXPECT_GE(nominal.servo, 0);
  EXPECT_LT(nominal.servo, wear::kServoCount);
  EXPECT_GE(nominal.mechanism, 0);
  EXPECT_LT(nominal.mechanism, wear::kMechanismCount);
  ASSERT_EQ(run.life.hours.size(), static_cast<std::size_t>(wear::kServoCount));
  EXPECT_DOUBLE_EQ(run.life.hours[nominal.servo][kNominal][nominal.mechanism], nominal.hours);
}

// The anchor narrows the servo table's band (docs/servo-model.md §8, "The anchor narrows the
// fatigue band"): with the tooth-strength safety factor at its band's low end (1.0 against the
// nominal 1.25) the same gait wears out its teeth in under 300 h, shorter than real AIBOs lasted.
TEST(ServiceLife, SafetyFactorAtItsBandsLowEndFallsShortOfTheAnchor) {
  const std::filesystem::path dir =
      std::filesystem::path(WEARLAB_DATA_DIR) / "robots" / "aibo_ers7";
  std::ifstream in(dir / "servos.toml");
  std::ostringstream text;
  text << in.rdbuf();
  std::string table = text.str();
  const std::string nominal_line = "\nfatigue_safety_factor = 1.25 ";
  const std::size_t at = table.find(nominal_line);
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(table.find(nominal_line, at + 1), std::string::npos);
  table.replace(at, nominal_line.size(), "\nfatigue_safety_factor = 1.0  ");
  const std::filesystem::path tmp = std::filesystem::path(WEARLAB_TEST_TMP) / "service_life";
  std::filesystem::create_directories(tmp);
  std::ofstream(tmp / "servos_sf_low.toml") << table;

  const SimulatedRobotModel robot(dir / "aibo_ers7.urdf", tmp / "servos_sf_low.toml");
  const ServiceLifeRun run = walk_service_life(robot, gait_preset("thesis-gen002"), 2);
  EXPECT_EQ(trial_end_reason_name(run.last.end_reason), "completed");
  const EndOfLife& nominal = run.life.first[kNominal];
  EXPECT_LT(nominal.hours, 300.0);
  EXPECT_EQ(nominal.mechanism, kGearFatigue);
}

}  // namespace
}  // namespace wearlab::aibo
