#include "study/study_runner.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "aibo/walk/gait_genes.h"
#include "deal/deal_history.h"
#include "deal/genetic_learner.h"
#include "deal/history_csv.h"
#include "deal/learner_factory.h"
#include "deal/random.h"
#include "study/journal.h"
#include "study/output_files.h"

namespace wearlab::study {
namespace {

// ---- one run ---------------------------------------------------------------------------------

// the learner of a stage, and its trial budget
struct Stage {
  std::unique_ptr<deal::Learner> learner;
  StudyPhase phase = StudyPhase::kLearning;
  int budget = 0;
};

// the population learners take the study's population size unless their settings say otherwise
deal::SettingsList effective_settings(const StudySpec& spec, const std::string& name,
                                      const deal::SettingsList& given) {
  deal::SettingsList settings = given;
  const bool population_learner = deal::has_population(name);
  const bool has = std::any_of(settings.begin(), settings.end(),
                               [](const auto& kv) { return kv.first == "population_size"; });
  if (population_learner && !has) settings.emplace_back("population_size", spec.population);
  return settings;
}

bool same_genes(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && (a.array() == b.array()).all();
}

class RunExecutor {
 public:
  RunExecutor(const StudyContext& context, std::size_t learner, int seed)
      : context_(context),
        spec_(context.spec()),
        entry_(spec_.learners.at(learner)),
        seed_(seed),
        run_seed_(context.run_seed(seed)),
        population_(context.initial_population(seed)),
        bank_(context.robot().servo_table()) {
    record_.learner = learner;
    record_.seed = seed;
    record_.run_seed = run_seed_;
  }

  RunRecord run(const std::filesystem::path& journal, const std::atomic<bool>* stop,
                const std::function<void(const ProposalRecord&)>& on_trial) {
    const bool paid_history = pays_first_phase(spec_, entry_);
    const int total_budget = budget_of(spec_, entry_);
    const std::vector<JournalEntry> replay =
        read_and_trim_journal(journal, context_.robot().servo_table()).entries;
    std::size_t next = 0;

    // stages: DEAL's paid first phase (a standard GA), then the learner itself
    std::vector<std::pair<StudyPhase, int>> stages;
    if (paid_history) {
      stages.emplace_back(StudyPhase::kHistory, spec_.first_phase_trials);
      stages.emplace_back(StudyPhase::kLearning, total_budget - spec_.first_phase_trials);
    } else {
      stages.emplace_back(StudyPhase::kLearning, total_budget);
    }
    for (const auto& [phase, budget] : stages) {
      Stage stage = make_stage(phase, budget);
      int stage_trials = 0;
      std::int64_t stage_proposals = 0;
      const std::int64_t max_proposals =
          static_cast<std::int64_t>(budget) * spec_.max_proposals_factor;
      while (stage_trials < budget && stage_proposals < max_proposals) {
        if (next < replay.size()) {
          replay_one(stage, replay[next++]);
        } else {
          if (stop != nullptr && stop->load()) return record_;
          append_new(stage, journal, on_trial);
        }
        ++stage_proposals;
        if (record_.proposals.back().trial) ++stage_trials;
      }
      carry_incumbent(stage);
      stage_learners_done_.push_back(std::move(stage));
    }
    record_.finished = true;
    return std::move(record_);
  }

