#include "deal/wear_aware_deal.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "deal/learner_factory.h"

namespace wearlab::deal {
namespace {

// the k-nearest-neighbour cost is the mean cost of the k nearest points: at 0.9 among
// 0, 1 and 3 (costs 10, 20, 30) the two nearest are 1 and 0, mean 15; k beyond the count
// takes every point
TEST(WearAwareDeal, NearestNeighbourCostIsTheMeanOfTheNearest) {
  const std::vector<Eigen::VectorXd> points = {Eigen::VectorXd::Constant(1, 0.0),
                                               Eigen::VectorXd::Constant(1, 1.0),
                                               Eigen::VectorXd::Constant(1, 3.0)};
  const std::vector<double> costs = {10.0, 20.0, 30.0};
  EXPECT_DOUBLE_EQ(nearest_neighbour_cost(points, costs, Eigen::VectorXd::Constant(1, 0.9), 2),
                   15.0);
  EXPECT_DOUBLE_EQ(nearest_neighbour_cost(points, costs, Eigen::VectorXd::Constant(1, 2.5), 1),
                   30.0);
  EXPECT_DOUBLE_EQ(nearest_neighbour_cost(points, costs, Eigen::VectorXd::Constant(1, 0.0), 9),
                   20.0);
}

// the quantile interpolates linearly between order statistics, as numpy.quantile does:
// numpy.quantile([4, 1, 3, 2], [0.5, 0.75, 0.1]) = [2.5, 3.25, 1.3]
TEST(WearAwareDeal, QuantileMatchesNumpyLinear) {
  EXPECT_DOUBLE_EQ(linear_quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(linear_quantile({4, 1, 3, 2}, 0.75), 3.25);
  EXPECT_NEAR(linear_quantile({4, 1, 3, 2}, 0.1), 1.3, 1e-12);
  EXPECT_DOUBLE_EQ(linear_quantile({7}, 0.5), 7.0);
}

constexpr int kGenes = 6;

// the synthetic problem: value = −Σ x², cost = 0.05 + max(0, x₁) (wear grows in one half-space)
double synthetic_value(const Eigen::VectorXd& x) {
  return -x.squaredNorm();
}
double synthetic_cost(const Eigen::VectorXd& x) {
  return 0.05 + std::max(0.0, x[0]);
}

struct SyntheticRun {
  double cost = 0.0;        // cumulative cost of every trial walked
  double best_value = 0.0;  // best value told
  double best_initial = -INFINITY;
  std::int64_t rejected = 0;
};

// runs `name` (deal or deal-wear) for `budget` trials on the synthetic problem from a random
// initial population of 12 and a history clustered around the optimum
SyntheticRun run_synthetic(const std::string& name, std::uint64_t seed, int budget) {
  const SearchSpace space = uniform_box(kGenes, -5.0, 5.0, 0.02);
  Rng rng(derive_seed(seed, "synthetic"));
  std::vector<Eigen::VectorXd> population;
  for (int i = 0; i < 12; ++i) {
    Eigen::VectorXd x(kGenes);
    for (int g = 0; g < kGenes; ++g) {
      x[g] = uniform(rng, -5.0, 5.0);
    }
    population.push_back(x);
  }
  DealHistory history;
  for (int i = 0; i < 7; ++i) {
    Eigen::VectorXd x(kGenes);
    for (int g = 0; g < kGenes; ++g) {
      x[g] = uniform(rng, -0.5, 0.5);
    }
    history.individuals.push_back(x);
  }
  LearnerExtras extras;
  extras.history = history;
  auto learner = make_learner(name, {{"diversity_reference", 2}}, space, population, seed, extras);
  SyntheticRun run;
  int walked = 0;
  for (int proposals = 0; walked < budget && proposals < 50 * budget; ++proposals) {
    const Candidate c = learner->ask();
    if (!learner->screen(c).accepted) {
      continue;
    }
    const double cost = synthetic_cost(c.genes);
    const double value = synthetic_value(c.genes);
    if (c.origin == "initial") {
      run.best_initial = std::max(run.best_initial, value);
    }
    learner->tell(c, value, cost);
    run.cost += cost;
    ++walked;
  }
  EXPECT_EQ(walked, budget) << name << " seed " << seed;
  run.best_value = learner->best().value;
  run.rejected = learner->rejected();
  return run;
}

// on the synthetic problem, over seeds 1-10 at 72 trials (12 initial + 60), the wear-aware
// DEAL uses less cumulative cost than DEAL on at least 9 of the 10 paired seeds (one-sided
// sign test p = 11/1024 = 0.011) and in total, and still finds speed: its best beats the
// best initial individual on every seed and its median best f is within 2× DEAL's median
TEST(WearAwareDeal, UsesLessWearThanDealAndStillFindsSpeed) {
  std::vector<double> deal_best;
  std::vector<double> wear_best;
  int lower_cost = 0;
  double deal_total = 0.0;
  double wear_total = 0.0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const SyntheticRun deal = run_synthetic("deal", seed, 72);
    const SyntheticRun wear = run_synthetic("deal-wear", seed, 72);
    lower_cost += wear.cost < deal.cost ? 1 : 0;
    deal_total += deal.cost;
    wear_total += wear.cost;
    EXPECT_GT(wear.best_value, wear.best_initial) << "seed " << seed;
    deal_best.push_back(-deal.best_value);
    wear_best.push_back(-wear.best_value);
  }
  std::sort(deal_best.begin(), deal_best.end());
  std::sort(wear_best.begin(), wear_best.end());
  EXPECT_GE(lower_cost, 9);
  EXPECT_LT(wear_total, deal_total);
  EXPECT_LT(wear_best[4] + wear_best[5], 2.0 * (deal_best[4] + deal_best[5]));
}

// the wear screen acts only after wear_min_trials costs and names itself when it rejects
TEST(WearAwareDeal, WearScreenRejectsAPredictedCostlyChild) {
  const SearchSpace space = uniform_box(kGenes, -5.0, 5.0, 0.02);
  std::vector<Eigen::VectorXd> population;
  for (int i = 0; i < 12; ++i) {
    population.push_back(Eigen::VectorXd::Constant(kGenes, -4.5 + 0.8 * i));
  }
  DealHistory history = DealHistory::of_individuals(
      {Eigen::VectorXd::Constant(kGenes, -0.1), Eigen::VectorXd::Constant(kGenes, 0.1)});
  WearAwareDealSettings s;
  s.deal.diversity_reference = 1;
  s.deal.tolerant_min_fraction = 1.0;  // the whole box: this test is about the wear screen
  WearAwareDeal learner(s, history, space, population, {}, 4);
  int wear_rejections = 0;
  for (int k = 0; k < 300; ++k) {
    const Candidate c = learner.ask();
    const ScreenResult r = learner.screen(c);
    if (k < 12) {
      ASSERT_TRUE(r.accepted);
    }
    if (!r.accepted && r.reason.rfind("wear screen", 0) == 0) {
      ++wear_rejections;
    }
    if (r.accepted) {
      learner.tell(c, synthetic_value(c.genes), synthetic_cost(c.genes));
    }
  }
  EXPECT_GT(wear_rejections, 0);
  EXPECT_EQ(learner.wear_rejected(), wear_rejections);
}

// continuing from a GA phase with the population's known speeds and costs, the wear screen
// acts from the first child: individual i (genes all −4.5 + 0.8 i) cost i, so children of
// the costly end are predicted above the median 5.5 and rejected before any tell; without
// the costs no child can be (fewer than wear_min_trials trials are known)
TEST(WearAwareDeal, InitialCostsLetTheScreenActFromTheFirstChild) {
  const SearchSpace space = uniform_box(kGenes, -5.0, 5.0, 0.02);
  std::vector<Eigen::VectorXd> population;
  std::vector<double> values;
  std::vector<double> costs;
  for (int i = 0; i < 12; ++i) {
    population.push_back(Eigen::VectorXd::Constant(kGenes, -4.5 + 0.8 * i));
    values.push_back(10.0 + i);
    costs.push_back(i);
  }
  const DealHistory history = DealHistory::of_individuals(
      {Eigen::VectorXd::Constant(kGenes, -0.1), Eigen::VectorXd::Constant(kGenes, 0.1)});
  WearAwareDealSettings s;
  s.deal.diversity_reference = 1;
  s.deal.screening = false;
  s.deal.tolerant_min_fraction = 1.0;
  WearAwareDeal with_costs(s, history, space, population, values, 2, costs);
  WearAwareDeal without(s, history, space, population, values, 2);
  // wear rejections while fewer than wear_min_trials = 12 trials of the learner's own are told
  const auto early_wear_rejections = [](WearAwareDeal& learner) {
    int early = 0;
    for (int k = 0; k < 30; ++k) {
      const Candidate c = learner.ask();
      const ScreenResult r = learner.screen(c);
      if (r.accepted) {
        learner.tell(c, 0.0, 0.0);
      } else if (learner.told() < 12) {
        ++early;
      }
    }
    return early;
  };
  EXPECT_GT(early_wear_rejections(with_costs), 0);
  EXPECT_EQ(early_wear_rejections(without), 0);
  EXPECT_THROW(WearAwareDeal(s, history, space, population, values, 2, {1.0}),
               std::invalid_argument);
  costs[3] = -1.0;
  EXPECT_THROW(WearAwareDeal(s, history, space, population, values, 2, costs),
               std::invalid_argument);
}

// impossible wear settings name their key
TEST(WearAwareDeal, RejectsImpossibleWearSettings) {
  const SearchSpace space = uniform_box(kGenes, -5.0, 5.0, 0.02);
  const DealHistory history = DealHistory::of_individuals(
      {Eigen::VectorXd::Constant(kGenes, -1.0), Eigen::VectorXd::Constant(kGenes, 1.0)});
  for (const auto& [key, value] : SettingsList{{"wear_quantile", 1.0},
                                               {"wear_neighbours", 0},
                                               {"wear_min_trials", 1},
                                               {"wear_max_rejections", 0}}) {
    try {
      make_learner("deal-wear", {{"diversity_reference", 4}, {key, value}}, space, {}, 1, history);
      ADD_FAILURE() << key << " = " << value << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace wearlab::deal
