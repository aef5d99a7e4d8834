#pragma once
/// DEAL's Database History and the divergent threshold of its Domain Range Prover (thesis
/// §3.2.2–§3.2.3 of ../shared/thesis/deal-thesis.txt).
///
/// The history holds n static-reference individuals from a first-phase GA run. Their per-gene
/// population standard deviation (thesis Equation 3.2) is the deviation-reference individual
/// σ_ref; the temporal-candidate individual σ_tmp is the same deviation over history ∪ {child}.
/// The child's divergence count is the number of genes with σ_tmp > σ_ref. Since
///
///     σ_tmp² = (n σ_ref² + n (x − μ)² / (n + 1)) / (n + 1)
///
/// (μ the history mean), the history enters only through (n, μ, σ_ref): a history can be
/// given as individuals, or as the deviation reference directly (for example
/// ../shared/data/thesis_deviation_reference.csv) with the mean and count it was computed from.

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace wearlab::deal {

/// DEAL's history and safe region, as given to the learner.
struct DealHistory {
  /// The static-reference individuals (each n_genes x 1); may be empty when
  /// `deviation_reference` is given.
  std::vector<Eigen::VectorXd> individuals;
  /// Their speeds [cm/s] (empty, or one per individual); informational.
  std::vector<double> speeds;
  /// σ_ref per gene (n_genes x 1), overriding the deviation of `individuals`.
  std::optional<Eigen::VectorXd> deviation_reference;
  /// μ per gene (n_genes x 1); default: the mean of `individuals`, or, when there are none,
  /// the mean of DEAL's initial population.
  std::optional<Eigen::VectorXd> mean;
  /// n, the number of individuals σ_ref was computed over; 0: `individuals.size()`, or 7 (the
  /// thesis's seven, §3.2.3) when only `deviation_reference` is given.
  int reference_count = 0;
  /// The tolerant threshold's safe region (n_genes x 1 each), overriding DEAL's default (the
  /// history's μ ± a multiple of σ_ref: DealSettings).
  std::optional<Eigen::VectorXd> safe_lower;
  std::optional<Eigen::VectorXd> safe_upper;

  /// A history of these static-reference individuals.
  static DealHistory of_individuals(std::vector<Eigen::VectorXd> individuals);
  /// A history given by its deviation-reference individual σ_ref, computed over `count`
  /// individuals with mean `mean` (none: the mean of DEAL's initial population).
  static DealHistory of_deviation_reference(Eigen::VectorXd sigma,
                                            std::optional<Eigen::VectorXd> mean = std::nullopt,
                                            int count = 7);
};

/// The sufficient statistics of a history: what the divergent threshold needs.
struct HistoryStatistics {
  int count = 0;              ///< n >= 2
  Eigen::VectorXd mean;       ///< μ (n_genes x 1)
  Eigen::VectorXd deviation;  ///< σ_ref (n_genes x 1), population standard deviation
};

/// Population standard deviation per gene (thesis Equation 3.2: σ = sqrt(Σ (x − x̄)² / N)).
/// Needs at least one individual.
Eigen::VectorXd population_deviation(const std::vector<Eigen::VectorXd>& individuals);

/// Mean per gene. Needs at least one individual.
Eigen::VectorXd population_mean(const std::vector<Eigen::VectorXd>& individuals);

/// Resolves `history` into (n, μ, σ_ref) for `dimension` genes, taking the mean from
/// `fallback_population` when neither individuals nor a mean are given. Throws
/// std::invalid_argument for wrong sizes, negative or non-finite deviations, a history
/// that gives neither individuals nor a deviation reference, fewer than two individuals
/// without a deviation reference, or reference_count = 1.
HistoryStatistics history_statistics(const DealHistory& history, int dimension,
                                     const std::vector<Eigen::VectorXd>& fallback_population);

/// σ_tmp: the deviation of history ∪ {child} per gene, by the closed form above.
Eigen::VectorXd temporal_candidate_deviation(const HistoryStatistics& stats,
                                             const Eigen::VectorXd& child);

/// The number of genes where σ_tmp > σ_ref (thesis §3.2.2, "number of diversity").
int divergence_count(const HistoryStatistics& stats, const Eigen::VectorXd& child);

/// One trial of a first-phase run, in the order walked.
struct RunRecord {
  Eigen::VectorXd genes;  ///< (n_genes x 1)
  double speed = 0.0;     ///< measured speed [cm/s]
  bool valid = true;      ///< false: an invalid walk (a fall, an unstable gait)
};

/// How the history is chosen from a first-phase run.
struct HistorySelection {
  int count = 7;       ///< individuals kept (thesis §3.2.3: "we choose seven best individuals")
  int skip_first = 1;  ///< leading trials ignored (thesis §4.1.3: "the first generation is
                       ///< excluded from the evaluation process due to its noisy fitness")
};

/// Chooses the history as the thesis did (§3.2.3, §4.1.3): the local maxima of the run's speed
/// sequence (a trial faster than the one before and no slower than the one after; the ends
/// compare with their one neighbour), faster than the run's average speed, with a valid walk;
/// of those the `count` fastest (ties: the earlier), returned in run order with their speeds.
/// Fewer than `count` are returned when the run has fewer such maxima.
DealHistory select_history(const std::vector<RunRecord>& run,
                           const HistorySelection& selection = {});

}  // namespace wearlab::deal
