#pragma once
/// A servo load profile: joint torque and speed per servo over time, piecewise constant, read
/// from a CSV with the columns `time_s, joint, torque_nm, speed_rad_s` (any order, further
/// columns ignored, `#` comment lines and blank lines skipped). A row sets one servo's inputs
/// from its time until that servo's next row; servos not yet named hold zero. The profile
/// ends at its last distinct time, so the rows at that time only mark the end.
///
/// `joint` is a servo name in URBI order (legLF1 .. legRH3) or its index 0..11.

#include <array>
#include <filesystem>
#include <string_view>
#include <vector>

#include "wear/servo_params.h"

namespace wearlab::wear {

/// Inputs of the twelve servos over a sequence of steps.
struct LoadProfile {
  /// Distinct times, increasing [s]; step k runs from times_s[k] to times_s[k + 1].
  std::vector<double> times_s;
  /// Joint torque of each servo during step k [N·m] (times_s.size() − 1 steps).
  std::vector<PerServo<double>> torque_nm;
  /// Joint speed of each servo during step k [rad/s].
  std::vector<PerServo<double>> speed_rad_s;
  /// True for the servos that appear in the file.
  PerServo<bool> servo_used{};
};

/// Parses a profile from CSV text; `source` names it in error messages.
/// @throws std::invalid_argument naming the source and line for a missing column, a
///   malformed or non-finite number, an unknown joint, a time going backwards, a servo named
///   twice at one time, or fewer than two distinct times.
LoadProfile parse_load_profile(std::string_view csv_text, std::string_view source);

/// Reads a profile from a CSV file.
/// @throws std::invalid_argument as parse_load_profile, or when the file cannot be read.
LoadProfile read_load_profile(const std::filesystem::path& path);

}  // namespace wearlab::wear
