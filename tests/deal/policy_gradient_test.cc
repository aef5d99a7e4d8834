#include "deal/policy_gradient.h"

#include <gtest/gtest.h>

namespace wearlab::deal {
namespace {

// the three-average rule by hand: gene 1 Avg₊ = 4.5, Avg₋ = 1 → 3.5; gene 2 Avg₀ = 3 ties
// Avg₊ = 3, so A = Avg₊ − Avg₋ = −1; gene 3 Avg₀ = 4.5 beats both → 0
TEST(PolicyGradient, DirectionMatchesHandComputedAverages) {
  Eigen::MatrixXi signs(3, 4);
  signs << 1, -1, 0, 1,  //
      0, 0, 1, -1,       //
      0, 1, -1, 0;
  const Eigen::Vector4d values(5.0, 1.0, 3.0, 4.0);
  const Eigen::VectorXd a = policy_gradient_direction(signs, values);
  EXPECT_DOUBLE_EQ(a[0], 3.5);
  EXPECT_DOUBLE_EQ(a[1], -1.0);
  EXPECT_DOUBLE_EQ(a[2], 0.0);
}

// t policies sit at θ + {−ε, 0, +ε} per gene; after them θ moves by η steps along A / |A|
TEST(PolicyGradient, IterationMovesEtaAlongTheNormalisedDirection) {
  PolicyGradientSettings s;
  s.policies_per_iteration = 6;
  const SearchSpace space = uniform_box(2, -50.0, 50.0, 0.01);  // step 1
  PolicyGradient pg(s, space, {Eigen::Vector2d(1.0, -1.0)}, {0.0}, 4);
  Eigen::MatrixXi signs(2, 6);
  Eigen::VectorXd values(6);
  for (int k = 0; k < 6; ++k) {
    const Candidate c = pg.ask();
    pg.screen(c);
    const Eigen::Vector2d offset = c.genes - Eigen::Vector2d(1.0, -1.0);
    for (int j = 0; j < 2; ++j) {
      ASSERT_TRUE(offset[j] == -1.0 || offset[j] == 0.0 || offset[j] == 1.0);
      signs(j, k) = static_cast<int>(offset[j]);
    }
    values[k] = 3.0 * offset[0] - offset[1] + 0.1 * k;
    pg.tell(c, values[k]);
  }
  const Eigen::VectorXd a = policy_gradient_direction(signs, values);
  const Eigen::Vector2d expected =
      Eigen::Vector2d(1.0, -1.0) +
      (a.norm() > 0 ? Eigen::Vector2d(2.0 * a / a.norm()) : Eigen::Vector2d::Zero());
  EXPECT_LT((pg.policy() - expected).norm(), 1e-12);
}

}  // namespace
}  // namespace wearlab::deal
