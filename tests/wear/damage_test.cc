#include "wear/damage.h"

#include <cmath>

#include <gtest/gtest.h>

#include "faulhaber_example.h"

namespace wearlab::wear {
namespace {

using testing::faulhaber_1524sr_example;

// Arrhenius with the derived E_a: 10 K above the reference doubles the ageing rate exactly
TEST(Damage, ArrheniusDoublesAgeingRatePerTenKelvinAtReference) {
  const ServoParams p = faulhaber_1524sr_example();
  const double t_ref = p.insulation_ref_k;
  EXPECT_NEAR(insulation_ageing_rate_per_s(p, t_ref) * p.insulation_life_s, 1.0, 1e-12);
  EXPECT_NEAR(
      insulation_ageing_rate_per_s(p, t_ref + 10.0) / insulation_ageing_rate_per_s(p, t_ref), 2.0,
      1e-12);
  // below the reference the factor per 10 K is larger (Arrhenius, not a fixed rule of thumb)
  const double t_cool = 60.0 + kZeroCelsiusK;
  const double factor =
      insulation_ageing_rate_per_s(p, t_cool + 10.0) / insulation_ageing_rate_per_s(p, t_cool);
  EXPECT_GT(factor, 2.0);
  EXPECT_LT(factor, 3.0);
}

// the activation energy for doubling at 155 °C is the reference's ≈1.1 eV (§3.5)
TEST(Damage, ActivationEnergyMatchesReference) {
  ServoParams p = faulhaber_1524sr_example();
  p.insulation_ref_k = 155.0 + kZeroCelsiusK;
  EXPECT_NEAR(insulation_activation_energy_ev(p), 1.1, 0.05);
}

// Archard: the wear rate is linear in the load and in the sliding speed
TEST(Damage, ArchardWearIsLinearInLoadAndDistance) {
  const ServoParams p = faulhaber_1524sr_example();
  const double base = gear_wear_rate_per_s(p, 0.2, 1.0);
  EXPECT_GT(base, 0.0);
  EXPECT_NEAR(gear_wear_rate_per_s(p, 0.4, 1.0), 2.0 * base, 1e-15 * base + 1e-30);
  EXPECT_NEAR(gear_wear_rate_per_s(p, 0.2, 3.0), 3.0 * base, 1e-15 * base + 1e-30);
  EXPECT_NEAR(gear_wear_rate_per_s(p, -0.2, -1.0), base, 1e-30);
  // at rated torque and speed the life is spent in gear_wear_life_s
  EXPECT_NEAR(gear_wear_rate_per_s(p, p.rated_torque_nm, p.rated_speed_rad_s) * p.gear_wear_life_s,
              1.0, 1e-12);
}

// no load or no motion: no Archard wear; at rest no wear of any rate mechanism
TEST(Damage, ZeroLoadAndZeroSpeedGiveZeroWear) {
  const ServoParams p = faulhaber_1524sr_example();
  EXPECT_EQ(gear_wear_rate_per_s(p, 0.0, 2.0), 0.0);
  EXPECT_EQ(gear_wear_rate_per_s(p, 0.3, 0.0), 0.0);
  EXPECT_EQ(bearing_damage_rate_per_s(p, 0.0, 2.0), 0.0);
  EXPECT_EQ(bearing_damage_rate_per_s(p, 0.3, 0.0), 0.0);
  EXPECT_EQ(brush_wear_rate_per_s(p, 0.0, 0.5), 0.0);
}

// L10: bearing damage goes with the cube of the load and linearly with revolutions
TEST(Damage, BearingDamageFollowsCubicLifeLaw) {
  const ServoParams p = faulhaber_1524sr_example();
  const double base = bearing_damage_rate_per_s(p, 0.2, 1.0);
  EXPECT_NEAR(bearing_damage_rate_per_s(p, 0.4, 1.0), 8.0 * base, 1e-12 * base);
  EXPECT_NEAR(bearing_damage_rate_per_s(p, 0.2, 2.0), 2.0 * base, 1e-12 * base);
  EXPECT_NEAR(
      bearing_damage_rate_per_s(p, p.rated_torque_nm, p.rated_speed_rad_s) * p.bearing_life_s, 1.0,
      1e-12);
}

// brush wear weighs revolutions by current: at rated speed and current the life is the rated one
TEST(Damage, BrushWearAtRatedPointSpendsRatedLife) {
  const ServoParams p = faulhaber_1524sr_example();
  const double rated_a = 0.4 / (200.0 * 0.6 * 6.0e-3) + 0.013;
  EXPECT_NEAR(brush_wear_rate_per_s(p, p.rated_speed_rad_s, rated_a) * p.brush_life_s, 1.0, 1e-12);
  // with no current only the mechanical half remains
  EXPECT_NEAR(brush_wear_rate_per_s(p, p.rated_speed_rad_s, 0.0) * p.brush_life_s, 0.5, 1e-12);
}

// a band re-expresses the rate mechanisms by their lives and takes the fatigue band's own sum
TEST(Damage, BandsScaleRateMechanismsByTheirLives) {
  const ServoParams p = faulhaber_1524sr_example();
  Damage d;
  d.gear_wear = 0.1;
  d.gear_fatigue = 0.2;
  d.gear_fatigue_low = 0.05;
  d.gear_fatigue_high = 0.6;
  d.bearing = 0.1;
  d.brush = 0.1;
  d.insulation = 0.1;
  const Damage low = banded_damage(p, d, Band::kLow);
  const Damage high = banded_damage(p, d, Band::kHigh);
  // lives 500/1000/2000 h (gear), 1000/2000/4000 (bearing), 1000/2000/5000 (brush)
  EXPECT_DOUBLE_EQ(low.gear_wear, 0.05);
  EXPECT_DOUBLE_EQ(high.gear_wear, 0.2);
  EXPECT_DOUBLE_EQ(low.bearing, 0.05);
  EXPECT_DOUBLE_EQ(low.brush, 0.04);
  EXPECT_DOUBLE_EQ(high.brush, 0.2);
  EXPECT_DOUBLE_EQ(high.insulation, 0.2);
  EXPECT_DOUBLE_EQ(low.gear_fatigue, 0.05);
  EXPECT_DOUBLE_EQ(high.gear_fatigue, 0.6);
  EXPECT_DOUBLE_EQ(high.life_used(), 0.6);
  EXPECT_DOUBLE_EQ(banded_damage(p, d, Band::kNominal).life_used(), 0.2);
}

// backlash and friction grow linearly from new to worn with the gear wear life used
TEST(Damage, BacklashAndFrictionGrowWithGearWear) {
  const ServoParams p = faulhaber_1524sr_example();
  EXPECT_DOUBLE_EQ(backlash_rad(p, 0.0), 0.005);
  EXPECT_DOUBLE_EQ(backlash_rad(p, 0.5), 0.010);
  EXPECT_DOUBLE_EQ(backlash_rad(p, 1.0), 0.015);
  EXPECT_DOUBLE_EQ(friction_nm(p, 0.5), 0.03);
}

// a servo's life used is its largest mechanism
TEST(Damage, LifeUsedIsLargestMechanism) {
  Damage d;
  d.gear_wear = 0.1;
  d.gear_fatigue = 0.3;
  d.bearing = 0.2;
  d.brush = 0.05;
  d.insulation = 0.01;
  EXPECT_EQ(d.life_used(), 0.3);
  EXPECT_EQ(d.of(Mechanism::kBearing), 0.2);
}

}  // namespace
}  // namespace wearlab::wear