 private:
  Stage make_stage(StudyPhase phase, int budget) {
    Stage stage;
    stage.phase = phase;
    stage.budget = budget;
    if (phase == StudyPhase::kHistory) {
      stage.learner =
          deal::make_learner("ga", effective_settings(spec_, "ga", {}), context_.space(),
                             population_, deal::derive_seed(run_seed_, "history-learner"));
    } else if (deal::uses_history(entry_.name) && !stage_learners_done_.empty()) {
      // DEAL continues from the first phase's final population with its known speeds (and,
      // for a wear-aware DEAL, the life each of them cost), so none of them is walked again
      const auto* ga =
          dynamic_cast<const deal::GeneticLearner*>(stage_learners_done_.back().learner.get());
      if (ga == nullptr) throw std::logic_error("DEAL's first phase is not a GA");
      deal::LearnerExtras extras;
      extras.initial_values.assign(ga->fitness().data(),
                                   ga->fitness().data() + ga->fitness().size());
      for (const Eigen::VectorXd& genes : ga->population())
        extras.initial_costs.push_back(cost_of(genes));
      extras.history = deal_history(*ga);
      stage.learner = deal::make_learner(
          entry_.name, effective_settings(spec_, entry_.name, entry_.settings), context_.space(),
          ga->population(), deal::derive_seed(run_seed_, "learner"), extras);
    } else if (deal::uses_history(entry_.name)) {
      stage.learner = deal::make_learner(
          entry_.name, effective_settings(spec_, entry_.name, entry_.settings), context_.space(),
          population_, deal::derive_seed(run_seed_, "learner"), context_.prior_history());
    } else if (const auto external = context_.external_learners().find(entry_.name);
               external != context_.external_learners().end()) {
      stage.learner =
          external->second(context_.space(), population_, deal::derive_seed(run_seed_, "learner"));
    } else {
      stage.learner = deal::make_learner(
          entry_.name, effective_settings(spec_, entry_.name, entry_.settings), context_.space(),
          population_, deal::derive_seed(run_seed_, "learner"));
    }
    return stage;
  }

  // DEAL's history chosen from the paid first phase as the thesis did; with fewer than two
  // local maxima above the average, the GA's final population stands in
  // (deal::run_on_test_function makes the same choice)
  deal::DealHistory deal_history(const deal::GeneticLearner& ga) const {
    std::vector<deal::RunRecord> first_phase;
    for (const ProposalRecord& r : record_.proposals) {
      if (r.phase != StudyPhase::kHistory || !r.trial) continue;
      first_phase.push_back(
          {r.genes, r.speed_cm_s, r.end_reason == aibo::TrialEndReason::kCompleted});
    }
    deal::DealHistory history = deal::select_history(first_phase);
    if (history.individuals.size() < 2) {
      history = deal::DealHistory{};
      history.individuals = ga.population();
    }
    return history;
  }

  // the run's incumbent after a stage: the better of the stage learner's best and the one
  // carried from earlier stages (a tie keeps the earlier), so a phase switch never resets it
  void carry_incumbent(const Stage& stage) { carried_ = incumbent(stage); }

  deal::Best incumbent(const Stage& stage) const {
    const deal::Best& best = stage.learner->best();
    if (carried_.evaluated && (!best.evaluated || carried_.value >= best.value)) return carried_;
    return best;
  }

  // the noise-free speed of an incumbent: nominal conditions, an unworn robot, no noise
  double true_speed(const Eigen::VectorXd& genes) {
    for (const auto& [g, v] : true_speed_cache_) {
      if (same_genes(g, genes)) return v;
    }
    wear::ServoBank fresh(context_.robot().servo_table());
    // new servos, without the friction and backlash that wear feedback would add
    const aibo::TrialResult r =
        aibo::run_trial(context_.robot(), aibo::GaitGenes::from_vector(genes), context_.protocol(),
                        aibo::TrialConditions{}, fresh, aibo::WearFeedback::kOff);
    true_speed_cache_.emplace_back(genes, r.true_speed_cm_s);
    return r.true_speed_cm_s;
  }

  void fill_best(Stage& stage, ProposalRecord& r) {
    const deal::Best best = incumbent(stage);
    r.best_speed_cm_s = best.evaluated ? best.value : 0.0;
    r.best_true_speed_cm_s = best.evaluated ? true_speed(best.genes) : 0.0;
  }

  // the robot life a trial used [-]: the rise of the most-worn servo's life used over the
  // trial and the rest before it (what a wear-aware learner is told)
  double trial_cost(const ProposalRecord& r) const {
    const double before = record_.proposals.empty() ? 0.0 : record_.proposals.back().life_used_max;
    return std::max(0.0, r.life_used_max - before);
  }

  // the life used by the trial of the most recent walked proposal with these genes [-]
  double cost_of(const Eigen::VectorXd& genes) const {
    double previous = 0.0;
    double cost = 0.0;
    for (const ProposalRecord& r : record_.proposals) {
      if (r.trial && same_genes(r.genes, genes)) cost = std::max(0.0, r.life_used_max - previous);
      previous = r.life_used_max;
    }
    return cost;
  }

