#include "study/study_report.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace wearlab::study {
namespace {

// a spec with two learners, DEAL first
StudySpec two_learner_spec() {
  StudySpec spec;
  spec.name = "hand";
  spec.seed = 3;
  spec.seeds = 2;
  spec.budget = 3;
  spec.learners = {{"deal", "deal", {}, {}, {}}, {"ga", "ga", {}, {}, {}}};
  spec.targets_cm_s = {34.0, 38.0};
  spec.reference = "deal";
  return spec;
}

// a walked proposal with its running best and wear
ProposalRecord walked(int trial, double speed, double best_true, double life) {
  ProposalRecord p;
  p.candidate = trial - 1;
  p.trial = trial;
  p.genes = Eigen::VectorXd::Constant(20, 1.0);
  p.speed_cm_s = speed;
  p.true_speed_cm_s = speed;
  p.best_speed_cm_s = speed;
  p.best_true_speed_cm_s = best_true;
  p.life_used_max = life;
  p.life_used_sum = 2 * life;
  p.end_reason = aibo::TrialEndReason::kCompleted;
  return p;
}

ProposalRecord rejected_after(const ProposalRecord& previous) {
  ProposalRecord p = previous;
  p.candidate = previous.candidate + 1;
  p.trial.reset();
  p.rejected_reason = "divergence 5 < 12";
  return p;
}

std::vector<RunRecord> hand_runs() {
  RunRecord a{
      0, 1, 11, true, {walked(1, 30, 30, 0.1), walked(2, 34, 34, 0.2), walked(3, 35, 35, 0.3)}};
  RunRecord b{0, 2, 12, true, {walked(1, 20, 20, 0.1)}};
  b.proposals.push_back(rejected_after(b.proposals.back()));
  b.proposals.push_back(walked(2, 40, 40, 0.25));
  b.proposals.back().candidate = 2;
  b.proposals.push_back(walked(3, 30, 40, 0.5));
  b.proposals.back().candidate = 3;
  RunRecord c{
      1, 1, 11, true, {walked(1, 20, 20, 0.2), walked(2, 21, 21, 0.4), walked(3, 22, 22, 0.6)}};
  RunRecord d{
      1, 2, 12, true, {walked(1, 25, 25, 0.1), walked(2, 36, 36, 0.3), walked(3, 36, 36, 0.5)}};
  return {a, b, c, d};
}

// trials and life used to each target are read at the first trial whose best true speed
// reaches it; a run that never does is not reached
TEST(StudyReport, RunMetricsMatchHandCountAtEveryTarget) {
  const StudySpec spec = two_learner_spec();
  const std::vector<RunMetrics> m = run_metrics(spec, hand_runs());
  ASSERT_EQ(m.size(), 4u);
  ASSERT_EQ(m[0].targets.size(), 2u);
  EXPECT_DOUBLE_EQ(m[0].targets[0].target_cm_s, 34.0);
  EXPECT_TRUE(m[0].targets[0].reached);
  EXPECT_EQ(m[0].targets[0].trials_to_target, 2);
  EXPECT_DOUBLE_EQ(m[0].targets[0].life_used_to_target, 0.2);
  EXPECT_FALSE(m[0].targets[1].reached);
  EXPECT_DOUBLE_EQ(m[0].life_used_final, 0.3);
  EXPECT_EQ(m[1].proposals, 4);
  EXPECT_EQ(m[1].rejected, 1);
  EXPECT_EQ(m[1].trials, 3);
  EXPECT_EQ(m[1].targets[0].trials_to_target, 2);
  EXPECT_EQ(m[1].targets[1].trials_to_target, 2);
  EXPECT_FALSE(m[2].targets[0].reached);
  EXPECT_EQ(m[3].targets[0].trials_to_target, 2);
  EXPECT_DOUBLE_EQ(m[3].targets[0].life_used_to_target, 0.3);
  EXPECT_FALSE(m[3].targets[1].reached);
}

// runs.csv has one row per run and target, sorted by learner, seed, target, with target_cm_s
TEST(StudyReport, RunsCsvHasOneRowPerRunAndTarget) {
  const StudySpec spec = two_learner_spec();
  const std::string csv = runs_csv(spec, run_metrics(spec, hand_runs()));
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  EXPECT_NE(line.find(",target_cm_s,reached_target,trials_to_target,"), std::string::npos) << line;
  std::vector<std::string> keys;
  while (std::getline(lines, line)) {
    std::istringstream cells(line);
    std::vector<std::string> c;
    std::string cell;
    while (std::getline(cells, cell, ',')) c.push_back(cell);
    ASSERT_GT(c.size(), 13u) << line;
    keys.push_back(c[1] + "/" + c[2] + "/" + c[11] + "/" + c[13]);
  }
  EXPECT_EQ(keys,
            (std::vector<std::string>{"deal/1/34/2", "deal/1/38/", "deal/2/34/2", "deal/2/38/2",
                                      "ga/1/34/", "ga/1/38/", "ga/2/34/2", "ga/2/38/"}));
}

// medians, COCO's aRT, and the paired comparison with DEAL per target, by hand:
// best speed ga {22, 36} vs deal {35, 40}: d = -13, -4, exact n = 2, R+ = 0, p = 2 P(R+ <= 0)
// = 0.5; A12 = P(ga > deal) = 1/4. Final life ga {0.6, 0.5} vs deal {0.3, 0.5}: one zero
// difference, normal approximation with n = 1: z = -1, p = erfc(1/sqrt 2); A12 (less is
// better) = P(ga < deal) + ties/2 = 0.5/4. Trials to 34: ga {inf, 2} vs deal {2, 2}: the same
// p; A12 = (0.5 + 0.5)/4. Holm over the six hypotheses (p 0.5, 0.317 x4, 0.5) gives 1 for all.
TEST(StudyReport, SummaryMatchesHandComputation) {
  const StudySpec spec = two_learner_spec();
  const auto s = summarize(spec, run_metrics(spec, hand_runs()));
  ASSERT_EQ(s.size(), 4u);
  // deal at 34: best true 35 and 40; both reach the target at trial 2
  EXPECT_EQ(s[0].learner, "deal");
  EXPECT_DOUBLE_EQ(s[0].target_cm_s, 34.0);
  EXPECT_DOUBLE_EQ(s[0].best_true_speed_cm_s.estimate, 37.5);
  EXPECT_DOUBLE_EQ(s[0].trials_to_target.estimate, 2.0);
  EXPECT_DOUBLE_EQ(s[0].trials_to_target_art.estimate, 2.0);
  EXPECT_TRUE(std::isnan(s[0].vs_trials_to_target.p));
  EXPECT_TRUE(std::isnan(s[0].vs_best_speed.a12));
  // deal at 38: one run reaches it at trial 2, the other spends 3: aRT = 5
  EXPECT_DOUBLE_EQ(s[1].target_cm_s, 38.0);
  EXPECT_DOUBLE_EQ(s[1].trials_to_target_art.estimate, 5.0);
  // ga at 34: one run never reaches it (3 trials spent), one at trial 2: aRT = (3 + 2) / 1
  EXPECT_EQ(s[2].learner, "ga");
  EXPECT_EQ(s[2].reached, 1);
  EXPECT_DOUBLE_EQ(s[2].trials_to_target_art.estimate, 5.0);
  EXPECT_TRUE(std::isinf(s[2].trials_to_target.estimate));
  EXPECT_NEAR(s[2].life_used_to_target_art.estimate, 0.9, 1e-12);  // (0.6 + 0.3) / 1
  // ga at 38: never reached
  EXPECT_EQ(s[3].reached, 0);
  EXPECT_TRUE(std::isinf(s[3].trials_to_target_art.estimate));
  // the paired comparisons
  const double p_one = std::erfc(1.0 / std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(s[2].vs_best_speed.p, 0.5);
  EXPECT_DOUBLE_EQ(s[2].vs_best_speed.a12, 0.25);
  EXPECT_DOUBLE_EQ(s[3].vs_best_speed.p, 0.5);  // target-independent: the same on every row
  EXPECT_NEAR(s[2].vs_life_used_final.p, p_one, 1e-12);
  EXPECT_DOUBLE_EQ(s[2].vs_life_used_final.a12, 0.125);
  EXPECT_NEAR(s[2].vs_trials_to_target.p, p_one, 1e-12);
  EXPECT_DOUBLE_EQ(s[2].vs_trials_to_target.a12, 0.25);
  EXPECT_DOUBLE_EQ(s[2].vs_life_used_to_target.p, 0.5);
  for (const LearnerSummary& row : {s[2], s[3]}) {
    for (const Comparison& c : {row.vs_best_speed, row.vs_life_used_final, row.vs_trials_to_target,
                                row.vs_life_used_to_target}) {
      EXPECT_DOUBLE_EQ(c.p_holm, 1.0);
    }
  }
  EXPECT_DOUBLE_EQ(s[0].rejected_fraction, 1.0 / 7.0);
}

// summary.csv has one row per learner and target with the column names of docs/study.md, and
// empty comparison cells for the reference learner
TEST(StudyReport, SummaryCsvHasDocumentedColumns) {
  const StudySpec spec = two_learner_spec();
  const std::string csv = summary_csv(spec, summarize(spec, run_metrics(spec, hand_runs())));
  const std::string header = csv.substr(0, csv.find('\n'));
  for (const char* column : {"study,learner,target_cm_s,", ",p_wilcoxon_holm,a12_vs_deal,",
                             ",p_wilcoxon_holm_life_to_target,", ",a12_vs_deal_life_to_target,",
                             ",p_wilcoxon_holm_best_speed,", ",a12_vs_deal_best_speed,",
                             ",p_wilcoxon_holm_life_final,", ",a12_vs_deal_life_final"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column;
  }
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  const std::size_t deal_row = csv.find("\nhand,deal,34,");
  ASSERT_NE(deal_row, std::string::npos);
  const std::string row = csv.substr(deal_row + 1, csv.find('\n', deal_row + 1) - deal_row - 1);
  EXPECT_EQ(row.substr(row.size() - 11), ",,,,,,,,,,,") << row;
}

// trials.csv has DESIGN.md's columns first, one row per proposal, and an empty trial index for
// a rejected candidate
TEST(StudyReport, TrialsCsvHasDesignColumnsAndRows) {
  const StudySpec spec = two_learner_spec();
  const std::string csv = trials_csv(spec, hand_runs());
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.rfind("study,learner,seed,candidate,trial,evaluated,rejected_reason,speed_cm_s,"
                         "best_speed_cm_s,best_true_speed_cm_s,fell,energy_j,life_used_max,"
                         "life_used_sum,winding_peak_c,g01,g02",
                         0),
            0u)
      << header;
  int rows = 0;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  bool saw_rejected = false;
  while (std::getline(lines, line)) {
    ++rows;
    if (line.find("divergence") != std::string::npos) {
      saw_rejected = true;
      EXPECT_EQ(line.rfind("hand,deal,2,1,,false,divergence 5 < 12,,", 0), 0u) << line;
    }
  }
  EXPECT_EQ(rows, 13);
  EXPECT_TRUE(saw_rejected);
}

// trials.csv ends with the plausibility measures under their `wearlab trial --json` keys: a
// walked trial's values in their columns, empty cells for a rejected proposal
TEST(StudyReport, TrialsCsvEndsWithThePlausibilityMeasures) {
  RunRecord run{0, 1, 11, true, {walked(1, 30, 30, 0.1)}};
  run.proposals[0].plausibility.emplace();
  run.proposals[0].plausibility->double_touchdowns = 7;
  run.proposals[0].plausibility->slip_per_stance_mm_max = 2.5;
  run.proposals[0].plausibility->cost_of_transport = 4.25;
  run.proposals.push_back(rejected_after(run.proposals[0]));
  run.proposals[1].plausibility.reset();
  std::istringstream lines(trials_csv(two_learner_spec(), {run}));
  std::string header;
  std::string walked_row;
  std::string rejected_row;
  std::getline(lines, header);
  std::getline(lines, walked_row);
  std::getline(lines, rejected_row);
  const std::string keys =
      ",life_used_max_high,stance_contact_fraction_min,swing_contact_fraction_max,"
      "double_touchdowns,double_touchdown_rise_mm_max,slip_per_stance_mm_max,"
      "non_paw_contact_fraction,non_paw_load_fraction,joint_speed_max_rad_s,"
      "joint_speed_over_no_load_fraction,joint_speed_over_no_load_max,torque_limited_fraction,"
      "stance_sag_mm,walk_sag_mm,cost_of_transport";
  ASSERT_GE(header.size(), keys.size());
  EXPECT_EQ(header.substr(header.size() - keys.size()), keys);
  // the last fourteen cells: stance contact 1 (the default), 7 touchdowns, 2.5 mm, 4.25
  const std::string walked_tail = ",1,0,7,0,2.5,0,0,0,0,0,0,0,0,4.25";
  ASSERT_GE(walked_row.size(), walked_tail.size());
  EXPECT_EQ(walked_row.substr(walked_row.size() - walked_tail.size()), walked_tail) << walked_row;
  const std::string empty_tail(14, ',');
  EXPECT_EQ(rejected_row.substr(rejected_row.size() - empty_tail.size() - 1), "0" + empty_tail)
      << rejected_row;
}

}  // namespace
}  // namespace wearlab::study
