#include "wear/gear_fatigue.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wearlab::wear {
namespace {

constexpr double kPi = std::numbers::pi;

ToothFatigueCurve steel_curve() {
  ToothFatigueCurve c;
  c.material = GearMaterial::kSteelCaseCarburized;
  c.design_torque_nm = 0.5;
  c.design_cycles = 3e6;
  c.safety_factor = 1.0;
  c.strength_factor = 1.0;
  c.mean_sensitivity = 0.4;
  return c;
}

// VDI 2736 POM at 23 °C: the reference's tabulated strengths (gear-fatigue-and-rainflow.md §2.4)
TEST(GearFatigue, PomCurveMatchesTabulatedStrengths) {
  EXPECT_NEAR(root_strength(GearMaterial::kPom, 23.0, 1e4), 88.1, 0.05);
  EXPECT_NEAR(root_strength(GearMaterial::kPom, 23.0, 1e6), 49.9, 0.05);
  EXPECT_NEAR(root_strength(GearMaterial::kPom, 60.0, 1e8), 27.0, 0.05);
  EXPECT_NEAR(root_strength(GearMaterial::kPa66, 23.0, 1e4), 131.0, 0.5);
  EXPECT_NEAR(root_strength(GearMaterial::kPa66, 60.0, 1e7), 23.9, 0.05);
}

// cycles_to_failure inverts the curve; at or below the asymptote the life is infinite
TEST(GearFatigue, CyclesToFailureInvertsStrength) {
  for (GearMaterial m : {GearMaterial::kPom, GearMaterial::kPa66,
                         GearMaterial::kSteelCaseCarburized, GearMaterial::kSteelThroughHardened}) {
    for (double n : {2e4, 1e5, 1e6}) {
      EXPECT_NEAR(cycles_to_failure(m, 40.0, root_strength(m, 40.0, n)), n, 1e-9 * n);
    }
  }
  EXPECT_TRUE(std::isinf(cycles_to_failure(GearMaterial::kPom, 23.0, 24.0)));
  EXPECT_TRUE(std::isinf(cycles_to_failure(GearMaterial::kSteelCaseCarburized, 23.0, 1.0)));
}

// ISO 6336 Eh: 1.5 × the endurance torque lives 8.7e4 cycles (the reference's overload table)
TEST(GearFatigue, CarburizedOverloadLifeMatchesReference) {
  const ToothFatigueCurve c = steel_curve();
  EXPECT_NEAR(c.cycles_at(0.75, 23.0), 8.7e4, 0.05e4);  // the reference gives two figures
  EXPECT_NEAR(c.cycles_at(0.6, 23.0), 6.1e5, 0.05e5);
}

// Haigh line: pulsating stays, fully reversed costs amplitude / 0.7 (ISO Y_d, AGMA) at M = 0.4
TEST(GearFatigue, ReversedCycleCostsAsPulsatingOverPointSeven) {
  EXPECT_DOUBLE_EQ(pulsating_torque_nm(0.0, 1.0, 0.4), 1.0);
  EXPECT_DOUBLE_EQ(pulsating_torque_nm(-1.0, 1.0, 0.4), 1.0 / 0.7);
  EXPECT_DOUBLE_EQ(pulsating_torque_nm(0.0, -1.0, 0.4), 1.0);
}

// Miner on a block load: n1 cycles at τ1 and n2 at τ2 cost n1/N1 + n2/N2, in any order
TEST(GearFatigue, BlockLoadSumsByMiner) {
  const ToothFatigueCurve c = steel_curve();
  RainflowCounter counter;
  double damage = 0.0;
  const auto add = [&](const RainflowCycle& cycle) { damage += c.damage(cycle, 23.0); };
  counter.push(0.0, add);
  for (int i = 0; i < 100; ++i) {
    counter.push(0.8, add);
    counter.push(0.0, add);
  }
  for (int i = 0; i < 20; ++i) {
    counter.push(1.0, add);
    counter.push(0.0, add);
  }
  counter.for_each_residue_cycle(add);
  const double n1 = 3e6 * std::pow(0.5 / 0.8, 8.738);
  const double n2 = 3e6 * std::pow(0.5 / 1.0, 8.738);
  // the first rise and last fall form one cycle of the larger range: 100 + 20 cycles in all
  EXPECT_NEAR(damage, 100.0 / n1 + 20.0 / n2, 1e-9 * damage);
}

// a pulsating sine 0..τ for n periods costs n / N(τ)
TEST(GearFatigue, PulsatingSineCostsCyclesOverLife) {
  const ToothFatigueCurve c = steel_curve();
  RainflowCounter counter;
  double damage = 0.0;
  const auto add = [&](const RainflowCycle& cycle) { damage += c.damage(cycle, 23.0); };
  for (int i = 0; i <= 50 * 400; ++i) {
    counter.push(0.45 * (1.0 - std::cos(2.0 * kPi * i / 400.0)), add);
  }
  counter.for_each_residue_cycle(add);
  EXPECT_NEAR(damage, 50.0 / c.cycles_at(0.9, 23.0), 1e-6 * damage);
}

// a walking-like torque trace counted at 1 kHz and at 250 Hz costs the same within 5 %
TEST(GearFatigue, DamageIsRateInvariantForWalkingTrace) {
  ToothFatigueCurve c;
  c.material = GearMaterial::kPom;
  c.design_torque_nm = 0.57;
  c.design_cycles = 1e8;
  c.design_root_c = 60.0;
  c.safety_factor = 2.0;
  c.strength_factor = 1.2;
  // 2.6 Hz stride with harmonics, stance peaks and a slow drift
  const auto torque = [](double t) {
    const double w = 2.0 * kPi * 2.6 * t;
    return 1.2 * std::sin(w) + 0.6 * std::sin(2.0 * w + 0.4) + 0.35 * std::sin(3.0 * w + 1.1) +
           0.2 * std::sin(5.0 * w + 0.3) + 0.9 * std::pow(std::max(0.0, std::sin(w)), 4.0) +
           0.1 * std::sin(2.0 * kPi * 0.1 * t);
  };
  const auto damage_at = [&](double rate_hz) {
    RainflowCounter counter;
    double d = 0.0;
    const auto add = [&](const RainflowCycle& cycle) { d += c.damage(cycle, 30.0); };
    for (long i = 0; i < static_cast<long>(60.0 * rate_hz); ++i)
      counter.push(torque(i / rate_hz), add);
    counter.for_each_residue_cycle(add);
    return d;
  };
  const double fast = damage_at(1000.0);
  const double slow = damage_at(250.0);
  EXPECT_GT(fast, 0.0);
  EXPECT_NEAR(slow, fast, 0.05 * fast);
}

// material names round-trip; a wrong name is bad input naming the key
TEST(GearFatigue, MaterialNamesRoundTrip) {
  for (GearMaterial m : {GearMaterial::kPom, GearMaterial::kPa66,
                         GearMaterial::kSteelCaseCarburized, GearMaterial::kSteelThroughHardened}) {
    EXPECT_EQ(parse_gear_material(gear_material_name(m), "k"), m);
  }
  EXPECT_THROW(parse_gear_material("brass", "servos.toml: common.fatigue_material"),
               std::invalid_argument);
}

}  // namespace
}  // namespace wearlab::wear
