#pragma once
/// One learner run on a standard test function (test_functions.h): the loop behind
/// `wearlab optimize`, and how the learners are checked against published behaviour.
///
/// The box is [-5, 5]^n with every step `step_fraction` of the width; the start is drawn
/// uniformly in the box (population learners draw their whole initial population so, the
/// start first). The learner maximises −f. `deal` runs as the thesis ran it, in two phases: a
/// standard GA for the first `first_phase` evaluations, whose history is selected by
/// select_history(); then DEAL from the GA's final population for the rest of the budget.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deal/settings_reader.h"

namespace wearlab::deal {

/// What to run.
struct FunctionRunOptions {
  std::string learner;    ///< factory name
  SettingsList settings;  ///< learner settings
  std::string function;   ///< test-function name ("noisy-sphere", ...)
  int dimension = 10;     ///< n >= 1
  int budget = 1000;      ///< evaluations (told values), >= 1
  std::uint64_t seed = 1;
  double target = 1e-8;           ///< f value defining "reached"
  double noise_level = 0.1;       ///< β of the noisy variants
  double step_fraction = 0.02;    ///< gene step as a fraction of the width
  int first_phase = -1;           ///< deal: GA evaluations first; -1: half the budget
  int max_proposals_factor = 50;  ///< stop after budget × this many proposals
};

/// One proposal of the run.
struct FunctionTraceRow {
  std::int64_t candidate = 0;  ///< 0-based proposal index over the whole run
  int evaluation = 0;          ///< 1-based evaluation count; 0 when rejected
  std::string phase;           ///< learner running ("ga" in DEAL's first phase)
  std::string origin;          ///< the candidate's origin
  bool clamped = false;
  std::string rejected_reason;  ///< empty when evaluated
  double measured = 0.0;        ///< f as measured (noisy variants: with noise)
  double value = 0.0;           ///< noise-free f
  double best_value = 0.0;      ///< lowest noise-free f evaluated so far
  Eigen::VectorXd genes;        ///< (n x 1)
};

/// The outcome.
struct FunctionRunResult {
  std::vector<FunctionTraceRow> trace;
  int evaluations = 0;                       ///< values told
  int rejected = 0;                          ///< candidates rejected
  std::optional<int> evaluations_to_target;  ///< first evaluation with noise-free f <= target
  double best_value = 0.0;                   ///< noise-free f of the learner's best at the end
  double best_evaluated_value = 0.0;         ///< lowest noise-free f evaluated
  Eigen::VectorXd best_genes;                ///< the learner's best
  std::string stop_reason;                   ///< "budget" or "proposals"
};

/// Runs the learner. Throws std::invalid_argument for bad options or learner settings.
FunctionRunResult run_on_test_function(const FunctionRunOptions& options);

}  // namespace wearlab::deal
