#pragma once
/// Random search within the bounds (`random-search`): every candidate is drawn uniformly in the
/// box, independently of every value told — the baseline any learner must beat.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deal/learner.h"
#include "deal/settings_reader.h"

namespace wearlab::deal {

/// Random search has no settings.
struct RandomSearchSettings {};

/// Parses random-search settings (any key is an error).
RandomSearchSettings parse_random_search_settings(const SettingsList& list);

/// Random search; its initial population is walked first like every learner's.
class RandomSearch final : public Learner {
 public:
  /// `initial_values` as in Learner.
  RandomSearch(const RandomSearchSettings& settings, const SearchSpace& space,
               const std::vector<Eigen::VectorXd>& initial_population,
               const std::vector<double>& initial_values, std::uint64_t seed);

  std::optional<LearnerKind> kind() const override { return LearnerKind::kRandomSearch; }
  std::unique_ptr<Learner> clone() const override;

 protected:
  void start(const std::vector<Eigen::VectorXd>&, const std::vector<double>&) override {}
  Candidate propose() override;
  void learn(const Candidate&, double) override {}
  void write_state(std::ostream&) const override {}
};

}  // namespace wearlab::deal
