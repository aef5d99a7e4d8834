#include "study/study_report.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>

#include "aibo/sim/plausibility.h"
#include "aibo/walk/gait_genes.h"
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
  return csv_field(spec.name) + "," + csv_field(label_of(spec, run)) + "," +
         std::to_string(run.seed);
}

std::string gene_header() {
  std::string out;
  for (int g = 1; g <= aibo::kGeneCount; ++g) out += (g < 10 ? ",g0" : ",g") + std::to_string(g);
  return out;
}

// ",stance_contact_fraction_min,...": the plausibility measures' keys, in their order
std::string plausibility_header() {
  std::string out;
  const aibo::Plausibility any;
  aibo::visit_plausibility(any,
                           [&out](const char* key, const auto&) { out += std::string(",") + key; });
  return out;
}

// the plausibility measures' cells: empty for a proposal that was not walked, or a trial whose
// journal line predates them
std::string plausibility_cells(const std::optional<aibo::Plausibility>& p) {
  std::string out;
  const aibo::Plausibility measures = p.value_or(aibo::Plausibility{});
  aibo::visit_plausibility(measures, [&](const char*, const auto& value) {
    out += ",";
    if (p) out += format_number(static_cast<double>(value));
  });
  return out;
}

// an empty CSV cell for NaN (pandas and R read it as missing)
std::string cell(double v) {
  return std::isnan(v) ? "" : format_number(v);
}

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

std::vector<RunMetrics> run_metrics(const StudySpec& spec, const std::vector<RunRecord>& runs) {
  std::vector<RunMetrics> out;
  for (const RunRecord& run : runs) {
    RunMetrics m;
    m.learner = label_of(spec, run);
    m.seed = run.seed;
    m.run_seed = run.run_seed;
    m.finished = run.finished;
    for (double target : spec.targets_cm_s) m.targets.push_back({target, false, 0, 0.0});
    for (const ProposalRecord& p : run.proposals) {
      ++m.proposals;
      if (!p.trial) {
        ++m.rejected;
        continue;
      }
      m.trials = *p.trial;
      m.falls += p.fell() ? 1 : 0;
      m.energy_j += p.energy_j;
      m.best_speed_cm_s = p.best_speed_cm_s;
      m.best_true_speed_cm_s = p.best_true_speed_cm_s;
      m.life_used_final = p.life_used_max;
      m.life_used_final_low = p.life_used_max_low;
      m.life_used_final_high = p.life_used_max_high;
      for (TargetOutcome& t : m.targets) {
        if (!t.reached && p.best_true_speed_cm_s >= t.target_cm_s) {
          t.reached = true;
          t.trials_to_target = *p.trial;
          t.life_used_to_target = p.life_used_max;
        }
      }
    }
    out.push_back(m);
  }
  // learner in spec order, then seed (targets are already ascending within a run)
  auto learner_index = [&](const std::string& label) {
    std::size_t i = 0;
    while (i < spec.learners.size() && spec.learners[i].label != label) ++i;
    return i;
  };
  std::stable_sort(out.begin(), out.end(), [&](const RunMetrics& a, const RunMetrics& b) {
    const std::size_t ia = learner_index(a.learner);
    const std::size_t ib = learner_index(b.learner);
    return ia != ib ? ia < ib : a.seed < b.seed;
  });
  return out;
}

