#include "study/statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace wearlab::study {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// type-7 quantiles of {1, 2, 3, 4} by hand: h = 3q, e.g. q = 0.25 gives 1 + 0.75 = 1.75
TEST(Quantile, LinearInterpolationMatchesHandComputedValues) {
  const std::vector<double> v = {3.0, 1.0, 4.0, 2.0};
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(v, 0.9), 3.7);
  EXPECT_EQ(quantile(v, 0.0), 1.0);
  EXPECT_EQ(quantile(v, 1.0), 4.0);
  const std::vector<double> qs = {0.25, 0.5, 0.9};
  const std::vector<double> all = quantiles(v, qs);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_DOUBLE_EQ(all[2], 3.7);
}

// numpy 1.24 prints np.quantile([0.1,0.7,0.2,1.3,0.9], 0.65) as 0.8200000000000001 and
// np.median([0.1,0.7,0.2,1.3]) as 0.44999999999999996; the results agree to the last bit
TEST(Quantile, AgreesWithNumpyBitForBit) {
  const std::vector<double> v = {0.1, 0.7, 0.2, 1.3, 0.9};
  EXPECT_EQ(quantile(v, 0.65), 0.8200000000000001);
  EXPECT_EQ(quantile(v, 0.3), 0.3);
  const std::vector<double> even = {0.1, 0.7, 0.2, 1.3};
  EXPECT_EQ(median(even), 0.44999999999999996);
}

// the median of an odd sample is its middle value, of an even one the mean of the two middle
TEST(Median, MiddleValueOrMeanOfTheTwoMiddleValues) {
  const std::vector<double> odd = {5.0, -1.0, 3.0};
  const std::vector<double> even = {5.0, -1.0, 3.0, 10.0};
  const std::vector<double> one = {7.5};
  EXPECT_EQ(median(odd), 3.0);
  EXPECT_EQ(median(even), 4.0);
  EXPECT_EQ(median(one), 7.5);
}

// runs that never reached a target are +inf: they sort last and interpolate to infinity
TEST(Quantile, InfinityActsAsTheLargestValue) {
  const std::vector<double> v = {kInf, 1.0, 2.0};
  EXPECT_EQ(median(v), 2.0);
  EXPECT_EQ(quantile(v, 0.75), kInf);
  EXPECT_EQ(quantile(v, 0.5), 2.0);
  const std::vector<double> mostly_failed = {kInf, kInf, 4.0};
  EXPECT_EQ(median(mostly_failed), kInf);
}

// empty samples, NaN values and probabilities outside [0, 1] are rejected with the bad value
TEST(Quantile, RejectsBadInput) {
  const std::vector<double> empty;
  const std::vector<double> with_nan = {1.0, std::nan(""), 2.0};
  const std::vector<double> ok = {1.0, 2.0};
  EXPECT_THROW(median(empty), std::invalid_argument);
  EXPECT_THROW(quantile(ok, 1.5), std::invalid_argument);
  EXPECT_THROW(quantile(ok, -0.1), std::invalid_argument);
  try {
    median(with_nan);
    FAIL() << "NaN accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("values[1] is NaN"), std::string::npos) << e.what();
  }
}

// for n = 2^63 + 1, `rng() % n` would put 3/4 of the draws below n/2; the rejection step
// restores 1/2 (10000 draws: standard error 0.005, the tolerance is 6 of them)
TEST(UniformIndex, HasNoModuloBias) {
  std::mt19937_64 rng(12345);
  const std::uint64_t n = (std::uint64_t{1} << 63) + 1;
  int below_half = 0;
  const int draws = 10000;
  for (int i = 0; i < draws; ++i) {
    const std::uint64_t k = uniform_index(rng, n);
    ASSERT_LT(k, n);
    if (k < n / 2) ++below_half;
  }
  EXPECT_NEAR(static_cast<double>(below_half) / draws, 0.5, 0.03);
  EXPECT_EQ(uniform_index(rng, 1), 0u);
  EXPECT_THROW(uniform_index(rng, 0), std::invalid_argument);
}

