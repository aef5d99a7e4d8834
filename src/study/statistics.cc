#include "study/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

namespace wearlab::study {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string format_value(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

[[noreturn]] void fail(const std::string& function, const std::string& what) {
  throw std::invalid_argument(function + ": " + what);
}

void require_sample(const std::string& function, const char* name, std::span<const double> values) {
  if (values.empty()) fail(function, std::string(name) + " is empty (expected at least one value)");
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (std::isnan(values[i])) {
      fail(function, std::string(name) + "[" + std::to_string(i) +
                         "] is NaN (expected a number or +-infinity)");
    }
  }
}

void require_probability(const std::string& function, const char* name, double p) {
  if (!(p >= 0.0 && p <= 1.0)) {
    fail(function, std::string(name) + " = " + format_value(p) + " (expected a value in [0, 1])");
  }
}

void require_bootstrap_settings(const std::string& function, int resamples, double confidence) {
  if (resamples < 1) {
    fail(function, "resamples = " + std::to_string(resamples) + " (expected >= 1)");
  }
  if (!(confidence > 0.0 && confidence < 1.0)) {
    fail(function, "confidence = " + format_value(confidence) + " (expected a value in (0, 1))");
  }
}

void require_runs(const std::string& function, std::span<const RunToTarget> runs) {
  if (runs.empty()) fail(function, "no runs (expected at least one)");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!std::isfinite(runs[i].cost) || runs[i].cost < 0.0) {
      fail(function, "runs[" + std::to_string(i) + "].cost = " + format_value(runs[i].cost) +
                         " (expected a finite value >= 0)");
    }
  }
}

// numpy's _lerp: from the upper neighbour when the weight is >= 1/2; an infinite neighbour
// (-inf below, +inf above) wins whenever its weight is non-zero
double lerp(double a, double b, double t) {
  if (a == b || t == 0.0) return a;
  if (std::isinf(a)) return a;
  if (std::isinf(b)) return b;
  const double diff = b - a;
  return t >= 0.5 ? b - diff * (1.0 - t) : a + diff * t;
}

// type-7 quantile of an already sorted sample
double sorted_quantile(const std::vector<double>& sorted, double q) {
  const std::size_t n = sorted.size();
  const double h = static_cast<double>(n - 1) * q;
  const double lower = std::floor(h);
  const auto j = std::min(static_cast<std::size_t>(lower), n - 1);
  const std::size_t k = std::min(j + 1, n - 1);
  return lerp(sorted[j], sorted[k], h - lower);
}

// numpy.median: the mean of the two middle values for even sizes
double sorted_median(const std::vector<double>& sorted) {
  const std::size_t n = sorted.size();
  if (n % 2 == 1) return sorted[n / 2];
  return (sorted[n / 2 - 1] + sorted[n / 2]) / 2.0;
}

// percentile interval from bootstrap replicates; may hold infinities
Interval percentile_interval(double estimate, std::vector<double> replicates, double confidence) {
  std::sort(replicates.begin(), replicates.end());
  const double tail = (1.0 - confidence) / 2.0;
  return {estimate, sorted_quantile(replicates, tail), sorted_quantile(replicates, 1.0 - tail)};
}

// exact null distribution of the signed-rank statistic R+ for n differences without zeros:
// pmf[r] = P(R+ = r), r = 0..n(n+1)/2, every sign pattern equally likely; built by adding one
// rank k at a time (its sign + moves the mass up by k), as scipy's _get_wilcoxon_distr does
std::vector<double> signed_rank_pmf(std::size_t n) {
  std::vector<double> pmf{1.0};
  for (std::size_t k = 1; k <= n; ++k) {
    std::vector<double> next(k * (k + 1) / 2 + 1, 0.0);
    for (std::size_t r = 0; r < pmf.size(); ++r) {
      next[r] += 0.5 * pmf[r];
      next[r + k] += 0.5 * pmf[r];
    }
    pmf = std::move(next);
  }
  return pmf;
}