  void replay_one(Stage& stage, const JournalEntry& e) {
    const deal::Candidate c = stage.learner->ask();
    if (!same_genes(c.genes, e.record.genes) || e.record.phase != stage.phase) {
      throw std::invalid_argument(
          "journal of run " + entry_.label + " seed " + std::to_string(seed_) + ": candidate " +
          std::to_string(e.record.candidate) +
          " differs from what the learner proposes (was the spec changed?)");
    }
    const deal::ScreenResult screen = stage.learner->screen(c);
    if (screen.accepted != e.record.trial.has_value()) {
      throw std::invalid_argument(
          "journal of run " + entry_.label + " seed " + std::to_string(seed_) + ": candidate " +
          std::to_string(e.record.candidate) + " screened differently on replay");
    }
    if (screen.accepted) {
      stage.learner->tell(c, e.record.speed_cm_s, trial_cost(e.record));
      if (e.bank) bank_.restore(*e.bank);
      ++trials_;
      const deal::Best best = incumbent(stage);
      if (best.evaluated) true_speed_cache_.emplace_back(best.genes, e.record.best_true_speed_cm_s);
    }
    record_.proposals.push_back(e.record);
  }

  void append_new(Stage& stage, const std::filesystem::path& journal,
                  const std::function<void(const ProposalRecord&)>& on_trial) {
    const deal::Candidate c = stage.learner->ask();
    const deal::ScreenResult screen = stage.learner->screen(c);
    ProposalRecord r;
    r.candidate = static_cast<std::int64_t>(record_.proposals.size());
    r.phase = stage.phase;
    r.origin = c.origin;
    r.clamped = c.clamped;
    r.genes = c.genes;
    if (!screen.accepted) {
      // a rejected candidate: no trial, no wear
      r.rejected_reason = screen.reason.empty() ? "rejected" : screen.reason;
      r.life_used_max = bank_.life_used_max();
      r.life_used_max_low = bank_.life_used_max(wear::Band::kLow);
      r.life_used_max_high = bank_.life_used_max(wear::Band::kHigh);
      r.life_used_sum = bank_.life_used_sum();
      fill_best(stage, r);
    } else {
      r.trial = ++trials_;
      if (trials_ > 1) bank_.rest(spec_.rest_s);
      deal::Rng noise(deal::derive_seed(run_seed_, "trial-" + std::to_string(trials_)));
      const aibo::TrialConditions conditions =
          aibo::draw_conditions(spec_.noise, context_.protocol().laps, noise);
      const aibo::TrialResult t = aibo::run_trial(
          context_.robot(), aibo::GaitGenes::from_vector(c.genes), context_.protocol(), conditions,
          bank_, spec_.wear_feedback ? aibo::WearFeedback::kOn : aibo::WearFeedback::kOff);
      r.life_used_max = t.life_used_max;
      stage.learner->tell(c, t.speed_cm_s, trial_cost(r));
      r.speed_cm_s = t.speed_cm_s;
      r.true_speed_cm_s = t.true_speed_cm_s;
      r.end_reason = t.end_reason;
      r.energy_j = t.energy_j;
      r.life_used_max = t.life_used_max;
      r.life_used_max_low = t.life_used_max_low;
      r.life_used_max_high = t.life_used_max_high;
      r.life_used_sum = t.life_used_sum;
      r.winding_peak_c = t.winding_peak_c;
      r.servos = t.servos;
      r.plausibility = t.plausibility;
      fill_best(stage, r);
    }
    append_line_durably(journal, journal_line(r, bank_.snapshot()));
    record_.proposals.push_back(r);
    if (r.trial && on_trial) on_trial(r);
  }

