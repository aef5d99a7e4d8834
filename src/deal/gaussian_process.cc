#include "deal/gaussian_process.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace wearlab::deal {

namespace {

const double kSqrt5 = std::sqrt(5.0);

}  // namespace

Eigen::VectorXd GpHyperparameters::packed() const {
  Eigen::VectorXd theta(log_length_scales.size() + 2);
  theta << log_length_scales, log_signal_variance, log_noise_variance;
  return theta;
}

GpHyperparameters GpHyperparameters::unpack(const Eigen::VectorXd& theta) {
  const Eigen::Index d = theta.size() - 2;
  return {theta.head(d), theta[d], theta[d + 1]};
}

double matern52(double r) {
  return (1.0 + kSqrt5 * r + 5.0 / 3.0 * r * r) * std::exp(-kSqrt5 * r);
}

std::vector<Eigen::MatrixXd> squared_differences(const Eigen::MatrixXd& inputs) {
  const Eigen::Index n = inputs.cols();
  std::vector<Eigen::MatrixXd> diffs;
  for (Eigen::Index d = 0; d < inputs.rows(); ++d) {
    const Eigen::RowVectorXd row = inputs.row(d);
    diffs.push_back(
        (row.replicate(n, 1).transpose() - row.replicate(n, 1)).array().square().matrix());
  }
  return diffs;
}

GaussianProcess::GaussianProcess(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& targets,
                                 const GpHyperparameters& hyperparameters)
    : inputs_(inputs), targets_(targets), hyper_(hyperparameters) {
  condition(squared_differences(inputs));
}

GaussianProcess::GaussianProcess(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& targets,
                                 const GpHyperparameters& hyperparameters,
                                 const std::vector<Eigen::MatrixXd>& squared_differences)
    : inputs_(inputs), targets_(targets), hyper_(hyperparameters) {
  condition(squared_differences);
}

void GaussianProcess::condition(const std::vector<Eigen::MatrixXd>& squared_differences) {
  if (inputs_.cols() != targets_.size() || inputs_.cols() < 1 ||
      hyper_.log_length_scales.size() != inputs_.rows() ||
      static_cast<Eigen::Index>(squared_differences.size()) != inputs_.rows()) {
    throw std::invalid_argument(
        "GaussianProcess: inconsistent sizes of inputs, targets and "
        "length scales");
  }
  inverse_length_ = (-hyper_.log_length_scales.array()).exp().matrix();
  signal_ = std::exp(hyper_.log_signal_variance);
  const double noise = std::exp(hyper_.log_noise_variance);
  const Eigen::Index n = inputs_.cols();
  // scaled distances r_ij and the kernel matrix with noise on the diagonal
  Eigen::ArrayXXd r2 = Eigen::ArrayXXd::Zero(n, n);
  for (std::size_t d = 0; d < squared_differences.size(); ++d) {
    const double w = inverse_length_[static_cast<Eigen::Index>(d)];
    r2 += squared_differences[d].array() * (w * w);
  }
  scaled_distance_ = r2.sqrt().matrix();
  const Eigen::ArrayXXd r = scaled_distance_.array();
  Eigen::MatrixXd k =
      (signal_ * (1.0 + kSqrt5 * r + 5.0 / 3.0 * r2) * (-kSqrt5 * r).exp()).matrix();
  k.diagonal().array() += noise;
  // factorise, adding jitter if needed
  double jitter = 0.0;
  llt_.compute(k);
  for (int attempt = 0; llt_.info() != Eigen::Success && attempt < 10; ++attempt) {
    jitter = jitter == 0.0 ? 1e-10 * (signal_ + noise) : 10.0 * jitter;
    llt_.compute(k + jitter * Eigen::MatrixXd::Identity(n, n));
  }
  if (llt_.info() != Eigen::Success) {
    log_likelihood_ = -std::numeric_limits<double>::infinity();
    alpha_ = Eigen::VectorXd::Zero(n);
    return;
  }
  alpha_ = llt_.solve(targets_);
  log_likelihood_ = -0.5 * targets_.dot(alpha_) - llt_.matrixLLT().diagonal().array().log().sum() -
                    0.5 * static_cast<double>(n) * std::log(2.0 * std::numbers::pi);
}

Eigen::VectorXd GaussianProcess::log_marginal_likelihood_gradient() const {
  return log_marginal_likelihood_gradient(squared_differences(inputs_));
}

