#pragma once
/// Statistics for comparing learners over seeded runs: quantiles, percentile-bootstrap
/// intervals, the Wilcoxon signed-rank test for paired seeds with Holm's correction, the
/// Vargha–Delaney effect size, COCO's runtime to a target
/// (aRT and simulated restarts) and empirical distribution functions.
///
/// Conventions follow ../shared/references/learners-and-reporting.md §3 ("Statistical tests":
/// paired seeds, Holm–Bonferroni, percentile-bootstrap 95% intervals; "COCO/BBOB": aRT,
/// simulated run-lengths, runtime ECDFs). Every random draw comes from the `std::mt19937_64`
/// passed in, through `uniform_index`, so results are identical on every standard library.
///
/// Bad input (an empty sample, a NaN, a probability outside [0, 1]) throws
/// std::invalid_argument naming the function, the bad value and what was expected.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <random>
#include <span>
#include <vector>

namespace wearlab::study {

/// Unbiased uniform draw from {0, 1, ..., n - 1}: raw 64-bit outputs below 2^64 mod n are
/// rejected before taking the remainder, so every index is exactly equally likely. Consumes
/// one or (rarely) more outputs of `rng`. Throws std::invalid_argument when n == 0.
std::uint64_t uniform_index(std::mt19937_64& rng, std::uint64_t n);

/// Sample quantile with linear interpolation between order statistics (Hyndman & Fan 1996
/// type 7; numpy.quantile's default `method="linear"`, pandas' `Series.quantile` default).
/// With the sorted sample x_0 <= ... <= x_{n-1}, h = (n - 1) q, j = floor(h), g = h - j:
///   Q(q) = x_j + g (x_{j+1} - x_j),
/// evaluated in numpy's form (from the upper neighbour when g >= 0.5) so that results agree
/// with numpy bit for bit. +-infinity is allowed (e.g. the runtime of a run that never reached
/// its target) and interpolates to infinity; NaN is rejected.
/// @param[in] values sample (any order, size >= 1)
/// @param[in] q probability in [0, 1]
double quantile(std::span<const double> values, double q);

/// Quantiles at several probabilities, sorting the sample once; same definition as `quantile`.
std::vector<double> quantiles(std::span<const double> values, std::span<const double> qs);

/// Median: `quantile(values, 0.5)` (the mean of the two middle values for even sizes).
double median(std::span<const double> values);

/// A statistic of a sample, for the bootstrap (e.g. `median`).
using Statistic = std::function<double(std::span<const double>)>;

/// A point estimate with a confidence interval.
struct Interval {
  double estimate = 0.0;  ///< the statistic on the full sample
  double low = 0.0;       ///< lower bound of the interval
  double high = 0.0;      ///< upper bound of the interval
};

/// Percentile bootstrap interval of `statistic` (Efron): `resamples` samples of the same size
/// are drawn with replacement (indices by `uniform_index`), the statistic is computed on each,
/// and the interval is the (1 - confidence)/2 and (1 + confidence)/2 quantiles (`quantile`,
/// type 7) of those values. Deterministic for a given state of `rng`.
/// @param[in] values sample, size >= 1
/// @param[in] statistic computed on the sample and on every resample
/// @param[in,out] rng generator; advanced by about resamples * size draws
/// @param[in] resamples number of bootstrap samples, >= 1
/// @param[in] confidence coverage in (0, 1), 0.95 for the 2.5–97.5 percentile interval
Interval bootstrap_interval(std::span<const double> values, const Statistic& statistic,
                            std::mt19937_64& rng, int resamples = 10000, double confidence = 0.95);

/// Percentile bootstrap interval of the median (`bootstrap_interval` with `median`).
Interval bootstrap_median_interval(std::span<const double> values, std::mt19937_64& rng,
                                   int resamples = 10000, double confidence = 0.95);

/// The alternative hypothesis of a paired test on the differences d = x - y.
enum class Alternative {
  kTwoSided,  ///< the distribution of d is not symmetric about zero
  kGreater,   ///< d tends to be positive (x tends to exceed y)
  kLess,      ///< d tends to be negative
};

/// How the Wilcoxon signed-rank p-value is computed.
enum class WilcoxonMethod {
  kAuto,    ///< kExact for at most kWilcoxonExactLimit pairs, else kNormal (scipy 1.10's
            ///< mode="auto"; the count is of all pairs, zero differences included)
  kExact,   ///< exact null distribution of R+; falls back to kNormal when a difference is zero
  kNormal,  ///< normal approximation with the tie correction, no continuity correction
};

/// Largest number of pairs for which kAuto uses the exact distribution (scipy 1.10: 50).
inline constexpr std::size_t kWilcoxonExactLimit = 50;

/// Result of a Wilcoxon signed-rank test.
struct WilcoxonResult {
  double statistic = 0.0;  ///< scipy's `statistic`: min(R+, R-) two-sided, R+ one-sided
  double r_plus = 0.0;     ///< sum of the midranks of |d| over positive differences
  double r_minus = 0.0;    ///< the same over negative differences
  double p_value = 1.0;    ///< in [0, 1]
  double z = 0.0;          ///< standardised statistic of the normal approximation (0 when exact)
  int n = 0;               ///< nonzero differences ranked
  int zeros = 0;           ///< zero differences, dropped (zero_method "wilcox")
  WilcoxonMethod method = WilcoxonMethod::kExact;  ///< kExact or kNormal, as used
};

/// Wilcoxon signed-rank test of paired samples, mirroring scipy.stats.wilcoxon 1.10 with its
/// defaults (zero_method="wilcox", correction=False, mode="auto"):
/// - d_i = x_i - y_i; zero differences are dropped. Both x_i and y_i infinite with the same
///   sign (a run of each learner that never reached a target) counts as a zero difference;
///   one of them infinite gives an infinite difference, which ranks above every finite one.
/// - |d| is ranked with midranks for ties; R+ and R- sum the ranks of positive and negative d.
/// - Exact: p from the null distribution of R+ (every sign pattern equally likely) at
///   r = floor(R+) (scipy truncates half-integer R+ from ties the same way); two-sided
///   p = min(1, 2 min(P(R+ <= r), P(R+ >= r))), and 1 when r = floor(n(n+1)/4);
///   greater: P(R+ >= r); less: P(R+ <= r). Any zero difference switches to the normal
///   approximation, as scipy does.
/// - Normal: mu = n(n+1)/4, sigma^2 = (n(n+1)(2n+1) - sum_t t(t^2-1)/2)/24 over tie groups of
///   size t, z = (T - mu)/sigma with T = min(R+, R-) two-sided (p = 2(1 - Phi(|z|))) and
///   T = R+ one-sided (greater: 1 - Phi(z), less: Phi(z)).
/// - When every difference is zero, p = 1 (scipy raises an error instead).
/// @param[in] x, y paired samples of equal size >= 1, no NaN
/// @param[in] alternative two-sided, or the direction of x - y under the alternative
/// @param[in] method kAuto, or force one
WilcoxonResult wilcoxon_signed_rank(std::span<const double> x, std::span<const double> y,
                                    Alternative alternative = Alternative::kTwoSided,
                                    WilcoxonMethod method = WilcoxonMethod::kAuto);

/// Vargha–Delaney A12: the probability that a random value of x exceeds a random value of y,
/// ties counting one half, over all n_x n_y pairs: #{x_i > y_j} + #{x_i == y_j}/2, divided by
/// n_x n_y. Infinities compare as extreme values (two +inf are tied).
/// @param[in] x, y samples of size >= 1, no NaN
double a12(std::span<const double> x, std::span<const double> y);

/// Which direction of a metric is better.
enum class Better {
  kHigher,  ///< e.g. speed
  kLower,   ///< e.g. trials to target, life used
};

/// A12 oriented so that above 0.5 means x is better than `reference`: the probability that a
/// random value of x is better than a random value of `reference`, ties counting one half.
/// kHigher: a12(x, reference); kLower: a12(reference, x).
double a12_better(std::span<const double> x, std::span<const double> reference, Better better);

/// Holm–Bonferroni adjusted p-values, in the input order. With the p-values sorted ascending,
/// p_(1) <= ... <= p_(m): adj_(i) = max_{j <= i} min(1, (m - j + 1) p_(j)). Rejecting every
/// hypothesis whose adjusted p-value is <= alpha is Holm's step-down procedure at family-wise
/// level alpha (the same numbers as statsmodels' multipletests(method="holm")).
/// @param[in] p_values each in [0, 1]; may be empty
std::vector<double> holm_adjust(std::span<const double> p_values);

/// The outcome of one run with respect to a target, in the currency of the runtime
/// (physical trials, or life used).
struct RunToTarget {
  double cost = 0.0;     ///< cost until the target was first reached; when not reached, the
                         ///< whole cost of the run (its budget spent), a lower bound on the runtime
  bool reached = false;  ///< whether the run reached the target
};

/// COCO's average runtime: aRT = (sum of `cost` over all runs) / (number of successful runs),
/// the estimator of E[RT_s] + (1 - p_s)/p_s E[RT_us] for a restarted algorithm
/// (learners-and-reporting.md §3, COCO/BBOB "aRT"). +infinity when no run reached the target.
/// @param[in] runs size >= 1, every cost finite and >= 0
double average_runtime(std::span<const RunToTarget> runs);

/// Percentile bootstrap interval of `average_runtime`: runs are resampled with replacement;
/// a resample without a success has aRT = +infinity, so `high` (and `low`) may be infinite.
Interval bootstrap_average_runtime_interval(std::span<const RunToTarget> runs, std::mt19937_64& rng,
                                            int resamples = 10000, double confidence = 0.95);

/// COCO's simulated restarts (learners-and-reporting.md §3, "simulated run-lengths"): for each
/// of `count` simulated runs, draw runs uniformly with replacement and add up their costs until
/// a successful run is drawn (its cost included). The simulated runtimes are samples of the
/// runtime of the restarted learner; their mean estimates aRT, and their ECDF is COCO's runtime
/// ECDF. When no run succeeded, every simulated runtime is +infinity.
/// @param[in] runs size >= 1, every cost finite and >= 0
/// @param[in] count number of simulated runs, >= 0
std::vector<double> simulated_restart_runtimes(std::span<const RunToTarget> runs,
                                               std::mt19937_64& rng, int count);

/// One step of an empirical distribution function.
struct EcdfPoint {
  double value = 0.0;     ///< a distinct finite sample value
  double fraction = 0.0;  ///< share of the whole sample that is <= value, in (0, 1]
};

/// Empirical distribution function F(v) = #{x_i <= v} / n as its steps: one point per distinct
/// finite value, ascending. +infinity (a run that never reached its target) counts in n but
/// makes no step, so the curve ends at the success rate, as in COCO's runtime ECDFs; -infinity
/// counts as below every value. NaN is rejected.
std::vector<EcdfPoint> ecdf(std::span<const double> values);

/// F(v) = #{x_i <= v} / n for one v; same conventions as `ecdf`.
double ecdf_at(std::span<const double> values, double v);

}  // namespace wearlab::study
