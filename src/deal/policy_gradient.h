#pragma once
/// Kohl & Stone's policy-gradient gait learner (`policy-gradient`, ICRA 2004; structure as in
/// ../shared/references/learners-and-reporting.md §1.1): around the current policy θ, t random
/// policies, each gene at θ_j + ε_j, θ_j or θ_j − ε_j (uniformly); after their t trials, per
/// gene the average speeds Avg₊, Avg₀, Avg₋ of the three groups; A_j = 0 when Avg₀ beats both,
/// else Avg₊ − Avg₋; θ ← θ + η A / |A|. ε and η are in units of each gene's step.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deal/learner.h"
#include "deal/settings_reader.h"

namespace wearlab::deal {

/// Settings of the policy-gradient learner.
struct PolicyGradientSettings {
  int policies_per_iteration = 15;  ///< t (Kohl & Stone's t = 15, [U] in the reference)
  double epsilon_steps = 1.0;       ///< ε_j = epsilon_steps × step_j
  double eta_steps = 2.0;           ///< η in step units (Kohl & Stone's η = 2, [U])

  /// Throws std::invalid_argument naming the setting and its value when impossible.
  void validate() const;
};

/// Parses policy-gradient settings from key/value pairs (unknown keys are errors).
PolicyGradientSettings parse_policy_gradient_settings(const SettingsList& list);

/// The policy-gradient learner; θ starts as the fastest initial individual (the box centre
/// when none).
class PolicyGradient final : public Learner {
 public:
  /// Validates the settings; `initial_values` as in Learner.
  PolicyGradient(const PolicyGradientSettings& settings, const SearchSpace& space,
                 const std::vector<Eigen::VectorXd>& initial_population,
                 const std::vector<double>& initial_values, std::uint64_t seed);

  std::optional<LearnerKind> kind() const override { return LearnerKind::kPolicyGradient; }
  std::unique_ptr<Learner> clone() const override;

  /// The current policy θ (n x 1).
  const Eigen::VectorXd& policy() const { return theta_; }

 protected:
  void start(const std::vector<Eigen::VectorXd>& population,
             const std::vector<double>& values) override;
  Candidate propose() override;
  void learn(const Candidate& candidate, double value) override;
  void write_state(std::ostream& out) const override;

 private:
  void update();

  PolicyGradientSettings settings_;
  Eigen::VectorXd theta_;
  Eigen::MatrixXi signs_;   // -1, 0, +1 per gene and policy (n x t)
  Eigen::VectorXd values_;  // speeds of this iteration's policies (t x 1)
  int next_policy_ = 0;
  int told_in_iteration_ = 0;
  int iteration_ = 0;
};

/// The update direction A of one iteration (before normalisation) from the perturbation signs
/// (n x t, entries −1, 0, +1) and the t speeds: per gene 0 when the unperturbed group's
/// average beats both others or when the + or − group is empty, else Avg₊ − Avg₋.
Eigen::VectorXd policy_gradient_direction(const Eigen::MatrixXi& signs,
                                          const Eigen::VectorXd& values);

}  // namespace wearlab::deal
