#include "deal/deal_history.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace wearlab::deal {

DealHistory DealHistory::of_individuals(std::vector<Eigen::VectorXd> individuals) {
  DealHistory h;
  h.individuals = std::move(individuals);
  return h;
}

DealHistory DealHistory::of_deviation_reference(Eigen::VectorXd sigma,
                                                std::optional<Eigen::VectorXd> mean, int count) {
  DealHistory h;
  h.deviation_reference = std::move(sigma);
  h.mean = std::move(mean);
  h.reference_count = count;
  return h;
}

Eigen::VectorXd population_mean(const std::vector<Eigen::VectorXd>& individuals) {
  if (individuals.empty()) {
    throw std::invalid_argument("population_mean: no individuals");
  }
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(individuals.front().size());
  for (const auto& x : individuals) {
    sum += x;
  }
  return sum / static_cast<double>(individuals.size());
}

Eigen::VectorXd population_deviation(const std::vector<Eigen::VectorXd>& individuals) {
  const Eigen::VectorXd mean = population_mean(individuals);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(mean.size());
  for (const auto& x : individuals) {
    sum += (x - mean).cwiseAbs2();
  }
  return (sum / static_cast<double>(individuals.size())).cwiseSqrt();
}

namespace {

// the values a history vector may hold
enum class Values { kFinite, kFiniteNonNegative };

void check_vector(const Eigen::VectorXd& v, int dimension, const std::string& what, Values values) {
  const bool nonnegative = values == Values::kFiniteNonNegative;
  if (v.size() != dimension) {
    throw std::invalid_argument("DEAL history: " + what + " has " + std::to_string(v.size()) +
                                " genes, expected " + std::to_string(dimension));
  }
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]) || (nonnegative && v[i] < 0.0)) {
      throw std::invalid_argument("DEAL history: " + what + " gene " + std::to_string(i + 1) +
                                  " = " + std::to_string(v[i]) + ", expected a finite" +
                                  (nonnegative ? " non-negative" : "") + " value");
    }
  }
}

}  // namespace

HistoryStatistics history_statistics(const DealHistory& history, int dimension,
                                     const std::vector<Eigen::VectorXd>& fallback_population) {
  for (std::size_t i = 0; i < history.individuals.size(); ++i) {
    check_vector(history.individuals[i], dimension, "individual " + std::to_string(i + 1),
                 Values::kFinite);
  }
  if (!history.speeds.empty() && history.speeds.size() != history.individuals.size()) {
    throw std::invalid_argument("DEAL history: " + std::to_string(history.speeds.size()) +
                                " speeds for " + std::to_string(history.individuals.size()) +
                                " individuals, expected none or one each");
  }
  if (history.individuals.empty() && !history.deviation_reference) {
    throw std::invalid_argument(
        "DEAL history: no static-reference individuals and no deviation reference, expected "
        "one of them");
  }
  if (history.reference_count < 0) {
    throw std::invalid_argument("DEAL history: reference_count = " +
                                std::to_string(history.reference_count) + ", expected >= 0");
  }
  if (!history.deviation_reference && history.individuals.size() < 2) {
    throw std::invalid_argument("DEAL history: " + std::to_string(history.individuals.size()) +
                                " static-reference individual(s), expected at least 2 (a "
                                "deviation reference needs two)");
  }
  if (history.reference_count == 1) {
    throw std::invalid_argument(
        "DEAL history: reference_count = 1, expected 0 (the "
        "individuals' count) or at least 2");
  }
  HistoryStatistics stats;
  stats.count = history.reference_count > 0   ? history.reference_count
                : history.individuals.empty() ? 7
                                              : static_cast<int>(history.individuals.size());
  if (history.deviation_reference) {
    check_vector(*history.deviation_reference, dimension, "deviation reference",
                 Values::kFiniteNonNegative);
    stats.deviation = *history.deviation_reference;
  } else {
    stats.deviation = population_deviation(history.individuals);
  }
  if (history.mean) {
    check_vector(*history.mean, dimension, "mean", Values::kFinite);
    stats.mean = *history.mean;
  } else if (!history.individuals.empty()) {
    stats.mean = population_mean(history.individuals);
  } else if (!fallback_population.empty()) {
    stats.mean = population_mean(fallback_population);
  } else {
    throw std::invalid_argument(
        "DEAL history: no mean, no individuals and no population to take "
        "the mean from");
  }
  return stats;
}

Eigen::VectorXd temporal_candidate_deviation(const HistoryStatistics& stats,
                                             const Eigen::VectorXd& child) {
  const double n = stats.count;
  const Eigen::ArrayXd d2 = (child - stats.mean).array().square();
  return ((n * stats.deviation.array().square() + n / (n + 1.0) * d2) / (n + 1.0)).sqrt().matrix();
}

int divergence_count(const HistoryStatistics& stats, const Eigen::VectorXd& child) {
  const Eigen::VectorXd tmp = temporal_candidate_deviation(stats, child);
  int count = 0;
  for (Eigen::Index g = 0; g < tmp.size(); ++g) {
    count += tmp[g] > stats.deviation[g] ? 1 : 0;
  }
  return count;
}

DealHistory select_history(const std::vector<RunRecord>& run, const HistorySelection& selection) {
  if (selection.count < 1 || selection.skip_first < 0) {
    throw std::invalid_argument("select_history: count = " + std::to_string(selection.count) +
                                ", skip_first = " + std::to_string(selection.skip_first) +
                                ", expected count >= 1 and skip_first >= 0");
  }
  DealHistory history;
  if (run.empty()) {
    return history;
  }
  double average = 0.0;
  for (const auto& r : run) {
    average += r.speed;
  }
  average /= static_cast<double>(run.size());
  // candidates: valid local maxima above the run's average
  std::vector<std::size_t> maxima;
  for (std::size_t i = static_cast<std::size_t>(selection.skip_first); i < run.size(); ++i) {
    const double v = run[i].speed;
    const bool above_left = i == 0 || v > run[i - 1].speed;
    const bool above_right = i + 1 == run.size() || v >= run[i + 1].speed;
    if (run[i].valid && above_left && above_right && v > average) {
      maxima.push_back(i);
    }
  }
  // the fastest `count`, then back in run order
  std::stable_sort(maxima.begin(), maxima.end(),
                   [&](std::size_t a, std::size_t b) { return run[a].speed > run[b].speed; });
  if (maxima.size() > static_cast<std::size_t>(selection.count)) {
    maxima.resize(static_cast<std::size_t>(selection.count));
  }
  std::sort(maxima.begin(), maxima.end());
  for (const std::size_t i : maxima) {
    history.individuals.push_back(run[i].genes);
    history.speeds.push_back(run[i].speed);
  }
  return history;
}

}  // namespace wearlab::deal
