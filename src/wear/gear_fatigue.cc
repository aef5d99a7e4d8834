#include "wear/gear_fatigue.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace wearlab::wear {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// VDI 2736 caps the root temperature of its curves at 120 °C [GF §2.4]
constexpr double kMaxRootC = 120.0;

// ISO 6336-3 life factor, method B, from the static limit to the knee [GF §2.2]
struct SteelCurve {
  double static_factor;  // Y_NT,stat [-]
  double static_cycles;  // end of the static branch [-]
  double knee_cycles;    // 3e6 [-]
  double exponent;       // k [-]
};

SteelCurve steel_curve(GearMaterial material) {
  if (material == GearMaterial::kSteelCaseCarburized) return {2.5, 1e3, 3e6, 8.738};
  return {2.5, 1e4, 3e6, 6.225};
}

// the constant term and the factor of the power term of the VDI 2736 curves [GF §2.4]
struct PlasticCurve {
  double constant;  // [N/mm²]
  double factor;    // [N/mm²]
  double power;     // exponent of N [-]
};

PlasticCurve plastic_curve(GearMaterial material, double root_c) {
  const double t = std::clamp(root_c, 0.0, kMaxRootC);
  if (material == GearMaterial::kPom) return {26.0 - 0.0025 * t * t, 400.0, -0.2};
  return {30.0 - 0.22 * t, 4600.0 - 900.0 * std::pow(t, 0.3), -1.0 / 3.0};
}

bool is_steel(GearMaterial material) {
  return material == GearMaterial::kSteelCaseCarburized ||
         material == GearMaterial::kSteelThroughHardened;
}

}  // namespace

GearMaterial parse_gear_material(std::string_view name, std::string_view where) {
  if (name == "pom") return GearMaterial::kPom;
  if (name == "pa66") return GearMaterial::kPa66;
  if (name == "steel_case_carburized") return GearMaterial::kSteelCaseCarburized;
  if (name == "steel_through_hardened") return GearMaterial::kSteelThroughHardened;
  throw std::invalid_argument(std::string(where) + " = \"" + std::string(name) +
                              "\": expected \"pom\", \"pa66\", \"steel_case_carburized\" or "
                              "\"steel_through_hardened\"");
}

std::string_view gear_material_name(GearMaterial material) {
  switch (material) {
    case GearMaterial::kPom:
      return "pom";
    case GearMaterial::kPa66:
      return "pa66";
    case GearMaterial::kSteelCaseCarburized:
      return "steel_case_carburized";
    case GearMaterial::kSteelThroughHardened:
      return "steel_through_hardened";
  }
  return "?";
}

double root_strength(GearMaterial material, double root_c, double cycles) {
  if (is_steel(material)) {
    const SteelCurve c = steel_curve(material);
    if (cycles <= c.static_cycles) return c.static_factor;
    if (cycles >= c.knee_cycles) return 1.0;
    return std::pow(c.knee_cycles / cycles, 1.0 / c.exponent);
  }
  const PlasticCurve c = plastic_curve(material, root_c);
  return c.constant + c.factor * std::pow(cycles, c.power);
}

double cycles_to_failure(GearMaterial material, double root_c, double strength) {
  if (is_steel(material)) {
    const SteelCurve c = steel_curve(material);
    if (strength <= 1.0) return kInf;
    // the finite-life line, continued past the static limit so that damage stays continuous
    return c.knee_cycles * std::pow(strength, -c.exponent);
  }
  const PlasticCurve c = plastic_curve(material, root_c);
  const double excess = strength - c.constant;
  if (excess <= 0.0) return kInf;
  return std::pow(excess / c.factor, 1.0 / c.power);
}

double ToothFatigueCurve::failure_torque_nm(double cycles, double root_c) const {
  return design_torque_nm * safety_factor * strength_factor *
         root_strength(material, root_c, cycles) /
         root_strength(material, design_root_c, design_cycles);
}

double ToothFatigueCurve::strength_per_nm() const {
  return root_strength(material, design_root_c, design_cycles) /
         (design_torque_nm * safety_factor * strength_factor);
}

double ToothFatigueCurve::cycles_at(double pulsating_nm, double root_c) const {
  return cycles_to_failure(material, root_c, pulsating_nm * strength_per_nm());
}

double ToothFatigueCurve::damage(const RainflowCycle& cycle, double root_c) const {
  return cycle_damage(*this, strength_per_nm(), cycle, root_c);
}

double cycle_damage(const ToothFatigueCurve& curve, double strength_per_nm,
                    const RainflowCycle& cycle, double root_c) {
  const double pulsating = pulsating_torque_nm(cycle.from, cycle.to, curve.mean_sensitivity);
  const double n = cycles_to_failure(curve.material, root_c, pulsating * strength_per_nm);
  // a cycle beyond the static strength breaks the tooth: at most one life per cycle
  return n == kInf ? 0.0 : cycle.count * std::min(1.0, 1.0 / n);
}

double pulsating_torque_nm(double from_nm, double to_nm, double mean_sensitivity) {
  const double amplitude = 0.5 * std::abs(to_nm - from_nm);
  const double mean = 0.5 * std::abs(to_nm + from_nm);
  return 2.0 * (amplitude + mean_sensitivity * mean) / (1.0 + mean_sensitivity);
}

}  // namespace wearlab::wear
