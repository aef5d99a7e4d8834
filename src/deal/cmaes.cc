#include "deal/cmaes.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <ostream>

#include <Eigen/Eigenvalues>

#include "deal/bound_transform.h"

namespace wearlab::deal {

void CmaesSettings::validate() const {
  require_setting(sigma0 > 0.0 && sigma0 <= 1.0, "cmaes", "sigma0", sigma0,
                  "a fraction of the range in (0, 1]");
  require_setting(population_size == 0 || population_size >= 2, "cmaes", "population_size",
                  population_size, "0 (the default 4 + floor(3 ln n)) or an integer >= 2");
  require_setting(bound_margin > 0.0 && bound_margin <= 0.5, "cmaes", "bound_margin", bound_margin,
                  "a fraction in (0, 0.5]");
}

CmaesSettings parse_cmaes_settings(const SettingsList& list) {
  SettingsReader reader("cmaes", list);
  CmaesSettings s;
  reader.read("sigma0", s.sigma0);
  reader.read("population_size", s.population_size);
  reader.read("bound_margin", s.bound_margin);
  reader.finish();
  return s;
}

bool refresh_eigendecomposition(Eigen::MatrixXd& cov, Eigen::MatrixXd& basis,
                                Eigen::VectorXd& scale) {
  if (cov.allFinite()) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov);
    if (eig.info() == Eigen::Success) {
      basis = eig.eigenvectors();
      scale = eig.eigenvalues().cwiseMax(1e-300).cwiseSqrt();
      return true;
    }
  }
  // keep sampling from the last good distribution shape, and adapt from it
  cov = basis * scale.cwiseAbs2().asDiagonal() * basis.transpose();
  return false;
}

Cmaes::Cmaes(const CmaesSettings& settings, const SearchSpace& space,
             const std::vector<Eigen::VectorXd>& initial_population,
             const std::vector<double>& initial_values, std::uint64_t seed)
    : Learner(space, population_or_centre(space, initial_population), initial_values, seed),
      settings_(settings),
      n_(space.dimension()) {
  settings_.validate();
  const double n = n_;
  // Hansen's defaults (tutorial Table 1)
  lambda_ = settings_.population_size > 0 ? settings_.population_size
                                          : 4 + static_cast<int>(std::floor(3.0 * std::log(n)));
  mu_ = lambda_ / 2;
  weights_.resize(mu_);
  for (int i = 0; i < mu_; ++i) {
    weights_[i] = std::log((lambda_ + 1.0) / 2.0) - std::log(i + 1.0);
  }
  weights_ /= weights_.sum();
  mu_eff_ = 1.0 / weights_.squaredNorm();
  cs_ = (mu_eff_ + 2.0) / (n + mu_eff_ + 5.0);
  ds_ = 1.0 + 2.0 * std::max(0.0, std::sqrt((mu_eff_ - 1.0) / (n + 1.0)) - 1.0) + cs_;
  cc_ = (4.0 + mu_eff_ / n) / (n + 4.0 + 2.0 * mu_eff_ / n);
  c1_ = 2.0 / ((n + 1.3) * (n + 1.3) + mu_eff_);
  cmu_ = std::min(1.0 - c1_,
                  2.0 * (mu_eff_ - 2.0 + 1.0 / mu_eff_) / ((n + 2.0) * (n + 2.0) + mu_eff_));
  chi_n_ = std::sqrt(n) * (1.0 - 1.0 / (4.0 * n) + 1.0 / (21.0 * n * n));
  sigma_ = settings_.sigma0;
  cov_ = Eigen::MatrixXd::Identity(n_, n_);
  basis_ = Eigen::MatrixXd::Identity(n_, n_);
  scale_ = Eigen::VectorXd::Ones(n_);
  path_c_ = Eigen::VectorXd::Zero(n_);
  path_s_ = Eigen::VectorXd::Zero(n_);
  costs_ = Eigen::VectorXd::Zero(lambda_);
}

std::unique_ptr<Learner> Cmaes::clone() const {
  return std::make_unique<Cmaes>(*this);
}

void Cmaes::start(const std::vector<Eigen::VectorXd>& population,
                  const std::vector<double>& values) {
  mean_ = (best_of(population, values) - space().lower).cwiseQuotient(space().width());
}

Eigen::VectorXd Cmaes::to_genes(const Eigen::VectorXd& y) const {
  const Eigen::VectorXd x = bound_transform(y, settings_.bound_margin);
  return space().clamp(space().lower + space().width().cwiseProduct(x));
}

Eigen::VectorXd Cmaes::mean_genes() const {
  return mean_.size() == n_ ? to_genes(mean_) : space().centre();
}

