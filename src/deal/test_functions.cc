#include "deal/test_functions.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wearlab::deal {

double sphere(const Eigen::VectorXd& x) {
  return x.squaredNorm();
}

double ellipsoid(const Eigen::VectorXd& x) {
  const Eigen::Index n = x.size();
  double f = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double exponent = n > 1 ? 6.0 * static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
    f += std::pow(10.0, exponent) * x[i] * x[i];
  }
  return f;
}

double rosenbrock(const Eigen::VectorXd& x) {
  double f = 0.0;
  for (Eigen::Index i = 0; i + 1 < x.size(); ++i) {
    const double a = x[i + 1] - x[i] * x[i];
    const double b = 1.0 - x[i];
    f += 100.0 * a * a + b * b;
  }
  return f;
}

double rastrigin(const Eigen::VectorXd& x) {
  double f = 10.0 * static_cast<double>(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    f += x[i] * x[i] - 10.0 * std::cos(2.0 * std::numbers::pi * x[i]);
  }
  return f;
}

std::string TestFunction::name() const {
  const char* base = kind == TestFunctionKind::kSphere       ? "sphere"
                     : kind == TestFunctionKind::kEllipsoid  ? "ellipsoid"
                     : kind == TestFunctionKind::kRosenbrock ? "rosenbrock"
                                                             : "rastrigin";
  return (noisy ? std::string("noisy-") : std::string()) + base;
}

double TestFunction::value(const Eigen::VectorXd& x) const {
  switch (kind) {
    case TestFunctionKind::kSphere:
      return sphere(x);
    case TestFunctionKind::kEllipsoid:
      return ellipsoid(x);
    case TestFunctionKind::kRosenbrock:
      return rosenbrock(x);
    case TestFunctionKind::kRastrigin:
      return rastrigin(x);
  }
  return sphere(x);
}

double TestFunction::measure(const Eigen::VectorXd& x, Rng& rng) const {
  const double f = value(x);
  return noisy ? f * std::exp(noise_level * normal(rng)) : f;
}

TestFunction parse_test_function(const std::string& name, double noise_level) {
  TestFunction f;
  f.noise_level = noise_level;
  std::string base = name;
  if (base.rfind("noisy-", 0) == 0) {
    f.noisy = true;
    base = base.substr(6);
  }
  if (base == "sphere") {
    f.kind = TestFunctionKind::kSphere;
  } else if (base == "ellipsoid") {
    f.kind = TestFunctionKind::kEllipsoid;
  } else if (base == "rosenbrock") {
    f.kind = TestFunctionKind::kRosenbrock;
  } else if (base == "rastrigin") {
    f.kind = TestFunctionKind::kRastrigin;
  } else {
    throw std::invalid_argument("unknown test function '" + name +
                                "', expected sphere, ellipsoid, rosenbrock or rastrigin, "
                                "optionally prefixed by noisy-");
  }
  if (!(noise_level >= 0.0) || !std::isfinite(noise_level)) {
    throw std::invalid_argument("test function noise level = " + std::to_string(noise_level) +
                                ", expected a finite value >= 0");
  }
  return f;
}

}  // namespace wearlab::deal
