#pragma once
/// From a study's runs to its tidy tables (DESIGN.md, "A study's output folder"): one CSV row
/// per proposal, per trial × servo, per run and target, per learner and target; all computed from
/// the run records alone, so the same runs give the same bytes.

#include <string>
#include <vector>

#include "study/statistics.h"
#include "study/study_runner.h"
#include "study/study_spec.h"

namespace wearlab::study {

/// A run's outcome with respect to one target.
struct TargetOutcome {
  double target_cm_s = 0.0;          ///< the target speed [cm/s]
  bool reached = false;              ///< best true speed reached the target within the budget
  int trials_to_target = 0;          ///< first trial whose best true speed >= target (if reached)
  double life_used_to_target = 0.0;  ///< robot life used at that trial [-] (if reached)
};

/// Per-run outcome; with its targets, the rows of runs.csv.
struct RunMetrics {
  std::string learner;
  int seed = 0;
  std::uint64_t run_seed = 0;
  int trials = 0;
  int proposals = 0;
  int rejected = 0;
  int falls = 0;
  bool finished = false;
  double best_speed_cm_s = 0.0;        ///< final best measured speed [cm/s]
  double best_true_speed_cm_s = 0.0;   ///< noise-free speed of the final best [cm/s]
  double life_used_final = 0.0;        ///< robot life used at the end of the budget [-]
  double life_used_final_low = 0.0;    ///< the same with the band's least-damage parameters [-]
  double life_used_final_high = 0.0;   ///< the same with the band's most-damage parameters [-]
  double energy_j = 0.0;               ///< electrical energy over all trials [J]
  std::vector<TargetOutcome> targets;  ///< one per spec target, in the spec's (ascending) order
};

/// Metrics of every run against every target of the spec (spec.targets_cm_s).
std::vector<RunMetrics> run_metrics(const StudySpec& spec, const std::vector<RunRecord>& runs);

/// trials.csv text.
std::string trials_csv(const StudySpec& spec, const std::vector<RunRecord>& runs);
/// servos.csv text.
std::string servos_csv(const StudySpec& spec, const std::vector<RunRecord>& runs);
/// runs.csv text: one row per run and target, sorted by learner (spec order), seed, target;
/// the target-independent columns repeat on each of a run's rows.
std::string runs_csv(const StudySpec& spec, const std::vector<RunMetrics>& metrics);

/// A paired comparison of one learner with the reference learner on one metric.
struct Comparison {
  double p = 0.0;       ///< two-sided Wilcoxon signed-rank p over the paired seeds
  double p_holm = 0.0;  ///< p Holm-adjusted over every comparison of the study
  double a12 = 0.0;     ///< probability that this learner is better than the reference (> 0.5:
                        ///< better), oriented per metric (higher speed, fewer trials, less life)
};

/// One learner's summary at one target (a row of summary.csv).
struct LearnerSummary {
  std::string learner;
  double target_cm_s = 0.0;
  int runs = 0;
  int reached = 0;
  Interval best_true_speed_cm_s;     ///< median and 95% bootstrap interval
  Interval trials_to_target;         ///< median (unreached runs count as never: +inf)
  Interval trials_to_target_art;     ///< COCO aRT and its bootstrap interval
  Interval life_used_to_target;      ///< median (unreached: +inf)
  Interval life_used_to_target_art;  ///< aRT with life used as the cost
  Interval life_used_final;          ///< median life used at the end of the budget
  Interval trials;                   ///< median physical trials spent
  double rejected_fraction = 0.0;    ///< rejected proposals / proposals
  /// Against the reference learner (every field NaN for the reference itself).
  Comparison vs_trials_to_target, vs_life_used_to_target, vs_best_speed, vs_life_used_final;
};

/// Summaries per learner (spec order) and target (ascending); bootstrap draws seeded from the
/// study seed. The comparisons pair runs by seed index. Holm's correction runs over every
/// distinct hypothesis of the study: per learner other than the reference, trials to target
/// and life used to target at each target, best true speed and final life used once (they do
/// not depend on the target; their rows repeat the same numbers).
std::vector<LearnerSummary> summarize(const StudySpec& spec,
                                      const std::vector<RunMetrics>& metrics);

/// summary.csv text.
std::string summary_csv(const StudySpec& spec, const std::vector<LearnerSummary>& summaries);

/// The comparison table printed at the end of a study.
std::string summary_table(const StudySpec& spec, const std::vector<LearnerSummary>& summaries);

}  // namespace wearlab::study
