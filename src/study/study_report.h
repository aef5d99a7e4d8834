#pragma once
/// From a study's runs to its tidy tables (DESIGN.md, "A study's output folder"): one CSV row
/// per proposal, per trial × servo, per run, per learner; all computed from the run records
/// alone, so the same runs give the same bytes.

#include <string>
#include <vector>

#include "study/statistics.h"
#include "study/study_runner.h"
#include "study/study_spec.h"

namespace wearlab::study {

/// Per-run outcome (a row of runs.csv).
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
  bool reached_target = false;
  int trials_to_target = 0;            ///< trials until best true speed >= target (if reached)
  double life_used_to_target = 0.0;    ///< robot life used when the target was reached [-]
  double life_used_final = 0.0;        ///< robot life used at the end of the budget [-]
  double life_used_final_low = 0.0;    ///< the same with the band's least-damage parameters [-]
  double life_used_final_high = 0.0;   ///< the same with the band's most-damage parameters [-]
  double energy_j = 0.0;               ///< electrical energy over all trials [J]
};

/// The convergence target speed of the study [cm/s]: the spec's speed, or its fraction of the
/// best true speed any run found.
double target_speed_cm_s(const StudySpec& spec, const std::vector<RunRecord>& runs);

/// Metrics of every run against `target_cm_s`.
std::vector<RunMetrics> run_metrics(const StudySpec& spec, const std::vector<RunRecord>& runs,
                                    double target_cm_s);

/// trials.csv text.
std::string trials_csv(const StudySpec& spec, const std::vector<RunRecord>& runs);
/// servos.csv text.
std::string servos_csv(const StudySpec& spec, const std::vector<RunRecord>& runs);
/// runs.csv text.
std::string runs_csv(const StudySpec& spec, const std::vector<RunMetrics>& metrics, double target_cm_s);

/// One learner's summary (a row of summary.csv).
struct LearnerSummary {
  std::string learner;
  int runs = 0;
  int reached = 0;
  double target_speed_cm_s = 0.0;
  Interval best_true_speed_cm_s;   ///< median and 95% bootstrap interval
  Interval trials_to_target;       ///< median (unreached runs count as never: +inf)
  Interval trials_to_target_art;   ///< COCO aRT and its bootstrap interval
  Interval life_used_to_target;    ///< median (unreached: +inf)
  Interval life_used_to_target_art;  ///< aRT with life used as the cost
  Interval life_used_final;        ///< median life used at the end of the budget
  Interval trials;                 ///< median physical trials spent
  double rejected_fraction = 0.0;  ///< rejected proposals / proposals
  /// Mann–Whitney U against DEAL (NaN for DEAL itself or without DEAL), Holm-adjusted across
  /// the learners, for best true speed, trials to target and final life used.
  double p_best_true_speed = 0.0, p_holm_best_true_speed = 0.0, a12_best_true_speed = 0.0;
  double p_trials_to_target = 0.0, p_holm_trials_to_target = 0.0, a12_trials_to_target = 0.0;
  double p_life_used_final = 0.0, p_holm_life_used_final = 0.0, a12_life_used_final = 0.0;
};

/// Summaries per learner, in spec order; bootstrap draws seeded from the study seed.
std::vector<LearnerSummary> summarize(const StudySpec& spec, const std::vector<RunMetrics>& metrics,
                                      double target_cm_s);

/// summary.csv text.
std::string summary_csv(const StudySpec& spec, const std::vector<LearnerSummary>& summaries);

/// The comparison table printed at the end of a study.
std::string summary_table(const std::vector<LearnerSummary>& summaries);

}  // namespace wearlab::study
