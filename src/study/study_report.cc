#include "study/study_report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "deal/random.h"
#include "study/output_files.h"

namespace wearlab::study {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kBootstrapResamples = 2000;

const std::string& label_of(const StudySpec& spec, const RunRecord& run) {
  return spec.learners.at(run.learner).label;
}

std::string prefix(const StudySpec& spec, const RunRecord& run) {
  return csv_field(spec.name) + "," + csv_field(label_of(spec, run)) + "," + std::to_string(run.seed);
}

std::string gene_header() {
  std::string out;
  for (int g = 1; g <= 20; ++g) out += (g < 10 ? ",g0" : ",g") + std::to_string(g);
  return out;
}

// an empty CSV cell for NaN (pandas and R read it as missing)
std::string cell(double v) { return std::isnan(v) ? "" : format_number(v); }

// median of a sample with +inf for failures, and its percentile-bootstrap interval
Interval median_interval(const std::vector<double>& values, std::uint64_t seed) {
  if (values.empty()) return {kNaN, kNaN, kNaN};
  std::mt19937_64 rng(seed);
  return bootstrap_median_interval(values, rng, kBootstrapResamples);
}

std::uint64_t summary_seed(const StudySpec& spec, const std::string& learner, const char* metric) {
  return deal::derive_seed(spec.seed, "summary/" + learner + "/" + metric);
}

}  // namespace

double target_speed_cm_s(const StudySpec& spec, const std::vector<RunRecord>& runs) {
  if (spec.target.speed_cm_s) return *spec.target.speed_cm_s;
  double best = 0.0;
  for (const RunRecord& run : runs) {
    for (const ProposalRecord& p : run.proposals) best = std::max(best, p.best_true_speed_cm_s);
  }
  return spec.target.fraction_of_best.value_or(1.0) * best;
}

std::vector<RunMetrics> run_metrics(const StudySpec& spec, const std::vector<RunRecord>& runs,
                                    double target_cm_s) {
  std::vector<RunMetrics> out;
  for (const RunRecord& run : runs) {
    RunMetrics m;
    m.learner = label_of(spec, run);
    m.seed = run.seed;
    m.run_seed = run.run_seed;
    m.finished = run.finished;
    for (const ProposalRecord& p : run.proposals) {
      ++m.proposals;
      if (!p.trial) {
        ++m.rejected;
        continue;
      }
      m.trials = *p.trial;
      m.falls += p.fell ? 1 : 0;
      m.energy_j += p.energy_j;
      m.best_speed_cm_s = p.best_speed_cm_s;
      m.best_true_speed_cm_s = p.best_true_speed_cm_s;
      m.life_used_final = p.life_used_max;
      m.life_used_final_low = p.life_used_max_low;
      m.life_used_final_high = p.life_used_max_high;
      if (!m.reached_target && target_cm_s > 0.0 && p.best_true_speed_cm_s >= target_cm_s) {
        m.reached_target = true;
        m.trials_to_target = *p.trial;
        m.life_used_to_target = p.life_used_max;
      }
    }
    out.push_back(m);
  }
  return out;
}

std::string trials_csv(const StudySpec& spec, const std::vector<RunRecord>& runs) {
  std::ostringstream out;
  out << "study,learner,seed,candidate,trial,evaluated,rejected_reason,speed_cm_s,"
         "best_speed_cm_s,best_true_speed_cm_s,fell,energy_j,life_used_max,life_used_sum,"
         "winding_peak_c"
      << gene_header()
      << ",phase,origin,clamped,true_speed_cm_s,end_reason,life_used_max_low,life_used_max_high\n";
  for (const RunRecord& run : runs) {
    for (const ProposalRecord& p : run.proposals) {
      const bool evaluated = p.trial.has_value();
      out << prefix(spec, run) << "," << p.candidate << ","
          << (evaluated ? std::to_string(*p.trial) : "") << "," << (evaluated ? "true" : "false")
          << "," << csv_field(p.rejected_reason) << ","
          << (evaluated ? format_number(p.speed_cm_s) : "") << ","
          << format_number(p.best_speed_cm_s) << "," << format_number(p.best_true_speed_cm_s) << ","
          << (evaluated ? (p.fell ? "true" : "false") : "") << ","
          << (evaluated ? format_number(p.energy_j) : "") << "," << format_number(p.life_used_max)
          << "," << format_number(p.life_used_sum) << ","
          << (evaluated ? format_number(p.winding_peak_c) : "");
      for (Eigen::Index g = 0; g < p.genes.size(); ++g) out << "," << format_number(p.genes[g]);
      out << "," << p.phase << "," << csv_field(p.origin) << "," << (p.clamped ? "true" : "false")
          << "," << (evaluated ? format_number(p.true_speed_cm_s) : "") << "," << p.end_reason
          << "," << format_number(p.life_used_max_low) << ","
          << format_number(p.life_used_max_high) << "\n";
    }
  }
  return out.str();
}

