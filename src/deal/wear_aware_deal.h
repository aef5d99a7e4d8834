#pragma once
/// A wear-aware DEAL (`deal-wear`): DEAL (genetic_learner.h) whose Domain Range Prover also
/// screens each child by its predicted wear. The robot life each trial used (the cost told
/// with Learner::tell(candidate, value, cost)) is kept with the trial's genes; a child's
/// predicted cost is the mean cost of its `wear_neighbours` nearest trials (Euclidean distance
/// in box-normalised genes, ties to the earlier trial). Once `wear_min_trials` trials have a
/// cost, a child whose predicted cost exceeds the `wear_quantile` quantile of the costs seen
/// (linear interpolation between order statistics) is rejected without a trial. Each wear
/// rejection in a row raises that quantile linearly, reaching 1 (the largest cost seen, which
/// no prediction exceeds) after `wear_max_rejections`: the search cannot stall, and when it
/// must walk a costly-looking child it walks the cheapest-looking one first. docs/learners.md
/// gives the settings.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deal/genetic_learner.h"

namespace wearlab::deal {

/// Settings of the wear-aware DEAL: DEAL's plus the wear screen's.
struct WearAwareDealSettings {
  DealSettings deal;            ///< DEAL's settings, keys as in DealSettings
  int wear_neighbours = 3;      ///< k of the k-nearest-neighbour cost model, >= 1
  double wear_quantile = 0.5;   ///< reject above this quantile of the costs seen, in (0, 1)
  int wear_min_trials = 12;     ///< trials with a cost before the screen acts, >= wear_neighbours
  int wear_max_rejections = 5;  ///< rejections in a row over which the quantile rises to 1, >= 1

  /// As DealSettings::validate, plus the ranges above.
  void validate(int dimension) const;
};

/// The keys WearAwareDealSettings reads beyond DealSettings's.
const std::vector<std::string>& wear_setting_keys();

/// Parses wear-aware DEAL settings from key/value pairs (unknown keys are errors).
WearAwareDealSettings parse_wear_aware_deal_settings(const SettingsList& list);

/// The k-nearest-neighbour prediction of a cost at `x` from `points` and their `costs`
/// (distance in the coordinates given; ties to the earlier point): the mean cost of the
/// min(k, size) nearest. Needs at least one point.
double nearest_neighbour_cost(const std::vector<Eigen::VectorXd>& points,
                              const std::vector<double>& costs, const Eigen::VectorXd& x, int k);

/// The q quantile of `values` by linear interpolation between order statistics (numpy's
/// default): position q (m − 1) in the sorted values. Needs at least one value.
double linear_quantile(std::vector<double> values, double q);

/// DEAL with a wear screen.
class WearAwareDeal final : public GeneticLearner {
 public:
  /// As DEAL's constructor (GeneticLearner), with the wear settings. `initial_costs` are the
  /// costs [-] of the initial individuals whose values are known (empty, or one per
  /// individual of `initial_population` when `initial_values` is given): they enter the wear
  /// model as trials, so a DEAL continuing from a GA phase screens wear from its first child.
  /// Throws std::invalid_argument for a count mismatch or a negative or non-finite cost.
  WearAwareDeal(const WearAwareDealSettings& settings, const DealHistory& history,
                const SearchSpace& space, const std::vector<Eigen::VectorXd>& initial_population,
                const std::vector<double>& initial_values, std::uint64_t seed,
                const std::vector<double>& initial_costs = {});

  std::optional<LearnerKind> kind() const override { return LearnerKind::kDealWear; }
  std::unique_ptr<Learner> clone() const override;

  /// Total cost told so far [-].
  double cost_used() const { return cost_used_; }
  /// Candidates rejected by the wear screen so far.
  std::int64_t wear_rejected() const { return wear_rejected_; }

 protected:
  ScreenResult judge(const Candidate& candidate) override;
  void observe_cost(const Candidate& candidate, double value, double cost) override;
  void write_state(std::ostream& out) const override;

 private:
  WearAwareDealSettings settings_;
  std::vector<Eigen::VectorXd> trial_points_;  // box-normalised genes of each trial told
  std::vector<double> trial_costs_;            // their costs [-]
  double cost_used_ = 0.0;
  std::int64_t wear_rejected_ = 0;
  int rejections_in_a_row_ = 0;
};

}  // namespace wearlab::deal
