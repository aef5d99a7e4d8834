#pragma once
/// Immutable description of the leg servos: the parameters of one servo type (motor, gear
/// train, thermal network, wear laws) and the table that maps the twelve leg servos of the
/// ERS-7 to their types. Loaded once from `robots/aibo_ers7/servos.toml`, validated on
/// construction; the state (temperatures, damage) lives in `ServoBank`.
///
/// The equations these numbers enter are in docs/servo-model.md. All members are SI
/// (temperatures in K, lives in s); the TOML file uses °C and hours at its edge.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "wear/gear_fatigue.h"
#include "wear/servo_layout.h"

namespace wearlab::wear {

/// The three leg joint types of the ERS-7: J1 rotator, J2 elevator, J3 knee.
enum class JointType : int { kJ1 = 0, kJ2 = 1, kJ3 = 2 };

/// Number of joint types.
inline constexpr int kJointTypeCount = 3;

/// Joint type named "J1", "J2" or "J3", or nullopt for anything else.
std::optional<JointType> parse_joint_type(std::string_view name);

/// "J1", "J2" or "J3".
std::string_view joint_type_name(JointType type);

/// Parameters of one servo type. Plain data; `validate_servo_params` checks every field.
struct ServoParams {
  // electrical (motor, driver, battery)
  double supply_voltage_v = 0.0;      ///< battery voltage at the driver [V]
  double current_limit_a = 0.0;       ///< driver current limit [A]
  double gear_ratio = 0.0;            ///< motor turns per joint turn [-]
  double gear_efficiency = 0.0;       ///< efficiency when the motor drives the load [-]
  double backdrive_efficiency = 0.0;  ///< efficiency when the load drives the motor [-]
  double torque_constant_nm_a = 0.0;  ///< k_M = k_E [N·m/A] = [V·s/rad]
  double resistance_ohm = 0.0;        ///< terminal resistance at `resistance_ref_k` [Ω]
  double resistance_ref_k = 0.0;      ///< temperature of `resistance_ohm` [K]
  double copper_tempco_per_k = 0.0;   ///< α of R(T) = R_ref (1 + α (T − T_ref)) [1/K]
  double no_load_current_a = 0.0;     ///< I_0, friction current while turning [A]

  // thermal (two-node network, datasheet convention C = τ / R_th)
  double rth_winding_housing_k_w = 0.0;  ///< R_th1 [K/W]
  double rth_housing_ambient_k_w = 0.0;  ///< R_th2 [K/W]
  double tau_winding_s = 0.0;            ///< winding time constant τ_w [s]
  double tau_housing_s = 0.0;            ///< motor (housing) time constant τ_m [s]
  double derate_start_k = 0.0;           ///< winding temperature where derating begins [K]
  double winding_max_k = 0.0;            ///< winding temperature where torque reaches zero [K]

  // rated operating point (the conditions the lives below refer to)
  double rated_torque_nm = 0.0;    ///< rated joint torque [N·m]
  double rated_speed_rad_s = 0.0;  ///< rated joint speed [rad/s]

  // gear tooth wear (Archard), and what it does to the joint
  double gear_wear_life_s = 0.0;       ///< median life at rated torque and speed [s]
  double gear_wear_life_low_s = 0.0;   ///< low end of its band [s]
  double gear_wear_life_high_s = 0.0;  ///< high end of its band [s]
  double backlash_new_rad = 0.0;       ///< joint backlash of a new gear train [rad]
  double backlash_worn_rad = 0.0;      ///< joint backlash at gear wear life used = 1 [rad]
  double friction_new_nm = 0.0;        ///< joint Coulomb friction of a new servo [N·m]
  double friction_worn_nm = 0.0;       ///< joint Coulomb friction at gear wear life used = 1 [N·m]

