#include "wear/servo_ode.h"

#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "faulhaber_example.h"
#include "wear/thermal.h"

namespace wearlab::wear {
namespace {

using testing::faulhaber_1524sr_example;

using State = std::array<double, kStateSize>;

State state_at(double winding_c, double housing_c) {
  State y{};
  y[kWindingK] = winding_c + kZeroCelsiusK;
  y[kHousingK] = housing_c + kZeroCelsiusK;
  y[kGearWearState] = 0.01;
  return y;
}

ServoParams derating_params() {
  ServoParams p = faulhaber_1524sr_example();
  p.derate_start_k = 100.0 + kZeroCelsiusK;
  p.winding_max_k = 120.0 + kZeroCelsiusK;
  return p;
}

// the analytic Jacobian matches central differences of the derivative, clamped or not
TEST(ServoOde, JacobianMatchesFiniteDifferences) {
  const ServoParams p = derating_params();
  struct Case {
    double winding_c, housing_c, torque_nm, speed_rad_s;
  };
  const Case cases[] = {
      {40.0, 35.0, 0.3, 1.5},    // driving, unclamped
      {40.0, 35.0, -0.3, 1.5},   // backdriven
      {110.0, 80.0, 0.5, 1.0},   // in the derating band, clamped
      {110.0, 80.0, -2.0, 1.0},  // braking, clamped
      {60.0, 50.0, 2.0, 0.0},    // stall, voltage-limited
  };
  for (const Case& c : cases) {
    const ServoInputs in{c.torque_nm, c.speed_rad_s, 25.0 + kZeroCelsiusK, false, {}};
    const State y = state_at(c.winding_c, c.housing_c);
    std::array<double, kStateSize * kStateSize> jac{};
    servo_jacobian(p, in, y, jac);
    for (int col = 0; col < kStateSize; ++col) {
      const double h = col <= kHousingK ? 1e-5 : 1e-7;
      State up = y;
      State down = y;
      up[col] += h;
      down[col] -= h;
      State f_up{};
      State f_down{};
      servo_derivative(p, in, up, f_up);
      servo_derivative(p, in, down, f_down);
      for (int row = 0; row < kStateSize; ++row) {
        const double fd = (f_up[row] - f_down[row]) / (2.0 * h);
        const double analytic = jac[col * kStateSize + row];
        EXPECT_NEAR(analytic, fd, 1e-6 * std::abs(fd) + 1e-12)
            << "row " << row << " col " << col << " case " << c.winding_c << "/" << c.torque_nm;
      }
    }
  }
}

// the energy rates balance exactly: P_el = W' + C_w T_w' + C_h T_h' + Q'
TEST(ServoOde, EnergyRatesBalance) {
  const ServoParams p = derating_params();
  const double cw = winding_capacity_j_k(p);
  const double ch = housing_capacity_j_k(p);
  for (double tau : {0.4, -0.4, 3.0}) {
    for (double omega : {2.0, -0.5, 0.0}) {
      for (double t_c : {30.0, 110.0}) {
        const ServoInputs in{tau, omega, 25.0 + kZeroCelsiusK, false, {}};
        const State y = state_at(t_c, t_c - 10.0);
        State f{};
        servo_derivative(p, in, y, f);
        const double stored = cw * f[kWindingK] + ch * f[kHousingK];
        EXPECT_NEAR(f[kElectricalEnergyJ], f[kWorkJ] + stored + f[kHeatLostJ], 1e-12)
            << tau << " " << omega << " " << t_c;
      }
    }
  }
}

// the delivered torque is the command below the limit and the limit above it
TEST(ServoOde, DeliveredTorqueIsCommandClampedToLimit) {
  ServoParams p = derating_params();
  p.current_limit_a = 0.5;
  const ServoInputs small{0.3, 1.0, 298.15, false, {}};
  EXPECT_EQ(delivered_torque(p, small, 320.0).torque_nm, 0.3);
  EXPECT_FALSE(delivered_torque(p, small, 320.0).limited);
  // at 110 °C the derating halves the limit
  const ServoInputs big{5.0, 0.0, 298.15, false, {}};
  const DeliveredTorque d = delivered_torque(p, big, 110.0 + kZeroCelsiusK);
  EXPECT_TRUE(d.limited);
  EXPECT_NEAR(d.torque_nm, 0.5 * 200.0 * 0.6 * 6.0e-3 * 0.5, 1e-12);  // current-limited
  // beyond the limit temperature nothing is delivered, so nothing is worn
  const ServoInputs moving{0.3, 1.0, 298.15, false, {}};
  State y = state_at(125.0, 90.0);
  State f{};
  servo_derivative(p, moving, y, f);
  EXPECT_EQ(delivered_torque(p, moving, y[kWindingK]).torque_nm, 0.0);
  EXPECT_EQ(f[kGearWearState], 0.0);
  EXPECT_EQ(f[kWorkJ], 0.0);
}

// the root functions cross zero at the derate start, the limit and where the clamp engages
TEST(ServoOde, RootsVanishAtSwitchPoints) {
  ServoParams p = derating_params();
  p.current_limit_a = 0.5;
  std::array<double, kRootCount> g{};
  // half the stall limit
  const ServoInputs in{0.5 * 200.0 * 0.6 * 6.0e-3 * 0.5, 0.0, 298.15, false, {}};
  servo_roots(p, in, state_at(100.0, 80.0), g);
  EXPECT_NEAR(g[kRootDerateStart], 0.0, 1e-9);
  servo_roots(p, in, state_at(120.0, 80.0), g);
  EXPECT_NEAR(g[kRootWindingMax], 0.0, 1e-9);
  servo_roots(p, in, state_at(110.0, 80.0), g);
  EXPECT_NEAR(g[kRootTorqueLimit], 0.0, 1e-9);
}

}  // namespace
}  // namespace wearlab::wear
