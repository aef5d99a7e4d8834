#pragma once
/// Gear tooth-root fatigue of a servo's output stage: S–N curves in the gear-standard forms,
/// a mean-stress (reversal) correction, and the Miner damage of one rainflow cycle of the
/// joint torque (docs/servo-model.md §3; ../shared/references/gear-fatigue-and-rainflow.md,
/// cited below as [GF]).
///
/// Root stress is linear in the tangential force, hence in the joint torque [GF §2.3], so a
/// curve is written in relative strength s(T, N) and the joint torque is mapped onto it by
/// the design rule of the output stage: the design torque τ_d gives the permissible stress at
/// the design life N_L and design root temperature T_d with safety factor S_F. The median
/// pulsating torque that breaks a tooth after N cycles at root temperature T is then
///
///   τ_f(N, T) = τ_d S_F f_R s(T, N) / s(T_d, N_L)
///
/// with f_R the ratio of the median strength to the standard's strength (the standards give
/// 1 % failure probability, [GF §4]).
///
/// Cycles are reduced to an equivalent pulsating (0 → τ_p → 0) load through a linear Haigh
/// line with mean-stress sensitivity M [GF §3]: τ_p = 2 (τ_a + M |τ_m|) / (1 + M), so a
/// fully reversed cycle of amplitude τ_a costs as a pulsating one of τ_a / Y_M(−1), with
/// Y_M(−1) = (1 + M)/2 (0.7 for M = 0.4, the ISO Y_d and AGMA factor for reversed loading).

#include <string_view>

#include "wear/rainflow.h"

namespace wearlab::wear {

/// Tooth material of the output stage, choosing the S–N curve.
enum class GearMaterial : int {
  kPom = 0,                   ///< POM, VDI 2736-2 root strength [GF §2.4]
  kPa66 = 1,                  ///< PA66, VDI 2736-2 root strength [GF §2.4]
  kSteelCaseCarburized = 2,   ///< ISO 6336-3 Eh: Y_NT 2.5 up to 1e3, knee 3e6, k = 8.738
  kSteelThroughHardened = 3,  ///< ISO 6336-3 St/V: Y_NT 2.5 up to 1e4, knee 3e6, k = 6.225
};

/// Material named "pom", "pa66", "steel_case_carburized" or "steel_through_hardened".
/// @throws std::invalid_argument naming `where` and the expected names otherwise.
GearMaterial parse_gear_material(std::string_view name, std::string_view where);

/// The material's name as `parse_gear_material` reads it.
std::string_view gear_material_name(GearMaterial material);

/// Relative root strength s(T, N) of the material after `cycles` load cycles with the root
/// at `root_c` [°C]: N/mm² for the plastics, the life factor Y_NT for steel.
double root_strength(GearMaterial material, double root_c, double cycles);

/// Cycles to failure at relative strength demand `strength` with the root at `root_c` [°C];
/// +infinity at or below the endurance strength (the curve's asymptote or knee).
double cycles_to_failure(GearMaterial material, double root_c, double strength);

/// One S–N curve of the output stage in joint torque (see the header comment).
struct ToothFatigueCurve {
  GearMaterial material = GearMaterial::kPom;
  double design_torque_nm = 1.0;  ///< τ_d, the design torque [N·m]
  double design_cycles = 1e8;     ///< N_L [-]
  double design_root_c = 23.0;    ///< T_d [°C]
  double safety_factor = 2.0;     ///< S_F [-]
  double strength_factor = 1.0;   ///< f_R, median over standard strength [-]
  double mean_sensitivity = 0.4;  ///< M of the Haigh line [-]

  /// Median pulsating torque [N·m] that breaks a tooth after `cycles` at `root_c` [°C].
  double failure_torque_nm(double cycles, double root_c) const;
  /// Median cycles to failure under pulsating torque `pulsating_nm` [N·m] at `root_c` [°C].
  double cycles_at(double pulsating_nm, double root_c) const;
  /// Miner damage [-] of one rainflow cycle of the joint torque [N·m] at `root_c` [°C].
  double damage(const RainflowCycle& cycle, double root_c) const;
  /// Relative strength demanded per N·m of pulsating torque [1/(N·m)].
  double strength_per_nm() const;
};

/// Miner damage [-] of one rainflow cycle on `curve`, with `strength_per_nm` =
/// `curve.strength_per_nm()` computed once (the per-sample path of the servo bank).
double cycle_damage(const ToothFatigueCurve& curve, double strength_per_nm,
                    const RainflowCycle& cycle, double root_c);

/// Equivalent pulsating torque [N·m] of a cycle between `from_nm` and `to_nm` with
/// mean-stress sensitivity `mean_sensitivity` (see the header comment).
double pulsating_torque_nm(double from_nm, double to_nm, double mean_sensitivity);

}  // namespace wearlab::wear