std::string servos_csv(const StudySpec& spec, const std::vector<RunRecord>& runs) {
  std::ostringstream out;
  out << "study,learner,seed,trial,servo,joint_type,winding_peak_c,housing_peak_c,energy_j,"
         "peak_torque_nm,life_gear_wear,life_gear_fatigue,life_bearing,life_brush,"
         "life_insulation,life_used\n";
  for (const RunRecord& run : runs) {
    for (const ProposalRecord& p : run.proposals) {
      if (!p.trial) continue;
      for (const aibo::ServoTrialSummary& s : p.servos) {
        out << prefix(spec, run) << "," << *p.trial << "," << s.joint << "," << s.joint_type << ","
            << format_number(s.winding_peak_c) << "," << format_number(s.housing_peak_c) << ","
            << format_number(s.energy_j) << "," << format_number(s.peak_torque_nm) << ","
            << format_number(s.life_gear_wear) << "," << format_number(s.life_gear_fatigue) << ","
            << format_number(s.life_bearing) << "," << format_number(s.life_brush) << ","
            << format_number(s.life_insulation) << "," << format_number(s.life_used) << "\n";
      }
    }
  }
  return out.str();
}

std::string runs_csv(const StudySpec& spec, const std::vector<RunMetrics>& metrics, double target_cm_s) {
  std::ostringstream out;
  out << "study,learner,seed,run_seed,trials,proposals,rejected,falls,finished,best_speed_cm_s,"
         "best_true_speed_cm_s,target_speed_cm_s,reached_target,trials_to_target,"
         "life_used_to_target,life_used_final,energy_j,life_used_max_low,life_used_max_high\n";
  for (const RunMetrics& m : metrics) {
    out << csv_field(spec.name) << "," << csv_field(m.learner) << "," << m.seed << "," << m.run_seed
        << "," << m.trials << "," << m.proposals << "," << m.rejected << "," << m.falls << ","
        << (m.finished ? "true" : "false") << "," << format_number(m.best_speed_cm_s) << ","
        << format_number(m.best_true_speed_cm_s) << "," << format_number(target_cm_s) << ","
        << (m.reached_target ? "true" : "false") << ","
        << (m.reached_target ? std::to_string(m.trials_to_target) : "") << ","
        << (m.reached_target ? format_number(m.life_used_to_target) : "") << ","
        << format_number(m.life_used_final) << "," << format_number(m.energy_j) << ","
        << format_number(m.life_used_final_low) << "," << format_number(m.life_used_final_high)
        << "\n";
  }
  return out.str();
}

