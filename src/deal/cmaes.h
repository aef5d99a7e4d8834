#pragma once
/// CMA-ES (`cmaes`) with Hansen's default constants (The CMA Evolution Strategy: A Tutorial,
/// arXiv:1604.00772, Table 1; cross-checked in ../shared/references/learners-and-reporting.md
/// §1.3), positive recombination weights only (as in pycma's purecma), in normalised
/// coordinates (the box mapped to [0, 1]^n) with bound handling by the smooth transform of
/// bound_transform.h. Asked one candidate at a time: the λ samples of a generation are drawn
/// together, and the distribution is updated when the λ-th value is told.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deal/learner.h"
#include "deal/settings_reader.h"

namespace wearlab::deal {

/// Settings of CMA-ES.
struct CmaesSettings {
  double sigma0 = 0.3;         ///< initial step size, as a fraction of each gene's range
  int population_size = 0;     ///< λ; 0: Hansen's default 4 + ⌊3 ln n⌋
  double bound_margin = 0.05;  ///< margin a of the bound transform, fraction of the range

  /// Throws std::invalid_argument naming the setting and its value when impossible.
  void validate() const;
};

/// Parses CMA-ES settings from key/value pairs (unknown keys are errors).
CmaesSettings parse_cmaes_settings(const SettingsList& list);

/// Largest step size σ of `Cmaes`, in normalised coordinates (widths of the box). Every sample
/// is reflected into the principal domain [−a, 1 + a] (bound_transform.h), a reflection of
/// period P = 2 (1 + 2a) <= 4 for every admissible margin a <= 0.5. A normal deviate of
/// standard deviation σ so folded has a density within a relative 2 Σ_k exp(−2π²k²σ²/P²) of
/// the uniform one (its Fourier series): already 1e-8 at σ = P, below 1e-50 at σ = 10. A larger
/// σ would sample the same uniform distribution and only take longer to shrink back, so the
/// cap changes no sample that matters and keeps σ finite. σ starts at sigma0 <= 1 and stays far
/// below the cap in the tests' and the studies' runs (`Cmaes::sigma_capped` counts the
/// generations it acted in).
inline constexpr double kCmaesMaxSigma = 10.0;

/// Refreshes the eigendecomposition C = B D² Bᵀ of a covariance matrix C (n x n, symmetric):
/// `basis` B (n x n, eigenvectors as columns) and `scale` D (n x 1, square roots of the
/// eigenvalues, each at least 1e-150). Returns true on success. When C is not finite or Eigen's
/// solver does not report Eigen::Success, keeps B and D (the last good decomposition, as
/// pagmo2's cmaes does), sets C = B D² Bᵀ so that the next update starts from that valid
/// matrix instead of compounding the bad one, and returns false.
bool refresh_eigendecomposition(Eigen::MatrixXd& cov, Eigen::MatrixXd& basis,
                                Eigen::VectorXd& scale);

/// CMA-ES; the initial mean is the fastest initial individual (the box centre when none).
class Cmaes final : public Learner {
 public:
  /// Validates the settings; `initial_values` as in Learner.
  Cmaes(const CmaesSettings& settings, const SearchSpace& space,
        const std::vector<Eigen::VectorXd>& initial_population,
        const std::vector<double>& initial_values, std::uint64_t seed);

  std::optional<LearnerKind> kind() const override { return LearnerKind::kCmaes; }
  std::unique_ptr<Learner> clone() const override;

  /// λ, μ and μ_eff as computed from the defaults.
  int lambda() const { return lambda_; }
  int mu() const { return mu_; }
  double mu_eff() const { return mu_eff_; }
  /// The learning rates c_σ, d_σ, c_c, c_1, c_μ.
  double c_sigma() const { return cs_; }
  double d_sigma() const { return ds_; }
  double c_c() const { return cc_; }
  double c_1() const { return c1_; }
  double c_mu() const { return cmu_; }
  /// The current step size σ (normalised coordinates) and generation count.
  double sigma() const { return sigma_; }
  int generation() const { return generation_; }
  /// Generations whose eigendecomposition failed (the distribution's shape was kept; see
  /// refresh_eigendecomposition).
  int eigendecomposition_failures() const { return eigendecomposition_failures_; }
  /// Generations whose step size was capped at kCmaesMaxSigma.
  int sigma_capped() const { return sigma_capped_; }
  /// The current mean in genes (n x 1), through the bound transform.
  Eigen::VectorXd mean_genes() const;

 protected:
  void start(const std::vector<Eigen::VectorXd>& population,
             const std::vector<double>& values) override;
  Candidate propose() override;
  void learn(const Candidate& candidate, double value) override;
  void write_state(std::ostream& out) const override;

 private:
  void sample_generation();
  void update();
  Eigen::VectorXd to_genes(const Eigen::VectorXd& y) const;

  CmaesSettings settings_;
  int n_ = 0;
  int lambda_ = 0;
  int mu_ = 0;
  Eigen::VectorXd weights_;  // (mu x 1), sum 1
  double mu_eff_ = 0.0;
  double cs_ = 0.0, ds_ = 0.0, cc_ = 0.0, c1_ = 0.0, cmu_ = 0.0, chi_n_ = 0.0;
  // distribution state, normalised genotype coordinates
  Eigen::VectorXd mean_;
  double sigma_ = 0.0;
  Eigen::MatrixXd cov_;     // C (n x n)
  Eigen::MatrixXd basis_;   // B, eigenvectors of C (n x n)
  Eigen::VectorXd scale_;   // D, square roots of the eigenvalues (n x 1)
  Eigen::VectorXd path_c_;  // p_c
  Eigen::VectorXd path_s_;  // p_σ
  int generation_ = 0;
  // numerical events, counted as data (not part of the state: they do not change the future)
  int eigendecomposition_failures_ = 0;
  int sigma_capped_ = 0;
  // the current generation
  Eigen::MatrixXd samples_;    // genotypes, reflected into the principal domain (n x λ)
  std::vector<bool> clamped_;  // whether each sample left the box before reflection
  Eigen::VectorXd costs_;      // -value per sample (λ x 1)
  int next_sample_ = 0;        // samples asked in this generation
  int told_in_generation_ = 0;
};

}  // namespace wearlab::deal
