#include "deal/cmaes.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "deal/function_optimization.h"

namespace wearlab::deal {
namespace {

// the defaults for n = 10 equal Hansen's tutorial Table 1 worked out by hand:
// λ = 4 + ⌊3 ln 10⌋ = 10, μ = 5, w_i ∝ ln 5.5 − ln i, μ_eff = 3.1673
TEST(Cmaes, DefaultConstantsMatchHansenTable1) {
  const SearchSpace space = uniform_box(10, -5.0, 5.0, 0.02);
  const Cmaes es(CmaesSettings{}, space, {}, {}, 1);
  EXPECT_EQ(es.lambda(), 10);
  EXPECT_EQ(es.mu(), 5);
  EXPECT_NEAR(es.mu_eff(), 3.1672992814107017, 1e-12);
  EXPECT_NEAR(es.c_sigma(), 0.28442858794636744, 1e-12);
  EXPECT_NEAR(es.d_sigma(), 1.2844285879463675, 1e-12);
  EXPECT_NEAR(es.c_c(), 0.29499038303562225, 1e-12);
  EXPECT_NEAR(es.c_1(), 0.015283824524751714, 1e-12);
  EXPECT_NEAR(es.c_mu(), 0.02015428276120837, 1e-12);
}

FunctionRunResult run(const std::string& function, std::uint64_t seed, int budget) {
  FunctionRunOptions o;
  o.learner = "cmaes";
  o.function = function;
  o.dimension = 10;
  o.budget = budget;
  o.seed = seed;
  o.target = 1e-8;
  return run_on_test_function(o);
}

// the 10-D sphere reaches 1e-8 within 2000 evaluations (Hansen's defaults need about
// 1.5e3 from a start of norm ~9; docs/learners.md gives the published figure)
TEST(Cmaes, SphereIn10DReaches1e8Within2000Evaluations) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const FunctionRunResult r = run("sphere", seed, 2000);
    ASSERT_TRUE(r.evaluations_to_target.has_value()) << "seed " << seed;
    EXPECT_LE(*r.evaluations_to_target, 2000);
  }
}

// the 10-D ellipsoid (conditioning 1e6) reaches 1e-8 within 8000 evaluations (about 6e3
// expected: docs/learners.md)
TEST(Cmaes, EllipsoidIn10DReaches1e8Within8000Evaluations) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const FunctionRunResult r = run("ellipsoid", seed, 8000);
    ASSERT_TRUE(r.evaluations_to_target.has_value()) << "seed " << seed;
    EXPECT_LE(*r.evaluations_to_target, 8000);
  }
}

// with the optimum outside the box every candidate stays inside and the search converges to
// the nearest corner
TEST(Cmaes, ConvergesToTheBoundWhenTheOptimumIsOutside) {
  const SearchSpace space = uniform_box(4, -5.0, 5.0, 0.02);
  Cmaes es(CmaesSettings{}, space, {Eigen::VectorXd::Zero(4)}, {}, 3);
  for (int k = 0; k < 1500; ++k) {
    const Candidate c = es.ask();
    ASSERT_TRUE(space.contains(c.genes));
    es.screen(c);
    es.tell(c, -(c.genes.array() - 7.0).square().sum());
  }
  EXPECT_LT((es.best().genes.array() - 5.0).abs().maxCoeff(), 1e-3);
  EXPECT_EQ(es.eigendecomposition_failures(), 0);
  EXPECT_EQ(es.sigma_capped(), 0);
}

// on a normal run (the 20-gene box of a study, a sphere around an inside optimum) σ stays far
// below its cap and every eigendecomposition succeeds
TEST(Cmaes, NormalRunNeverCapsSigmaNorFailsADecomposition) {
  const SearchSpace space = uniform_box(20, 0.0, 1.0, 0.05);
  Cmaes es(CmaesSettings{}, space, {}, {}, 5);
  double largest_sigma = es.sigma();
  for (int k = 0; k < 3000; ++k) {
    const Candidate c = es.ask();
    es.screen(c);
    es.tell(c, -(c.genes.array() - 0.3).square().sum());
    largest_sigma = std::max(largest_sigma, es.sigma());
  }
  EXPECT_GT(es.generation(), 100);
  EXPECT_LT(largest_sigma, 0.1 * kCmaesMaxSigma);
  EXPECT_EQ(es.sigma_capped(), 0);
  EXPECT_EQ(es.eigendecomposition_failures(), 0);
}

// a good covariance is decomposed into C = B D² Bᵀ
TEST(Cmaes, RefreshDecomposesAGoodCovariance) {
  Eigen::MatrixXd cov(2, 2);
  cov << 4.0, 1.0, 1.0, 3.0;
  const Eigen::MatrixXd original = cov;
  Eigen::MatrixXd basis = Eigen::MatrixXd::Identity(2, 2);
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(2);
  ASSERT_TRUE(refresh_eigendecomposition(cov, basis, scale));
  EXPECT_EQ(cov, original);
  EXPECT_LT((basis * scale.cwiseAbs2().asDiagonal() * basis.transpose() - original).norm(), 1e-12);
}

// a covariance holding a NaN fails: the last decomposition is kept and C is reset from it
TEST(Cmaes, RefreshKeepsTheLastDecompositionOnFailure) {
  Eigen::MatrixXd cov(2, 2);
  cov << 4.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
      3.0;
  Eigen::MatrixXd basis(2, 2);
  basis << std::sqrt(0.5), -std::sqrt(0.5), std::sqrt(0.5), std::sqrt(0.5);
  Eigen::VectorXd scale(2);
  scale << 2.0, 0.5;
  const Eigen::MatrixXd basis_before = basis;
  const Eigen::VectorXd scale_before = scale;
  EXPECT_FALSE(refresh_eigendecomposition(cov, basis, scale));
  EXPECT_EQ(basis, basis_before);
  EXPECT_EQ(scale, scale_before);
  // B D² Bᵀ written out: ((4 + 0.25) / 2, (4 - 0.25) / 2; (4 - 0.25) / 2, (4 + 0.25) / 2)
  ASSERT_TRUE(cov.allFinite());
  EXPECT_NEAR(cov(0, 0), 2.125, 1e-12);
  EXPECT_NEAR(cov(0, 1), 1.875, 1e-12);
  EXPECT_NEAR(cov(1, 0), 1.875, 1e-12);
  EXPECT_NEAR(cov(1, 1), 2.125, 1e-12);
}

}  // namespace
}  // namespace wearlab::deal
