#include "deal/hill_climber.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/SVD>

#include "deal/function_optimization.h"

namespace wearlab::deal {
namespace {

// the counted constant sweeps up to its maximum and down to its minimum alternately: with
// L = 4, min 1 and max 3 steps (step 1) every gene moves by 1, 1.5, 2, 2.5, 3, 2.5, 2, 1.5, 1,
// 1.5 in turn, each with a sign of its own
TEST(HillClimber, CounterSweepsUpAndDownAlternately) {
  HillClimbingSettings s;
  s.sweep_length = 4;
  s.min_steps = 1.0;
  s.max_steps = 3.0;
  const SearchSpace space = uniform_box(3, -50.0, 50.0, 0.01);  // step 1
  HillClimber hc(s, space, {Eigen::Vector3d::Zero()}, {100.0}, 1);
  const double expected[] = {1, 1.5, 2, 2.5, 3, 2.5, 2, 1.5, 1, 1.5};
  for (const double e : expected) {
    const Candidate c = hc.ask();
    ASSERT_TRUE(hc.screen(c).accepted);
    EXPECT_EQ(c.genes.cwiseAbs(), Eigen::Vector3d::Constant(e));
    hc.tell(c, 0.0);  // never faster: the current individual stays
  }
  EXPECT_EQ(hc.current(), Eigen::Vector3d::Zero());
}

// each gene's constants come from its own minimum and maximum arrays (step-scaled per gene)
TEST(HillClimber, EachGeneUsesItsOwnArrays) {
  HillClimbingSettings s;
  s.sweep_length = 2;
  s.min_steps = 1.0;
  s.max_steps = 2.0;
  SearchSpace space = uniform_box(3, -50.0, 50.0, 0.01);
  space.step = Eigen::Vector3d(1.0, 2.0, 4.0);
  HillClimber hc(s, space, {Eigen::Vector3d::Zero()}, {100.0}, 1);
  const double count[] = {1.0, 1.5, 2.0};
  for (const double k : count) {
    const Candidate c = hc.ask();
    hc.screen(c);
    EXPECT_EQ(c.genes.cwiseAbs(), Eigen::Vector3d(k * 1.0, k * 2.0, k * 4.0));
    hc.tell(c, 0.0);
  }
}

// a faster candidate becomes the current individual, and later perturbations start from it
TEST(HillClimber, FasterCandidateReplacesTheCurrent) {
  HillClimbingSettings s;
  s.sweep_length = 4;
  s.min_steps = 1.0;
  s.max_steps = 3.0;
  const SearchSpace space = uniform_box(2, -50.0, 50.0, 0.01);
  HillClimber hc(s, space, {Eigen::Vector2d::Zero()}, {10.0}, 1);
  Candidate first = hc.ask();  // ±1 per gene
  hc.screen(first);
  hc.tell(first, 11.0);
  EXPECT_EQ(hc.current(), first.genes);
  const Candidate second = hc.ask();  // ±1.5 from the new current
  EXPECT_EQ((second.genes - first.genes).cwiseAbs(), Eigen::Vector2d::Constant(1.5));
}

// the perturbations of successive candidates span the whole gene space, not one line: the
// 40 differences candidate − current of a 5-gene climber have rank 5, with the smallest
// singular value far from zero
TEST(HillClimber, CandidatesAreNotCollinear) {
  const SearchSpace space = uniform_box(5, -50.0, 50.0, 0.01);
  HillClimber hc(HillClimbingSettings{}, space, {Eigen::VectorXd::Zero(5)}, {100.0}, 3);
  Eigen::MatrixXd directions(5, 40);
  for (int k = 0; k < 40; ++k) {
    const Candidate c = hc.ask();
    hc.screen(c);
    directions.col(k) = (c.genes - hc.current()).normalized();
    hc.tell(c, 0.0);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(directions);
  const Eigen::VectorXd sv = svd.singularValues();
  EXPECT_GT(sv[1] / sv[0], 0.3);
  EXPECT_GT(sv[4] / sv[0], 0.3);
}

// with genes_per_step = 1 one gene is perturbed at a time, cycling through the genes
TEST(HillClimber, SingleGeneModeCyclesThroughGenes) {
  HillClimbingSettings s;
  s.sweep_length = 4;
  s.min_steps = 1.0;
  s.max_steps = 3.0;
  s.genes_per_step = 1;
  const SearchSpace space = uniform_box(3, -50.0, 50.0, 0.01);
  HillClimber hc(s, space, {Eigen::Vector3d::Zero()}, {10.0}, 1);
  const Eigen::Vector3d expected[] = {{1, 0, 0}, {0, 1.5, 0}, {0, 0, 2}, {2.5, 0, 0}};
  for (const auto& e : expected) {
    const Candidate c = hc.ask();
    hc.screen(c);
    EXPECT_EQ(c.genes.cwiseAbs(), e);
    hc.tell(c, 0.0);
  }
}

// perturbations beyond the box are clamped and flagged
TEST(HillClimber, ClampsAtTheBox) {
  HillClimbingSettings s;
  s.sweep_length = 2;
  s.min_steps = 10.0;
  s.max_steps = 20.0;
  const SearchSpace space = uniform_box(2, -5.0, 5.0, 0.1);  // step 1
  HillClimber hc(s, space, {Eigen::Vector2d(0.0, 0.0)}, {10.0}, 1);
  const Candidate c = hc.ask();  // ±10 steps on both genes
  EXPECT_TRUE(c.clamped);
  EXPECT_EQ(c.genes.cwiseAbs(), Eigen::Vector2d(5.0, 5.0));
}

// a minimum array of zero (a trial of the current individual itself) is an impossible
// setting naming min_steps
TEST(HillClimber, RejectsAZeroMinimum) {
  HillClimbingSettings s;
  s.min_steps = 0.0;
  try {
    HillClimber(s, uniform_box(2, -5.0, 5.0, 0.1), {}, {}, 1);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("min_steps = 0"), std::string::npos) << e.what();
  }
}

// a maximum array not above the minimum is an impossible setting naming max_steps
TEST(HillClimber, RejectsMaximumBelowMinimum) {
  HillClimbingSettings s;
  s.min_steps = 2.0;
  s.max_steps = 1.0;
  try {
    HillClimber(s, uniform_box(2, -5.0, 5.0, 0.1), {}, {}, 1);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_steps"), std::string::npos) << e.what();
  }
}

// issue 11's target: on the 10-D sphere from a uniform random start, budget 2000, the median
// best value over seeds 1-10 is below 1e-2 (the former line search stalled at the start's
// squared distance from its line: f = 46-72 on seeds 1-3)
TEST(HillClimber, TenDimensionalSphereMedianBelow1em2In2000) {
  std::vector<double> best;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    FunctionRunOptions o;
    o.learner = "hill-climbing";
    o.function = "sphere";
    o.dimension = 10;
    o.budget = 2000;
    o.seed = seed;
    best.push_back(run_on_test_function(o).best_value);
  }
  std::sort(best.begin(), best.end());
  EXPECT_LT(0.5 * (best[4] + best[5]), 1e-2);
}

}  // namespace
}  // namespace wearlab::deal
