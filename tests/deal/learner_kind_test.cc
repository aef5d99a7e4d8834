#include "deal/learner_kind.h"

#include <set>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace wearlab::deal {
namespace {

// every kind has its own name, and parsing the name gives the kind back
TEST(LearnerKind, NamesAreDistinctAndParseBack) {
  std::set<std::string> names;
  for (LearnerKind kind : kLearnerKinds) {
    const std::string name(learner_kind_name(kind));
    EXPECT_TRUE(names.insert(name).second) << name;
    EXPECT_EQ(parse_learner_kind(name), kind);
    EXPECT_EQ(find_learner_kind(name), kind);
  }
  EXPECT_EQ(names.size(), 9u);
  EXPECT_EQ(learner_kind_name(LearnerKind::kDeal), "deal");
  EXPECT_EQ(learner_kind_name(LearnerKind::kDealWear), "deal-wear");
  EXPECT_EQ(learner_kind_name(LearnerKind::kHillClimbing), "hill-climbing");
}

// an unknown name is not found, and parsing it throws naming it and listing the known names
TEST(LearnerKind, UnknownNameIsRejectedWithTheKnownOnes) {
  EXPECT_FALSE(find_learner_kind("Deal").has_value());
  try {
    parse_learner_kind("simulated-annealing");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "unknown learner 'simulated-annealing', expected one of: deal, ga, "
                 "hill-climbing, cmaes, one-plus-one-es, policy-gradient, bayesian-optimization, "
                 "random-search, deal-wear");
  }
}

// only the DEAL kinds need a history; they and the GA keep a population
TEST(LearnerKind, HistoryAndPopulationKinds) {
  for (LearnerKind kind : kLearnerKinds) {
    const bool deal = kind == LearnerKind::kDeal || kind == LearnerKind::kDealWear;
    EXPECT_EQ(uses_history(kind), deal) << learner_kind_name(kind);
    EXPECT_EQ(has_population(kind), deal || kind == LearnerKind::kGa) << learner_kind_name(kind);
  }
}

}  // namespace
}  // namespace wearlab::deal