std::string trials_csv(const StudySpec& spec, const std::vector<RunRecord>& runs) {
  std::ostringstream out;
  out << "study,learner,seed,candidate,trial,evaluated,rejected_reason,speed_cm_s,"
         "best_speed_cm_s,best_true_speed_cm_s,fell,energy_j,life_used_max,life_used_sum,"
         "winding_peak_c"
      << gene_header()
      << ",phase,origin,clamped,true_speed_cm_s,end_reason,life_used_max_low,life_used_max_high"
      << plausibility_header() << "\n";
  for (const RunRecord& run : runs) {
    for (const ProposalRecord& p : run.proposals) {
      const bool evaluated = p.trial.has_value();
      out << prefix(spec, run) << "," << p.candidate << ","
          << (evaluated ? std::to_string(*p.trial) : "") << "," << (evaluated ? "true" : "false")
          << "," << csv_field(p.rejected_reason) << ","
          << (evaluated ? format_number(p.speed_cm_s) : "") << ","
          << format_number(p.best_speed_cm_s) << "," << format_number(p.best_true_speed_cm_s) << ","
          << (evaluated ? (p.fell() ? "true" : "false") : "") << ","
          << (evaluated ? format_number(p.energy_j) : "") << "," << format_number(p.life_used_max)
          << "," << format_number(p.life_used_sum) << ","
          << (evaluated ? format_number(p.winding_peak_c) : "");
      for (Eigen::Index g = 0; g < p.genes.size(); ++g) out << "," << format_number(p.genes[g]);
      out << "," << study_phase_name(p.phase) << "," << csv_field(p.origin) << ","
          << (p.clamped ? "true" : "false") << ","
          << (evaluated ? format_number(p.true_speed_cm_s) : "") << ","
          << (p.end_reason ? aibo::trial_end_reason_name(*p.end_reason) : "") << ","
          << format_number(p.life_used_max_low) << "," << format_number(p.life_used_max_high)
          << plausibility_cells(p.plausibility) << "\n";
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

std::string runs_csv(const StudySpec& spec, const std::vector<RunMetrics>& metrics) {
  std::ostringstream out;
  out << "study,learner,seed,run_seed,trials,proposals,rejected,falls,finished,best_speed_cm_s,"
         "best_true_speed_cm_s,target_cm_s,reached_target,trials_to_target,"
         "life_used_to_target,life_used_final,energy_j,life_used_max_low,life_used_max_high\n";
  for (const RunMetrics& m : metrics) {
    for (const TargetOutcome& t : m.targets) {
      out << csv_field(spec.name) << "," << csv_field(m.learner) << "," << m.seed << ","
          << m.run_seed << "," << m.trials << "," << m.proposals << "," << m.rejected << ","
          << m.falls << "," << (m.finished ? "true" : "false") << ","
          << format_number(m.best_speed_cm_s) << "," << format_number(m.best_true_speed_cm_s) << ","
          << format_number(t.target_cm_s) << "," << (t.reached ? "true" : "false") << ","
          << (t.reached ? std::to_string(t.trials_to_target) : "") << ","
          << (t.reached ? format_number(t.life_used_to_target) : "") << ","
          << format_number(m.life_used_final) << "," << format_number(m.energy_j) << ","
          << format_number(m.life_used_final_low) << "," << format_number(m.life_used_final_high)
          << "\n";
    }
  }
  return out.str();
}

namespace {

// one learner's runs, by seed index
struct Samples {
  std::vector<int> seeds;
  std::vector<double> best, life_final, trials;
  std::vector<std::vector<double>> to_target, life_to_target;  // [target][run], +inf: never
  std::vector<std::vector<RunToTarget>> art_trials, art_life;  // [target][run]
  int proposals = 0, rejected = 0;
};

// the values of `x` and `reference` at the seeds both have, in seed order
std::pair<std::vector<double>, std::vector<double>> paired(const Samples& x,
                                                           const std::vector<double>& xv,
                                                           const Samples& ref,
                                                           const std::vector<double>& rv) {
  std::pair<std::vector<double>, std::vector<double>> out;
  for (std::size_t i = 0; i < x.seeds.size(); ++i) {
    for (std::size_t j = 0; j < ref.seeds.size(); ++j) {
      if (x.seeds[i] != ref.seeds[j]) continue;
      out.first.push_back(xv[i]);
      out.second.push_back(rv[j]);
    }
  }
  return out;
}

Comparison compare(const Samples& x, const std::vector<double>& xv, const Samples& ref,
                   const std::vector<double>& rv, Better better) {
  const auto [a, b] = paired(x, xv, ref, rv);
  if (a.empty()) return {kNaN, kNaN, kNaN};
  return {wilcoxon_signed_rank(a, b).p_value, kNaN, a12_better(a, b, better)};
}

// each learner's samples (spec order), from the runs' metrics
std::vector<Samples> gather_samples(const StudySpec& spec, const std::vector<RunMetrics>& metrics) {
  const std::size_t targets = spec.targets_cm_s.size();
  std::vector<Samples> samples(spec.learners.size());
  for (Samples& s : samples) {
    s.to_target.resize(targets);
    s.life_to_target.resize(targets);
    s.art_trials.resize(targets);
    s.art_life.resize(targets);
  }
  for (const RunMetrics& m : metrics) {
    std::size_t i = 0;
    while (i < spec.learners.size() && spec.learners[i].label != m.learner) ++i;
    Samples& s = samples.at(i);
    s.seeds.push_back(m.seed);
    s.best.push_back(m.best_true_speed_cm_s);
    s.life_final.push_back(m.life_used_final);
    s.trials.push_back(m.trials);
    for (std::size_t k = 0; k < targets; ++k) {
      const TargetOutcome& t = m.targets.at(k);
      s.to_target[k].push_back(t.reached ? t.trials_to_target : kInf);
      s.life_to_target[k].push_back(t.reached ? t.life_used_to_target : kInf);
      s.art_trials[k].push_back(
          {t.reached ? double(t.trials_to_target) : double(m.trials), t.reached});
      s.art_life[k].push_back({t.reached ? t.life_used_to_target : m.life_used_final, t.reached});
    }
    s.proposals += m.proposals;
    s.rejected += m.rejected;
  }
  return samples;
}

// one learner's row at target `k`, its comparisons left NaN; `best`, `life_final` and `trials`
// do not depend on the target
LearnerSummary target_row(const StudySpec& spec, const std::string& label, const Samples& s,
                          std::size_t k, const Interval& best, const Interval& life_final,
                          const Interval& trials) {
  const std::string at = label + "/" + format_number(spec.targets_cm_s[k]);
  LearnerSummary r;
  r.learner = label;
  r.target_cm_s = spec.targets_cm_s[k];
  r.runs = static_cast<int>(s.best.size());
  r.reached = static_cast<int>(std::count_if(s.art_trials[k].begin(), s.art_trials[k].end(),
                                             [](const RunToTarget& t) { return t.reached; }));
  r.best_true_speed_cm_s = best;
  r.life_used_final = life_final;
  r.trials = trials;
  r.trials_to_target = median_interval(s.to_target[k], summary_seed(spec, at, "to_target"));
  r.life_used_to_target =
      median_interval(s.life_to_target[k], summary_seed(spec, at, "life_to_target"));
  if (!s.art_trials[k].empty()) {
    std::mt19937_64 rng_t(summary_seed(spec, at, "art_trials"));
    r.trials_to_target_art =
        bootstrap_average_runtime_interval(s.art_trials[k], rng_t, kBootstrapResamples);
    std::mt19937_64 rng_l(summary_seed(spec, at, "art_life"));
    r.life_used_to_target_art =
        bootstrap_average_runtime_interval(s.art_life[k], rng_l, kBootstrapResamples);
  } else {
    r.trials_to_target_art = r.life_used_to_target_art = {kNaN, kNaN, kNaN};
  }
  r.rejected_fraction = s.proposals > 0 ? double(s.rejected) / s.proposals : 0.0;
  r.vs_trials_to_target = r.vs_life_used_to_target = r.vs_best_speed =
      r.vs_life_used_final = {kNaN, kNaN, kNaN};
  return r;
}

// every learner against the reference, paired by seed, into the rows of `out` (learner-major,
// then target); then Holm over the whole family
void compare_with_reference(const StudySpec& spec, const std::vector<Samples>& samples,
                            std::vector<LearnerSummary>& out) {
  const std::size_t targets = spec.targets_cm_s.size();
  const std::size_t ref = reference_index(spec);
  std::vector<double> p_values;
  std::vector<std::vector<Comparison*>> rows_of;  // the summary fields each p-value fills
  auto add = [&](const Comparison& c, std::vector<Comparison*> fields) {
    for (Comparison* f : fields) *f = c;
    if (std::isnan(c.p)) return;
    p_values.push_back(c.p);
    rows_of.push_back(std::move(fields));
  };
  for (std::size_t i = 0; i < spec.learners.size(); ++i) {
    if (i == ref) continue;
    LearnerSummary* rows = &out[i * targets];
    std::vector<Comparison*> best_fields, final_fields;
    for (std::size_t k = 0; k < targets; ++k) {
      best_fields.push_back(&rows[k].vs_best_speed);
      final_fields.push_back(&rows[k].vs_life_used_final);
    }
    add(compare(samples[i], samples[i].best, samples[ref], samples[ref].best, Better::kHigher),
        best_fields);
    add(compare(samples[i], samples[i].life_final, samples[ref], samples[ref].life_final,
                Better::kLower),
        final_fields);
    for (std::size_t k = 0; k < targets; ++k) {
      add(compare(samples[i], samples[i].to_target[k], samples[ref], samples[ref].to_target[k],
                  Better::kLower),
          {&rows[k].vs_trials_to_target});
      add(compare(samples[i], samples[i].life_to_target[k], samples[ref],
                  samples[ref].life_to_target[k], Better::kLower),
          {&rows[k].vs_life_used_to_target});
    }
  }
  const std::vector<double> adjusted = holm_adjust(p_values);
  for (std::size_t h = 0; h < adjusted.size(); ++h) {
    for (Comparison* f : rows_of[h]) f->p_holm = adjusted[h];
  }
}

}  // namespace

std::vector<LearnerSummary> summarize(const StudySpec& spec,
                                      const std::vector<RunMetrics>& metrics) {
  const std::vector<Samples> samples = gather_samples(spec, metrics);
  std::vector<LearnerSummary> out;
  for (std::size_t i = 0; i < spec.learners.size(); ++i) {
    const std::string& label = spec.learners[i].label;
    const Samples& s = samples[i];
    const Interval best = median_interval(s.best, summary_seed(spec, label, "best"));
    const Interval life_final =
        median_interval(s.life_final, summary_seed(spec, label, "life_final"));
    const Interval trials = median_interval(s.trials, summary_seed(spec, label, "trials"));
    for (std::size_t k = 0; k < spec.targets_cm_s.size(); ++k) {
      out.push_back(target_row(spec, label, s, k, best, life_final, trials));
    }
  }
  compare_with_reference(spec, samples, out);
  return out;
}

std::string summary_csv(const StudySpec& spec, const std::vector<LearnerSummary>& summaries) {
  std::ostringstream out;
  out << "study,learner,target_cm_s,runs,reached_target,reference,"
         "best_true_speed_cm_s_median,best_true_speed_cm_s_ci_low,best_true_speed_cm_s_ci_high,"
         "trials_to_target_median,trials_to_target_ci_low,trials_to_target_ci_high,"
         "trials_to_target_art,trials_to_target_art_ci_low,trials_to_target_art_ci_high,"
         "life_used_to_target_median,life_used_to_target_ci_low,life_used_to_target_ci_high,"
         "life_used_to_target_art,life_used_to_target_art_ci_low,life_used_to_target_art_ci_high,"
         "life_used_final_median,life_used_final_ci_low,life_used_final_ci_high,"
         "trials_median,rejected_fraction,"
         "p_wilcoxon,p_wilcoxon_holm,a12_vs_deal,"
         "p_wilcoxon_life_to_target,p_wilcoxon_holm_life_to_target,a12_vs_deal_life_to_target,"
         "p_wilcoxon_best_speed,p_wilcoxon_holm_best_speed,a12_vs_deal_best_speed,"
         "p_wilcoxon_life_final,p_wilcoxon_holm_life_final,a12_vs_deal_life_final\n";
  auto interval = [](const Interval& i) {
    return cell(i.estimate) + "," + cell(i.low) + "," + cell(i.high);
  };
  auto comparison = [](const Comparison& c) {
    return cell(c.p) + "," + cell(c.p_holm) + "," + cell(c.a12);
  };
  for (const LearnerSummary& s : summaries) {
    out << csv_field(spec.name) << "," << csv_field(s.learner) << ","
        << format_number(s.target_cm_s) << "," << s.runs << "," << s.reached << ","
        << csv_field(spec.reference) << "," << interval(s.best_true_speed_cm_s) << ","
        << interval(s.trials_to_target) << "," << interval(s.trials_to_target_art) << ","
        << interval(s.life_used_to_target) << "," << interval(s.life_used_to_target_art) << ","
        << interval(s.life_used_final) << "," << cell(s.trials.estimate) << ","
        << format_number(s.rejected_fraction) << "," << comparison(s.vs_trials_to_target) << ","
        << comparison(s.vs_life_used_to_target) << "," << comparison(s.vs_best_speed) << ","
        << comparison(s.vs_life_used_final) << "\n";
  }
  return out.str();
}

std::string summary_table(const StudySpec& spec, const std::vector<LearnerSummary>& summaries) {
  std::ostringstream out;
  auto fixed = [](double v, int digits) {
    std::ostringstream s;
    if (std::isnan(v)) return std::string("-");
    if (std::isinf(v)) return std::string("never");
    s << std::fixed << std::setprecision(digits) << v;
    return s.str();
  };
  auto span = [&](const Interval& i, int digits) {
    return fixed(i.estimate, digits) + " [" + fixed(i.low, digits) + ", " + fixed(i.high, digits) +
           "]";
  };
  out << "targets: best true speed >= the target; medians with 95% bootstrap intervals; p: paired "
         "Wilcoxon against "
      << spec.reference << ", Holm-adjusted; A12 > 0.5: better than " << spec.reference << "\n";
  out << std::left << std::setw(22) << "learner" << std::setw(8) << "target" << std::setw(9)
      << "reached" << std::setw(26) << "best true speed [cm/s]" << std::setw(24)
      << "trials to target" << std::setw(12) << "aRT trials" << std::setw(30)
      << "life used to target [%]" << std::setw(30) << "life used at end [%]"
      << "p trials  A12\n";
  for (const LearnerSummary& s : summaries) {
    Interval life_target = s.life_used_to_target;
    Interval life_final = s.life_used_final;
    for (Interval* i : {&life_target, &life_final}) {
      i->estimate *= 100.0;
      i->low *= 100.0;
      i->high *= 100.0;
    }
    out << std::left << std::setw(22) << s.learner << std::setw(8) << fixed(s.target_cm_s, 1)
        << std::setw(9) << (std::to_string(s.reached) + "/" + std::to_string(s.runs))
        << std::setw(26) << span(s.best_true_speed_cm_s, 2) << std::setw(24)
        << span(s.trials_to_target, 0) << std::setw(12) << fixed(s.trials_to_target_art.estimate, 1)
        << std::setw(30) << span(life_target, 4) << std::setw(30) << span(life_final, 4)
        << std::setw(10) << fixed(s.vs_trials_to_target.p_holm, 3)
        << fixed(s.vs_trials_to_target.a12, 2) << "\n";
  }
  return out.str();
}

}  // namespace wearlab::study
