#include "deal/wear_aware_deal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <ostream>
#include <stdexcept>

namespace wearlab::deal {

void WearAwareDealSettings::validate(int dimension) const {
  deal.validate(dimension, "deal-wear");
  require_setting(wear_neighbours >= 1, "deal-wear", "wear_neighbours", wear_neighbours,
                  "an integer >= 1");
  require_setting(wear_quantile > 0.0 && wear_quantile < 1.0, "deal-wear", "wear_quantile",
                  wear_quantile, "a quantile in (0, 1)");
  require_setting(wear_min_trials >= wear_neighbours, "deal-wear", "wear_min_trials",
                  wear_min_trials,
                  "an integer >= wear_neighbours = " + std::to_string(wear_neighbours));
  require_setting(wear_max_rejections >= 1, "deal-wear", "wear_max_rejections", wear_max_rejections,
                  "an integer >= 1");
}

const std::vector<std::string>& wear_setting_keys() {
  static const std::vector<std::string> keys = {"wear_neighbours", "wear_quantile",
                                                "wear_min_trials", "wear_max_rejections"};
  return keys;
}

WearAwareDealSettings parse_wear_aware_deal_settings(const SettingsList& list) {
  SettingsReader reader("deal-wear", list);
  WearAwareDealSettings s;
  s.deal.read(reader);
  reader.read("wear_neighbours", s.wear_neighbours);
  reader.read("wear_quantile", s.wear_quantile);
  reader.read("wear_min_trials", s.wear_min_trials);
  reader.read("wear_max_rejections", s.wear_max_rejections);
  reader.finish();
  return s;
}

double nearest_neighbour_cost(const std::vector<Eigen::VectorXd>& points,
                              const std::vector<double>& costs, const Eigen::VectorXd& x, int k) {
  if (points.empty() || points.size() != costs.size() || k < 1) {
    throw std::invalid_argument("nearest_neighbour_cost: " + std::to_string(points.size()) +
                                " points, " + std::to_string(costs.size()) + " costs, k = " +
                                std::to_string(k) + ", expected one cost per point, >= 1 each");
  }
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> distance(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    distance[i] = (points[i] - x).squaredNorm();
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return distance[a] < distance[b]; });
  const std::size_t m = std::min(points.size(), static_cast<std::size_t>(k));
  double sum = 0.0;
  for (std::size_t j = 0; j < m; ++j) {
    sum += costs[order[j]];
  }
  return sum / static_cast<double>(m);
}

double linear_quantile(std::vector<double> values, double q) {
  if (values.empty() || !(q >= 0.0 && q <= 1.0)) {
    throw std::invalid_argument("linear_quantile: " + std::to_string(values.size()) +
                                " values, q = " + std::to_string(q) +
                                ", expected at least one value and q in [0, 1]");
  }
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double t = position - static_cast<double>(below);
  return values[below] + t * (values[above] - values[below]);
}

namespace {

const DealSettings& validated(const WearAwareDealSettings& settings, const SearchSpace& space) {
  space.validate();
  settings.validate(space.dimension());
  return settings.deal;
}

}  // namespace

WearAwareDeal::WearAwareDeal(const WearAwareDealSettings& settings, const DealHistory& history,
                             const SearchSpace& space,
                             const std::vector<Eigen::VectorXd>& initial_population,
                             const std::vector<double>& initial_values, std::uint64_t seed,
                             const std::vector<double>& initial_costs)
    : GeneticLearner(validated(settings, space), history, space, initial_population, initial_values,
                     seed),
      settings_(settings) {
  if (initial_costs.empty()) {
    return;
  }
  if (initial_values.empty() || initial_costs.size() != initial_population.size()) {
    throw std::invalid_argument(
        "deal-wear: " + std::to_string(initial_costs.size()) + " initial costs for " +
        std::to_string(initial_population.size()) + " initial individuals with " +
        std::to_string(initial_values.size()) +
        " known values, expected none, or one per individual whose value is known");
  }
  for (std::size_t i = 0; i < initial_costs.size(); ++i) {
    if (!std::isfinite(initial_costs[i]) || initial_costs[i] < 0.0) {
      throw std::invalid_argument("deal-wear: initial cost " + std::to_string(i + 1) + " = " +
                                  std::to_string(initial_costs[i]) +
                                  ", expected a finite robot life used >= 0");
    }
    trial_points_.push_back((initial_population[i] - space.lower).cwiseQuotient(space.width()));
    trial_costs_.push_back(initial_costs[i]);
  }
}

std::unique_ptr<Learner> WearAwareDeal::clone() const {
  return std::make_unique<WearAwareDeal>(*this);
}

ScreenResult WearAwareDeal::judge(const Candidate& candidate) {
  ScreenResult verdict = GeneticLearner::judge(candidate);
  if (!verdict.accepted) {
    return verdict;
  }
  const auto trials = static_cast<int>(trial_costs_.size());
  if (trials < settings_.wear_min_trials) {
    return verdict;
  }
  // the bar rises from the wear_quantile quantile to the largest cost seen over
  // wear_max_rejections rejections in a row, so the cheapest-looking child is walked first
  const double relax =
      std::min(1.0, static_cast<double>(rejections_in_a_row_) / settings_.wear_max_rejections);
  const double quantile = settings_.wear_quantile + (1.0 - settings_.wear_quantile) * relax;
  const Eigen::VectorXd x = (candidate.genes - space().lower).cwiseQuotient(space().width());
  const double predicted =
      nearest_neighbour_cost(trial_points_, trial_costs_, x, settings_.wear_neighbours);
  const double limit = linear_quantile(trial_costs_, quantile);
  if (predicted <= limit) {
    rejections_in_a_row_ = 0;
    return verdict;
  }
  ++rejections_in_a_row_;
  ++wear_rejected_;
  char reason[160];
  std::snprintf(reason, sizeof reason,
                "wear screen: predicted cost %.6g above the %.3g quantile %.6g of %d trials",
                predicted, quantile, limit, trials);
  return ScreenResult::reject(reason);
}

void WearAwareDeal::observe_cost(const Candidate& candidate, double, double cost) {
  trial_points_.push_back((candidate.genes - space().lower).cwiseQuotient(space().width()));
  trial_costs_.push_back(cost);
  cost_used_ += cost;
}

void WearAwareDeal::write_state(std::ostream& out) const {
  GeneticLearner::write_state(out);
  out << "wear rejected " << wear_rejected_ << " in a row " << rejections_in_a_row_
      << " cost used ";
  write_vector(out, Eigen::VectorXd::Constant(1, cost_used_));
  out << "\n";
  for (std::size_t i = 0; i < trial_costs_.size(); ++i) {
    out << "trial " << i << " cost ";
    write_vector(out, Eigen::VectorXd::Constant(1, trial_costs_[i]));
    out << " at ";
    write_vector(out, trial_points_[i]);
    out << "\n";
  }
}

}  // namespace wearlab::deal
