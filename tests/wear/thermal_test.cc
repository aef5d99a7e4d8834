#include "wear/thermal.h"

#include <cmath>

#include <gtest/gtest.h>

#include "faulhaber_example.h"

namespace wearlab::wear {
namespace {

using testing::faulhaber_1524sr_example;

// C = τ / R_th gives the worked example's capacities 0.56 and 7.59 J/K (§1.4)
TEST(Thermal, CapacitiesFollowDatasheetConvention) {
  const ServoParams p = faulhaber_1524sr_example();
  EXPECT_NEAR(winding_capacity_j_k(p), 0.56, 1e-12);
  EXPECT_NEAR(housing_capacity_j_k(p), 7.59, 0.005);
}

// the network's eigen time constants are the worked example's 5.21 s and 236.6 s, not τ_w, τ_m
TEST(Thermal, TimeConstantsMatchWorkedExample) {
  const auto tau = thermal_time_constants_s(faulhaber_1524sr_example());
  EXPECT_NEAR(tau[0], 5.21, 0.005);
  EXPECT_NEAR(tau[1], 236.6, 0.05);
}

// α R_th R I² = 1 at the worked example's runaway current 1.13 A
TEST(Thermal, RunawayCurrentMatchesWorkedExample) {
  const ServoParams p = faulhaber_1524sr_example();
  EXPECT_NEAR(runaway_current_a(p), 1.13, 0.005);
  EXPECT_FALSE(steady_winding_k(p, 1.2, 298.15).has_value());
  EXPECT_TRUE(steady_winding_k(p, 1.0, 298.15).has_value());
}

// the steady winding temperatures of the worked example's hold table: 41.5, 65.4, 180.8 °C
TEST(Thermal, SteadyStateMatchesWorkedExampleHoldTable) {
  const ServoParams p = faulhaber_1524sr_example();
  const double current_a[] = {0.2 / 0.72, 0.3 / 0.72, 0.5 / 0.72};  // τ_j / (N η k_M)
  const double expected_c[] = {41.5, 65.4, 180.8};
  for (int i = 0; i < 3; ++i) {
    const auto t_k = steady_winding_k(p, current_a[i], 25.0 + kZeroCelsiusK);
    ASSERT_TRUE(t_k.has_value());
    EXPECT_NEAR(*t_k - kZeroCelsiusK, expected_c[i], 0.05) << i;
  }
  // and the maximum continuous current for 125 °C is the worked example's 0.598 A
  EXPECT_NEAR(*steady_winding_k(p, 0.598, 25.0 + kZeroCelsiusK) - kZeroCelsiusK, 125.0, 0.2);
}

// at the steady state both rates vanish (the closed form solves the network's equations)
TEST(Thermal, RatesVanishAtSteadyState) {
  const ServoParams p = faulhaber_1524sr_example();
  const double ambient_k = 25.0 + kZeroCelsiusK;
  const double current_a = 0.5;
  const double housing_heat_w = 0.2;
  const double t_w = *steady_winding_k(p, current_a, ambient_k, housing_heat_w);
  const double copper_w =
      current_a * current_a * 5.1 * (1.0 + 0.00393 * (t_w - p.resistance_ref_k));
  const double t_h = t_w - 10.0 * copper_w;
  const ThermalRates r = thermal_rates(p, t_w, t_h, ambient_k, copper_w, housing_heat_w);
  EXPECT_NEAR(r.winding_k_s, 0.0, 1e-12);
  EXPECT_NEAR(r.housing_k_s, 0.0, 1e-12);
}

}  // namespace
}  // namespace wearlab::wear
