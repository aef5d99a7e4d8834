#include "deal/function_optimization.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "deal/deal_history.h"
#include "deal/genetic_learner.h"
#include "deal/learner_factory.h"
#include "deal/random.h"
#include "deal/test_functions.h"
#include "deal/wear_aware_deal.h"

namespace wearlab::deal {

namespace {

// why a run stopped; its name is FunctionRunResult::stop_reason
enum class StopReason { kBudget, kProposals };

std::string stop_reason_name(StopReason reason) {
  return reason == StopReason::kProposals ? "proposals" : "budget";
}

struct RunState {
  FunctionRunResult result;
  StopReason stop = StopReason::kBudget;
  std::int64_t proposals = 0;
  double best_true = std::numeric_limits<double>::infinity();
  std::vector<RunRecord> records;  // evaluated candidates of the current phase
};

// drives `learner` until `evaluations` values have been told (or too many proposals)
void drive(Learner& learner, int evaluations, std::int64_t max_proposals,
           const TestFunction& function, const FunctionRunOptions& options, Rng& noise,
           RunState& run) {
  const int stop_at = run.result.evaluations + evaluations;
  while (run.result.evaluations < stop_at) {
    if (run.proposals >= max_proposals) {
      run.stop = StopReason::kProposals;
      return;
    }
    const Candidate c = learner.ask();
    ++run.proposals;
    FunctionTraceRow row;
    row.candidate = run.proposals - 1;
    row.phase = learner.name();
    row.origin = c.origin;
    row.clamped = c.clamped;
    row.genes = c.genes;
    const ScreenResult s = learner.screen(c);
    if (!s.accepted) {
      ++run.result.rejected;
      row.rejected_reason = s.reason;
      row.measured = row.value = std::numeric_limits<double>::quiet_NaN();
      row.best_value = run.best_true;
      run.result.trace.push_back(row);
      continue;
    }
    row.measured = function.measure(c.genes, noise);
    row.value = function.value(c.genes);
    learner.tell(c, -row.measured);
    row.evaluation = ++run.result.evaluations;
    run.best_true = std::min(run.best_true, row.value);
    row.best_value = run.best_true;
    if (!run.result.evaluations_to_target && row.value <= options.target) {
      run.result.evaluations_to_target = row.evaluation;
    }
    run.records.push_back({c.genes, -row.measured, true});
    run.result.trace.push_back(row);
  }
  run.stop = StopReason::kBudget;
}

bool has_key(const SettingsList& list, const std::string& key) {
  return std::any_of(list.begin(), list.end(), [&](const auto& kv) { return kv.first == key; });
}

// the options' ranges (the test function's name is checked by parse_test_function)
void check_run_options(const FunctionRunOptions& options) {
  if (options.dimension < 1) {
    throw std::invalid_argument("dimension = " + std::to_string(options.dimension) +
                                ", expected >= 1");
  }
  if (options.budget < 1) {
    throw std::invalid_argument("budget = " + std::to_string(options.budget) + ", expected >= 1");
  }
  if (!(options.step_fraction > 0.0 && options.step_fraction <= 1.0)) {
    throw std::invalid_argument("step fraction = " + std::to_string(options.step_fraction) +
                                ", expected a fraction in (0, 1]");
  }
  if (options.max_proposals_factor < 1) {
    throw std::invalid_argument("max proposals factor = " +
                                std::to_string(options.max_proposals_factor) + ", expected >= 1");
  }
}

// the learner's settings, and the GA's share of them (DEAL's first phase, a population's size)
struct RunSettings {
  SettingsList learner;
  SettingsList ga;
};

// DEAL's settings: its diversity reference scales with the gene count when not given
RunSettings run_settings(const FunctionRunOptions& options, LearnerKind kind) {
  RunSettings out{options.settings, {}};
  const auto& deal_keys = deal_only_setting_keys();
  const auto& wear_keys = wear_setting_keys();
  for (const auto& kv : out.learner) {
    if (std::find(deal_keys.begin(), deal_keys.end(), kv.first) == deal_keys.end() &&
        std::find(wear_keys.begin(), wear_keys.end(), kv.first) == wear_keys.end()) {
      out.ga.push_back(kv);
    }
  }
  if (uses_history(kind) && !has_key(out.learner, "diversity_reference")) {
    out.learner.emplace_back("diversity_reference",
                             std::ceil(12.0 / 20.0 * static_cast<double>(options.dimension)));
  }
  return out;
}

// the start, uniform in the box; population learners draw their whole population
std::vector<Eigen::VectorXd> draw_start(const FunctionRunOptions& options, const SearchSpace& space,
                                        int count) {
  Rng start_rng(derive_seed(options.seed, "start"));
  std::vector<Eigen::VectorXd> initial;
  for (int i = 0; i < count; ++i) {
    Eigen::VectorXd x(options.dimension);
    for (int g = 0; g < options.dimension; ++g) {
      x[g] = uniform(start_rng, space.lower[g], space.upper[g]);
    }
    initial.push_back(x);
  }
  return initial;
}

// what every phase of a run shares
struct RunContext {
  const FunctionRunOptions& options;
  const TestFunction& function;
  const SearchSpace& space;
  std::int64_t max_proposals;
  Rng& noise;
};

// DEAL's first phase: the standard GA gathers the history; DEAL then starts from the GA's
// final population
std::unique_ptr<Learner> run_first_phase(LearnerKind kind, const RunSettings& settings,
                                         const std::vector<Eigen::VectorXd>& initial,
                                         const RunContext& context, RunState& run) {
  const FunctionRunOptions& options = context.options;
  const int first =
      options.first_phase >= 0 ? std::min(options.first_phase, options.budget) : options.budget / 2;
  GeneticLearner ga(parse_ga_settings(settings.ga), context.space, initial, {}, options.seed);
  drive(ga, first, context.max_proposals, context.function, options, context.noise, run);
  DealHistory history = select_history(run.records);
  if (history.individuals.size() < 2) {
    // too few local maxima: the GA's final population stands in
    history = DealHistory{};
    history.individuals = ga.population();
  }
  std::vector<double> values(ga.fitness().data(), ga.fitness().data() + ga.fitness().size());
  LearnerExtras extras;
  extras.initial_values = values;
  extras.history = history;
  return make_learner(kind, settings.learner, context.space, ga.population(),
                      derive_seed(options.seed, "deal"), extras);
}

}  // namespace

FunctionRunResult run_on_test_function(const FunctionRunOptions& options) {
  const TestFunction function = parse_test_function(options.function, options.noise_level);
  check_run_options(options);
  const SearchSpace space = uniform_box(options.dimension, -5.0, 5.0, options.step_fraction);
  const LearnerKind kind = parse_learner_kind(options.learner);
  const RunSettings settings = run_settings(options, kind);
  const int start_count = has_population(kind) ? parse_ga_settings(settings.ga).population_size : 1;
  const std::vector<Eigen::VectorXd> initial = draw_start(options, space, start_count);
  Rng noise(derive_seed(options.seed, "noise"));
  const RunContext context{options, function, space,
                           static_cast<std::int64_t>(options.budget) * options.max_proposals_factor,
                           noise};
  RunState run;
  const std::unique_ptr<Learner> learner =
      uses_history(kind) ? run_first_phase(kind, settings, initial, context, run)
                         : make_learner(kind, settings.learner, space, initial, options.seed);
  if (run.stop != StopReason::kProposals) {
    drive(*learner, options.budget - run.result.evaluations, context.max_proposals, function,
          options, noise, run);
  }
  FunctionRunResult result = std::move(run.result);
  result.stop_reason = stop_reason_name(run.stop);
  result.best_genes = learner->best().genes;
  result.best_value = function.value(result.best_genes);
  result.best_evaluated_value = run.best_true;
  return result;
}

}  // namespace wearlab::deal
