#include "wear/servo_bank.h"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "faulhaber_example.h"
#include "wear/motor.h"
#include "wear/thermal.h"

namespace wearlab::wear {
namespace {

using testing::faulhaber_1524sr_example;
using testing::uniform_table;
using Inputs = PerServo<double>;

constexpr double kAmbientK = 25.0 + kZeroCelsiusK;
constexpr double kPi = std::numbers::pi;
const std::string kShippedPath = std::string(WEARLAB_DATA_DIR) + "/robots/aibo_ers7/servos.toml";

// exact solution of u' = M u + c, u(0) = u0, for a 2×2 M with real distinct eigenvalues
// (Sylvester's formula for the matrix exponential)
struct Linear2 {
  double m11, m12, m21, m22, c1, c2;

  std::array<double, 2> at(double t_s, std::array<double, 2> u0) const {
    const double det = m11 * m22 - m12 * m21;
    const std::array<double, 2> ss = {-(m22 * c1 - m12 * c2) / det, -(-m21 * c1 + m11 * c2) / det};
    const double tr = m11 + m22;
    const double disc = std::sqrt(tr * tr - 4.0 * det);
    const double l1 = 0.5 * (tr + disc);
    const double l2 = 0.5 * (tr - disc);
    const double e1 = std::exp(l1 * t_s);
    const double e2 = std::exp(l2 * t_s);
    const double a = (l1 * e2 - l2 * e1) / (l1 - l2);
    const double b = (e1 - e2) / (l1 - l2);
    const double d1 = u0[0] - ss[0];
    const double d2 = u0[1] - ss[1];
    return {ss[0] + a * d1 + b * (m11 * d1 + m12 * d2), ss[1] + a * d2 + b * (m21 * d1 + m22 * d2)};
  }
};

// the two-node network from ambient with winding heat I² R(T) at a constant current
Linear2 heated_network(const ServoParams& p, double current_a, double ambient_k) {
  const double cw = p.tau_winding_s / p.rth_winding_housing_k_w;
  const double ch = p.tau_housing_s / p.rth_housing_ambient_k_w;
  const double r1 = p.rth_winding_housing_k_w;
  const double r2 = p.rth_housing_ambient_k_w;
  const double i2r = current_a * current_a * p.resistance_ohm;
  const double alpha = p.copper_tempco_per_k;
  return {-1.0 / (r1 * cw) + alpha * i2r / cw,
          1.0 / (r1 * cw),
          1.0 / (r1 * ch),
          -(1.0 / r1 + 1.0 / r2) / ch,
          i2r * (1.0 + alpha * (ambient_k - p.resistance_ref_k)) / cw,
          0.0};
}

// the time in [lo, hi] at which f crosses zero upwards (bisection)
template <typename F>
double crossing_time(F f, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// the same torque and speed on every servo
void advance_all(ServoBank& bank, double dt_s, double torque_nm, double speed_rad_s) {
  Inputs torque;
  Inputs speed;
  torque.fill(torque_nm);
  speed.fill(speed_rad_s);
  bank.advance(dt_s, torque, speed);
}

// gait-like inputs: each servo a 2 Hz swing with its own phase and size
void gait_inputs(double t_s, Inputs& torque, Inputs& speed) {
  for (int i = 0; i < kServoCount; ++i) {
    const double phase = 2.0 * kPi * 2.0 * t_s + 0.5 * i;
    torque[i] = (0.25 + 0.03 * i) * std::sin(phase) + 0.1 * (i % 3);
    speed[i] = (2.0 + 0.1 * i) * std::cos(phase);
  }
}

// constant copper loss (α = 0): both nodes follow the exact two-node solution to 1e-6 relative
TEST(ServoBank, TwoNodeClosedFormWithConstantResistance) {
  ServoParams p = faulhaber_1524sr_example();
  p.copper_tempco_per_k = 0.0;
  ServoBank bank(uniform_table(p, kAmbientK));
  const double torque_nm = 0.4;
  const Linear2 exact = heated_network(p, torque_nm / (200.0 * 0.6 * 6.0e-3), kAmbientK);
  double t = 0.0;
  for (double checkpoint : {0.5, 2.0, 5.0, 20.0, 100.0, 300.0, 1000.0, 3000.0}) {
    advance_all(bank, checkpoint - t, torque_nm, 0.0);
    t = checkpoint;
    const auto u = exact.at(t, {0.0, 0.0});
    EXPECT_NEAR(bank.servo(0).winding_k, kAmbientK + u[0], 1e-6 * (kAmbientK + u[0])) << t;
    EXPECT_NEAR(bank.servo(0).housing_k, kAmbientK + u[1], 1e-6 * (kAmbientK + u[1])) << t;
  }
  // and over 8 ms control intervals too
  ServoBank stepped(uniform_table(p, kAmbientK));
  for (int k = 0; k < 2500; ++k) advance_all(stepped, 0.008, torque_nm, 0.0);
  const auto u = exact.at(20.0, {0.0, 0.0});
  EXPECT_NEAR(stepped.servo(5).winding_k, kAmbientK + u[0], 1e-6 * (kAmbientK + u[0]));
  EXPECT_NEAR(stepped.servo(5).housing_k, kAmbientK + u[1], 1e-6 * (kAmbientK + u[1]));
}

// with R(T) the hold settles at the closed-form steady state (0.3 N·m: 65.4 °C, §1.4)
TEST(ServoBank, SteadyStateWithHotResistanceMatchesClosedForm) {
  const ServoParams p = faulhaber_1524sr_example();
  ServoBank bank(uniform_table(p, kAmbientK));
  advance_all(bank, 6000.0, 0.3, 0.0);
  // T_w = [T_a + R_th R I² (1 − α T_ref)] / [1 − α R_th R I²], written out
  const double i = 0.3 / 0.72;
  const double rri = 39.0 * 5.1 * i * i;
  const double expected_k =
      (kAmbientK + rri * (1.0 - 0.00393 * p.resistance_ref_k)) / (1.0 - 0.00393 * rri);
  EXPECT_NEAR(bank.servo(0).winding_k, expected_k, 1e-6 * expected_k);
  EXPECT_NEAR(expected_k - kZeroCelsiusK, 65.4, 0.05);
  EXPECT_EQ(bank.servo(0).counters.runaway_intervals, 0);
}

// a hold above the runaway current is reported, and the protection keeps the winding bounded
TEST(ServoBank, RunawayIsReportedAndWindingStaysBounded) {
  ServoParams p = faulhaber_1524sr_example();
  p.derate_start_k = 112.5 + kZeroCelsiusK;
  p.winding_max_k = 125.0 + kZeroCelsiusK;
  ServoBank bank(uniform_table(p, kAmbientK));
  const double torque_nm = 0.9;  // 1.25 A
  ASSERT_GT(torque_nm / 0.72, runaway_current_a(p));
  for (int k = 0; k < 2000; ++k) advance_all(bank, 0.5, torque_nm, 0.0);
  const ServoState& s = bank.servo(0);
  EXPECT_EQ(s.counters.runaway_intervals, 2000);
  EXPECT_TRUE(bank.reading(0).runaway);
  EXPECT_EQ(s.counters.solver_failures, 0);
  EXPECT_TRUE(std::isfinite(s.winding_k));
  EXPECT_LE(s.peak_winding_k, p.winding_max_k + 1e-3);
  EXPECT_GT(s.winding_k, p.derate_start_k);
  EXPECT_GE(s.counters.derating_events, 1);
  EXPECT_LT(bank.reading(0).torque_nm, torque_nm);
}

// the worked example's 0.5 N·m hold reaches 125 °C after ≈302 s (§1.4)
TEST(ServoBank, FaulhaberHoldReachesLimitAtWorkedExampleTime) {
  ServoParams p = faulhaber_1524sr_example();
  p.derate_start_k = 125.0 + kZeroCelsiusK;
  p.winding_max_k = 130.0 + kZeroCelsiusK;
  ServoBank bank(uniform_table(p, kAmbientK));
  for (int k = 0; k < 400; ++k) advance_all(bank, 1.0, 0.5, 0.0);
  ASSERT_TRUE(bank.servo(0).first_derating_s.has_value());
  EXPECT_NEAR(*bank.servo(0).first_derating_s, 302.0, 1.0);
}

// the derate-start root lies where the exact R(T) solution crosses, within solver tolerance
TEST(ServoBank, DerateRootLocatedAtExactCrossing) {
  ServoParams p = faulhaber_1524sr_example();
  p.derate_start_k = 125.0 + kZeroCelsiusK;
  p.winding_max_k = 130.0 + kZeroCelsiusK;
  ServoBank bank(uniform_table(p, kAmbientK));
  for (int k = 0; k < 40000; ++k) advance_all(bank, 0.008, 0.5, 0.0);
  const Linear2 exact = heated_network(p, 0.5 / 0.72, kAmbientK);
  const double limit_u = p.derate_start_k - kAmbientK;
  const double t_exact = crossing_time(
      [&](double t) {
        return exact.at(t, {0.0, 0.0})[0] - limit_u;
      },
      0.0, 320.0);
  ASSERT_TRUE(bank.servo(3).first_derating_s.has_value());
  const double t_root = *bank.servo(3).first_derating_s;
  // the exact temperature at the located time is the threshold to within the solver's
  // temperature tolerance, atol + rtol·T
  const ServoBankOptions options;
  const double tolerance_k =
      options.temperature_tolerance_k + options.relative_tolerance * p.derate_start_k;
  EXPECT_NEAR(exact.at(t_root, {0.0, 0.0})[0], limit_u, tolerance_k) << t_root << " vs " << t_exact;
  EXPECT_EQ(bank.servo(3).counters.derating_events, 1);
}

// the over-temperature root of a passively heated servo, and the derated torque in the band
TEST(ServoBank, OverTemperatureRootAndDeratedTorque) {
  ServoParams p = faulhaber_1524sr_example();
  p.derate_start_k = 100.0 + kZeroCelsiusK;
  p.winding_max_k = 120.0 + kZeroCelsiusK;
  p.current_limit_a = 0.5;
  ServoBank bank(uniform_table(p, kAmbientK));
  const double hot_k = 140.0 + kZeroCelsiusK;
  bank.rest(1000.0, hot_k);
  // passive network: u = T − T_hot from u0 = T_a − T_hot, no heat input
  const Linear2 passive = heated_network(p, 0.0, hot_k);
  const double u0 = kAmbientK - hot_k;
  auto winding_k = [&](double t) { return hot_k + passive.at(t, {u0, u0})[0]; };
  const double t_exact =
      crossing_time([&](double t) { return winding_k(t) - p.winding_max_k; }, 0.0, 1000.0);
  const ServoState& s = bank.servo(0);
  ASSERT_TRUE(s.first_over_temperature_s.has_value());
  // one 1000 s integration: its global error is allowed ten local temperature tolerances
  const ServoBankOptions options;
  const double tolerance_k =
      10.0 * (options.temperature_tolerance_k + options.relative_tolerance * p.winding_max_k);
  EXPECT_NEAR(winding_k(*s.first_over_temperature_s), p.winding_max_k, tolerance_k)
      << *s.first_over_temperature_s << " vs " << t_exact;
  EXPECT_EQ(s.counters.over_temperature_events, 1);
  EXPECT_EQ(s.counters.derating_events, 1);
  EXPECT_EQ(bank.available_torque_nm(0, 0.0), 0.0);

  // restore the winding into the band: the torque falls linearly from start to limit
  const double full_nm = 200.0 * 0.6 * 6.0e-3 * 0.5;  // current-limited stall
  for (double t_c : {90.0, 105.0, 110.0, 115.0}) {
    ServoBankState state = bank.snapshot();
    for (ServoState& servo : state.servos) servo.winding_k = t_c + kZeroCelsiusK;
    bank.restore(state);
    const double expected = full_nm * std::min(1.0, (120.0 - t_c) / 20.0);
    EXPECT_NEAR(bank.available_torque_nm(0, 0.0), expected, 1e-12) << t_c;
  }
}

// a command above the derated limit is cut, and the winding settles below its limit
TEST(ServoBank, DeratingHoldsWindingBelowLimit) {
  ServoParams p = faulhaber_1524sr_example();
  p.derate_start_k = 100.0 + kZeroCelsiusK;
  p.winding_max_k = 120.0 + kZeroCelsiusK;
  ServoBank bank(uniform_table(p, kAmbientK));
  for (int k = 0; k < 300; ++k) advance_all(bank, 10.0, 0.9, 0.0);
  const ServoState& s = bank.servo(0);
  const ServoReading r = bank.reading(0);
  EXPECT_GT(s.winding_k, p.derate_start_k);
  EXPECT_LT(s.peak_winding_k, p.winding_max_k);
  EXPECT_GT(r.derating, 0.0);
  EXPECT_LT(r.derating, 1.0);
  EXPECT_LT(r.torque_nm, 0.9);
  EXPECT_NEAR(r.torque_nm, r.available_torque_nm, 1e-9);
  EXPECT_EQ(s.counters.solver_failures, 0);
}

// over a walk and a rest, electrical energy = work + heat stored + heat lost, work = Σ τ ω dt
TEST(ServoBank, EnergyBalanceOverTrial) {
  const ServoTable table = load_servo_table(kShippedPath);
  ServoBank bank(table);
  Inputs torque;
  Inputs speed;
  Inputs work_j{};
  const double dt = 0.008;
  for (int k = 0; k < 2500; ++k) {
    gait_inputs((k + 0.5) * dt, torque, speed);
    for (int i = 0; i < kServoCount; ++i) work_j[i] += torque[i] * speed[i] * dt;
    bank.advance(dt, torque, speed);
  }
  bank.rest(30.0);
  for (int i = 0; i < kServoCount; ++i) {
    const ServoState& s = bank.servo(i);
    const ServoParams& p = table.params(i);
    const double stored_j = winding_capacity_j_k(p) * (s.winding_k - table.ambient_k()) +
                            housing_capacity_j_k(p) * (s.housing_k - table.ambient_k());
    const double out_j = s.work_j + stored_j + s.heat_lost_j;
    EXPECT_GT(s.electrical_energy_j, 0.0);
    EXPECT_NEAR(s.electrical_energy_j, out_j, 1e-6 * s.electrical_energy_j) << kServoNames[i];
    EXPECT_NEAR(s.work_j, work_j[i], 1e-6 * std::abs(work_j[i]) + 1e-6) << kServoNames[i];
    EXPECT_EQ(s.counters.solver_failures, 0);
  }
}

// every damage state only grows, through walking, stumbles (torque peaks) and rests
TEST(ServoBank, DamageNeverDecreases) {
  ServoBank bank(load_servo_table(kShippedPath));
  Inputs torque;
  Inputs speed;
  Inputs peak;
  PerServo<Damage> last{};
  for (int k = 0; k < 1500; ++k) {
    gait_inputs(k * 0.008, torque, speed);
    for (int i = 0; i < kServoCount; ++i) peak[i] = (k % 97 == 0) ? 4.0 : std::abs(torque[i]);
    bank.advance(0.008, torque, speed, peak);
    if (k % 500 == 499) bank.rest(5.0);
    for (int i = 0; i < kServoCount; ++i) {
      const Damage& d = bank.servo(i).damage;
      for (int m = 0; m < kMechanismCount; ++m) {
        const auto mech = static_cast<Mechanism>(m);
        ASSERT_GE(d.of(mech), last[i].of(mech)) << kServoNames[i] << " " << kMechanismNames[m];
      }
      last[i] = d;
    }
  }
  EXPECT_GT(bank.servo(0).damage.gear_wear, 0.0);
  EXPECT_GT(bank.servo(0).damage.gear_fatigue, 0.0);
  EXPECT_GT(bank.servo(0).damage.bearing, 0.0);
  EXPECT_GT(bank.servo(0).damage.brush, 0.0);
  EXPECT_GT(bank.life_used_sum(), bank.life_used_max());
}

// at rest (zero load, zero speed) nothing wears; only the insulation ages, at the ambient rate
TEST(ServoBank, RestWearsNothingButInsulation) {
  const ServoTable table = load_servo_table(kShippedPath);
  ServoBank bank(table);
  bank.rest(3600.0);
  for (int i = 0; i < kServoCount; ++i) {
    const Damage& d = bank.servo(i).damage;
    EXPECT_EQ(d.gear_wear, 0.0);
    EXPECT_EQ(d.gear_fatigue, 0.0);
    EXPECT_EQ(d.bearing, 0.0);
    EXPECT_EQ(d.brush, 0.0);
    const double expected =
        3600.0 * insulation_ageing_rate_per_s(table.params(i), table.ambient_k());
    EXPECT_NEAR(d.insulation, expected, 1e-9 * expected);
  }
}

// a fall's torque peak costs about one rainflow cycle to the peak; walking on POM below its
// endurance strength none
TEST(ServoBank, TorquePeakOfFallCostsOneFatigueCycle) {
  const ServoTable table = load_servo_table(kShippedPath);
  ServoBank bank(table);
  Inputs torque;
  Inputs speed;
  for (int k = 0; k < 500; ++k) {
    gait_inputs(k * 0.008, torque, speed);
    bank.advance(0.008, torque, speed);
  }
  EXPECT_EQ(bank.servo(2).damage.gear_fatigue, 0.0);
  Inputs peak;
  for (int i = 0; i < kServoCount; ++i) peak[i] = std::abs(torque[i]);
  peak[2] = 4.0;
  bank.advance(0.008, torque, speed, peak);
  const ToothFatigueCurve curve = tooth_fatigue_curve(table.params(2), Band::kNominal);
  const double root_c = bank.servo(2).housing_k - 273.15;
  const double start = torque[2] >= 0.0 ? 4.0 : -4.0;
  const double expected = curve.damage(RainflowCycle{0.0, start, 1.0}, root_c);
  EXPECT_GT(expected, 0.0);
  EXPECT_NEAR(bank.servo(2).damage.gear_fatigue, expected, 0.25 * expected);
  EXPECT_EQ(bank.servo(1).damage.gear_fatigue, 0.0);
}

// a bank restored from a snapshot continues exactly as the original does
TEST(ServoBank, SnapshotContinuesIdentically) {
  const ServoTable table = load_servo_table(kShippedPath);
  ServoBank original(table);
  Inputs torque;
  Inputs speed;
  for (int k = 0; k < 300; ++k) {
    gait_inputs(k * 0.008, torque, speed);
    original.advance(0.008, torque, speed);
  }
  ServoBank copy(table, original.snapshot());
  for (int k = 300; k < 600; ++k) {
    gait_inputs(k * 0.008, torque, speed);
    original.advance(0.008, torque, speed);
    copy.advance(0.008, torque, speed);
  }
  EXPECT_EQ(copy.time_s(), original.time_s());
  for (int i = 0; i < kServoCount; ++i) {
    const ServoState& a = original.servo(i);
    const ServoState& b = copy.servo(i);
    EXPECT_NEAR(a.winding_k, b.winding_k, 1e-12 * a.winding_k);
    EXPECT_NEAR(a.electrical_energy_j, b.electrical_energy_j, 1e-12 * a.electrical_energy_j);
    EXPECT_NEAR(a.damage.gear_wear, b.damage.gear_wear, 1e-12 * a.damage.gear_wear);
    EXPECT_EQ(a.damage.gear_fatigue, b.damage.gear_fatigue);
    EXPECT_EQ(a.rainflow.stack(), b.rainflow.stack());
  }
}

// banks on separate threads give the same numbers as one bank run alone
TEST(ServoBank, BanksOnSeparateThreadsAgree) {
  const ServoTable table = load_servo_table(kShippedPath);
  auto run = [&table](ServoBank& bank) {
    Inputs torque;
    Inputs speed;
    for (int k = 0; k < 1000; ++k) {
      gait_inputs(k * 0.008, torque, speed);
      bank.advance(0.008, torque, speed);
    }
  };
  ServoBank alone(table);
  run(alone);
  ServoBank a(table);
  ServoBank b(table);
  std::thread ta([&] { run(a); });
  std::thread tb([&] { run(b); });
  ta.join();
  tb.join();
  for (int i = 0; i < kServoCount; ++i) {
    EXPECT_EQ(a.servo(i).winding_k, alone.servo(i).winding_k);
    EXPECT_EQ(b.servo(i).winding_k, alone.servo(i).winding_k);
    EXPECT_EQ(b.servo(i).damage.brush, alone.servo(i).damage.brush);
  }
}

// a moved bank keeps its state and keeps integrating
TEST(ServoBank, MovedBankKeepsWorking) {
  ServoBank bank(load_servo_table(kShippedPath));
  advance_all(bank, 1.0, 0.5, 0.0);
  const double winding_k = bank.servo(0).winding_k;
  ServoBank moved(std::move(bank));
  EXPECT_EQ(moved.servo(0).winding_k, winding_k);
  advance_all(moved, 1.0, 0.5, 0.0);
  EXPECT_GT(moved.servo(0).winding_k, winding_k);
}

// the integrator restarts only when inputs change: constant inputs cost one restart per servo
TEST(ServoBank, IntegratorRestartsOnlyWhenInputsChange) {
  ServoBank bank(load_servo_table(kShippedPath));
  for (int k = 0; k < 100; ++k) advance_all(bank, 0.008, 0.3, 1.0);
  EXPECT_EQ(bank.stats().reinits, kServoCount);
  Inputs torque;
  Inputs speed;
  for (int k = 0; k < 100; ++k) {
    gait_inputs(k * 0.008, torque, speed);
    bank.advance(0.008, torque, speed);
  }
  EXPECT_EQ(bank.stats().reinits, kServoCount + 100 * kServoCount);
}

// a rest cools a hot servo back to the ambient temperature
TEST(ServoBank, RestCoolsToAmbient) {
  ServoBank bank(load_servo_table(kShippedPath));
  advance_all(bank, 20.0, 1.0, 0.0);
  const double rise_k = bank.servo(0).winding_k - bank.ambient_k();
  EXPECT_GT(rise_k, 5.0);
  bank.rest(5000.0);
  EXPECT_LT(bank.servo(0).winding_k - bank.ambient_k(), 1e-6 * rise_k + 1e-4);
  EXPECT_GT(bank.servo(0).peak_winding_k, bank.ambient_k() + 5.0);
  bank.reset_peaks();
  EXPECT_EQ(bank.servo(0).peak_winding_k, bank.servo(0).winding_k);
}

// a rest of no time leaves the bank as it was; a negative one is an error
TEST(ServoBank, ZeroRestChangesNothing) {
  ServoBank bank(load_servo_table(kShippedPath));
  advance_all(bank, 2.0, 1.0, 0.0);
  const ServoBankState before = bank.snapshot();
  bank.rest(0.0);
  EXPECT_EQ(bank.time_s(), before.time_s);
  EXPECT_EQ(bank.servo(0).winding_k, before.servos[0].winding_k);
  EXPECT_THROW(bank.rest(-1.0), std::invalid_argument);
  EXPECT_THROW(bank.rest(std::nan("")), std::invalid_argument);
}

// bad calls throw; non-finite inputs are counted as data and taken as zero
TEST(ServoBank, BadInputsAreRejectedOrCounted) {
  ServoBank bank(load_servo_table(kShippedPath));
  const std::array<double, 3> short_span{};
  Inputs zero{};
  EXPECT_THROW(bank.advance(0.008, short_span, zero), std::invalid_argument);
  EXPECT_THROW(bank.advance(0.0, zero, zero), std::invalid_argument);
  EXPECT_THROW(bank.advance(0.008, zero, zero, short_span), std::invalid_argument);
  Inputs torque{};
  torque[4] = std::nan("");
  bank.advance(0.008, torque, zero);
  EXPECT_EQ(bank.servo(4).counters.bad_inputs, 1);
  EXPECT_TRUE(std::isfinite(bank.servo(4).winding_k));
  ServoBankState state = bank.snapshot();
  state.servos[7].damage.brush = -1.0;
  EXPECT_THROW(bank.restore(state), std::invalid_argument);
}

// backlash and friction exposed to the physics grow with the servo's gear wear
TEST(ServoBank, BacklashAndFrictionFollowGearWear) {
  const ServoTable table = load_servo_table(kShippedPath);
  ServoBankState state = ServoBank(table).snapshot();
  state.servos[0].damage.gear_wear = 0.5;
  ServoBank worn(table, state);
  const ServoParams& p = table.params(0);
  EXPECT_NEAR(worn.backlash_rad(0), 0.5 * (p.backlash_new_rad + p.backlash_worn_rad), 1e-15);
  EXPECT_NEAR(worn.friction_nm(0), 0.5 * (p.friction_new_nm + p.friction_worn_nm), 1e-15);
  EXPECT_EQ(worn.backlash_rad(1), p.backlash_new_rad);
  EXPECT_EQ(worn.life_used_max(), 0.5);
}

}  // namespace
}  // namespace wearlab::wear

namespace wearlab::wear {
namespace {

// samples alternating ±τ at rest heat by I_rms²: the winding settles where the closed form
// puts a constant current |I| (a mean-current model would not heat at all)
TEST(ServoBankSamples, AlternatingTorqueHeatsByRmsCurrent) {
  ServoParams p = faulhaber_1524sr_example();
  ServoBank bank(uniform_table(p, 298.15));
  const double torque_nm = 0.3;
  for (int k = 0; k < 6000; ++k) {  // 3000 s of 0.5 s intervals, 8 samples each
    for (int j = 0; j < 8; ++j) {
      for (int i = 0; i < kServoCount; ++i) {
        bank.sample(i, j % 2 == 0 ? torque_nm : -torque_nm, 0.0);
      }
    }
    bank.advance(0.5);
  }
  const double current_a = torque_nm / (p.gear_ratio * p.gear_efficiency * p.torque_constant_nm_a);
  const double expected_k = *steady_winding_k(p, current_a, 298.15);
  EXPECT_NEAR(bank.servo(0).winding_k, expected_k, 0.01);
  EXPECT_GT(expected_k, 298.15 + 30.0);
}

// Archard wear adds |τ ω| of every physics step, not |mean τ| |mean ω| of the interval
TEST(ServoBankSamples, ArchardWearSumsStepPower) {
  const ServoParams p = faulhaber_1524sr_example();
  ServoBank bank(uniform_table(p, 298.15));
  // (τ, ω) = (+0.2, +2) then (−0.2, −2): mean torque and speed are zero, |τ ω| is 0.4 W
  for (int k = 0; k < 1000; ++k) {
    for (int j = 0; j < 8; ++j) {
      const double sign = j % 2 == 0 ? 1.0 : -1.0;
      for (int i = 0; i < kServoCount; ++i) bank.sample(i, 0.2 * sign, 2.0 * sign);
    }
    bank.advance(0.008);
  }
  const double expected =
      8.0 * 0.4 / (p.rated_torque_nm * p.rated_speed_rad_s * p.gear_wear_life_s);
  EXPECT_NEAR(bank.servo(3).damage.gear_wear, expected, 1e-9 * expected);
}

// with a rotor between them, the motor's torque heats the winding and the gear's torque loads
// the teeth: a split sample wears and fatigues as a gear-torque sample, and heats as a
// motor-torque sample
TEST(ServoBankSamples, GearTorqueLoadsTheTeethMotorTorqueHeatsTheWinding) {
  const ServoParams p = faulhaber_1524sr_example();
  ServoBank split(uniform_table(p, 298.15));
  ServoBank motor(uniform_table(p, 298.15));
  ServoBank gear(uniform_table(p, 298.15));
  for (int k = 0; k < 500; ++k) {
    for (int j = 0; j < 8; ++j) {
      const double motor_nm = j % 2 == 0 ? 1.2 : -1.2;  // the motor swings its rotor
      const double gear_nm = j % 2 == 0 ? 0.1 : -0.1;   // the link takes a small share
      split.sample(0, motor_nm, gear_nm, 1.5);
      motor.sample(0, motor_nm, 1.5);
      gear.sample(0, gear_nm, 1.5);
    }
    split.advance(0.008);
    motor.advance(0.008);
    gear.advance(0.008);
  }
  EXPECT_DOUBLE_EQ(split.servo(0).damage.gear_fatigue, gear.servo(0).damage.gear_fatigue);
  EXPECT_DOUBLE_EQ(split.servo(0).damage.gear_wear, gear.servo(0).damage.gear_wear);
  EXPECT_DOUBLE_EQ(split.servo(0).winding_k, motor.servo(0).winding_k);
  // and the distinction matters: the motor-torque sample fatigues the teeth far more
  EXPECT_GT(motor.servo(0).damage.gear_fatigue, 10.0 * gear.servo(0).damage.gear_fatigue);
}

// the shipped rated point is one the thermal model sustains: the winding settles at (not above)
// the derating start, so every life normalised to it refers to a reachable duty
TEST(ServoBankSamples, ShippedRatedPointIsThermallySustainable) {
  const ServoTable table = load_servo_table(kShippedPath);
  for (int type = 0; type < kJointTypeCount; ++type) {
    const ServoParams& p = table.type_params(static_cast<JointType>(type));
    const MotorPoint m = motor_point(p, p.derate_start_k, p.rated_torque_nm, p.rated_speed_rad_s);
    const double current_a = std::abs(m.current_a);
    const auto settled_k =
        steady_winding_k(p, current_a, table.ambient_k(), m.gear_loss_w + m.friction_loss_w);
    ASSERT_TRUE(settled_k.has_value());
    EXPECT_LE(*settled_k, p.derate_start_k + 0.5) << type;
    EXPECT_GE(*settled_k, p.derate_start_k - 3.0) << type;
    // and the drive limit there covers the rated torque
    EXPECT_GE(torque_limits(p, *settled_k, p.rated_speed_rad_s).drive_nm, p.rated_torque_nm);
  }
}

// sampled intervals continue exactly from a snapshot: rainflow residue and fatigue included
TEST(ServoBankSamples, SnapshotContinuesSampledRunIdentically) {
  const ServoTable table = load_servo_table(kShippedPath);
  ServoBank original(table);
  const auto walk = [](ServoBank& bank, int from, int to) {
    for (int k = from; k < to; ++k) {
      for (int j = 0; j < 8; ++j) {
        const double t = (8 * k + j) * 0.001;
        for (int i = 0; i < kServoCount; ++i) {
          bank.sample(i, 2.5 * std::sin(2.0 * kPi * 2.5 * t + i) + 0.6 * std::sin(31.0 * t),
                      4.0 * std::cos(2.0 * kPi * 2.5 * t + i));
        }
      }
      bank.advance(0.008);
    }
  };
  walk(original, 0, 400);
  ServoBank copy(table, original.snapshot());
  walk(original, 400, 800);
  walk(copy, 400, 800);
  for (int i = 0; i < kServoCount; ++i) {
    EXPECT_GT(original.servo(i).damage.gear_fatigue, 0.0);
    EXPECT_EQ(original.servo(i).damage.gear_fatigue, copy.servo(i).damage.gear_fatigue);
    EXPECT_EQ(original.servo(i).damage.gear_fatigue_high, copy.servo(i).damage.gear_fatigue_high);
    EXPECT_EQ(original.servo(i).rainflow.stack(), copy.servo(i).rainflow.stack());
    EXPECT_NEAR(original.servo(i).winding_k, copy.servo(i).winding_k, 1e-12 * 300.0);
    EXPECT_LT(original.life_used(i, Band::kLow), original.life_used(i));
    EXPECT_GT(original.life_used(i, Band::kHigh), original.life_used(i));
  }
}

}  // namespace
}  // namespace wearlab::wear