std::vector<LearnerSummary> summarize(const StudySpec& spec, const std::vector<RunMetrics>& metrics,
                                      double target_cm_s) {
  // the samples of each learner
  struct Samples {
    std::vector<double> best, to_target, life_to_target, life_final, trials;
    std::vector<RunToTarget> art_trials, art_life;
    int proposals = 0, rejected = 0;
  };
  std::vector<Samples> samples(spec.learners.size());
  for (const RunMetrics& m : metrics) {
    std::size_t i = 0;
    while (i < spec.learners.size() && spec.learners[i].label != m.learner) ++i;
    Samples& s = samples.at(i);
    s.best.push_back(m.best_true_speed_cm_s);
    s.to_target.push_back(m.reached_target ? m.trials_to_target : kInf);
    s.life_to_target.push_back(m.reached_target ? m.life_used_to_target : kInf);
    s.life_final.push_back(m.life_used_final);
    s.trials.push_back(m.trials);
    s.art_trials.push_back({m.reached_target ? double(m.trials_to_target) : double(m.trials), m.reached_target});
    s.art_life.push_back({m.reached_target ? m.life_used_to_target : m.life_used_final, m.reached_target});
    s.proposals += m.proposals;
    s.rejected += m.rejected;
  }

  std::vector<LearnerSummary> out;
  for (std::size_t i = 0; i < spec.learners.size(); ++i) {
    const std::string& label = spec.learners[i].label;
    const Samples& s = samples[i];
    LearnerSummary r;
    r.learner = label;
    r.runs = static_cast<int>(s.best.size());
    r.reached = static_cast<int>(std::count_if(s.art_trials.begin(), s.art_trials.end(),
                                               [](const RunToTarget& t) { return t.reached; }));
    r.target_speed_cm_s = target_cm_s;
    r.best_true_speed_cm_s = median_interval(s.best, summary_seed(spec, label, "best"));
    r.trials_to_target = median_interval(s.to_target, summary_seed(spec, label, "to_target"));
    r.life_used_to_target = median_interval(s.life_to_target, summary_seed(spec, label, "life_to_target"));
    r.life_used_final = median_interval(s.life_final, summary_seed(spec, label, "life_final"));
    r.trials = median_interval(s.trials, summary_seed(spec, label, "trials"));
    if (!s.art_trials.empty()) {
      std::mt19937_64 rng_t(summary_seed(spec, label, "art_trials"));
      r.trials_to_target_art = bootstrap_average_runtime_interval(s.art_trials, rng_t, kBootstrapResamples);
      std::mt19937_64 rng_l(summary_seed(spec, label, "art_life"));
      r.life_used_to_target_art = bootstrap_average_runtime_interval(s.art_life, rng_l, kBootstrapResamples);
    }
    r.rejected_fraction = s.proposals > 0 ? double(s.rejected) / s.proposals : 0.0;
    out.push_back(r);
  }

  // each learner against DEAL, Holm-adjusted across the learners compared
  std::size_t deal = spec.learners.size();
  for (std::size_t i = 0; i < spec.learners.size(); ++i) {
    if (spec.learners[i].name == "deal") {
      deal = i;
      break;
    }
  }
  struct Metric {
    std::vector<double> Samples::*sample;
    double LearnerSummary::*p;
    double LearnerSummary::*p_holm;
    double LearnerSummary::*a12;
  };
  const std::array<Metric, 3> tests = {{
      {&Samples::best, &LearnerSummary::p_best_true_speed, &LearnerSummary::p_holm_best_true_speed,
       &LearnerSummary::a12_best_true_speed},
      {&Samples::to_target, &LearnerSummary::p_trials_to_target,
       &LearnerSummary::p_holm_trials_to_target, &LearnerSummary::a12_trials_to_target},
      {&Samples::life_final, &LearnerSummary::p_life_used_final,
       &LearnerSummary::p_holm_life_used_final, &LearnerSummary::a12_life_used_final},
  }};
  for (const Metric& metric : tests) {
    std::vector<double> p_values;
    std::vector<std::size_t> compared;
    for (std::size_t i = 0; i < out.size(); ++i) {
      out[i].*metric.p = kNaN;
      out[i].*metric.p_holm = kNaN;
      out[i].*metric.a12 = kNaN;
      if (deal == spec.learners.size() || i == deal) continue;
      const auto& x = samples[i].*metric.sample;
      const auto& y = samples[deal].*metric.sample;
      if (x.empty() || y.empty()) continue;
      // unreached targets rank as the largest values, tied with one another
      std::vector<double> xs(x), ys(y);
      for (auto* vec : {&xs, &ys}) {
        for (double& v : *vec) {
          if (std::isinf(v)) v = std::numeric_limits<double>::max();
        }
      }
      const MannWhitneyResult test = mann_whitney_u(xs, ys);
      out[i].*metric.p = test.p_value;
      out[i].*metric.a12 = test.a12;
      p_values.push_back(test.p_value);
      compared.push_back(i);
    }
    const std::vector<double> adjusted = holm_adjust(p_values);
    for (std::size_t k = 0; k < compared.size(); ++k) out[compared[k]].*metric.p_holm = adjusted[k];
  }
  return out;
}

