#pragma once
/// The thesis's hill-climbing search (`hill-climbing`, §3.3.2 and Figure 3.35 of
/// ../shared/thesis/deal-thesis.txt): one individual; per gene an array of minimum and one of
/// maximum values; a constant that counts up linearly to its maximum and then down to its
/// minimum, alternately; one trial per generation; a faster candidate replaces the current
/// individual, otherwise the same individual is modified again.
///
/// Here the counter p runs 0, 1, ..., L, L-1, ..., 0, 1, ... (L = sweep_length). Gene g's
/// constant is c_g(p) = min_g + (p / L) (max_g − min_g), with min_g = min_steps × step_g and
/// max_g = max_steps × step_g (its own arrays, in the gene's own units). Each generation every
/// perturbed gene moves by s_g c_g(p), with its own sign s_g = ±1 drawn from the learner's
/// generator, so successive candidates span the gene space rather than one line.
/// docs/learners.md gives the reading and the sentences it rests on.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deal/learner.h"
#include "deal/settings_reader.h"

namespace wearlab::deal {

/// Settings of the hill-climber.
struct HillClimbingSettings {
  int sweep_length = 36;    ///< generations from minimum to maximum (Figures 4.37-4.39)
  double min_steps = 0.01;  ///< minimum array = this × step per gene, > 0 [steps]
  double max_steps = 3.0;   ///< maximum array = this × step per gene, > min_steps [steps]
  int genes_per_step = 0;   ///< 0: every gene each generation; k: k genes, cycling

  /// Throws std::invalid_argument naming the setting and its value when impossible.
  void validate(int dimension) const;
};

/// Parses hill-climbing settings from key/value pairs (unknown keys are errors).
HillClimbingSettings parse_hill_climbing_settings(const SettingsList& list);

/// The hill-climber. Starts from the fastest initial individual (the box centre when none).
class HillClimber final : public Learner {
 public:
  /// Validates the settings; `initial_values` as in Learner.
  HillClimber(const HillClimbingSettings& settings, const SearchSpace& space,
              const std::vector<Eigen::VectorXd>& initial_population,
              const std::vector<double>& initial_values, std::uint64_t seed);

  std::optional<LearnerKind> kind() const override { return LearnerKind::kHillClimbing; }
  std::unique_ptr<Learner> clone() const override;

  /// The current individual (n x 1) and its speed.
  const Eigen::VectorXd& current() const { return current_; }
  double current_value() const { return current_value_; }

  /// The counter p in [0, sweep_length] the next candidate will use.
  int counter() const { return counter_; }

 protected:
  void start(const std::vector<Eigen::VectorXd>& population,
             const std::vector<double>& values) override;
  Candidate propose() override;
  void learn(const Candidate& candidate, double value) override;
  void write_state(std::ostream& out) const override;

 private:
  void advance_counter();

  HillClimbingSettings settings_;
  Eigen::VectorXd min_array_;  // smallest constant per gene (n x 1), gene units
  Eigen::VectorXd max_array_;  // largest constant per gene (n x 1), gene units
  Eigen::VectorXd current_;
  double current_value_ = 0.0;
  int counter_ = 0;      // p in [0, L]
  int direction_ = 1;    // +1 counting up, -1 counting down
  int gene_cursor_ = 0;  // first gene of the next block (genes_per_step > 0)
};

}  // namespace wearlab::deal