// the paired difference x - y: both infinite with the same sign is no difference
double paired_difference(double x, double y) {
  if (std::isinf(x) && std::isinf(y) && (x > 0.0) == (y > 0.0)) return 0.0;
  return x - y;
}

// the standard normal survival function 1 - Phi(z)
double normal_sf(double z) {
  return 0.5 * std::erfc(z / std::sqrt(2.0));
}

}  // namespace

std::uint64_t uniform_index(std::mt19937_64& rng, std::uint64_t n) {
  if (n == 0) fail("uniform_index", "n = 0 (expected n >= 1)");
  static_assert(std::mt19937_64::min() == 0 &&
                std::mt19937_64::max() == std::numeric_limits<std::uint64_t>::max());
  // outputs below 2^64 mod n would make the smallest indices more likely
  const std::uint64_t threshold = (0 - n) % n;
  std::uint64_t r = rng();
  while (r < threshold) r = rng();
  return r % n;
}

double quantile(std::span<const double> values, double q) {
  require_sample("quantile", "values", values);
  require_probability("quantile", "q", q);
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  return sorted_quantile(sorted, q);
}

std::vector<double> quantiles(std::span<const double> values, std::span<const double> qs) {
  require_sample("quantiles", "values", values);
  for (double q : qs) require_probability("quantiles", "q", q);
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> out;
  out.reserve(qs.size());
  for (double q : qs) out.push_back(sorted_quantile(sorted, q));
  return out;
}

double median(std::span<const double> values) {
  require_sample("median", "values", values);
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  return sorted_median(sorted);
}

Interval bootstrap_interval(std::span<const double> values, const Statistic& statistic,
                            std::mt19937_64& rng, int resamples, double confidence) {
  require_sample("bootstrap_interval", "values", values);
  require_bootstrap_settings("bootstrap_interval", resamples, confidence);
  if (!statistic) fail("bootstrap_interval", "statistic is empty (expected a callable)");
  const double estimate = statistic(values);

  // draw resamples with replacement, in a fixed order of draws
  std::vector<double> replicates;
  replicates.reserve(static_cast<std::size_t>(resamples));
  std::vector<double> resample(values.size());
  for (int b = 0; b < resamples; ++b) {
    for (double& v : resample) v = values[uniform_index(rng, values.size())];
    const double r = statistic(resample);
    if (std::isnan(r)) {
      fail("bootstrap_interval",
           "the statistic returned NaN on resample " + std::to_string(b) + " (expected a number)");
    }
    replicates.push_back(r);
  }
  return percentile_interval(estimate, std::move(replicates), confidence);
}

Interval bootstrap_median_interval(std::span<const double> values, std::mt19937_64& rng,
                                   int resamples, double confidence) {
  require_sample("bootstrap_median_interval", "values", values);
  const Statistic statistic = [](std::span<const double> sample) {
    std::vector<double> sorted(sample.begin(), sample.end());
    std::sort(sorted.begin(), sorted.end());
    return sorted_median(sorted);
  };
  return bootstrap_interval(values, statistic, rng, resamples, confidence);
}

namespace {

// the midranks of |d| (an infinite difference ranks above every finite one) summed into
// R+ and R-; returns the tie term, the sum of t(t^2 - 1) over groups of t tied |d|
double rank_sums(const std::vector<double>& d, WilcoxonResult& result) {
  const std::size_t n = d.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return std::abs(d[a]) < std::abs(d[b]); });
  double tie_term = 0.0;
  for (std::size_t i = 0; i < n;) {
    std::size_t end = i + 1;
    while (end < n && std::abs(d[order[end]]) == std::abs(d[order[i]])) ++end;
    const double t = static_cast<double>(end - i);
    const double midrank = static_cast<double>(i + 1 + end) / 2.0;  // mean of ranks i+1..end
    for (std::size_t k = i; k < end; ++k) {
      (d[order[k]] > 0.0 ? result.r_plus : result.r_minus) += midrank;
    }
    tie_term += t * (t * t - 1.0);
    i = end;
  }
  return tie_term;
}