std::string summary_csv(const StudySpec& spec, const std::vector<LearnerSummary>& summaries) {
  std::ostringstream out;
  out << "study,learner,runs,reached_target,target_speed_cm_s,"
         "best_true_speed_cm_s_median,best_true_speed_cm_s_ci_low,best_true_speed_cm_s_ci_high,"
         "trials_to_target_median,trials_to_target_ci_low,trials_to_target_ci_high,"
         "trials_to_target_art,trials_to_target_art_ci_low,trials_to_target_art_ci_high,"
         "life_used_to_target_median,life_used_to_target_ci_low,life_used_to_target_ci_high,"
         "life_used_to_target_art,life_used_to_target_art_ci_low,life_used_to_target_art_ci_high,"
         "life_used_final_median,life_used_final_ci_low,life_used_final_ci_high,"
         "trials_median,rejected_fraction,"
         "best_true_speed_p_vs_deal,best_true_speed_p_holm,best_true_speed_a12,"
         "trials_to_target_p_vs_deal,trials_to_target_p_holm,trials_to_target_a12,"
         "life_used_final_p_vs_deal,life_used_final_p_holm,life_used_final_a12\n";
  auto interval = [](const Interval& i) {
    return cell(i.estimate) + "," + cell(i.low) + "," + cell(i.high);
  };
  for (const LearnerSummary& s : summaries) {
    out << csv_field(spec.name) << "," << csv_field(s.learner) << "," << s.runs << "," << s.reached
        << "," << format_number(s.target_speed_cm_s) << "," << interval(s.best_true_speed_cm_s)
        << "," << interval(s.trials_to_target) << "," << interval(s.trials_to_target_art) << ","
        << interval(s.life_used_to_target) << "," << interval(s.life_used_to_target_art) << ","
        << interval(s.life_used_final) << "," << cell(s.trials.estimate) << ","
        << format_number(s.rejected_fraction) << "," << cell(s.p_best_true_speed) << ","
        << cell(s.p_holm_best_true_speed) << "," << cell(s.a12_best_true_speed) << ","
        << cell(s.p_trials_to_target) << "," << cell(s.p_holm_trials_to_target) << ","
        << cell(s.a12_trials_to_target) << "," << cell(s.p_life_used_final) << ","
        << cell(s.p_holm_life_used_final) << "," << cell(s.a12_life_used_final) << "\n";
  }
  return out.str();
}

std::string summary_table(const std::vector<LearnerSummary>& summaries) {
  std::ostringstream out;
  auto fixed = [](double v, int digits) {
    std::ostringstream s;
    if (std::isnan(v)) return std::string("-");
    if (std::isinf(v)) return std::string("never");
    s << std::fixed << std::setprecision(digits) << v;
    return s.str();
  };
  auto span = [&](const Interval& i, int digits) {
    return fixed(i.estimate, digits) + " [" + fixed(i.low, digits) + ", " + fixed(i.high, digits) + "]";
  };
  const double target = summaries.empty() ? 0.0 : summaries.front().target_speed_cm_s;
  out << "target: best true speed >= " << fixed(target, 2) << " cm/s; medians with 95% bootstrap intervals\n";
  out << std::left << std::setw(22) << "learner" << std::setw(7) << "runs" << std::setw(9) << "reached"
      << std::setw(26) << "best true speed [cm/s]" << std::setw(24) << "trials to target"
      << std::setw(12) << "aRT trials" << std::setw(30) << "life used to target [%]"
      << "life used at end [%]\n";
  for (const LearnerSummary& s : summaries) {
    Interval life_target = s.life_used_to_target;
    Interval life_final = s.life_used_final;
    for (Interval* i : {&life_target, &life_final}) {
      i->estimate *= 100.0;
      i->low *= 100.0;
      i->high *= 100.0;
    }
    out << std::left << std::setw(22) << s.learner << std::setw(7) << s.runs << std::setw(9)
        << s.reached << std::setw(26) << span(s.best_true_speed_cm_s, 2) << std::setw(24)
        << span(s.trials_to_target, 0) << std::setw(12) << fixed(s.trials_to_target_art.estimate, 1)
        << std::setw(30) << span(life_target, 4) << span(life_final, 4) << "\n";
  }
  return out.str();
}

}  // namespace wearlab::study
