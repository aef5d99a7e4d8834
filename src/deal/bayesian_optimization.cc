#include "deal/bayesian_optimization.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <ostream>

namespace wearlab::deal {

void BayesianOptimizationSettings::validate() const {
  const std::string l = "bayesian-optimization";
  require_setting(initial_samples >= 0, l, "initial_samples", initial_samples,
                  "0 (automatic) or a count >= 1");
  require_setting(restarts >= 1, l, "restarts", restarts, "an integer >= 1");
  require_setting(fit_iterations >= 1, l, "fit_iterations", fit_iterations, "an integer >= 1");
  require_setting(acquisition_samples >= 1, l, "acquisition_samples", acquisition_samples,
                  "an integer >= 1");
  require_setting(xi >= 0.0, l, "xi", xi, "a jitter >= 0");
}

BayesianOptimizationSettings parse_bayesian_optimization_settings(const SettingsList& list) {
  SettingsReader reader("bayesian-optimization", list);
  BayesianOptimizationSettings s;
  reader.read("initial_samples", s.initial_samples);
  reader.read("restarts", s.restarts);
  reader.read("fit_iterations", s.fit_iterations);
  reader.read("acquisition_samples", s.acquisition_samples);
  reader.read("xi", s.xi);
  reader.finish();
  return s;
}

double expected_improvement(double mean, double sd, double best, double xi) {
  const double gain = mean - best - xi;
  if (!(sd > 0.0)) {
    return std::max(gain, 0.0);
  }
  const double z = gain / sd;
  const double cdf = 0.5 * std::erfc(-z / std::numbers::sqrt2);
  const double pdf = std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
  return gain * cdf + sd * pdf;
}

BayesianOptimization::BayesianOptimization(const BayesianOptimizationSettings& settings,
                                           const SearchSpace& space,
                                           const std::vector<Eigen::VectorXd>& initial_population,
                                           const std::vector<double>& initial_values,
                                           std::uint64_t seed)
    : Learner(space, initial_population, initial_values, seed), settings_(settings) {
  settings_.validate();
  initial_samples_ = settings_.initial_samples > 0
                         ? settings_.initial_samples
                         : std::max(static_cast<int>(initial_population.size()),
                                    std::min(space.dimension() + 1, 10));
}

std::unique_ptr<Learner> BayesianOptimization::clone() const {
  return std::make_unique<BayesianOptimization>(*this);
}

void BayesianOptimization::start(const std::vector<Eigen::VectorXd>& population,
                                 const std::vector<double>& values) {
  for (std::size_t i = 0; i < population.size(); ++i) {
    points_.push_back((population[i] - space().lower).cwiseQuotient(space().width()));
    values_.push_back(values[i]);
  }
}

Eigen::VectorXd BayesianOptimization::uniform_point() {
  Eigen::VectorXd u(space().dimension());
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    u[i] = uniform01(rng());
  }
  return u;
}

Eigen::VectorXd BayesianOptimization::maximise_acquisition(const GaussianProcess& gp, double best) {
  const int n = space().dimension();
  double best_ei = -1.0;
  Eigen::VectorXd best_x = uniform_point();
  auto consider = [&](const Eigen::VectorXd& x) {
    double mean = 0.0;
    double variance = 0.0;
    gp.predict(x, mean, variance);
    const double ei = expected_improvement(mean, std::sqrt(variance), best, settings_.xi);
    if (ei > best_ei) {
      best_ei = ei;
      best_x = x;
    }
  };
  // uniform samples over the box
  for (int k = 0; k < settings_.acquisition_samples; ++k) {
    consider(uniform_point());
  }
  // samples around the five best points walked
  std::vector<std::size_t> order(values_.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values_[a] > values_[b]; });
  const std::size_t around = std::min<std::size_t>(5, order.size());
  for (std::size_t r = 0; r < around; ++r) {
    for (int k = 0; k < 100; ++k) {
      Eigen::VectorXd x = points_[order[r]];
      for (int i = 0; i < n; ++i) {
        x[i] += 0.05 * normal(rng());
      }
      consider(x.cwiseMax(0.0).cwiseMin(1.0));
    }
  }
  // local refinement of the best sample, step halved after every failure streak
  double step = 0.02;
  for (int k = 0; k < 100 && step > 1e-4; ++k) {
    const double before = best_ei;
    Eigen::VectorXd x = best_x;
    for (int i = 0; i < n; ++i) {
      x[i] += step * normal(rng());
    }
    consider(x.cwiseMax(0.0).cwiseMin(1.0));
    if (!(best_ei > before) && k % 10 == 9) {
      step *= 0.5;
    }
  }
  return best_x;
}