// the exact p-value of R+ over `n` nonzero differences
double exact_p_value(std::size_t n, double r_plus, Alternative alternative) {
  const std::vector<double> pmf = signed_rank_pmf(n);
  // scipy 1.10 truncates R+ to an integer here, also when midranks make it a half
  const auto r = static_cast<std::size_t>(r_plus);
  double p_less = 0.0;
  double p_greater = 0.0;
  for (std::size_t k = 0; k < pmf.size(); ++k) {
    if (k <= r) p_less += pmf[k];
    if (k >= r) p_greater += pmf[k];
  }
  double p = 0.0;
  if (alternative == Alternative::kTwoSided) {
    p = r == (pmf.size() - 1) / 2 ? 1.0 : 2.0 * std::min(p_less, p_greater);
  } else {
    p = alternative == Alternative::kGreater ? p_greater : p_less;
  }
  return std::clamp(p, 0.0, 1.0);
}

// the normal approximation with the tie correction and no continuity correction: sets z and
// the p-value
void normal_p_value(std::size_t n, double tie_term, Alternative alternative,
                    WilcoxonResult& result) {
  const double nd = static_cast<double>(n);
  const double mean = nd * (nd + 1.0) / 4.0;
  const double variance = (nd * (nd + 1.0) * (2.0 * nd + 1.0) - 0.5 * tie_term) / 24.0;
  if (!(variance > 0.0)) {
    result.p_value = 1.0;
    return;
  }
  result.z = (result.statistic - mean) / std::sqrt(variance);
  if (alternative == Alternative::kTwoSided) {
    result.p_value = std::min(1.0, 2.0 * normal_sf(std::abs(result.z)));
  } else if (alternative == Alternative::kGreater) {
    result.p_value = normal_sf(result.z);
  } else {
    result.p_value = normal_sf(-result.z);
  }
}

}  // namespace

WilcoxonResult wilcoxon_signed_rank(std::span<const double> x, std::span<const double> y,
                                    Alternative alternative, WilcoxonMethod method) {
  require_sample("wilcoxon_signed_rank", "x", x);
  require_sample("wilcoxon_signed_rank", "y", y);
  if (x.size() != y.size()) {
    fail("wilcoxon_signed_rank", "x has " + std::to_string(x.size()) + " values and y has " +
                                     std::to_string(y.size()) +
                                     " (expected paired samples of equal size)");
  }
  WilcoxonResult result;
  std::vector<double> d;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double diff = paired_difference(x[i], y[i]);
    if (diff == 0.0) {
      ++result.zeros;
    } else {
      d.push_back(diff);
    }
  }
  result.n = static_cast<int>(d.size());

  if (method == WilcoxonMethod::kAuto) {
    method = x.size() <= kWilcoxonExactLimit ? WilcoxonMethod::kExact : WilcoxonMethod::kNormal;
  }
  if (method == WilcoxonMethod::kExact && result.zeros > 0) method = WilcoxonMethod::kNormal;
  result.method = method;
  if (d.empty()) {
    // every difference is zero: no evidence either way (scipy raises here)
    result.p_value = 1.0;
    return result;
  }

  const double tie_term = rank_sums(d, result);
  result.statistic = alternative == Alternative::kTwoSided ? std::min(result.r_plus, result.r_minus)
                                                           : result.r_plus;
  if (method == WilcoxonMethod::kExact) {
    result.p_value = exact_p_value(d.size(), result.r_plus, alternative);
  } else {
    normal_p_value(d.size(), tie_term, alternative, result);
  }
  return result;
}

double a12(std::span<const double> x, std::span<const double> y) {
  require_sample("a12", "x", x);
  require_sample("a12", "y", y);
  double wins = 0.0;
  for (double a : x) {
    for (double b : y) wins += a > b ? 1.0 : (a == b ? 0.5 : 0.0);
  }
  return wins / (static_cast<double>(x.size()) * static_cast<double>(y.size()));
}

