#include "deal/learner_factory.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace wearlab::deal {
namespace {

// the factory knows exactly the nine names (the design's eight and deal-wear) and builds each by
// its name
TEST(LearnerFactory, BuildsEveryNamedLearner) {
  ASSERT_EQ(learner_names().size(), 9u);
  const SearchSpace space = uniform_box(20, 0.0, 1.0, 0.05);
  for (const auto& name : learner_names()) {
    const auto learner = make_learner(
        name, {}, space, {}, 1,
        DealHistory::of_individuals({Eigen::VectorXd::Zero(20), Eigen::VectorXd::Ones(20)}));
    EXPECT_EQ(learner->name(), name);
  }
}

// the factory builds a learner of every kind, which reports that kind; the names are the kinds
TEST(LearnerFactory, BuildsEveryKind) {
  const SearchSpace space = uniform_box(20, 0.0, 1.0, 0.05);
  ASSERT_EQ(learner_names().size(), kLearnerKinds.size());
  for (std::size_t i = 0; i < kLearnerKinds.size(); ++i) {
    const LearnerKind kind = kLearnerKinds[i];
    EXPECT_EQ(learner_names()[i], learner_kind_name(kind));
    LearnerExtras extras;
    extras.history =
        DealHistory::of_individuals({Eigen::VectorXd::Zero(20), Eigen::VectorXd::Ones(20)});
    EXPECT_EQ(make_learner(kind, {}, space, {}, 1, extras)->kind(), kind);
  }
}

// the name queries follow the kinds, and are false for an unknown name
TEST(LearnerFactory, NameQueriesFollowTheKinds) {
  EXPECT_TRUE(uses_history("deal-wear"));
  EXPECT_FALSE(uses_history("ga"));
  EXPECT_TRUE(has_population("ga"));
  EXPECT_FALSE(has_population("cmaes"));
  EXPECT_FALSE(uses_history("simulated-annealing"));
  EXPECT_FALSE(has_population("simulated-annealing"));
}

// an unknown name is an error listing the valid ones
TEST(LearnerFactory, UnknownNameListsTheValidOnes) {
  try {
    make_learner("simulated-annealing", {}, uniform_box(3, 0.0, 1.0, 0.1), {}, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("simulated-annealing"), std::string::npos);
    EXPECT_NE(what.find("bayesian-optimization"), std::string::npos);
  }
}

// deal without a history is an error; a history given as the thesis's deviation reference
// (σ only, seven individuals) is enough
TEST(LearnerFactory, DealNeedsAHistory) {
  const SearchSpace space = uniform_box(20, 0.0, 1.0, 0.05);
  EXPECT_THROW(make_learner("deal", {}, space, {}, 1), std::invalid_argument);
  DealHistory h;
  h.deviation_reference = Eigen::VectorXd::Constant(20, 0.1);
  const auto deal = make_learner("deal", {}, space, {}, 1, h);
  EXPECT_EQ(deal->name(), "deal");
}

// deal-wear takes the initial individuals' costs through the extras: one per individual with
// a known value, or an error
TEST(LearnerFactory, DealWearTakesInitialCostsThroughTheExtras) {
  const SearchSpace space = uniform_box(3, 0.0, 1.0, 0.05);
  LearnerExtras extras;
  extras.history = DealHistory::of_individuals({Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()});
  std::vector<Eigen::VectorXd> pop(12, Eigen::Vector3d::Constant(0.5));
  extras.initial_values.assign(12, 1.0);
  extras.initial_costs.assign(12, 0.01);
  const SettingsList settings = {{"diversity_reference", 1}};
  EXPECT_EQ(make_learner("deal-wear", settings, space, pop, 1, extras)->name(), "deal-wear");
  extras.initial_costs.assign(11, 0.01);
  EXPECT_THROW(make_learner("deal-wear", settings, space, pop, 1, extras), std::invalid_argument);
}

// an unknown key lists the valid keys; a key given twice is an error
TEST(LearnerFactory, UnknownKeyListsTheValidKeys) {
  try {
    make_learner("cmaes", {{"sigma", 0.2}}, uniform_box(3, 0.0, 1.0, 0.1), {}, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown setting sigma"), std::string::npos) << what;
    EXPECT_NE(what.find("sigma0, population_size, bound_margin"), std::string::npos) << what;
  }
  EXPECT_THROW(make_learner("cmaes", {{"sigma0", 0.2}, {"sigma0", 0.3}},
                            uniform_box(3, 0.0, 1.0, 0.1), {}, 1),
               std::invalid_argument);
  EXPECT_THROW(make_learner("ga", {{"population_size", 2.5}}, uniform_box(3, 0.0, 1.0, 0.1), {}, 1),
               std::invalid_argument);
}

}  // namespace
}  // namespace wearlab::deal