// every index of a small range is drawn about equally often (60000 draws of 6 values:
// expected 10000 each, standard deviation about 91)
TEST(UniformIndex, SmallRangeIsUniform) {
  std::mt19937_64 rng(7);
  std::vector<int> counts(6, 0);
  for (int i = 0; i < 60000; ++i) ++counts[uniform_index(rng, 6)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
}

// a sample {0, 1} has bootstrap medians 0, 1/2, 1 with probabilities 1/4, 1/2, 1/4, so the
// 2.5% and 97.5% percentiles are exactly 0 and 1
TEST(Bootstrap, MedianIntervalOfTwoPointSampleIsItsSupport) {
  std::mt19937_64 rng(1);
  const std::vector<double> v = {0.0, 1.0};
  const Interval ci = bootstrap_median_interval(v, rng, 4000);
  EXPECT_EQ(ci.estimate, 0.5);
  EXPECT_EQ(ci.low, 0.0);
  EXPECT_EQ(ci.high, 1.0);
}

// the same seed gives the same interval; a constant sample gives a point
TEST(Bootstrap, IsDeterministicForASeed) {
  const std::vector<double> v = {3.1, 2.7, 5.5, 4.0, 3.3, 2.2, 6.1, 4.4};
  std::mt19937_64 a(99);
  std::mt19937_64 b(99);
  const Interval ia = bootstrap_median_interval(v, a, 2000);
  const Interval ib = bootstrap_median_interval(v, b, 2000);
  EXPECT_EQ(ia.low, ib.low);
  EXPECT_EQ(ia.high, ib.high);
  EXPECT_LE(ia.low, ia.estimate);
  EXPECT_GE(ia.high, ia.estimate);
  const std::vector<double> constant(5, 2.5);
  const Interval ic = bootstrap_median_interval(constant, a, 500);
  EXPECT_EQ(ic.low, 2.5);
  EXPECT_EQ(ic.high, 2.5);
}

// for the mean of 400 values the percentile interval matches the normal-theory interval
// mean +- 1.96 s / sqrt(n) (here s^2 = 8.25 for the digits 0..9, half-width 0.2815)
TEST(Bootstrap, MeanIntervalMatchesNormalTheory) {
  std::vector<double> v;
  for (int i = 0; i < 400; ++i) v.push_back(static_cast<double>(i % 10));
  const Statistic mean = [](std::span<const double> s) {
    double sum = 0.0;
    for (double x : s) sum += x;
    return sum / static_cast<double>(s.size());
  };
  std::mt19937_64 rng(2024);
  const Interval ci = bootstrap_interval(v, mean, rng, 4000);
  const double half_width = 1.96 * std::sqrt(8.25 / 400.0);
  EXPECT_DOUBLE_EQ(ci.estimate, 4.5);
  EXPECT_NEAR(ci.low, 4.5 - half_width, 0.03);
  EXPECT_NEAR(ci.high, 4.5 + half_width, 0.03);
}

// bad bootstrap settings are rejected
TEST(Bootstrap, RejectsBadSettings) {
  std::mt19937_64 rng(1);
  const std::vector<double> v = {1.0, 2.0};
  EXPECT_THROW(bootstrap_median_interval(v, rng, 0), std::invalid_argument);
  EXPECT_THROW(bootstrap_median_interval(v, rng, 100, 1.0), std::invalid_argument);
  EXPECT_THROW(bootstrap_interval(v, Statistic{}, rng), std::invalid_argument);
}

// Reference values below are printed by tests/study/wilcoxon_reference.py
// (/usr/bin/python3, scipy 1.10.1, scipy.stats.wilcoxon with its defaults).
constexpr double kPTolerance = 1e-12;

// y = 1 everywhere, d = 0.8 2.1 -0.6 1.7 4.2 3.4 5.1 -0.1: R- = 1 + 2 = 3, exact (n = 8)
TEST(Wilcoxon, ExactPMatchesScipyWithoutTies) {
  const std::vector<double> x = {1.8, 3.1, 0.4, 2.7, 5.2, 4.4, 6.1, 0.9};
  const std::vector<double> y(8, 1.0);
  const WilcoxonResult two = wilcoxon_signed_rank(x, y);
  EXPECT_EQ(two.method, WilcoxonMethod::kExact);
  EXPECT_DOUBLE_EQ(two.statistic, 3.0);
  EXPECT_DOUBLE_EQ(two.r_plus, 33.0);
  EXPECT_NEAR(two.p_value, 0.0390625, kPTolerance);
  EXPECT_NEAR(wilcoxon_signed_rank(x, y, Alternative::kGreater).p_value, 0.01953125, kPTolerance);
  EXPECT_NEAR(wilcoxon_signed_rank(x, y, Alternative::kLess).p_value, 0.98828125, kPTolerance);
}

// exact p by hand: with 8 pairs all positive, P(R+ >= 36) = 1/256, two-sided 2/256
TEST(Wilcoxon, AllPositiveExactPIsOneOverTwoToTheN) {
  const std::vector<double> x = {2, 3, 4, 5, 6, 7, 8, 9};
  const std::vector<double> y(8, 0.0);
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank(x, y, Alternative::kGreater).p_value, 1.0 / 256.0);
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank(x, y).p_value, 2.0 / 256.0);
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank(x, y, Alternative::kLess).p_value, 1.0);
}

