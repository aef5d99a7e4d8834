#pragma once
/// The (1+1)-ES with the 1/5th success rule (`one-plus-one-es`), in the modern form of
/// Hansen, Arnold & Auger 2015 (../shared/references/learners-and-reporting.md §1.4):
/// y = x + σ N(0, I); σ ← σ exp((1[f(y) better than f(x)] − 1/5) / d) with d = √(n + 1);
/// y replaces x when it is at least as good. Normalised coordinates (the box mapped to
/// [0, 1]^n); a sample outside the box is brought in by the transform of bound_transform.h.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deal/learner.h"
#include "deal/settings_reader.h"

namespace wearlab::deal {

/// Settings of the (1+1)-ES.
struct OnePlusOneEsSettings {
  double sigma0 = 0.3;         ///< initial step size, as a fraction of each gene's range
  double bound_margin = 0.05;  ///< margin a of the bound transform, fraction of the range

  /// Throws std::invalid_argument naming the setting and its value when impossible.
  void validate() const;
};

/// Parses (1+1)-ES settings from key/value pairs (unknown keys are errors).
OnePlusOneEsSettings parse_one_plus_one_es_settings(const SettingsList& list);

/// The (1+1)-ES; the parent starts as the fastest initial individual (the box centre when none).
class OnePlusOneEs final : public Learner {
 public:
  /// Validates the settings; `initial_values` as in Learner.
  OnePlusOneEs(const OnePlusOneEsSettings& settings, const SearchSpace& space,
               const std::vector<Eigen::VectorXd>& initial_population,
               const std::vector<double>& initial_values, std::uint64_t seed);

  std::optional<LearnerKind> kind() const override { return LearnerKind::kOnePlusOneEs; }
  std::unique_ptr<Learner> clone() const override;

  /// The current step size σ (normalised coordinates).
  double sigma() const { return sigma_; }

 protected:
  void start(const std::vector<Eigen::VectorXd>& population,
             const std::vector<double>& values) override;
  Candidate propose() override;
  void learn(const Candidate& candidate, double value) override;
  void write_state(std::ostream& out) const override;

 private:
  OnePlusOneEsSettings settings_;
  Eigen::VectorXd parent_;  // normalised (n x 1)
  double parent_value_ = 0.0;
  Eigen::VectorXd offspring_;  // normalised, after the bound transform (n x 1)
  double sigma_ = 0.0;
};

}  // namespace wearlab::deal
