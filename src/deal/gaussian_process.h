#pragma once
/// Gaussian-process regression with the Matérn 5/2 kernel, one length scale per input (ARD),
/// and observation noise, for Bayesian optimisation (bayesian_optimization.h):
///
///   k(x, x') = s² (1 + √5 r + 5 r² / 3) exp(−√5 r),  r² = Σ_d (x_d − x'_d)² / ℓ_d²
///   y = f(x) + ε,  ε ~ N(0, σ_n²),  zero prior mean
///
/// The hyperparameters θ = (log ℓ_1..log ℓ_d, log s², log σ_n²) are fitted by maximising the
/// log marginal likelihood log p(y | X, θ) = −½ yᵀ K⁻¹ y − ½ log |K| − (N/2) log 2π, with its
/// analytic gradient ½ tr((α αᵀ − K⁻¹) ∂K/∂θ), α = K⁻¹ y (Rasmussen & Williams 2006, §5.4.1).

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace wearlab::deal {

/// GP hyperparameters, all as logarithms.
struct GpHyperparameters {
  Eigen::VectorXd log_length_scales;  ///< log ℓ_d (d x 1), in input units
  double log_signal_variance = 0.0;   ///< log s², in squared target units
  double log_noise_variance = -4.6;   ///< log σ_n², in squared target units

  /// θ packed as (log ℓ, log s², log σ_n²) ((d + 2) x 1).
  Eigen::VectorXd packed() const;
  /// The inverse of packed().
  static GpHyperparameters unpack(const Eigen::VectorXd& theta);
};

/// The Matérn 5/2 correlation (1 + √5 r + 5 r²/3) exp(−√5 r) at scaled distance r >= 0.
double matern52(double r);

/// A GP conditioned on data.
class GaussianProcess {
 public:
  /// `inputs` holds the N points as columns (d x N); `targets` their values (N x 1).
  /// A kernel matrix that is not positive definite gets a growing jitter on its diagonal.
  GaussianProcess(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& targets,
                  const GpHyperparameters& hyperparameters);

  /// As above, reusing the per-input squared differences of the inputs
  /// (squared_differences(inputs)), which do not depend on the hyperparameters.
  GaussianProcess(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& targets,
                  const GpHyperparameters& hyperparameters,
                  const std::vector<Eigen::MatrixXd>& squared_differences);

  /// log p(y | X, θ).
  double log_marginal_likelihood() const { return log_likelihood_; }

  /// ∂ log p(y | X, θ) / ∂θ, θ packed as in GpHyperparameters::packed() ((d + 2) x 1).
  Eigen::VectorXd log_marginal_likelihood_gradient() const;

  /// As above, with the inputs' squared_differences() given.
  Eigen::VectorXd log_marginal_likelihood_gradient(
      const std::vector<Eigen::MatrixXd>& squared_differences) const;

  /// Posterior mean and variance of the latent f at `x` (d x 1); variance >= 0.
  void predict(const Eigen::VectorXd& x, double& mean, double& variance) const;

  /// The hyperparameters conditioned on.
  const GpHyperparameters& hyperparameters() const { return hyper_; }

 private:
  Eigen::VectorXd kernel_vector(const Eigen::VectorXd& x) const;
  void condition(const std::vector<Eigen::MatrixXd>& squared_differences);

  Eigen::MatrixXd inputs_;
  Eigen::VectorXd targets_;
  GpHyperparameters hyper_;
  Eigen::VectorXd inverse_length_;   // 1 / ℓ_d
  double signal_ = 1.0;              // s²
  Eigen::MatrixXd scaled_distance_;  // r_ij (N x N)
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd alpha_;  // K⁻¹ y
  double log_likelihood_ = 0.0;
};

/// (x_di − x_dj)² for every input d: d matrices of N x N, from inputs (d x N).
std::vector<Eigen::MatrixXd> squared_differences(const Eigen::MatrixXd& inputs);

/// Box bounds on the packed hyperparameters ((d + 2) x 1 each).
struct GpHyperparameterBounds {
  Eigen::VectorXd lower;  ///< lowest packed θ ((d + 2) x 1)
  Eigen::VectorXd upper;  ///< highest packed θ ((d + 2) x 1)
};

/// Maximises the log marginal likelihood from each of `starts` by iRprop+ (resilient
/// propagation on the gradient's signs, Igel & Hüsken 2000) for `iterations` steps within
/// `bounds`, and returns the best hyperparameters found.
GpHyperparameters fit_gp_hyperparameters(const Eigen::MatrixXd& inputs,
                                         const Eigen::VectorXd& targets,
                                         const std::vector<GpHyperparameters>& starts,
                                         const GpHyperparameterBounds& bounds, int iterations);

}  // namespace wearlab::deal