double a12_better(std::span<const double> x, std::span<const double> reference, Better better) {
  return better == Better::kHigher ? a12(x, reference) : a12(reference, x);
}

std::vector<double> holm_adjust(std::span<const double> p_values) {
  for (std::size_t i = 0; i < p_values.size(); ++i) {
    if (!(p_values[i] >= 0.0 && p_values[i] <= 1.0)) {
      fail("holm_adjust", "p_values[" + std::to_string(i) + "] = " + format_value(p_values[i]) +
                              " (expected a value in [0, 1])");
    }
  }
  const std::size_t m = p_values.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return p_values[a] < p_values[b]; });
  // step down: multiply by the number of hypotheses still standing, keep monotone
  std::vector<double> adjusted(m);
  double running = 0.0;
  for (std::size_t rank = 0; rank < m; ++rank) {
    const std::size_t i = order[rank];
    const double scaled = std::min(1.0, static_cast<double>(m - rank) * p_values[i]);
    running = std::max(running, scaled);
    adjusted[i] = running;
  }
  return adjusted;
}

double average_runtime(std::span<const RunToTarget> runs) {
  require_runs("average_runtime", runs);
  double total = 0.0;
  int successes = 0;
  for (const RunToTarget& run : runs) {
    total += run.cost;
    if (run.reached) ++successes;
  }
  return successes == 0 ? kInf : total / successes;
}

Interval bootstrap_average_runtime_interval(std::span<const RunToTarget> runs, std::mt19937_64& rng,
                                            int resamples, double confidence) {
  require_runs("bootstrap_average_runtime_interval", runs);
  require_bootstrap_settings("bootstrap_average_runtime_interval", resamples, confidence);
  const double estimate = average_runtime(runs);
  std::vector<double> replicates;
  replicates.reserve(static_cast<std::size_t>(resamples));
  std::vector<RunToTarget> resample(runs.size());
  for (int b = 0; b < resamples; ++b) {
    for (RunToTarget& run : resample) run = runs[uniform_index(rng, runs.size())];
    replicates.push_back(average_runtime(resample));
  }
  return percentile_interval(estimate, std::move(replicates), confidence);
}

std::vector<double> simulated_restart_runtimes(std::span<const RunToTarget> runs,
                                               std::mt19937_64& rng, int count) {
  require_runs("simulated_restart_runtimes", runs);
  if (count < 0) {
    fail("simulated_restart_runtimes", "count = " + std::to_string(count) + " (expected >= 0)");
  }
  const bool any_success =
      std::any_of(runs.begin(), runs.end(), [](const RunToTarget& r) { return r.reached; });
  std::vector<double> runtimes;
  runtimes.reserve(static_cast<std::size_t>(count));
  for (int s = 0; s < count; ++s) {
    if (!any_success) {
      runtimes.push_back(kInf);
      continue;
    }
    // restart from drawn runs until a successful one is drawn
    double runtime = 0.0;
    for (;;) {
      const RunToTarget& run = runs[uniform_index(rng, runs.size())];
      runtime += run.cost;
      if (run.reached) break;
    }
    runtimes.push_back(runtime);
  }
  return runtimes;
}

std::vector<EcdfPoint> ecdf(std::span<const double> values) {
  require_sample("ecdf", "values", values);
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  const double n = static_cast<double>(sorted.size());
  std::vector<EcdfPoint> points;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const bool last_of_group = i + 1 == sorted.size() || sorted[i + 1] != sorted[i];
    if (last_of_group && std::isfinite(sorted[i])) {
      points.push_back({sorted[i], static_cast<double>(i + 1) / n});
    }
  }
  return points;
}

double ecdf_at(std::span<const double> values, double v) {
  require_sample("ecdf_at", "values", values);
  if (std::isnan(v)) fail("ecdf_at", "v is NaN (expected a number)");
  const auto below = std::count_if(values.begin(), values.end(), [v](double x) { return x <= v; });
  return static_cast<double>(below) / static_cast<double>(values.size());
}

}  // namespace wearlab::study
