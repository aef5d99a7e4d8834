#pragma once
/// Building any learner by name from the key/value settings of a study spec.
///
/// Names: deal, ga, hill-climbing, cmaes, one-plus-one-es, policy-gradient,
/// bayesian-optimization, random-search, deal-wear (DEAL with a wear screen: it uses the cost
/// told with Learner::tell(candidate, value, cost)).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deal/deal_history.h"
#include "deal/learner.h"
#include "deal/learner_kind.h"
#include "deal/settings_reader.h"

namespace wearlab::deal {

/// Every learner name the factory knows, in the order above.
const std::vector<std::string>& learner_names();

/// `uses_history(kind)` of the learner called `name`; false for an unknown name.
bool uses_history(const std::string& name);

/// `has_population(kind)` of the learner called `name`; false for an unknown name.
bool has_population(const std::string& name);

/// What a learner may be given beyond the common arguments.
struct LearnerExtras {
  /// Known values (speeds) of the initial population, one each; empty: the learner asks for
  /// them first.
  std::vector<double> initial_values;
  /// The robot life [-] the initial individuals with known values used, one each (empty:
  /// unknown); used by `deal-wear`'s wear model, ignored by the others.
  std::vector<double> initial_costs;
  /// DEAL's Database History (required for `deal` and `deal-wear`, ignored by the others).
  std::optional<DealHistory> history;
};

/// Builds a learner of `kind` with `settings` over `space`, starting from `initial_population`
/// (may be empty: see each learner) and seeded with `seed`. Throws std::invalid_argument for an
/// unknown setting key (listing the valid ones), an impossible value, or `deal` without a
/// history.
std::unique_ptr<Learner> make_learner(LearnerKind kind, const SettingsList& settings,
                                      const SearchSpace& space,
                                      const std::vector<Eigen::VectorXd>& initial_population,
                                      std::uint64_t seed, const LearnerExtras& extras = {});

/// As make_learner(parse_learner_kind(name), ...): also throws std::invalid_argument for an
/// unknown name (listing the valid ones).
std::unique_ptr<Learner> make_learner(const std::string& name, const SettingsList& settings,
                                      const SearchSpace& space,
                                      const std::vector<Eigen::VectorXd>& initial_population,
                                      std::uint64_t seed, const LearnerExtras& extras = {});

/// As make_learner, with DEAL's history given directly.
std::unique_ptr<Learner> make_learner(const std::string& name, const SettingsList& settings,
                                      const SearchSpace& space,
                                      const std::vector<Eigen::VectorXd>& initial_population,
                                      std::uint64_t seed, const DealHistory& history);

}  // namespace wearlab::deal
