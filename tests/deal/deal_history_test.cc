#include "deal/deal_history.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "deal/random.h"

namespace wearlab::deal {
namespace {

// a three-individual, three-gene history worked by hand
std::vector<Eigen::VectorXd> small_history() {
  return {Eigen::Vector3d(1.0, 0.0, 1.0), Eigen::Vector3d(2.0, 0.0, 3.0),
          Eigen::Vector3d(3.0, 0.0, 5.0)};
}

// Equation 3.2 by hand: σ = sqrt(2/3), 0, sqrt(8/3)
TEST(DealHistory, DeviationReferenceMatchesEquation32ByHand) {
  const Eigen::VectorXd sigma = population_deviation(small_history());
  EXPECT_NEAR(sigma[0], std::sqrt(2.0 / 3.0), 1e-15);
  EXPECT_EQ(sigma[1], 0.0);
  EXPECT_NEAR(sigma[2], std::sqrt(8.0 / 3.0), 1e-15);
}

// child (2, 1, 6): gene 1 {1,2,3,2} σ = sqrt(1/2) < sqrt(2/3); gene 2 {0,0,0,1} σ = sqrt(3/16)
// > 0; gene 3 {1,3,5,6} σ = sqrt(14.75/4) > sqrt(8/3): two genes diverge
TEST(DealHistory, DivergenceCountMatchesHandWorkedExample) {
  DealHistory h;
  h.individuals = small_history();
  const HistoryStatistics stats = history_statistics(h, 3, {});
  const Eigen::Vector3d child(2.0, 1.0, 6.0);
  const Eigen::VectorXd tmp = temporal_candidate_deviation(stats, child);
  EXPECT_NEAR(tmp[0], std::sqrt(0.5), 1e-14);
  EXPECT_NEAR(tmp[1], std::sqrt(3.0 / 16.0), 1e-14);
  EXPECT_NEAR(tmp[2], std::sqrt(14.75 / 4.0), 1e-14);
  EXPECT_EQ(divergence_count(stats, child), 2);
  // a child at the history mean diverges nowhere
  EXPECT_EQ(divergence_count(stats, Eigen::Vector3d(2.0, 0.0, 3.0)), 0);
}

// the closed form equals the deviation of history ∪ {child} computed directly
TEST(DealHistory, ClosedFormEqualsDeviationOfTheUnion) {
  Rng rng(13);
  std::vector<Eigen::VectorXd> individuals;
  for (int i = 0; i < 7; ++i) {
    Eigen::VectorXd x(20);
    for (int g = 0; g < 20; ++g) {
      x[g] = uniform(rng, -3.0, 8.0);
    }
    individuals.push_back(x);
  }
  DealHistory h;
  h.individuals = individuals;
  const HistoryStatistics stats = history_statistics(h, 20, {});
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd child(20);
    for (int g = 0; g < 20; ++g) {
      child[g] = uniform(rng, -5.0, 10.0);
    }
    std::vector<Eigen::VectorXd> with_child = individuals;
    with_child.push_back(child);
    const Eigen::VectorXd direct = population_deviation(with_child);
    const Eigen::VectorXd closed = temporal_candidate_deviation(stats, child);
    EXPECT_LT((direct - closed).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// a deviation reference given directly, with its mean and count, stands in for the individuals
TEST(DealHistory, DirectDeviationReferenceUsesItsMeanAndCount) {
  DealHistory direct;
  direct.deviation_reference = population_deviation(small_history());
  direct.mean = Eigen::Vector3d(2.0, 0.0, 3.0);
  direct.reference_count = 3;
  DealHistory from_individuals;
  from_individuals.individuals = small_history();
  const Eigen::Vector3d child(2.0, 1.0, 6.0);
  EXPECT_EQ(divergence_count(history_statistics(direct, 3, {}), child),
            divergence_count(history_statistics(from_individuals, 3, {}), child));
  // without a mean the fallback population supplies it; without anything it is an error
  DealHistory sigma_only;
  sigma_only.deviation_reference = Eigen::Vector3d::Ones();
  const HistoryStatistics s = history_statistics(sigma_only, 3, small_history());
  EXPECT_EQ(s.count, 7);
  EXPECT_EQ(s.mean, Eigen::Vector3d(2.0, 0.0, 3.0));
  EXPECT_THROW(history_statistics(DealHistory{}, 3, {}), std::invalid_argument);
  DealHistory wrong_size;
  wrong_size.deviation_reference = Eigen::Vector2d::Ones();
  EXPECT_THROW(history_statistics(wrong_size, 3, small_history()), std::invalid_argument);
}

// the history is the valid local maxima above the run's average, the fastest `count` of them,
// in run order; the first trial and invalid walks never qualify
TEST(DealHistory, SelectionTakesValidLocalMaximaAboveAverage) {
  // speeds:       0     1     2     3     4     5     6     7     8     9
  const double v[] = {40.0, 30.0, 36.0, 28.0, 27.0, 33.0, 31.0, 35.0, 34.5, 37.0};
  const bool valid[] = {true, true, true, true, true, true, true, true, true, false};
  std::vector<RunRecord> run;
  for (int i = 0; i < 10; ++i) {
    run.push_back({Eigen::VectorXd::Constant(2, i), v[i], valid[i]});
  }
  // average 33.15: maxima are 0 (skipped: first), 2 (36), 5 (33 < average), 7 (35),
  // 9 (37, invalid)
  const DealHistory all = select_history(run, {7, 1});
  ASSERT_EQ(all.individuals.size(), 2u);
  EXPECT_EQ(all.individuals[0][0], 2.0);
  EXPECT_EQ(all.individuals[1][0], 7.0);
  EXPECT_EQ(all.speeds[1], 35.0);
  const DealHistory one = select_history(run, {1, 1});
  ASSERT_EQ(one.individuals.size(), 1u);
  EXPECT_EQ(one.speeds[0], 36.0);
  // counting the first trial too, it is the fastest maximum
  const DealHistory with_first = select_history(run, {7, 0});
  EXPECT_EQ(with_first.individuals.size(), 3u);
  EXPECT_EQ(with_first.speeds[0], 40.0);
}

// a history of fewer than two individuals (and no deviation reference) is an error naming the
// count, as is a reference count of one
TEST(DealHistory, FewerThanTwoIndividualsIsAnError) {
  for (const std::size_t size : {std::size_t{0}, std::size_t{1}}) {
    DealHistory h;
    h.individuals.assign(size, Eigen::Vector3d(1.0, 2.0, 3.0));
    EXPECT_THROW(history_statistics(h, 3, {Eigen::Vector3d::Zero()}), std::invalid_argument);
  }
  DealHistory one = DealHistory::of_individuals({Eigen::Vector3d(1.0, 2.0, 3.0)});
  try {
    history_statistics(one, 3, {});
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("1 static-reference individual"), std::string::npos)
        << e.what();
  }
  DealHistory direct =
      DealHistory::of_deviation_reference(Eigen::Vector3d::Ones(), Eigen::Vector3d::Zero(), 1);
  EXPECT_THROW(history_statistics(direct, 3, {}), std::invalid_argument);
}

}  // namespace
}  // namespace wearlab::deal
