#include "deal/learner_factory.h"

#include <stdexcept>

#include "deal/bayesian_optimization.h"
#include "deal/cmaes.h"
#include "deal/genetic_learner.h"
#include "deal/hill_climber.h"
#include "deal/one_plus_one_es.h"
#include "deal/policy_gradient.h"
#include "deal/random_search.h"
#include "deal/wear_aware_deal.h"

namespace wearlab::deal {

const std::vector<std::string>& learner_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (LearnerKind kind : kLearnerKinds) out.emplace_back(learner_kind_name(kind));
    return out;
  }();
  return names;
}

bool uses_history(const std::string& name) {
  const std::optional<LearnerKind> kind = find_learner_kind(name);
  return kind && uses_history(*kind);
}

bool has_population(const std::string& name) {
  const std::optional<LearnerKind> kind = find_learner_kind(name);
  return kind && has_population(*kind);
}

namespace {

// DEAL's Database History, or an error naming the learner that needs it
const DealHistory& required_history(LearnerKind kind, const LearnerExtras& extras) {
  if (!extras.history) {
    throw std::invalid_argument(std::string(learner_kind_name(kind)) +
                                ": no Database History given, expected static-reference "
                                "individuals or a deviation reference (DealHistory)");
  }
  return *extras.history;
}

}  // namespace

std::unique_ptr<Learner> make_learner(LearnerKind kind, const SettingsList& settings,
                                      const SearchSpace& space,
                                      const std::vector<Eigen::VectorXd>& initial_population,
                                      std::uint64_t seed, const LearnerExtras& extras) {
  const auto& pop = initial_population;
  const auto& values = extras.initial_values;
  switch (kind) {
    case LearnerKind::kDeal: {
      const DealSettings s = parse_deal_settings(settings);
      return std::make_unique<GeneticLearner>(s, required_history(kind, extras), space, pop, values,
                                              seed);
    }
    case LearnerKind::kDealWear: {
      const WearAwareDealSettings s = parse_wear_aware_deal_settings(settings);
      return std::make_unique<WearAwareDeal>(s, required_history(kind, extras), space, pop, values,
                                             seed, extras.initial_costs);
    }
    case LearnerKind::kGa:
      return std::make_unique<GeneticLearner>(parse_ga_settings(settings), space, pop, values,
                                              seed);
    case LearnerKind::kHillClimbing:
      return std::make_unique<HillClimber>(parse_hill_climbing_settings(settings), space, pop,
                                           values, seed);
    case LearnerKind::kCmaes:
      return std::make_unique<Cmaes>(parse_cmaes_settings(settings), space, pop, values, seed);
    case LearnerKind::kOnePlusOneEs:
      return std::make_unique<OnePlusOneEs>(parse_one_plus_one_es_settings(settings), space, pop,
                                            values, seed);
    case LearnerKind::kPolicyGradient:
      return std::make_unique<PolicyGradient>(parse_policy_gradient_settings(settings), space, pop,
                                              values, seed);
    case LearnerKind::kBayesianOptimization:
      return std::make_unique<BayesianOptimization>(parse_bayesian_optimization_settings(settings),
                                                    space, pop, values, seed);
    case LearnerKind::kRandomSearch:
      return std::make_unique<RandomSearch>(parse_random_search_settings(settings), space, pop,
                                            values, seed);
  }
  throw std::logic_error("make_learner: a LearnerKind without a learner");
}

std::unique_ptr<Learner> make_learner(const std::string& name, const SettingsList& settings,
                                      const SearchSpace& space,
                                      const std::vector<Eigen::VectorXd>& initial_population,
                                      std::uint64_t seed, const LearnerExtras& extras) {
  return make_learner(parse_learner_kind(name), settings, space, initial_population, seed, extras);
}

std::unique_ptr<Learner> make_learner(const std::string& name, const SettingsList& settings,
                                      const SearchSpace& space,
                                      const std::vector<Eigen::VectorXd>& initial_population,
                                      std::uint64_t seed, const DealHistory& history) {
  LearnerExtras extras;
  extras.history = history;
  return make_learner(name, settings, space, initial_population, seed, extras);
}

}  // namespace wearlab::deal