  const StudyContext& context_;
  const StudySpec& spec_;
  const LearnerEntry& entry_;
  int seed_;
  std::uint64_t run_seed_;
  std::vector<Eigen::VectorXd> population_;
  wear::ServoBank bank_;
  int trials_ = 0;
  RunRecord record_;
  std::vector<Stage> stage_learners_done_;
  deal::Best carried_;  // the incumbent of the stages before the current one
  std::vector<std::pair<Eigen::VectorXd, double>> true_speed_cache_;
};

}  // namespace

std::string_view study_phase_name(StudyPhase phase) {
  switch (phase) {
    case StudyPhase::kHistory:
      return "history";
    case StudyPhase::kLearning:
      return "learning";
  }
  throw std::logic_error("study_phase_name: not a StudyPhase");
}

StudyPhase parse_study_phase(std::string_view name) {
  for (const StudyPhase phase : {StudyPhase::kHistory, StudyPhase::kLearning}) {
    if (study_phase_name(phase) == name) return phase;
  }
  throw std::invalid_argument("phase '" + std::string(name) +
                              "' is not a study phase (expected history or learning)");
}

StudyContext::StudyContext(StudySpec spec, ExternalLearners external)
    : spec_(std::move(spec)), protocol_(spec_.protocol), external_(std::move(external)) {
  aibo::SimulatorParams params;
  if (!spec_.params.empty()) params = aibo::load_simulator_params(spec_.params);
  robot_ = std::make_unique<aibo::SimulatedRobotModel>(spec_.urdf, spec_.servos, params);
  const aibo::GeneSearchSpace genes = aibo::gene_search_space();
  space_.lower = genes.lower;
  space_.upper = genes.upper;
  space_.step = genes.initial_step;
  // [search] narrows genes inside their safe range; a step stays within half the new width
  for (const GeneLimit& limit : spec_.search_limits) {
    space_.lower[limit.gene] = limit.lower;
    space_.upper[limit.gene] = limit.upper;
    space_.step[limit.gene] = std::min(space_.step[limit.gene], 0.5 * (limit.upper - limit.lower));
  }
  space_.validate();
  // DEAL's prior: the thesis's deviation reference over its seven static-reference individuals;
  // the thesis prints no mean, so the mean of the logged individuals stands in for it
  prior_history_ = deal::DealHistory::of_deviation_reference(
      deal::read_deviation_reference_csv(spec_.deviation_reference),
      deal::population_mean(deal::read_history_csv(spec_.history_individuals).individuals));
  aibo::gait_preset(spec_.start_gait);  // throws for an unknown preset

  // every learner and its settings are checked before any trial
  const auto population = initial_population(1);
  for (std::size_t i = 0; i < spec_.learners.size(); ++i) {
    const LearnerEntry& e = spec_.learners[i];
    std::string where = spec_.source_path.string();
    if (e.line > 0) where.append(":").append(std::to_string(e.line));
    where.append(": key 'learner[")
        .append(std::to_string(i))
        .append("]' ('")
        .append(e.name)
        .append("')");
    if (external_.count(e.name) > 0) continue;
    try {
      if (deal::uses_history(e.name)) {
        deal::make_learner(e.name, effective_settings(spec_, e.name, e.settings), space_,
                           population, 1, prior_history_);
      } else {
        deal::make_learner(e.name, effective_settings(spec_, e.name, e.settings), space_,
                           population, 1);
      }
    } catch (const std::invalid_argument& err) {
      throw std::invalid_argument(where + ": " + err.what());
    }
    if (pays_first_phase(spec_, e) && budget_of(spec_, e) <= spec_.first_phase_trials) {
      throw std::invalid_argument(where + ": budget " + std::to_string(budget_of(spec_, e)) +
                                  " must exceed history.first_phase_trials " +
                                  std::to_string(spec_.first_phase_trials));
    }
  }
}

std::uint64_t StudyContext::run_seed(int seed) const {
  return deal::derive_seed(spec_.seed, "run-" + std::to_string(seed));
}

std::vector<Eigen::VectorXd> StudyContext::initial_population(int seed) const {
  // the start gait itself, then individuals spread uniformly around it
  const aibo::GaitGenes start = aibo::gait_preset(spec_.start_gait);
  const Eigen::VectorXd centre = space_.clamp(Eigen::VectorXd(start.values()));
  deal::Rng rng(deal::derive_seed(run_seed(seed), "initial-population"));
  std::vector<Eigen::VectorXd> population{centre};
  const Eigen::VectorXd width = space_.width();
  while (static_cast<int>(population.size()) < spec_.population) {
    Eigen::VectorXd x = centre;
    for (Eigen::Index g = 0; g < x.size(); ++g) {
      x[g] += spec_.start_spread * width[g] * deal::uniform(rng, -1.0, 1.0);
    }
    population.push_back(space_.clamp(x));
  }
  return population;
}

RunRecord execute_run(const StudyContext& context, std::size_t learner, int seed,
                      const std::filesystem::path& journal, const std::atomic<bool>* stop,
                      const std::function<void(const ProposalRecord&)>& on_trial) {
  RunExecutor executor(context, learner, seed);
  return executor.run(journal, stop, on_trial);
}

}  // namespace wearlab::study
