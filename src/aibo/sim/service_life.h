#pragma once
/// Service life of a gait (docs/servo-model.md §8): the life each servo's mechanisms used
/// during one trial, extrapolated at that rate to hours of continuous walking until the life
/// is spent, hours = (1 − D)·t_walk/ΔD, for the nominal parameters and both ends of the band.
/// The earliest of these is the robot's first end of life.

#include <array>
#include <limits>
#include <vector>

#include "aibo/protocol/trial_protocol.h"
#include "aibo/sim/simulated_robot.h"
#include "aibo/sim/trial.h"
#include "aibo/walk/gait_genes.h"
#include "wear/damage.h"
#include "wear/servo_params.h"

namespace wearlab::aibo {

/// One value per band (indexed by wear::Band) and mechanism (indexed by wear::Mechanism).
using BandedMechanismValues =
    std::array<std::array<double, wear::kMechanismCount>, wear::kBandCount>;

/// Life used by one servo's mechanisms before and after the trial whose rate is extrapolated,
/// per band [-] (1 = that mechanism's median life is spent).
struct ServoLifeSpan {
  BandedMechanismValues before{};  ///< life used at the start of the trial [-]
  BandedMechanismValues after{};   ///< life used at its end [-]
};

/// The span of one servo from its nominal damage before and after the trial, re-expressed in
/// each band with `params` (wear::banded_damage).
ServoLifeSpan servo_life_span(const wear::ServoParams& params, const wear::Damage& before,
                              const wear::Damage& after);

/// The earliest end of life in one band.
struct EndOfLife {
  double hours = std::numeric_limits<double>::infinity();  ///< walking left [h]; inf: never
  int servo = -1;      ///< index into the spans (URBI order for a bank); -1 when never
  int mechanism = -1;  ///< a wear::Mechanism; -1 when never
};

/// Hours of continuous walking left per servo, band and mechanism, and the first end of life.
struct ServiceLife {
  std::vector<BandedMechanismValues> hours;  ///< per servo [h]; inf where the rate is not > 0
  /// Earliest end of life per band (indexed by wear::Band): kHigh, the most-damage parameters,
  /// gives the fewest hours, kLow the most.
  std::array<EndOfLife, wear::kBandCount> first{};
};

/// Extrapolates each span's rate over `walked_s` [s] to hours until its life is spent:
/// (1 − D_after)·walked_s/(D_after − D_before), 0 for a life already spent, infinity for a
/// rate that is not positive. Ties go to the lower servo, then the lower mechanism. Throws
/// std::invalid_argument if `walked_s` is negative or not finite.
ServiceLife extrapolate_service_life(const std::vector<ServoLifeSpan>& spans, double walked_s);

/// A gait's service life and the trial it was extrapolated from.
struct ServiceLifeRun {
  ServiceLife life;
  TrialResult last;  ///< the last trial (its sim_time_s is the walked time)
  int trials = 0;    ///< trials walked back to back
};

/// Walks `genes` through `trials` trials back to back on a new ServoBank of `robot` (so the
/// last starts warm and worn) and extrapolates the last trial's wear. Throws
/// std::invalid_argument if `trials` < 1.
ServiceLifeRun walk_service_life(const SimulatedRobotModel& robot, const GaitGenes& genes,
                                 int trials, const TrialProtocol& protocol = {},
                                 const TrialConditions& conditions = {});

}  // namespace wearlab::aibo
