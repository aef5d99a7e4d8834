#include "wear/rainflow.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <numeric>

namespace wearlab::wear {
namespace {

constexpr double kPi = std::numbers::pi;

// range -> cycles
std::map<double, double> by_range(const std::vector<RainflowCycle>& cycles) {
  std::map<double, double> out;
  for (const RainflowCycle& c : cycles) out[c.range()] += c.count;
  return out;
}

const std::vector<double> kAstm = {-2, 1, -3, 5, -1, 3, -4, 4, -2};

// ASTM E1049-85 §5.4.4 Fig. 6: the standard's table of ranges and counts
// (gear-fatigue-and-rainflow.md §1.1)
TEST(Rainflow, AstmWorkedExampleMatchesStandardTable) {
  const std::map<double, double> expected = {{3, 0.5}, {4, 1.5}, {6, 0.5}, {8, 1.0}, {9, 0.5}};
  EXPECT_EQ(by_range(count_rainflow(kAstm)), expected);
}

// the same example cycle by cycle (range, mean, count), in counting order (MATLAB doc table)
TEST(Rainflow, AstmWorkedExampleCyclesInOrder) {
  const std::vector<std::array<double, 3>> expected = {
      {3, -0.5, 0.5}, {4, -1.0, 0.5}, {4, 1.0, 1.0}, {8, 1.0, 0.5},
      {9, 0.5, 0.5},  {8, 0.0, 0.5},  {6, 1.0, 0.5}};
  const std::vector<RainflowCycle> cycles = count_rainflow(kAstm);
  ASSERT_EQ(cycles.size(), expected.size());
  for (std::size_t i = 0; i < cycles.size(); ++i) {
    EXPECT_EQ(cycles[i].range(), expected[i][0]) << i;
    EXPECT_EQ(cycles[i].mean(), expected[i][1]) << i;
    EXPECT_EQ(cycles[i].count, expected[i][2]) << i;
  }
}

// iamlikeme/rainflow TEST_CASE_2, aggregated (gear-fatigue-and-rainflow.md §1.4 A)
TEST(Rainflow, ReferenceCaseTwoMatchesPublishedCounts) {
  const std::vector<double> history = {-1.5, 1.0, -3.0, 10.0, -1.0, 3.0, -8.0, 4.0,
                                       -2.0, 6.0, -1.0, -4.0, -8.0, 2.0, 1.0,  -5.0,
                                       0.0,  2.5, -4.0, 1.0,  0.0,  2.0, -0.5};
  const std::map<double, double> expected = {{1.0, 1.0},  {2.5, 1.0}, {4.0, 1.5},  {6.0, 1.5},
                                             {6.5, 0.5},  {7.0, 1.0}, {10.5, 0.5}, {13.0, 0.5},
                                             {14.0, 1.0}, {18.0, 0.5}};
  EXPECT_EQ(by_range(count_rainflow(history)), expected);
}

// repeated samples are plateaus, not reversals: doubling every sample changes nothing
TEST(Rainflow, DoubledSamplesGiveIdenticalCounts) {
  std::vector<double> doubled;
  for (double x : kAstm) doubled.insert(doubled.end(), {x, x});
  EXPECT_EQ(by_range(count_rainflow(doubled)), by_range(count_rainflow(kAstm)));
}

// samples inside a monotone run are no reversals: a densely sampled history counts the same
TEST(Rainflow, DenseSamplingOfRunsCountsTheSame) {
  std::vector<double> dense;
  for (std::size_t i = 0; i + 1 < kAstm.size(); ++i) {
    for (int k = 0; k < 10; ++k) dense.push_back(kAstm[i] + (kAstm[i + 1] - kAstm[i]) * k / 10.0);
  }
  dense.push_back(kAstm.back());
  EXPECT_EQ(by_range(count_rainflow(dense)), by_range(count_rainflow(kAstm)));
}

// a sine of amplitude A over n periods: n − 1/2 full cycles of range 2A plus residue halves
TEST(Rainflow, SineGivesOneCycleOfTwiceAmplitudePerPeriod) {
  std::vector<double> x;
  for (int i = 0; i <= 10 * 1000; ++i) x.push_back(1.5 * std::sin(2.0 * kPi * i / 1000.0));
  double big = 0.0;
  double total = 0.0;
  for (const RainflowCycle& c : count_rainflow(x)) {
    if (std::abs(c.range() - 3.0) < 1e-6) big += c.count;
    total += c.count;
  }
  // reversals: 0, then 20 extremes, then the end point: (22 − 1)/2 cycles
  EXPECT_NEAR(big, 10.0, 0.5);
  EXPECT_DOUBLE_EQ(total, 10.5);
}

// total variation is conserved: Σ 2·count·range equals Σ|Δ| over the reversals
TEST(Rainflow, CountsConserveTotalVariation) {
  const std::vector<double> history = {-1.5, 1.0, -3.0, 10.0, -1.0, 3.0, -8.0, 4.0, -2.0, 6.0};
  double variation = 0.0;
  for (std::size_t i = 1; i < history.size(); ++i)
    variation += std::abs(history[i] - history[i - 1]);
  double counted = 0.0;
  for (const RainflowCycle& c : count_rainflow(history)) counted += 2.0 * c.count * c.range();
  EXPECT_DOUBLE_EQ(counted, variation);
}

// a history split over calls, the counter saved and rebuilt in between, counts as one piece
TEST(Rainflow, SavedCounterContinuesTheHistoryExactly) {
  std::vector<RainflowCycle> split;
  const auto keep = [&](const RainflowCycle& c) { split.push_back(c); };
  RainflowCounter first;
  for (std::size_t i = 0; i < 5; ++i) first.push(kAstm[i], keep);
  RainflowCounter second(first.stack());
  for (std::size_t i = 5; i < kAstm.size(); ++i) second.push(kAstm[i], keep);
  second.for_each_residue_cycle(keep);
  EXPECT_EQ(by_range(split), by_range(count_rainflow(kAstm)));
}

}  // namespace
}  // namespace wearlab::wear