Eigen::VectorXd GaussianProcess::log_marginal_likelihood_gradient(
    const std::vector<Eigen::MatrixXd>& squared_differences) const {
  const Eigen::Index n = inputs_.cols();
  const Eigen::Index d = inputs_.rows();
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(d + 2);
  if (!std::isfinite(log_likelihood_)) {
    return grad;
  }
  // G = α αᵀ − K⁻¹
  const Eigen::MatrixXd g =
      alpha_ * alpha_.transpose() - llt_.solve(Eigen::MatrixXd::Identity(n, n));
  const Eigen::ArrayXXd r = scaled_distance_.array();
  const Eigen::ArrayXXd e = (-kSqrt5 * r).exp();
  // ∂K/∂log s² = the signal part of K (diagonal included)
  const Eigen::ArrayXXd signal_part = signal_ * (1.0 + kSqrt5 * r + 5.0 / 3.0 * r.square()) * e;
  grad[d] = 0.5 * (g.array() * signal_part).sum();
  // ∂K_ij/∂log ℓ_k = s² (5/3) (1 + √5 r) e^{−√5 r} (x_ki − x_kj)² / ℓ_k²
  const Eigen::ArrayXXd base = g.array() * (signal_ * 5.0 / 3.0 * (1.0 + kSqrt5 * r) * e);
  for (Eigen::Index k = 0; k < d; ++k) {
    const double w = inverse_length_[k];
    grad[k] = 0.5 * w * w * (base * squared_differences[static_cast<std::size_t>(k)].array()).sum();
  }
  // ∂K/∂log σ_n² = σ_n² I
  grad[d + 1] = 0.5 * std::exp(hyper_.log_noise_variance) * g.trace();
  return grad;
}

Eigen::VectorXd GaussianProcess::kernel_vector(const Eigen::VectorXd& x) const {
  const Eigen::ArrayXd r = ((inputs_.colwise() - x).array().colwise() * inverse_length_.array())
                               .matrix()
                               .colwise()
                               .norm()
                               .transpose()
                               .array();
  return (signal_ * (1.0 + kSqrt5 * r + 5.0 / 3.0 * r.square()) * (-kSqrt5 * r).exp()).matrix();
}

void GaussianProcess::predict(const Eigen::VectorXd& x, double& mean, double& variance) const {
  const Eigen::VectorXd k = kernel_vector(x);
  mean = k.dot(alpha_);
  const Eigen::VectorXd v = llt_.matrixL().solve(k);
  variance = std::max(0.0, signal_ - v.squaredNorm());
}

GpHyperparameters fit_gp_hyperparameters(const Eigen::MatrixXd& inputs,
                                         const Eigen::VectorXd& targets,
                                         const std::vector<GpHyperparameters>& starts,
                                         const GpHyperparameterBounds& bounds, int iterations) {
  if (starts.empty()) {
    throw std::invalid_argument("fit_gp_hyperparameters: no starting point");
  }
  const std::vector<Eigen::MatrixXd> diffs = squared_differences(inputs);
  Eigen::VectorXd best_theta =
      starts.front().packed().cwiseMax(bounds.lower).cwiseMin(bounds.upper);
  double best_value = -std::numeric_limits<double>::infinity();
  for (const GpHyperparameters& start : starts) {
    // iRprop+: per-parameter steps grow while the gradient keeps its sign
    Eigen::VectorXd theta = start.packed().cwiseMax(bounds.lower).cwiseMin(bounds.upper);
    const Eigen::Index p = theta.size();
    Eigen::VectorXd step = Eigen::VectorXd::Constant(p, 0.1);
    Eigen::VectorXd previous_grad = Eigen::VectorXd::Zero(p);
    Eigen::VectorXd previous_move = Eigen::VectorXd::Zero(p);
    GaussianProcess gp(inputs, targets, GpHyperparameters::unpack(theta), diffs);
    double value = gp.log_marginal_likelihood();
    double previous_value = value;
    for (int it = 0; it < iterations; ++it) {
      if (value > best_value) {
        best_value = value;
        best_theta = theta;
      }
      Eigen::VectorXd grad = gp.log_marginal_likelihood_gradient(diffs);
      for (Eigen::Index i = 0; i < p; ++i) {
        const double sign_product = grad[i] * previous_grad[i];
        if (sign_product > 0.0) {
          step[i] = std::min(step[i] * 1.2, 1.0);
          previous_move[i] = (grad[i] > 0.0 ? 1.0 : -1.0) * step[i];
          theta[i] += previous_move[i];
        } else if (sign_product < 0.0) {
          step[i] = std::max(step[i] * 0.5, 1e-6);
          if (value < previous_value) {
            theta[i] -= previous_move[i];  // backtrack only when the fit got worse
          }
          grad[i] = 0.0;
          previous_move[i] = 0.0;
        } else {
          previous_move[i] = grad[i] > 0.0 ? step[i] : (grad[i] < 0.0 ? -step[i] : 0.0);
          theta[i] += previous_move[i];
        }
      }
      theta = theta.cwiseMax(bounds.lower).cwiseMin(bounds.upper);
      previous_grad = grad;
      previous_value = value;
      gp = GaussianProcess(inputs, targets, GpHyperparameters::unpack(theta), diffs);
      value = gp.log_marginal_likelihood();
    }
    if (value > best_value) {
      best_value = value;
      best_theta = theta;
    }
  }
  return GpHyperparameters::unpack(best_theta);
}

}  // namespace wearlab::deal
