#pragma once
/// The thesis's steady-state genetic algorithm (`ga`, §3.3.2 of
/// ../shared/thesis/deal-thesis.txt) and DEAL (`deal`, §3.2): a population of twelve;
/// roulette-wheel selection of two distinct parents; two-point crossover giving one child;
/// mutation of the child by constants; one trial per child; a faster child replaces the
/// slowest member. DEAL adds the Domain Range Prover: the tolerant threshold clamps the child
/// into the safe region (narrower than the search box: see DealSettings), and the divergent
/// threshold accepts it for a trial only when at least `diversity_reference` genes have
/// σ_tmp > σ_ref against the Database History (deal_history.h). docs/learners.md gives every
/// choice and the sentence it rests on.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deal/deal_history.h"
#include "deal/genetic_operators.h"
#include "deal/learner.h"
#include "deal/settings_reader.h"

namespace wearlab::deal {

/// Which member an evaluated child replaces.
enum class Replacement {
  kFasterThanSlowest = 0,  ///< the slowest, when the child is faster than it (default)
  kFasterThanFastest = 1,  ///< the slowest, only when the child is faster than every member
  kAlways = 2,             ///< the slowest, whatever the child's speed
};

/// Settings of the standard GA (keys as in the study spec).
struct GaSettings {
  int population_size = 12;                 ///< thesis Table 3.2, "12 Individuals"
  double mutation_probability = 0.82;       ///< §3.2.1, "more than 82 percent"
  double gene_mutation_probability = 0.25;  ///< §3.2.1 and Table 3.2, "25%"
  int mutated_gene_count = 0;               ///< > 0: exactly this many genes per mutation
  int mutation_constant_count = 12;         ///< Figure 3.28, "Array of Twelve Constant Values"
  double mutation_constant_scale = 1.0;     ///< constants = scale × step × {±1..±count/2}
  int replacement = 0;                      ///< a Replacement value
  bool inherit_replaced_fitness = false;    ///< §3.2.1 read literally (see docs/learners.md)

  /// Throws std::invalid_argument naming the setting and its value when impossible for
  /// `dimension` genes; `learner` prefixes the message.
  void validate(int dimension, const std::string& learner) const;
  /// Reads the keys above from `reader`.
  void read(SettingsReader& reader);
};

/// Settings of DEAL: the GA's plus the Domain Range Prover's.
///
/// The tolerant threshold's safe region, unless the history gives one explicitly
/// (DealHistory::safe_lower/safe_upper), is per gene g the interval
/// μ_g ± max(tolerant_sigmas × σ_ref,g, tolerant_min_fraction × width_g) within the box,
/// with μ and σ_ref the history's mean and deviation reference: the range the first-phase
/// run showed to be walkable, widened to keep a gene with σ_ref = 0 searchable
/// (tolerant_min_fraction = 1 makes it the whole box).
struct DealSettings {
  GaSettings ga;                        ///< the GA's settings, keys as in GaSettings
  int diversity_reference = 12;         ///< §3.3.3, "a minimum twelve-gene diversity value"
  bool screening = true;                ///< false: no divergent threshold (every child is walked)
  double tolerant_sigmas = 3.0;         ///< half-width of the safe region in σ_ref, > 0
  double tolerant_min_fraction = 0.25;  ///< smallest half-width, fraction of the box width, (0, 1]

  /// As GaSettings::validate, plus 1 <= diversity_reference <= dimension and the tolerant
  /// threshold's ranges above.
  void validate(int dimension, const std::string& learner = "deal") const;
  /// Reads the keys from `reader`.
  void read(SettingsReader& reader);
};

/// The keys DealSettings reads beyond GaSettings's.
const std::vector<std::string>& deal_only_setting_keys();

/// Parses GA settings from key/value pairs (unknown keys are errors).
GaSettings parse_ga_settings(const SettingsList& list);
/// Parses DEAL settings from key/value pairs (unknown keys are errors).
DealSettings parse_deal_settings(const SettingsList& list);

/// The steady-state GA, with or without DEAL's Domain Range Prover and Database History.
class GeneticLearner : public Learner {
 public:
  /// The standard GA. `initial_population` has population_size individuals, or none (then
  /// population_size are drawn uniformly in the box from the seed); `initial_values` are
  /// their known speeds, or empty (then they are asked first).
  GeneticLearner(const GaSettings& settings, const SearchSpace& space,
                 const std::vector<Eigen::VectorXd>& initial_population,
                 const std::vector<double>& initial_values, std::uint64_t seed);

  /// DEAL, with its history (and optional explicit safe region) in `history`. Throws
  /// std::invalid_argument for a history of fewer than two individuals.
  GeneticLearner(const DealSettings& settings, const DealHistory& history, const SearchSpace& space,
                 const std::vector<Eigen::VectorXd>& initial_population,
                 const std::vector<double>& initial_values, std::uint64_t seed);

  std::optional<LearnerKind> kind() const override {
    return deal_ ? LearnerKind::kDeal : LearnerKind::kGa;
  }
  std::unique_ptr<Learner> clone() const override;

  /// The current population (population_size x n_genes each) and its fitness (speeds).
  const std::vector<Eigen::VectorXd>& population() const { return population_; }
  const Eigen::VectorXd& fitness() const { return fitness_; }

  /// DEAL's history statistics (n, μ, σ_ref); empty vectors for the GA.
  const HistoryStatistics& history_statistics() const { return stats_; }

  /// The region children are clamped into (n x 1 each): the box for the GA, the tolerant
  /// threshold's safe region for DEAL.
  const Eigen::VectorXd& region_lower() const { return region_lower_; }
  const Eigen::VectorXd& region_upper() const { return region_upper_; }

 protected:
  void start(const std::vector<Eigen::VectorXd>& population,
             const std::vector<double>& values) override;
  Candidate propose() override;
  ScreenResult judge(const Candidate& candidate) override;
  void learn(const Candidate& candidate, double value) override;
  void write_state(std::ostream& out) const override;

 private:
  GaSettings settings_;
  bool deal_ = false;
  bool screening_ = false;
  int diversity_reference_ = 0;
  DealHistory history_;
  HistoryStatistics stats_;
  Eigen::VectorXd region_lower_;  // clamping region: box (GA) or safe region ∩ box (DEAL)
  Eigen::VectorXd region_upper_;
  Eigen::MatrixXd constants_;  // mutation constants (n_genes x count)
  std::vector<Eigen::VectorXd> population_;
  Eigen::VectorXd fitness_;
  std::int64_t offspring_ = 0;  // children proposed
};

}  // namespace wearlab::deal