// tied |d| (2, 2, 2 and 4, 4) take midranks 3 and 6.5: R+ = 24, R- = 4, exact as in scipy
TEST(Wilcoxon, TiesTakeMidranksAndMatchScipy) {
  const std::vector<double> x = {3, 5, 2, 7, 4, 6, 9};
  const std::vector<double> y = {1, 2, 4, 3, 2, 7, 5};
  const WilcoxonResult two = wilcoxon_signed_rank(x, y);
  EXPECT_DOUBLE_EQ(two.r_plus, 24.0);
  EXPECT_DOUBLE_EQ(two.r_minus, 4.0);
  EXPECT_NEAR(two.p_value, 0.109375, kPTolerance);
  EXPECT_NEAR(wilcoxon_signed_rank(x, y, Alternative::kGreater).p_value, 0.0546875, kPTolerance);
  EXPECT_NEAR(wilcoxon_signed_rank(x, y, Alternative::kLess).p_value, 0.9609375, kPTolerance);
}

// d = 1 -1 2 3 4 5: R+ = 19.5; scipy's exact branch evaluates at floor(R+) = 19
// (P(R+ >= 19) = 3/64, where 19.5 itself would give 2/64)
TEST(Wilcoxon, HalfIntegerRankSumIsTruncatedAsScipyDoes) {
  const std::vector<double> x = {2, 0, 3, 4, 5, 6};
  const std::vector<double> y(6, 1.0);
  const WilcoxonResult two = wilcoxon_signed_rank(x, y);
  EXPECT_DOUBLE_EQ(two.statistic, 1.5);
  EXPECT_NEAR(two.p_value, 0.09375, kPTolerance);
  EXPECT_NEAR(wilcoxon_signed_rank(x, y, Alternative::kGreater).p_value, 0.046875, kPTolerance);
  EXPECT_NEAR(wilcoxon_signed_rank(x, y, Alternative::kLess).p_value, 0.96875, kPTolerance);
}

// two zero differences are dropped and switch the exact mode to the normal approximation
TEST(Wilcoxon, ZerosAreDroppedAndSwitchToNormalAsScipyDoes) {
  const std::vector<double> x = {4, 6, 3, 8, 5, 7, 10, 2};
  const std::vector<double> y = {4, 3, 3, 5, 1, 9, 4, 5};
  const WilcoxonResult two = wilcoxon_signed_rank(x, y);
  EXPECT_EQ(two.method, WilcoxonMethod::kNormal);
  EXPECT_EQ(two.zeros, 2);
  EXPECT_EQ(two.n, 6);
  EXPECT_DOUBLE_EQ(two.statistic, 4.0);
  EXPECT_NEAR(two.p_value, 0.16820413904818, kPTolerance);
  EXPECT_NEAR(wilcoxon_signed_rank(x, y, Alternative::kGreater).p_value, 0.08410206952409,
              kPTolerance);
  EXPECT_NEAR(wilcoxon_signed_rank(x, y, Alternative::kLess).p_value, 0.9158979304759101,
              kPTolerance);
}

// 60 pairs are above scipy's exact limit of 50: normal approximation with tied |d|
TEST(Wilcoxon, LargeSampleUsesNormalApproximationAsScipyDoes) {
  const std::vector<double> x = {
      0.8, 5.8, -0.5, -3.8, 3.3, 4.8,  -2.7, -2.3, 5.1, 2.8,  -4.0, 0.1, 5.8, 0.3,  -4.1,
      2.6, 5.2, -2.1, -2.8, 4.7, 3.4,  -3.7, -0.7, 5.7, 1.0,  -4.2, 1.9, 5.5, -1.5, -3.3,
      4.2, 4.0, -3.4, -1.4, 5.5, 1.7,  -4.2, 1.1,  5.7, -0.8, -3.7, 3.6, 4.6, -2.9, -2.0,
      5.3, 2.5, -4.1, 0.4,  5.8, -0.1, -4.0, 2.9,  5.0, -2.4, -2.6, 4.9, 3.2, -3.9, -0.3};
  const std::vector<double> y(60, 0.0);
  const WilcoxonResult two = wilcoxon_signed_rank(x, y);
  EXPECT_EQ(two.method, WilcoxonMethod::kNormal);
  EXPECT_DOUBLE_EQ(two.statistic, 669.0);
  EXPECT_NEAR(two.p_value, 0.07012513079642096, kPTolerance);
  const WilcoxonResult greater = wilcoxon_signed_rank(x, y, Alternative::kGreater);
  EXPECT_DOUBLE_EQ(greater.statistic, 1161.0);
  EXPECT_NEAR(greater.p_value, 0.03506256539821048, kPTolerance);
  EXPECT_NEAR(wilcoxon_signed_rank(x, y, Alternative::kLess).p_value, 0.9649374346017895,
              kPTolerance);
}