  // gear tooth-root fatigue of the output stage (gear_fatigue.h, rainflow and Miner)
  GearMaterial fatigue_material = GearMaterial::kPom;  ///< S–N curve of the output stage
  double fatigue_design_torque_nm = 0.0;               ///< τ_d, the stage's design torque [N·m]
  double fatigue_design_cycles = 0.0;         ///< N_L, design life of the stage at τ_d [-]
  double fatigue_design_root_k = 0.0;         ///< T_d, design root temperature [K]
  double fatigue_safety_factor = 0.0;         ///< S_F of the design at τ_d [-]
  double fatigue_safety_factor_low = 0.0;     ///< low end of its band [-]
  double fatigue_safety_factor_high = 0.0;    ///< high end of its band [-]
  double fatigue_strength_factor = 0.0;       ///< f_R, median over standard strength [-]
  double fatigue_strength_factor_low = 0.0;   ///< low end of its band [-]
  double fatigue_strength_factor_high = 0.0;  ///< high end of its band [-]
  double fatigue_mean_sensitivity = 0.0;      ///< M of the Haigh line [-]

  // output bearing (Miner summation of the L10 law, scaled to the median life)
  double bearing_life_s = 0.0;         ///< median life at rated torque and speed [s]
  double bearing_life_low_s = 0.0;     ///< low end of its band [s]
  double bearing_life_high_s = 0.0;    ///< high end of its band [s]
  double bearing_load_exponent = 0.0;  ///< p: 3 for ball, 10/3 for roller bearings [-]

  // brushes and commutator
  double brush_life_s = 0.0;            ///< median life at rated speed and rated current [s]
  double brush_life_low_s = 0.0;        ///< low end of its band [s]
  double brush_life_high_s = 0.0;       ///< high end of its band [s]
  double brush_electrical_share = 0.0;  ///< share of brush wear that scales with current [-]

  // winding insulation (Arrhenius)
  double insulation_life_s = 0.0;       ///< median life at `insulation_ref_k` [s]
  double insulation_life_low_s = 0.0;   ///< low end of its band [s]
  double insulation_life_high_s = 0.0;  ///< high end of its band [s]
  double insulation_ref_k = 0.0;        ///< reference temperature of that life [K]
  double insulation_halving_k = 0.0;    ///< rise above the reference that halves the life [K]
};

/// Which end of the parameter band a life figure is computed with.
enum class Band : int {
  kLow = 0,      ///< the parameters that give the least damage (long lives, strong teeth)
  kNominal = 1,  ///< the nominal parameters
  kHigh = 2,     ///< the parameters that give the most damage
};

/// Number of bands.
inline constexpr int kBandCount = 3;

/// The output stage's S–N curve with the fatigue parameters of band `band`.
ToothFatigueCurve tooth_fatigue_curve(const ServoParams& params, Band band);

/// Throws std::invalid_argument if any field of `params` is out of its range. The message
/// names `where` (e.g. "servos.toml: types.J1"), the TOML key, the bad value and the
/// expected range, in the TOML file's units.
void validate_servo_params(const ServoParams& params, std::string_view where);

/// The twelve leg servos: parameters per joint type and each servo's type. Immutable.
class ServoTable {
 public:
  /// Builds and validates a table. `ambient_k` is the default ambient temperature [K];
  /// `source` names where the numbers came from (used in error messages).
  /// @throws std::invalid_argument for any parameter out of range.
  ServoTable(std::array<ServoParams, kJointTypeCount> types, PerServo<JointType> servo_types,
             double ambient_k, std::string source = "servo table");

  /// Parameters of servo `servo` (0..11, URBI order).
  const ServoParams& params(int servo) const;
  /// Parameters of one joint type.
  const ServoParams& type_params(JointType type) const;
  /// Joint type of servo `servo`.
  JointType joint_type(int servo) const;
  /// Default ambient temperature [K].
  double ambient_k() const { return ambient_k_; }
  /// Where the table came from.
  const std::string& source() const { return source_; }

 private:
  std::array<ServoParams, kJointTypeCount> types_;
  PerServo<JointType> servo_types_;
  double ambient_k_;  // [K]
  std::string source_;
};

/// Parses a servo table from TOML text (layout in robots/aibo_ers7/servos.toml). `source`
/// names the text in error messages.
/// @throws std::invalid_argument naming the source, the key and the expected range for a
///   syntax error, a missing, unknown, mistyped or out-of-range value.
ServoTable parse_servo_table(std::string_view toml_text, std::string_view source);

/// Loads a servo table from a TOML file.
/// @throws std::invalid_argument naming the file (and key) when it cannot be read or parsed.
ServoTable load_servo_table(const std::filesystem::path& path);

}  // namespace wearlab::wear
