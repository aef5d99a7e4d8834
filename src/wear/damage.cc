#include "wear/damage.h"

#include <algorithm>
#include <cmath>

#include "wear/motor.h"

namespace wearlab::wear {
namespace {

constexpr double kBoltzmannEvPerK = 8.617333262e-5;  // [eV/K], CODATA 2018

// x^p, exact and cheap for the ball bearing's p = 3
double power(double x, double p) {
  return p == 3.0 ? x * x * x : std::pow(x, p);
}

}  // namespace

double Damage::of(Mechanism mechanism) const {
  switch (mechanism) {
    case Mechanism::kGearWear:
      return gear_wear;
    case Mechanism::kGearFatigue:
      return gear_fatigue;
    case Mechanism::kBearing:
      return bearing;
    case Mechanism::kBrush:
      return brush;
    case Mechanism::kInsulation:
      return insulation;
  }
  return 0.0;
}

double Damage::life_used() const {
  return std::max({gear_wear, gear_fatigue, bearing, brush, insulation});
}

Damage banded_damage(const ServoParams& params, const Damage& damage, Band band) {
  if (band == Band::kNominal) return damage;
  const bool low = band == Band::kLow;
  // a longer life uses a smaller share of it
  auto scaled = [&](double used, double nominal_s, double low_s, double high_s) {
    return used * nominal_s / (low ? high_s : low_s);
  };
  Damage out = damage;
  out.gear_wear = scaled(damage.gear_wear, params.gear_wear_life_s, params.gear_wear_life_low_s,
                         params.gear_wear_life_high_s);
  out.gear_fatigue = low ? damage.gear_fatigue_low : damage.gear_fatigue_high;
  out.bearing = scaled(damage.bearing, params.bearing_life_s, params.bearing_life_low_s,
                       params.bearing_life_high_s);
  out.brush =
      scaled(damage.brush, params.brush_life_s, params.brush_life_low_s, params.brush_life_high_s);
  out.insulation = scaled(damage.insulation, params.insulation_life_s, params.insulation_life_low_s,
                          params.insulation_life_high_s);
  return out;
}

double gear_wear_rate_per_s(const ServoParams& params, double joint_torque_nm,
                            double joint_speed_rad_s) {
  return std::abs(joint_torque_nm * joint_speed_rad_s) /
         (params.rated_torque_nm * params.rated_speed_rad_s * params.gear_wear_life_s);
}

double bearing_damage_rate_per_s(const ServoParams& params, double joint_torque_nm,
                                 double joint_speed_rad_s) {
  const double load = std::abs(joint_torque_nm) / params.rated_torque_nm;
  return std::abs(joint_speed_rad_s) / params.rated_speed_rad_s *
         power(load, params.bearing_load_exponent) / params.bearing_life_s;
}

double brush_wear_rate_per_s(const ServoParams& params, double joint_speed_rad_s,
                             double current_a) {
  const double share = params.brush_electrical_share;
  const double weight = (1.0 - share) + share * std::abs(current_a) / rated_current_a(params);
  return std::abs(joint_speed_rad_s) / params.rated_speed_rad_s * weight / params.brush_life_s;
}

double insulation_activation_energy_ev(const ServoParams& params) {
  const double t0 = params.insulation_ref_k;
  const double t1 = t0 + params.insulation_halving_k;
  return kBoltzmannEvPerK * std::log(2.0) * t0 * t1 / params.insulation_halving_k;
}

double insulation_ageing_rate_per_s(const ServoParams& params, double winding_k) {
  const double ea_over_k = insulation_activation_energy_ev(params) / kBoltzmannEvPerK;  // [K]
  return std::exp(ea_over_k * (1.0 / params.insulation_ref_k - 1.0 / winding_k)) /
         params.insulation_life_s;
}

double insulation_ageing_slope_per_s_k(const ServoParams& params, double winding_k) {
  const double ea_over_k = insulation_activation_energy_ev(params) / kBoltzmannEvPerK;  // [K]
  return insulation_ageing_rate_per_s(params, winding_k) * ea_over_k / (winding_k * winding_k);
}

double backlash_rad(const ServoParams& params, double gear_wear) {
  return params.backlash_new_rad + (params.backlash_worn_rad - params.backlash_new_rad) * gear_wear;
}

double friction_nm(const ServoParams& params, double gear_wear) {
  return params.friction_new_nm + (params.friction_worn_nm - params.friction_new_nm) * gear_wear;
}

}  // namespace wearlab::wear
