#pragma once
/// The learners the factory builds, as a closed set: `LearnerKind` inside wearlab, the names
/// ("deal", "cmaes", ...) only at the edges (study specs, the command line, CSV and JSON).

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace wearlab::deal {

/// One learner of the factory (learner_factory.h).
enum class LearnerKind {
  kDeal,                  ///< "deal": the thesis's DEAL, a GA screened by its history
  kGa,                    ///< "ga": the standard genetic algorithm
  kHillClimbing,          ///< "hill-climbing"
  kCmaes,                 ///< "cmaes": CMA-ES
  kOnePlusOneEs,          ///< "one-plus-one-es": the (1+1)-ES with the 1/5th rule
  kPolicyGradient,        ///< "policy-gradient"
  kBayesianOptimization,  ///< "bayesian-optimization"
  kRandomSearch,          ///< "random-search"
  kDealWear,              ///< "deal-wear": DEAL with a wear screen
};

/// Every learner kind, in the factory's order (the order of `learner_names()`).
inline constexpr std::array<LearnerKind, 9> kLearnerKinds = {LearnerKind::kDeal,
                                                             LearnerKind::kGa,
                                                             LearnerKind::kHillClimbing,
                                                             LearnerKind::kCmaes,
                                                             LearnerKind::kOnePlusOneEs,
                                                             LearnerKind::kPolicyGradient,
                                                             LearnerKind::kBayesianOptimization,
                                                             LearnerKind::kRandomSearch,
                                                             LearnerKind::kDealWear};

/// The factory name of `kind`, e.g. "hill-climbing".
std::string_view learner_kind_name(LearnerKind kind);

/// The kind called `name`, or nullopt when no learner has that name.
std::optional<LearnerKind> find_learner_kind(std::string_view name);

/// The kind called `name`.
/// @throws std::invalid_argument "unknown learner 'NAME', expected one of: deal, ga, ..."
LearnerKind parse_learner_kind(std::string_view name);

/// Whether learners of `kind` need DEAL's Database History (`deal`, `deal-wear`).
bool uses_history(LearnerKind kind);

/// Whether learners of `kind` keep a population whose size is the `population_size` setting
/// (`deal`, `deal-wear`, `ga`).
bool has_population(LearnerKind kind);

}  // namespace wearlab::deal
