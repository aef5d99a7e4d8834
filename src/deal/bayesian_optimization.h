#pragma once
/// Gaussian-process Bayesian optimisation (`bayesian-optimization`), the sample-efficient
/// anchor (Lizotte et al. 2007 used GP regression on an AIBO;
/// ../shared/references/learners-and-reporting.md §1.5). Inputs are the box mapped to
/// [0, 1]^n, told values are standardised; the GP (gaussian_process.h: Matérn 5/2 with one
/// length scale per gene and a fitted noise variance) is refitted by marginal likelihood
/// before every proposal, from the previous fit, a default and random restarts. The next
/// candidate maximises expected improvement over the best posterior mean at the points walked
/// (the plug-in for noisy values), searched over uniform samples and samples around the best
/// points, then refined locally.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deal/gaussian_process.h"
#include "deal/learner.h"
#include "deal/settings_reader.h"

namespace wearlab::deal {

/// Settings of Bayesian optimisation.
struct BayesianOptimizationSettings {
  int initial_samples = 0;         ///< walked points before the model is used; 0: the
                                   ///< initial population, at least min(n + 1, 10)
  int restarts = 3;                ///< hyperparameter fits per proposal (warm start included)
  int fit_iterations = 40;         ///< iRprop+ steps per fit
  int acquisition_samples = 1000;  ///< uniform samples for the expected-improvement search
  double xi = 0.01;                ///< EI jitter ξ, in standard deviations of the told values

  /// Throws std::invalid_argument naming the setting and its value when impossible.
  void validate() const;
};

/// Parses Bayesian-optimisation settings from key/value pairs (unknown keys are errors).
BayesianOptimizationSettings parse_bayesian_optimization_settings(const SettingsList& list);

/// Expected improvement for maximisation, EI = (μ − best − ξ) Φ(z) + s φ(z) with
/// z = (μ − best − ξ) / s; for s = 0, max(μ − best − ξ, 0).
double expected_improvement(double mean, double sd, double best, double xi);

/// Bayesian optimisation.
class BayesianOptimization final : public Learner {
 public:
  /// Validates the settings; `initial_values` as in Learner.
  BayesianOptimization(const BayesianOptimizationSettings& settings, const SearchSpace& space,
                       const std::vector<Eigen::VectorXd>& initial_population,
                       const std::vector<double>& initial_values, std::uint64_t seed);

  std::optional<LearnerKind> kind() const override { return LearnerKind::kBayesianOptimization; }
  std::unique_ptr<Learner> clone() const override;

  /// The hyperparameters of the last fit (none before the model is first used).
  const std::optional<GpHyperparameters>& hyperparameters() const { return hyper_; }

 protected:
  void start(const std::vector<Eigen::VectorXd>& population,
             const std::vector<double>& values) override;
  Candidate propose() override;
  void learn(const Candidate& candidate, double value) override;
  void write_state(std::ostream& out) const override;

 private:
  Eigen::VectorXd uniform_point();
  Eigen::VectorXd maximise_acquisition(const GaussianProcess& gp, double best);

  BayesianOptimizationSettings settings_;
  int initial_samples_ = 0;
  std::vector<Eigen::VectorXd> points_;  // normalised inputs walked (n x 1 each)
  std::vector<double> values_;           // their told values
  std::optional<GpHyperparameters> hyper_;
};

}  // namespace wearlab::deal
