#pragma once
/// Wear and damage laws of one servo, each expressed as the fraction of that mechanism's
/// median life used (1 = half of such servos would have failed), scaled by a median life at
/// rated conditions (docs/servo-model.md §3):
///
///   gear wear (Archard)    dD/dt = |τ_j ω_j| / (τ_r ω_r L_gear)
///   bearing (Miner)        dD/dt = (|ω_j| / ω_r) (|τ_j| / τ_r)^p / L_bearing
///   brush and commutator   dD/dt = (|ω_j| / ω_r) ((1 − β) + β |I| / I_r) / L_brush
///   insulation (Arrhenius) dD/dt = exp(E_a/k_B (1/T_ref − 1/T_w)) / L_ins
///   tooth fatigue          D = Σ over the rainflow cycles of the joint torque of
///                          count / N(τ_p, T_root) (gear_fatigue.h, Miner)
///
/// The rate laws are integrated by the bank's ODE from the interval means of physics-rate
/// samples; the fatigue sum is accumulated as the rainflow counter closes cycles.

#include <array>
#include <string_view>

#include "wear/servo_params.h"

namespace wearlab::wear {

/// The wear and damage mechanisms, in the order of `Damage`'s members.
enum class Mechanism : int {
  kGearWear = 0,
  kGearFatigue = 1,
  kBearing = 2,
  kBrush = 3,
  kInsulation = 4,
};

/// Number of mechanisms.
inline constexpr int kMechanismCount = 5;

/// Column names of the mechanisms: gear_wear, gear_fatigue, bearing, brush, insulation.
inline constexpr std::array<std::string_view, kMechanismCount> kMechanismNames = {
    "gear_wear", "gear_fatigue", "bearing", "brush", "insulation"};

/// Life used by each mechanism of one servo [-] (1 = that mechanism's life is spent).
struct Damage {
  double gear_wear = 0.0;          ///< Archard tooth wear
  double gear_fatigue = 0.0;       ///< tooth-root fatigue, nominal curve (Miner sum)
  double gear_fatigue_low = 0.0;   ///< tooth-root fatigue with the band's strongest teeth
  double gear_fatigue_high = 0.0;  ///< tooth-root fatigue with the band's weakest teeth
  double bearing = 0.0;            ///< output bearing L10 (Miner sum)
  double brush = 0.0;              ///< brush and commutator wear
  double insulation = 0.0;         ///< winding insulation ageing

  /// Life used by one mechanism.
  double of(Mechanism mechanism) const;
  /// The servo's life used: the largest over the mechanisms.
  double life_used() const;
};

/// The damage of `damage` (computed with the nominal parameters) re-expressed with the
/// parameters of band `band`: the rate mechanisms scale with their median lives, the
/// fatigue sum is the band's own (kept alongside, as the S–N curve is not linear).
Damage banded_damage(const ServoParams& params, const Damage& damage, Band band);

/// Archard gear tooth wear rate [1/s] at joint torque [N·m] and joint speed [rad/s].
double gear_wear_rate_per_s(const ServoParams& params, double joint_torque_nm,
                            double joint_speed_rad_s);

/// Output bearing damage rate [1/s] at joint torque [N·m] and joint speed [rad/s].
double bearing_damage_rate_per_s(const ServoParams& params, double joint_torque_nm,
                                 double joint_speed_rad_s);

/// Brush and commutator wear rate [1/s] at joint speed [rad/s] and motor current [A].
double brush_wear_rate_per_s(const ServoParams& params, double joint_speed_rad_s, double current_a);

/// Insulation ageing rate [1/s] with the winding at `winding_k` [K].
double insulation_ageing_rate_per_s(const ServoParams& params, double winding_k);

/// Derivative of the insulation ageing rate with respect to the winding temperature
/// [1/(s·K)] at `winding_k` [K].
double insulation_ageing_slope_per_s_k(const ServoParams& params, double winding_k);

/// Arrhenius activation energy [eV] that makes the ageing rate double exactly between
/// `insulation_ref_k` and `insulation_ref_k + insulation_halving_k`.
double insulation_activation_energy_ev(const ServoParams& params);

/// Joint backlash [rad] after gear wear life used `gear_wear`: grows linearly from the new
/// to the worn value (flank wear depth is linear in the Archard volume).
double backlash_rad(const ServoParams& params, double gear_wear);

/// Joint Coulomb friction [N·m] after gear wear life used `gear_wear`, linear likewise.
double friction_nm(const ServoParams& params, double gear_wear);

}  // namespace wearlab::wear