Candidate BayesianOptimization::propose() {
  Candidate c;
  const int n = space().dimension();
  Eigen::VectorXd u;
  if (static_cast<int>(points_.size()) < std::max(initial_samples_, 2)) {
    u = uniform_point();
    c.origin = "sample";
  } else {
    // standardised data
    const auto m = static_cast<Eigen::Index>(points_.size());
    Eigen::MatrixXd x(n, m);
    Eigen::VectorXd y(m);
    for (Eigen::Index i = 0; i < m; ++i) {
      x.col(i) = points_[static_cast<std::size_t>(i)];
      y[i] = values_[static_cast<std::size_t>(i)];
    }
    const double mean = y.mean();
    double sd = std::sqrt((y.array() - mean).square().mean());
    if (!(sd > 1e-12)) {
      sd = 1.0;
    }
    const Eigen::VectorXd z = (y.array() - mean).matrix() / sd;
    // hyperparameter fit: the previous fit, a default, random restarts
    GpHyperparameterBounds bounds;
    bounds.lower.resize(n + 2);
    bounds.upper.resize(n + 2);
    bounds.lower << Eigen::VectorXd::Constant(n, std::log(0.01)), std::log(0.01), std::log(1e-6);
    bounds.upper << Eigen::VectorXd::Constant(n, std::log(10.0)), std::log(100.0), std::log(2.0);
    std::vector<GpHyperparameters> starts;
    if (hyper_) {
      starts.push_back(*hyper_);
    }
    starts.push_back({Eigen::VectorXd::Constant(n, std::log(0.5)), 0.0, std::log(0.01)});
    while (static_cast<int>(starts.size()) < settings_.restarts) {
      GpHyperparameters h;
      h.log_length_scales.resize(n);
      for (int i = 0; i < n; ++i) {
        h.log_length_scales[i] = uniform(rng(), std::log(0.05), std::log(2.0));
      }
      h.log_signal_variance = uniform(rng(), std::log(0.3), std::log(3.0));
      h.log_noise_variance = uniform(rng(), std::log(1e-4), std::log(0.3));
      starts.push_back(h);
    }
    starts.resize(static_cast<std::size_t>(settings_.restarts));
    hyper_ = fit_gp_hyperparameters(x, z, starts, bounds, settings_.fit_iterations);
    const GaussianProcess gp(x, z, *hyper_);
    // incumbent: the best posterior mean at the points walked
    double incumbent = -std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < m; ++i) {
      double mu = 0.0;
      double var = 0.0;
      gp.predict(x.col(i), mu, var);
      incumbent = std::max(incumbent, mu);
    }
    u = maximise_acquisition(gp, incumbent);
    c.origin = "model";
  }
  c.genes = space().clamp(space().lower + space().width().cwiseProduct(u));
  return c;
}

void BayesianOptimization::learn(const Candidate& candidate, double value) {
  points_.push_back((candidate.genes - space().lower).cwiseQuotient(space().width()));
  values_.push_back(value);
}

void BayesianOptimization::write_state(std::ostream& out) const {
  out << "points " << points_.size() << "\n";
  for (std::size_t i = 0; i < points_.size(); ++i) {
    write_vector(out, points_[i]);
    out << " : ";
    write_vector(out, Eigen::VectorXd::Constant(1, values_[i]));
    out << "\n";
  }
  if (hyper_) {
    out << "hyperparameters ";
    write_vector(out, hyper_->packed());
    out << "\n";
  }
}

}  // namespace wearlab::deal