// both infinite: a zero difference; one infinite: ranks above every finite difference
// (scipy, given the differences with 1e6 for infinity, prints these p-values)
TEST(Wilcoxon, InfiniteValuesRankAboveEveryFiniteDifference) {
  const std::vector<double> x = {kInf, kInf, 1, 5, kInf, 6, 2, 9, 10, 11};
  const std::vector<double> y = {kInf, 3, 3, 2, 4, 2, 3, 4, 4, 4};
  const WilcoxonResult two = wilcoxon_signed_rank(x, y);
  EXPECT_EQ(two.zeros, 1);
  EXPECT_DOUBLE_EQ(two.r_plus, 42.0);
  EXPECT_DOUBLE_EQ(two.statistic, 3.0);
  EXPECT_NEAR(two.p_value, 0.020767228881243147, kPTolerance);
  EXPECT_NEAR(wilcoxon_signed_rank(x, y, Alternative::kGreater).p_value, 0.010383614440621573,
              kPTolerance);
}

// identical samples (every difference zero) give p = 1; unequal sizes and NaN are rejected
TEST(Wilcoxon, AllZeroDifferencesGivePOneAndBadInputThrows) {
  const std::vector<double> x = {1, 2, kInf};
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank(x, x).p_value, 1.0);
  const std::vector<double> shorter = {1, 2};
  EXPECT_THROW(wilcoxon_signed_rank(x, shorter), std::invalid_argument);
  const std::vector<double> nan = {1, std::numeric_limits<double>::quiet_NaN(), 3};
  EXPECT_THROW(wilcoxon_signed_rank(x, nan), std::invalid_argument);
}

// A12 by hand: x = {3, 5, 7}, y = {1, 5, 6}: of 9 pairs x wins 3>1, 5>1, 7>1, 7>5, 7>6 and
// ties 5=5, so A12 = (5 + 0.5)/9; reversed: (3 + 0.5)/9
TEST(A12, CountsWinsAndHalfTiesOverAllPairs) {
  const std::vector<double> x = {3, 5, 7};
  const std::vector<double> y = {1, 5, 6};
  EXPECT_DOUBLE_EQ(a12(x, y), 5.5 / 9.0);
  EXPECT_DOUBLE_EQ(a12(y, x), 3.5 / 9.0);
}

// oriented A12: for speeds, higher x is better (5.5/9); for trials to target, lower is better,
// so the same numbers give 3.5/9, and a learner that never reaches the target (+inf) against
// one that always does scores 0
TEST(A12, OrientationMakesAboveOneHalfMeanBetter) {
  const std::vector<double> x = {3, 5, 7};
  const std::vector<double> y = {1, 5, 6};
  EXPECT_DOUBLE_EQ(a12_better(x, y, Better::kHigher), 5.5 / 9.0);
  EXPECT_DOUBLE_EQ(a12_better(x, y, Better::kLower), 3.5 / 9.0);
  const std::vector<double> never = {kInf, kInf};
  const std::vector<double> fast = {10, 20};
  EXPECT_DOUBLE_EQ(a12_better(never, fast, Better::kLower), 0.0);
  EXPECT_DOUBLE_EQ(a12_better(fast, never, Better::kLower), 1.0);
}

// Holm by hand: sorted 0.005, 0.01, 0.03, 0.04 times 4, 3, 2, 1 give 0.02, 0.03, 0.06, 0.04,
// and the running maximum turns the last into 0.06
TEST(Holm, AdjustsStepDownWithRunningMaximum) {
  const std::vector<double> p = {0.01, 0.04, 0.03, 0.005};
  const std::vector<double> adj = holm_adjust(p);
  ASSERT_EQ(adj.size(), 4u);
  EXPECT_NEAR(adj[0], 0.03, 1e-15);
  EXPECT_NEAR(adj[1], 0.06, 1e-15);
  EXPECT_NEAR(adj[2], 0.06, 1e-15);
  EXPECT_NEAR(adj[3], 0.02, 1e-15);
  const std::vector<double> big = {0.5, 0.9};
  const std::vector<double> capped = holm_adjust(big);
  EXPECT_EQ(capped[0], 1.0);
  EXPECT_EQ(capped[1], 1.0);
  EXPECT_TRUE(holm_adjust(std::vector<double>{}).empty());
  EXPECT_THROW(holm_adjust(std::vector<double>{0.1, 1.2}), std::invalid_argument);
}

