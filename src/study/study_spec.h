#pragma once
/// A study's description: which learners, how many seeded runs, the trial budget, the fixed
/// targets that define convergence, the noise model and the robot. Immutable once loaded; a run is
/// a pure function of (spec, learner, seed).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "aibo/sim/trial.h"

namespace wearlab::study {

/// How DEAL's Database History is accounted for.
enum class HistoryMode {
  kPrior,       ///< given as prior experience (the thesis's deviation reference), no wear charged
  kFirstPhase,  ///< paid for: a first-phase GA on the same robot, its trials and wear charged
};

/// One learner of a study, with the settings given to the learner factory.
struct LearnerEntry {
  std::string name;                                      ///< factory name (`deal`, `ga`, ...)
  std::string label;                                     ///< name in outputs (defaults to `name`)
  std::vector<std::pair<std::string, double>> settings;  ///< passed to the factory as given
  std::optional<int> budget;           ///< physical trials per run, overriding the study's budget
  std::optional<HistoryMode> history;  ///< DEAL's history accounting, overriding the study's
  int line = 0;  ///< line of the learner's table in the spec, for errors (0: unknown)
};

/// The default convergence targets [cm/s] when a spec has no [target] table.
inline const std::vector<double> kDefaultTargetsCmS = {28.0, 30.0, 32.0, 34.0};

/// A narrower search range for one gene, `[search] gNN = [lower, upper]` [the gene's unit].
struct GeneLimit {
  int gene = 0;        ///< 0..19 (g01..g20)
  double lower = 0.0;  ///< at or above the gene's safe lower bound
  double upper = 0.0;  ///< above `lower`, at or below the gene's safe upper bound
};

/// The whole study.
struct StudySpec {
  std::string name = "study";     ///< safe as a file name (letters, digits, '.', '_', '-')
  std::uint64_t seed = 1;         ///< master seed; run seeds derive from it
  int seeds = 3;                  ///< runs per learner
  int budget = 30;                ///< physical trials per run
  int max_proposals_factor = 20;  ///< a run stops after budget × this many proposals
  double rest_s = 60.0;           ///< rest between trials at zero load [s]
  bool wear_feedback = true;      ///< grown backlash and friction change the physics
  int population = 12;            ///< initial population size for population learners
  double start_spread =
      0.25;  ///< initial individuals spread around the start gait (fraction of range)
  std::string start_gait = "thesis-gen002";  ///< preset the initial population is drawn around
  /// absolute convergence targets, ascending, each > 0 [cm/s]; fixed before any run, so no
  /// target depends on results
  std::vector<double> targets_cm_s = kDefaultTargetsCmS;
  std::string reference;         ///< label of the learner every other is compared with
  aibo::TrialNoise noise;        ///< how trials vary
  aibo::TrialProtocol protocol;  ///< the trial (default: the thesis's two laps of 1.8 m)
  HistoryMode history = HistoryMode::kPrior;  ///< default of the learners' `history`
  int first_phase_trials = 30;                ///< GA trials of the first phase (kFirstPhase)
  std::filesystem::path deviation_reference;  ///< CSV of DEAL's deviation reference (kPrior)
  std::filesystem::path
      history_individuals;       ///< lap log whose gaits give the prior's mean (kPrior)
  std::filesystem::path urdf;    ///< robot description
  std::filesystem::path servos;  ///< servo parameter table
  std::filesystem::path params;  ///< calibrated simulator parameters (optional)
  std::vector<LearnerEntry> learners;
  /// [search]: genes whose search range is narrowed inside their safe range, in gene order
  /// (say, to the logged gaits' range, where the simulator was validated; docs/study.md)
  std::vector<GeneLimit> search_limits;
  std::string source_text;            ///< the spec as read, for meta.json and its hash
  std::filesystem::path source_path;  ///< where it came from ("<embedded>" for the default)
};

/// Parses a study spec from TOML text. Relative paths resolve against `base_dir`.
/// Throws std::invalid_argument naming the file, line and key for unknown keys, wrong types and
/// out-of-range values.
StudySpec parse_study_spec(const std::string& toml_text, const std::string& source_name,
                           const std::filesystem::path& base_dir);

/// Loads a study spec from a file (see parse_study_spec).
StudySpec load_study_spec(const std::filesystem::path& path, const std::filesystem::path& base_dir);

/// The physical-trial budget of a learner in this study.
int budget_of(const StudySpec& spec, const LearnerEntry& learner);

/// The history accounting of a learner: its own `history`, else the study's [history] mode.
HistoryMode history_of(const StudySpec& spec, const LearnerEntry& learner);

/// Whether a learner runs DEAL's paid first phase (a `deal` learner in kFirstPhase).
bool pays_first_phase(const StudySpec& spec, const LearnerEntry& learner);

/// Index of the reference learner in spec.learners (the label in spec.reference).
std::size_t reference_index(const StudySpec& spec);

}  // namespace wearlab::study
