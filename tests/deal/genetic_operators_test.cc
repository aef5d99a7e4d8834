#include "deal/genetic_operators.h"

#include <cmath>
#include <map>
#include <set>
#include <utility>

#include <gtest/gtest.h>

namespace wearlab::deal {
namespace {

// the wheel gives each individual its share of the total weight (speeds 10, 20, 30, 40 cm/s)
TEST(GeneticOperators, RouletteProbabilitiesAreSharesOfTotalSpeed) {
  const Eigen::Vector4d speeds(10.0, 20.0, 30.0, 40.0);
  const Eigen::VectorXd p = roulette_probabilities(roulette_weights(speeds));
  EXPECT_DOUBLE_EQ(p[0], 0.1);
  EXPECT_DOUBLE_EQ(p[1], 0.2);
  EXPECT_DOUBLE_EQ(p[2], 0.3);
  EXPECT_DOUBLE_EQ(p[3], 0.4);
}

// negative fitness (negated test functions) is windowed: value minus the smallest
TEST(GeneticOperators, RouletteWeightsWindowNegativeFitness) {
  const Eigen::Vector3d fitness(-3.0, -1.0, -2.0);
  EXPECT_EQ(roulette_weights(fitness), Eigen::Vector3d(0.0, 2.0, 1.0));
  EXPECT_EQ(roulette_probabilities(Eigen::Vector3d::Zero()), Eigen::Vector3d::Constant(1.0 / 3.0));
}

// parent frequencies match the hand-computed wheel: P(first = i) = w_i / W and
// P(second = j) = Σ_i P(first = i) w_j / (W − w_i), and the two are never the same
TEST(GeneticOperators, ParentFrequenciesMatchHandComputedWheel) {
  const Eigen::Vector4d w(1.0, 2.0, 3.0, 4.0);
  Rng rng(2024);
  const int draws = 200000;
  std::map<int, int> first;
  std::map<int, int> second;
  for (int k = 0; k < draws; ++k) {
    const auto [a, b] = select_parents(w, rng);
    ASSERT_NE(a, b);
    ++first[a];
    ++second[b];
  }
  // hand-computed: second parent j = 3 (w = 4): 0.1·4/9 + 0.2·4/8 + 0.3·4/7 = 0.315873
  const double second_expected[4] = {0.1 * 0 + 0.2 * 1 / 8 + 0.3 * 1 / 7 + 0.4 * 1 / 6,
                                     0.1 * 2 / 9 + 0.3 * 2 / 7 + 0.4 * 2 / 6,
                                     0.1 * 3 / 9 + 0.2 * 3 / 8 + 0.4 * 3 / 6, 0.315873};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(first[i] / static_cast<double>(draws), w[i] / 10.0, 0.005);
    EXPECT_NEAR(second[i] / static_cast<double>(draws), second_expected[i], 0.005);
  }
}

// a zero-weight individual is never drawn while others have weight
TEST(GeneticOperators, ZeroWeightIsNeverDrawnFirst) {
  const Eigen::Vector3d w(0.0, 1.0, 1.0);
  Rng rng(1);
  for (int k = 0; k < 1000; ++k) {
    EXPECT_NE(roulette_draw(w, rng), 0);
  }
}

// every gene of the child comes from one parent in the pattern one | two | one, with
// non-empty segments, and each of the (n-1)(n-2)/2 cut pairs occurs equally often
TEST(GeneticOperators, TwoPointCrossoverGivesThreeSegments) {
  const int n = 6;
  const Eigen::VectorXd one = Eigen::VectorXd::LinSpaced(n, 1.0, 6.0);
  const Eigen::VectorXd two = -one;
  Rng rng(9);
  std::map<std::pair<int, int>, int> pairs;
  const int draws = 50000;
  for (int k = 0; k < draws; ++k) {
    const Crossover c = two_point_crossover(one, two, rng);
    ASSERT_GE(c.first_cut, 1);
    ASSERT_LT(c.first_cut, c.second_cut);
    ASSERT_LE(c.second_cut, n - 1);
    for (int g = 0; g < n; ++g) {
      const bool middle = g >= c.first_cut && g < c.second_cut;
      ASSERT_EQ(c.child[g], middle ? two[g] : one[g]);
    }
    ++pairs[{c.first_cut, c.second_cut}];
  }
  ASSERT_EQ(pairs.size(), 10u);  // (6-1)(6-2)/2
  for (const auto& [cut, count] : pairs) {
    EXPECT_NEAR(count / static_cast<double>(draws), 0.1, 0.01);
  }
}

// gene g's twelve constants are step_g × {−6..−1, 1..6}
TEST(GeneticOperators, MutationConstantsAreSignedMultiplesOfTheStep) {
  const Eigen::MatrixXd c = mutation_constants(Eigen::Vector2d(0.5, 2.0), 12, 1.0);
  ASSERT_EQ(c.cols(), 12);
  const double expected[12] = {-6, -5, -4, -3, -2, -1, 1, 2, 3, 4, 5, 6};
  for (int k = 0; k < 12; ++k) {
    EXPECT_DOUBLE_EQ(c(0, k), 0.5 * expected[k]);
    EXPECT_DOUBLE_EQ(c(1, k), 2.0 * expected[k]);
  }
}

// 82 % of children are mutated; a mutated child of 20 genes has 5 genes changed on average,
// each by one of its constants, and the other genes untouched
TEST(GeneticOperators, MutationCountsMatchTheProbabilities) {
  const int n = 20;
  const Eigen::VectorXd step = Eigen::VectorXd::LinSpaced(n, 0.1, 2.0);
  const Eigen::MatrixXd constants = mutation_constants(step, 12, 1.0);
  const Eigen::VectorXd child = Eigen::VectorXd::Zero(n);
  Rng rng(77);
  const int draws = 20000;
  int mutated = 0;
  long genes = 0;
  for (int k = 0; k < draws; ++k) {
    const Mutation m = mutate(child, constants, {0.82, 0.25, 0}, rng);
    int changed = 0;
    for (int g = 0; g < n; ++g) {
      if (m.genes[g] != 0.0) {
        ++changed;
        bool is_constant = false;
        for (int j = 0; j < 12; ++j) {
          is_constant = is_constant || m.genes[g] == constants(g, j);
        }
        ASSERT_TRUE(is_constant);
      }
    }
    ASSERT_EQ(changed, m.mutated_genes);
    ASSERT_TRUE(m.mutated || changed == 0);
    mutated += m.mutated ? 1 : 0;
    genes += m.mutated ? m.mutated_genes : 0;
  }
  EXPECT_NEAR(mutated / static_cast<double>(draws), 0.82, 0.01);
  EXPECT_NEAR(genes / static_cast<double>(mutated), 5.0, 0.08);
}

// with an exact gene count, every mutated child has exactly that many distinct genes changed
TEST(GeneticOperators, ExactGeneCountMutatesExactlyThatMany) {
  const Eigen::MatrixXd constants = mutation_constants(Eigen::VectorXd::Ones(20), 12, 1.0);
  Rng rng(5);
  for (int k = 0; k < 2000; ++k) {
    const Mutation m = mutate(Eigen::VectorXd::Zero(20), constants, {1.0, 0.25, 5}, rng);
    ASSERT_TRUE(m.mutated);
    ASSERT_EQ(m.mutated_genes, 5);
    ASSERT_EQ((m.genes.array() != 0.0).count(), 5);
  }
}

// the tolerant threshold sets a gene outside the safe region to the region's value
TEST(GeneticOperators, ClampToRegionSetsOutlyingGenesToTheBound) {
  const auto [genes, moved] = clamp_to_region(Eigen::Vector3d(-1.0, 0.5, 3.0),
                                              Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  EXPECT_EQ(genes, Eigen::Vector3d(0.0, 0.5, 1.0));
  EXPECT_EQ(moved, 2);
}

}  // namespace
}  // namespace wearlab::deal
