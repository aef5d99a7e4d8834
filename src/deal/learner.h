#pragma once
/// The interface every gait learner presents to the study: ask → screen → (tell if accepted).
///
/// A learner sees a box of genes (SearchSpace) and an initial population, never a robot. The
/// study owns the loop and the trials:
///
///     Candidate c = learner.ask();
///     ScreenResult s = learner.screen(c);      // rejected: no trial, no wear
///     if (s.accepted) learner.tell(c, trial(c.genes).speed_cm_s, trial_life_used);
///
/// Values told are maximised (a walking speed: larger is better); a test function f is
/// minimised by telling -f. A learner is a pure function of (settings, search space, initial
/// population, seed, sequence of told values): replaying the recorded (ask, screen, tell)
/// sequence into a freshly built learner reproduces its state exactly, which is how a run is
/// resumed without repeating trials.
///
/// Every learner first asks for the individuals of its initial population whose values it was
/// not given, in order (origin "initial"); then it proposes its own candidates.

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deal/learner_kind.h"
#include "deal/random.h"
#include "deal/search_space.h"

namespace wearlab::deal {

/// A proposed individual.
struct Candidate {
  std::int64_t id = -1;   ///< 0-based index of the ask that produced it
  Eigen::VectorXd genes;  ///< inside the search space (n x 1)
  bool clamped = false;   ///< whether genes were moved back into the allowed region
  std::string origin;     ///< how it was made: "initial", "offspring", "sample", ...
};

/// A learner's verdict on its own candidate before any trial.
struct ScreenResult {
  bool accepted = true;  ///< true: walk it; false: discard it without a trial
  std::string reason;    ///< why it was rejected (empty when accepted)

  /// An acceptance.
  static ScreenResult accept() { return {}; }
  /// A rejection with its reason.
  static ScreenResult reject(std::string why) { return {false, std::move(why)}; }
};

/// The best individual told so far.
struct Best {
  Eigen::VectorXd genes;   ///< (n x 1); before any tell, the first initial individual
  double value = 0.0;      ///< its told value (meaningful only when `evaluated`)
  bool evaluated = false;  ///< whether any value has been told yet
};

/// Abstract learner. Derived classes are copyable values; `clone()` copies one.
class Learner {
 public:
  virtual ~Learner() = default;

  /// Proposes the next candidate. Throws std::logic_error if the previous candidate was
  /// accepted but not yet told, or asked but not screened.
  Candidate ask();

  /// Accepts `candidate` for a trial or rejects it with a reason; a rejected candidate costs
  /// no trial, and the next ask proposes another. `candidate` must be the one just asked
  /// (std::logic_error otherwise).
  ScreenResult screen(const Candidate& candidate);

  /// Reports the trial of an accepted candidate: `measured_value` is maximised (speed [cm/s]
  /// in a study; -f for a test function). Throws std::invalid_argument for a non-finite value
  /// and std::logic_error when `candidate` is not the accepted one awaiting its value.
  void tell(const Candidate& candidate, double measured_value);

  /// As tell(candidate, measured_value), with `cost` >= 0 the robot life the trial used [-]
  /// (wear; the two-argument tell means cost 0). Every learner is given the cost through
  /// observe_cost(); those that ignore it behave as with the two-argument tell. Throws
  /// std::invalid_argument for a negative or non-finite cost.
  void tell(const Candidate& candidate, double measured_value, double cost);

  /// The best individual told so far (by told value; ties keep the earlier one).
  const Best& best() const { return best_; }

  /// The factory kind of this learner; none for a learner made outside the factory (a Python
  /// object's, `wearlab.Learner`).
  virtual std::optional<LearnerKind> kind() const = 0;

  /// The learner's name: its kind's factory name ("deal", "ga", "cmaes", ...); a learner made
  /// outside the factory names itself ("external" unless it says otherwise).
  virtual std::string name() const {
    const std::optional<LearnerKind> k = kind();
    return k ? std::string(learner_kind_name(*k)) : std::string("external");
  }

  /// A copy of this learner, state included.
  virtual std::unique_ptr<Learner> clone() const = 0;

  /// The complete mutable state as text (every number to 17 significant digits, the
  /// generator's state included): two learners with equal state() propose the same future.
  std::string state() const;

  /// The box searched.
  const SearchSpace& space() const { return space_; }

  /// Number of candidates asked so far.
  std::int64_t asked() const { return next_id_; }
  /// Number of values told so far.
  std::int64_t told() const { return told_; }
  /// Number of candidates rejected by screen() so far.
  std::int64_t rejected() const { return rejected_; }

 protected:
  /// Validates `space` and every initial individual (which must lie inside it);
  /// `initial_values` is empty or one value per initial individual (known values: those
  /// individuals are not asked again).
  Learner(const SearchSpace& space, const std::vector<Eigen::VectorXd>& initial_population,
          const std::vector<double>& initial_values, std::uint64_t seed);

  Learner(const Learner&) = default;
  Learner& operator=(const Learner&) = default;

  /// Called once, when every initial individual has its value (possibly with none at all),
  /// before the first call of propose().
  virtual void start(const std::vector<Eigen::VectorXd>& population,
                     const std::vector<double>& values) = 0;

  /// The learner's own next candidate (id is filled in by ask()).
  virtual Candidate propose() = 0;

  /// The learner's screen of its own candidate; accepts by default.
  virtual ScreenResult judge(const Candidate& candidate);

  /// Takes the value of one of the learner's own candidates.
  virtual void learn(const Candidate& candidate, double value) = 0;

  /// Takes the cost [-] of every trial told, initial individuals included, before its value
  /// reaches learn(); ignores it by default.
  virtual void observe_cost(const Candidate& candidate, double value, double cost);

  /// Writes the derived learner's state (see state()).
  virtual void write_state(std::ostream& out) const = 0;

  /// The learner's generator (seeded from the constructor's seed).
  Rng& rng() { return rng_; }

  /// Writes `v` as space-separated numbers with 17 significant digits.
  static void write_vector(std::ostream& out, const Eigen::VectorXd& v);

  /// The initial individual with the highest value (the first if none has a value).
  static Eigen::VectorXd best_of(const std::vector<Eigen::VectorXd>& population,
                                 const std::vector<double>& values);

 private:
  enum class Phase { kIdle, kAsked, kAccepted };

  void check_pending(const Candidate& candidate, const char* what) const;

  SearchSpace space_;
  Rng rng_;
  std::vector<Eigen::VectorXd> initial_;  // initial population (clamped into the box)
  std::vector<double> initial_values_;    // values known so far, in order
  bool started_ = false;
  std::int64_t next_id_ = 0;
  std::int64_t told_ = 0;
  std::int64_t rejected_ = 0;
  Phase phase_ = Phase::kIdle;
  Candidate pending_;
  bool pending_initial_ = false;
  Best best_;
};

}  // namespace wearlab::deal
