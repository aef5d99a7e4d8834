#pragma once
/// Running a study: every (learner, seed) run, in parallel on a pool of threads, each run a
/// pure function of (spec, learner, seed), journalled trial by trial so that an interrupted
/// study resumes without repeating or losing a trial; then the tidy output files.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "aibo/sim/simulated_robot.h"
#include "aibo/sim/trial.h"
#include "deal/deal_history.h"
#include "deal/learner.h"
#include "deal/search_space.h"
#include "study/study_spec.h"
#include "wear/servo_bank.h"

namespace wearlab::study {

/// The phase of a run a proposal belongs to.
enum class StudyPhase {
  kHistory,   ///< DEAL's paid first phase: a standard GA whose trials become DEAL's history
  kLearning,  ///< the run's learner itself
};

/// The phase's name in the journal and in trials.csv: "history" or "learning".
std::string_view study_phase_name(StudyPhase phase);

/// The phase named `name` ("history" or "learning"). Throws std::invalid_argument naming the
/// bad value and the expected ones.
StudyPhase parse_study_phase(std::string_view name);

/// One candidate a learner proposed: a row of trials.csv (and, when walked, twelve rows of
/// servos.csv).
struct ProposalRecord {
  std::int64_t candidate = 0;                ///< 0-based index among the run's proposals
  std::optional<int> trial;                  ///< 1-based physical trial index; empty when rejected
  StudyPhase phase = StudyPhase::kLearning;  ///< DEAL's paid first phase, or the learner
  std::string origin;                 ///< how the learner made it ("initial", "offspring", ...)
  bool clamped = false;               ///< genes were moved into the search space
  std::string rejected_reason;        ///< empty when evaluated
  Eigen::VectorXd genes;              ///< g01..g20
  double speed_cm_s = 0.0;            ///< measured (noisy) speed [cm/s]
  double true_speed_cm_s = 0.0;       ///< the same trial without timing noise [cm/s]
  double best_speed_cm_s = 0.0;       ///< learner's best measured speed so far [cm/s]
  double best_true_speed_cm_s = 0.0;  ///< noise-free speed of the learner's current best [cm/s]
  std::optional<aibo::TrialEndReason> end_reason;  ///< how its trial ended; none if not walked
  double energy_j = 0.0;                           ///< electrical energy of this trial [J]
  double life_used_max = 0.0;                      ///< robot's life used after this proposal [-]
  double life_used_max_low = 0.0;   ///< the same with the band's least-damage parameters [-]
  double life_used_max_high = 0.0;  ///< the same with the band's most-damage parameters [-]
  double life_used_sum = 0.0;       ///< sum of the servos' life used after this proposal [-]
  double winding_peak_c = 0.0;      ///< hottest winding in this trial [°C]
  std::vector<aibo::ServoTrialSummary> servos;  ///< per servo (evaluated only)
  /// The trial's physics plausibility measures (`aibo::Plausibility`); empty when not walked,
  /// and for a trial read from a journal written before they were recorded.
  std::optional<aibo::Plausibility> plausibility;

  /// Whether its trial ended in a fall.
  bool fell() const { return end_reason == aibo::TrialEndReason::kFell; }
};

/// A finished (or interrupted) run.
struct RunRecord {
  std::size_t learner = 0;     ///< index into the spec's learners
  int seed = 1;                ///< 1-based seed index
  std::uint64_t run_seed = 0;  ///< the derived seed everything in the run draws from
  bool finished = false;       ///< false when interrupted before its budget
  std::vector<ProposalRecord> proposals;
};

/// A learner built by the caller instead of the learner factory (e.g. a Python optimiser, see
/// docs/python.md): given the gene box, the seed's initial population and the run's learner
/// seed, it returns a new learner for one run. It may be called from any worker thread.
using ExternalLearner = std::function<std::unique_ptr<deal::Learner>(
    const deal::SearchSpace& space, const std::vector<Eigen::VectorXd>& initial_population,
    std::uint64_t seed)>;

/// External learners by the spec's learner `name`; a name here is not looked up in the factory.
using ExternalLearners = std::map<std::string, ExternalLearner>;

/// What does not change within a study: the spec, the robot, the gene box, the deviation
/// reference. Shared read-only by every run.
class StudyContext {
 public:
  /// Loads the robot and the servo table named by the spec. Throws std::invalid_argument for
  /// bad files and for learners the factory does not know or settings it rejects (checked
  /// here, before any trial).
  explicit StudyContext(StudySpec spec, ExternalLearners external = {});

  const StudySpec& spec() const { return spec_; }
  const aibo::SimulatedRobotModel& robot() const { return *robot_; }
  const deal::SearchSpace& space() const { return space_; }
  const aibo::TrialProtocol& protocol() const { return protocol_; }

  /// The seed a run draws from (the same for every learner at a seed index: runs are paired).
  std::uint64_t run_seed(int seed) const;
  /// The initial population of seed `seed` (shared by every learner, so runs are paired).
  std::vector<Eigen::VectorXd> initial_population(int seed) const;
  /// DEAL's prior history: the spec's deviation reference, with the mean of the spec's history
  /// individuals.
  const deal::DealHistory& prior_history() const { return prior_history_; }
  /// The caller-built learners of the study, by name.
  const ExternalLearners& external_learners() const { return external_; }

 private:
  StudySpec spec_;
  std::unique_ptr<aibo::SimulatedRobotModel> robot_;
  deal::SearchSpace space_;
  aibo::TrialProtocol protocol_;
  deal::DealHistory prior_history_;
  ExternalLearners external_;
};

/// Runs (or resumes from `journal`, when it exists) one run, appending a line to `journal`
/// for every new proposal before the next is made. Stops early, unfinished, when `stop` is
/// set. `on_trial` is called after each new physical trial with its record.
RunRecord execute_run(const StudyContext& context, std::size_t learner, int seed,
                      const std::filesystem::path& journal, const std::atomic<bool>* stop,
                      const std::function<void(const ProposalRecord&)>& on_trial = {});

}  // namespace wearlab::study