void Cmaes::sample_generation() {
  Eigen::MatrixXd z(n_, lambda_);
  for (int k = 0; k < lambda_; ++k) {
    for (int i = 0; i < n_; ++i) {
      z(i, k) = normal(rng());
    }
  }
  samples_ = (sigma_ * (basis_ * scale_.asDiagonal() * z)).colwise() + mean_;
  clamped_.assign(static_cast<std::size_t>(lambda_), false);
  for (int k = 0; k < lambda_; ++k) {
    // adapt with the genotype in the principal domain (bound_transform.h)
    const Eigen::VectorXd y = samples_.col(k);
    clamped_[static_cast<std::size_t>(k)] = (y.array() < 0.0).any() || (y.array() > 1.0).any();
    samples_.col(k) = bound_reflect(y, settings_.bound_margin);
  }
}

Candidate Cmaes::propose() {
  if (next_sample_ == 0) {
    sample_generation();
  }
  const Eigen::VectorXd y = samples_.col(next_sample_);
  Candidate c;
  c.genes = to_genes(y);
  c.clamped = clamped_[static_cast<std::size_t>(next_sample_++)];
  c.origin = "sample";
  return c;
}

void Cmaes::learn(const Candidate&, double value) {
  costs_[told_in_generation_++] = -value;
  if (told_in_generation_ == lambda_) {
    update();
    next_sample_ = 0;
    told_in_generation_ = 0;
  }
}

void Cmaes::update() {
  // rank the samples by cost (stable: ties keep sampling order)
  std::vector<int> order(static_cast<std::size_t>(lambda_));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return costs_[a] < costs_[b]; });
  Eigen::MatrixXd steps(n_, mu_);  // y_{i:λ} = (x_{i:λ} - m) / σ
  for (int i = 0; i < mu_; ++i) {
    steps.col(i) = (samples_.col(order[static_cast<std::size_t>(i)]) - mean_) / sigma_;
  }
  const Eigen::VectorXd step_w = steps * weights_;
  // mean (c_m = 1)
  mean_ += sigma_ * step_w;
  // step-size path, with C^{-1/2} = B D^{-1} B^T
  const Eigen::VectorXd whitened =
      basis_ * scale_.cwiseInverse().asDiagonal() * (basis_.transpose() * step_w);
  path_s_ = (1.0 - cs_) * path_s_ + std::sqrt(cs_ * (2.0 - cs_) * mu_eff_) * whitened;
  const double ps_norm = path_s_.norm();
  const double hsig_bound = (1.4 + 2.0 / (n_ + 1.0)) * chi_n_;
  const bool hsig =
      ps_norm / std::sqrt(1.0 - std::pow(1.0 - cs_, 2.0 * (generation_ + 1))) < hsig_bound;
  // covariance path and rank-one plus rank-mu update
  path_c_ = (1.0 - cc_) * path_c_ + (hsig ? std::sqrt(cc_ * (2.0 - cc_) * mu_eff_) : 0.0) * step_w;
  const double delta_h = hsig ? 0.0 : cc_ * (2.0 - cc_);
  Eigen::MatrixXd rank_mu = steps * weights_.asDiagonal() * steps.transpose();
  cov_ = (1.0 + c1_ * delta_h - c1_ - cmu_) * cov_ + c1_ * path_c_ * path_c_.transpose() +
         cmu_ * rank_mu;
  cov_ = 0.5 * (cov_ + cov_.transpose());
  // step size, capped where a larger one samples the same distribution (kCmaesMaxSigma)
  sigma_ *= std::exp((cs_ / ds_) * (ps_norm / chi_n_ - 1.0));
  if (sigma_ > kCmaesMaxSigma) ++sigma_capped_;
  sigma_ = std::min(sigma_, kCmaesMaxSigma);
  // eigendecomposition C = B D^2 B^T
  if (!refresh_eigendecomposition(cov_, basis_, scale_)) ++eigendecomposition_failures_;
  ++generation_;
}

void Cmaes::write_state(std::ostream& out) const {
  out << "generation " << generation_ << " next " << next_sample_ << " told " << told_in_generation_
      << "\nmean ";
  write_vector(out, mean_);
  out << "\nsigma ";
  write_vector(out, Eigen::VectorXd::Constant(1, sigma_));
  out << "\nps ";
  write_vector(out, path_s_);
  out << "\npc ";
  write_vector(out, path_c_);
  out << "\ncov ";
  write_vector(out, cov_.reshaped());
  out << "\ncosts ";
  write_vector(out, costs_);
  out << "\nsamples ";
  write_vector(out, samples_.reshaped());
  out << "\n";
}

}  // namespace wearlab::deal
