#pragma once
/// The twelve leg servos of the ERS-7: how many there are, their names and their order. Every
/// per-servo array in wearlab is indexed in this order (URBI order, the order of
/// ../shared/references/aibo-ers7.md §1.1: legs LF, RF, LH, RH, joints J1..J3 within a leg).
///
/// @code
///   wear::PerServo<double> torque_nm{};          // one value per servo, URBI order
///   for (int i = 0; i < wear::kServoCount; ++i) std::cout << wear::kServoNames[i] << '\n';
///   const std::optional<int> knee = wear::servo_index("legLF3");   // 2
/// @endcode

#include <array>
#include <optional>
#include <string_view>

namespace wearlab::wear {

/// Number of leg servos (and of leg joints): four legs of three joints.
inline constexpr int kServoCount = 12;

/// One value per leg servo, in URBI order.
template <class T>
using PerServo = std::array<T, kServoCount>;

/// Leg servo (and URDF joint, and URBI device) names in URBI order; the index of a name is the
/// servo's index in every per-servo array.
// clang-format off
inline constexpr PerServo<std::string_view> kServoNames = {
    "legLF1", "legLF2", "legLF3",
    "legRF1", "legRF2", "legRF3",
    "legLH1", "legLH2", "legLH3",
    "legRH1", "legRH2", "legRH3"};
// clang-format on

/// Index of a servo name in `kServoNames`, or nullopt when the name is not one of them.
constexpr std::optional<int> servo_index(std::string_view name) {
  for (int i = 0; i < kServoCount; ++i) {
    if (kServoNames[i] == name) return i;
  }
  return std::nullopt;
}

}  // namespace wearlab::wear
