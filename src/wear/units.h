#pragma once
/// Temperature at the edges: wearlab computes in kelvin and prints and reads °C (servos.toml,
/// CSV and JSON columns ending in `_c`). This is the one definition of the offset.

namespace wearlab::wear {

/// 0 °C in kelvin [K].
inline constexpr double kZeroCelsiusK = 273.15;

/// `celsius` [°C] in kelvin [K].
constexpr double celsius_to_kelvin(double celsius) {
  return celsius + kZeroCelsiusK;
}

/// `kelvin` [K] in °C.
constexpr double kelvin_to_celsius(double kelvin) {
  return kelvin - kZeroCelsiusK;
}

}  // namespace wearlab::wear
