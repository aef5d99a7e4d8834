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
  static const std::vector<std::string> names = {"deal",
                                                 "ga",
                                                 "hill-climbing",
                                                 "cmaes",
                                                 "one-plus-one-es",
                                                 "policy-gradient",
                                                 "bayesian-optimization",
                                                 "random-search",
                                                 "deal-wear"};
  return names;
}

bool uses_history(const std::string& name) {
  return name == "deal" || name == "deal-wear";
}

bool has_population(const std::string& name) {
  return uses_history(name) || name == "ga";
}

std::unique_ptr<Learner> make_learner(const std::string& name, const SettingsList& settings,
                                      const SearchSpace& space,
                                      const std::vector<Eigen::VectorXd>& initial_population,
                                      std::uint64_t seed, const LearnerExtras& extras) {
  const auto& pop = initial_population;
  const auto& values = extras.initial_values;
  if (name == "deal") {
    const DealSettings s = parse_deal_settings(settings);
    if (!extras.history) {
      throw std::invalid_argument(
          "deal: no Database History given, expected static-reference individuals or a "
          "deviation reference (DealHistory)");
    }
    return std::make_unique<GeneticLearner>(s, *extras.history, space, pop, values, seed);
  }
  if (name == "deal-wear") {
    const WearAwareDealSettings s = parse_wear_aware_deal_settings(settings);
    if (!extras.history) {
      throw std::invalid_argument(
          "deal-wear: no Database History given, expected static-reference individuals or a "
          "deviation reference (DealHistory)");
    }
    return std::make_unique<WearAwareDeal>(s, *extras.history, space, pop, values, seed,
                                           extras.initial_costs);
  }
  if (name == "ga") {
    return std::make_unique<GeneticLearner>(parse_ga_settings(settings), space, pop, values, seed);
  }
  if (name == "hill-climbing") {
    return std::make_unique<HillClimber>(parse_hill_climbing_settings(settings), space, pop, values,
                                         seed);
  }
  if (name == "cmaes") {
    return std::make_unique<Cmaes>(parse_cmaes_settings(settings), space, pop, values, seed);
  }
  if (name == "one-plus-one-es") {
    return std::make_unique<OnePlusOneEs>(parse_one_plus_one_es_settings(settings), space, pop,
                                          values, seed);
  }
  if (name == "policy-gradient") {
    return std::make_unique<PolicyGradient>(parse_policy_gradient_settings(settings), space, pop,
                                            values, seed);
  }
  if (name == "bayesian-optimization") {
    return std::make_unique<BayesianOptimization>(parse_bayesian_optimization_settings(settings),
                                                  space, pop, values, seed);
  }
  if (name == "random-search") {
    return std::make_unique<RandomSearch>(parse_random_search_settings(settings), space, pop,
                                          values, seed);
  }
  std::string valid;
  for (const auto& n : learner_names()) {
    valid += (valid.empty() ? "" : ", ") + n;
  }
  throw std::invalid_argument("unknown learner '" + name + "', expected one of: " + valid);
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