// aRT by hand: runs reaching the target after 10 and 20 trials and one failing after its
// budget of 30: (10 + 20 + 30) / 2 = 30; no success gives infinity
TEST(AverageRuntime, TotalCostOverSuccesses) {
  const std::vector<RunToTarget> runs = {{10, true}, {20, true}, {30, false}};
  EXPECT_DOUBLE_EQ(average_runtime(runs), 30.0);
  const std::vector<RunToTarget> all_ok = {{4, true}, {8, true}};
  EXPECT_DOUBLE_EQ(average_runtime(all_ok), 6.0);
  const std::vector<RunToTarget> none = {{30, false}, {30, false}};
  EXPECT_EQ(average_runtime(none), kInf);
  const std::vector<RunToTarget> bad = {{-1, true}};
  EXPECT_THROW(average_runtime(bad), std::invalid_argument);
}

// simulated restarts from {fail after 30, success after 10} are 10 + 30 k with k geometric
// (p = 1/2): mean 40 = aRT, and half of them are exactly 10
TEST(SimulatedRestarts, RuntimesAreRestartSumsWithMeanART) {
  const std::vector<RunToTarget> runs = {{30, false}, {10, true}};
  std::mt19937_64 rng(5);
  const std::vector<double> rt = simulated_restart_runtimes(runs, rng, 40000);
  ASSERT_EQ(rt.size(), 40000u);
  double sum = 0.0;
  int first_try = 0;
  for (double r : rt) {
    const double k = (r - 10.0) / 30.0;
    ASSERT_EQ(k, std::round(k)) << r;
    ASSERT_GE(k, 0.0);
    sum += r;
    if (r == 10.0) ++first_try;
  }
  // standard error of the mean: sd 42.4 / sqrt(40000) = 0.21
  EXPECT_NEAR(sum / 40000.0, average_runtime(runs), 1.5);
  EXPECT_NEAR(first_try / 40000.0, 0.5, 0.015);
  const std::vector<RunToTarget> none = {{30, false}};
  for (double r : simulated_restart_runtimes(none, rng, 3)) EXPECT_EQ(r, kInf);
}

// resampled aRT: with identical runs the interval is a point; with failures in the sample
// some resamples have no success, so the upper bound is infinite
TEST(AverageRuntime, BootstrapIntervalCoversEstimate) {
  std::mt19937_64 rng(11);
  const std::vector<RunToTarget> same = {{12, true}, {12, true}, {12, true}};
  const Interval point = bootstrap_average_runtime_interval(same, rng, 200);
  EXPECT_EQ(point.low, 12.0);
  EXPECT_EQ(point.high, 12.0);
  const std::vector<RunToTarget> mixed = {{5, true}, {40, false}, {40, false}, {40, false}};
  const Interval ci = bootstrap_average_runtime_interval(mixed, rng, 2000);
  EXPECT_DOUBLE_EQ(ci.estimate, 125.0);
  EXPECT_LE(ci.low, ci.estimate);
  EXPECT_EQ(ci.high, kInf);  // P(no success in 4 draws) = (3/4)^4 = 0.32 > 0.025
}

// ECDF of {3, 1, 2, 2, inf}: steps 1 -> 0.2, 2 -> 0.6, 3 -> 0.8, and it never reaches 1
TEST(Ecdf, StepsAtDistinctFiniteValuesOverWholeSample) {
  const std::vector<double> v = {3.0, 1.0, 2.0, 2.0, kInf};
  const std::vector<EcdfPoint> f = ecdf(v);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].value, 1.0);
  EXPECT_DOUBLE_EQ(f[0].fraction, 0.2);
  EXPECT_EQ(f[1].value, 2.0);
  EXPECT_DOUBLE_EQ(f[1].fraction, 0.6);
  EXPECT_EQ(f[2].value, 3.0);
  EXPECT_DOUBLE_EQ(f[2].fraction, 0.8);
  EXPECT_DOUBLE_EQ(ecdf_at(v, 2.5), 0.6);
  EXPECT_DOUBLE_EQ(ecdf_at(v, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(ecdf_at(v, kInf), 1.0);
}

}  // namespace
}  // namespace wearlab::study
