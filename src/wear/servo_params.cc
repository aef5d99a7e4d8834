#include "wear/servo_params.h"
#include "wear/units.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <toml++/toml.h>

namespace wearlab::wear {
namespace {

constexpr double kSecondsPerHour = 3600.0;

// how a TOML value converts to the SI member
enum class Unit { kPlain, kCelsius, kHours };

double to_si(Unit unit, double value) {
  switch (unit) {
    case Unit::kCelsius:
      return value + kZeroCelsiusK;
    case Unit::kHours:
      return value * kSecondsPerHour;
    case Unit::kPlain:
      break;
  }
  return value;
}

double from_si(Unit unit, double value) {
  switch (unit) {
    case Unit::kCelsius:
      return value - kZeroCelsiusK;
    case Unit::kHours:
      return value / kSecondsPerHour;
    case Unit::kPlain:
      break;
  }
  return value;
}

// one parameter: its TOML key, its member, and its admissible range in TOML units
struct Field {
  std::string_view key;
  double ServoParams::*member;
  Unit unit;
  double lo;
  double hi;
  bool lo_open;  // true: value must be > lo; false: >= lo
};

constexpr Field kFields[] = {
    {"supply_voltage_v", &ServoParams::supply_voltage_v, Unit::kPlain, 0.0, 100.0, true},
    {"current_limit_a", &ServoParams::current_limit_a, Unit::kPlain, 0.0, 1000.0, true},
    {"gear_ratio", &ServoParams::gear_ratio, Unit::kPlain, 1.0, 1e5, false},
    {"gear_efficiency", &ServoParams::gear_efficiency, Unit::kPlain, 0.0, 1.0, true},
    {"backdrive_efficiency", &ServoParams::backdrive_efficiency, Unit::kPlain, 0.0, 1.0, true},
    {"torque_constant_nm_a", &ServoParams::torque_constant_nm_a, Unit::kPlain, 0.0, 10.0, true},
    {"resistance_ohm", &ServoParams::resistance_ohm, Unit::kPlain, 0.0, 1e4, true},
    {"resistance_ref_c", &ServoParams::resistance_ref_k, Unit::kCelsius, -50.0, 150.0, false},
    {"copper_tempco_per_k", &ServoParams::copper_tempco_per_k, Unit::kPlain, 0.0, 0.01, false},
    {"no_load_current_a", &ServoParams::no_load_current_a, Unit::kPlain, 0.0, 100.0, false},
    {"rth_winding_housing_k_w", &ServoParams::rth_winding_housing_k_w, Unit::kPlain, 0.0, 1e3,
     true},
    {"rth_housing_ambient_k_w", &ServoParams::rth_housing_ambient_k_w, Unit::kPlain, 0.0, 1e3,
     true},
    {"tau_winding_s", &ServoParams::tau_winding_s, Unit::kPlain, 0.0, 1e5, true},
    {"tau_housing_s", &ServoParams::tau_housing_s, Unit::kPlain, 0.0, 1e6, true},
    {"derate_start_c", &ServoParams::derate_start_k, Unit::kCelsius, 0.0, 400.0, true},
    {"winding_max_c", &ServoParams::winding_max_k, Unit::kCelsius, 0.0, 400.0, true},
    {"rated_torque_nm", &ServoParams::rated_torque_nm, Unit::kPlain, 0.0, 1e4, true},
    {"rated_speed_rad_s", &ServoParams::rated_speed_rad_s, Unit::kPlain, 0.0, 1e4, true},
    {"gear_wear_life_h", &ServoParams::gear_wear_life_s, Unit::kHours, 0.0, 1e7, true},
    {"gear_wear_life_low_h", &ServoParams::gear_wear_life_low_s, Unit::kHours, 0.0, 1e7, true},
    {"gear_wear_life_high_h", &ServoParams::gear_wear_life_high_s, Unit::kHours, 0.0, 1e7, true},
    {"backlash_new_rad", &ServoParams::backlash_new_rad, Unit::kPlain, 0.0, 1.0, false},
    {"backlash_worn_rad", &ServoParams::backlash_worn_rad, Unit::kPlain, 0.0, 1.0, false},
    {"friction_new_nm", &ServoParams::friction_new_nm, Unit::kPlain, 0.0, 1e3, false},
    {"friction_worn_nm", &ServoParams::friction_worn_nm, Unit::kPlain, 0.0, 1e3, false},
    {"fatigue_design_torque_nm", &ServoParams::fatigue_design_torque_nm, Unit::kPlain, 0.0, 1e4,
     true},
    {"fatigue_design_cycles", &ServoParams::fatigue_design_cycles, Unit::kPlain, 1e3, 1e12, false},
    {"fatigue_design_root_c", &ServoParams::fatigue_design_root_k, Unit::kCelsius, 0.0, 120.0,
     false},
    {"fatigue_safety_factor", &ServoParams::fatigue_safety_factor, Unit::kPlain, 0.5, 10.0, false},
    {"fatigue_safety_factor_low", &ServoParams::fatigue_safety_factor_low, Unit::kPlain, 0.5, 10.0,
     false},
    {"fatigue_safety_factor_high", &ServoParams::fatigue_safety_factor_high, Unit::kPlain, 0.5,
     10.0, false},
    {"fatigue_strength_factor", &ServoParams::fatigue_strength_factor, Unit::kPlain, 0.5, 5.0,
     false},
    {"fatigue_strength_factor_low", &ServoParams::fatigue_strength_factor_low, Unit::kPlain, 0.5,
     5.0, false},
    {"fatigue_strength_factor_high", &ServoParams::fatigue_strength_factor_high, Unit::kPlain, 0.5,
     5.0, false},
    {"fatigue_mean_sensitivity", &ServoParams::fatigue_mean_sensitivity, Unit::kPlain, 0.0, 1.0,
     false},
    {"bearing_life_h", &ServoParams::bearing_life_s, Unit::kHours, 0.0, 1e7, true},
    {"bearing_life_low_h", &ServoParams::bearing_life_low_s, Unit::kHours, 0.0, 1e7, true},
    {"bearing_life_high_h", &ServoParams::bearing_life_high_s, Unit::kHours, 0.0, 1e7, true},
    {"bearing_load_exponent", &ServoParams::bearing_load_exponent, Unit::kPlain, 1.0, 10.0, false},
    {"brush_life_h", &ServoParams::brush_life_s, Unit::kHours, 0.0, 1e7, true},
    {"brush_life_low_h", &ServoParams::brush_life_low_s, Unit::kHours, 0.0, 1e7, true},
    {"brush_life_high_h", &ServoParams::brush_life_high_s, Unit::kHours, 0.0, 1e7, true},
    {"brush_electrical_share", &ServoParams::brush_electrical_share, Unit::kPlain, 0.0, 1.0, false},
    {"insulation_life_h", &ServoParams::insulation_life_s, Unit::kHours, 0.0, 1e8, true},
    {"insulation_life_low_h", &ServoParams::insulation_life_low_s, Unit::kHours, 0.0, 1e8, true},
    {"insulation_life_high_h", &ServoParams::insulation_life_high_s, Unit::kHours, 0.0, 1e8, true},
    {"insulation_ref_c", &ServoParams::insulation_ref_k, Unit::kCelsius, 0.0, 400.0, true},
    {"insulation_halving_k", &ServoParams::insulation_halving_k, Unit::kPlain, 1.0, 100.0, false},
};

std::string format_number(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

std::string range_text(const Field& field) {
  return std::string(field.lo_open ? "(" : "[") + format_number(field.lo) + ", " +
         format_number(field.hi) + "]";
}

[[noreturn]] void fail(std::string_view where, std::string_view key, double value,
                       std::string_view expected) {
  throw std::invalid_argument(std::string(where) + "." + std::string(key) + " = " +
                              format_number(value) + ": expected " + std::string(expected));
}

// throws unless `value` (in TOML units) lies in the field's range
void check_field(const Field& field, double value, std::string_view where) {
  const bool above = field.lo_open ? value > field.lo : value >= field.lo;
  if (!std::isfinite(value) || !above || value > field.hi) {
    fail(where, field.key, value, "a number in " + range_text(field));
  }
}

const Field& field_named(std::string_view key) {
  for (const Field& field : kFields) {
    if (field.key == key) return field;
  }
  throw std::logic_error("no servo parameter named " + std::string(key));
}

double toml_value(const ServoParams& params, std::string_view key) {
  const Field& field = field_named(key);
  return from_si(field.unit, params.*field.member);
}

// the TOML node's line, for error messages
std::string line_of(const toml::node& node) {
  const auto line = node.source().begin.line;
  std::string text;
  if (line > 0) text.append(":").append(std::to_string(line));
  return text;
}

constexpr std::string_view kMaterialKey = "fatigue_material";

}  // namespace

ToothFatigueCurve tooth_fatigue_curve(const ServoParams& params, Band band) {
  ToothFatigueCurve curve;
  curve.material = params.fatigue_material;
  curve.design_torque_nm = params.fatigue_design_torque_nm;
  curve.design_cycles = params.fatigue_design_cycles;
  curve.design_root_c = params.fatigue_design_root_k - kZeroCelsiusK;
  curve.mean_sensitivity = params.fatigue_mean_sensitivity;
  // the least damage comes with the strongest teeth
  switch (band) {
    case Band::kLow:
      curve.safety_factor = params.fatigue_safety_factor_high;
      curve.strength_factor = params.fatigue_strength_factor_high;
      break;
    case Band::kNominal:
      curve.safety_factor = params.fatigue_safety_factor;
      curve.strength_factor = params.fatigue_strength_factor;
      break;
    case Band::kHigh:
      curve.safety_factor = params.fatigue_safety_factor_low;
      curve.strength_factor = params.fatigue_strength_factor_low;
      break;
  }
  return curve;
}

std::optional<JointType> parse_joint_type(std::string_view name) {
  if (name == "J1") return JointType::kJ1;
  if (name == "J2") return JointType::kJ2;
  if (name == "J3") return JointType::kJ3;
  return std::nullopt;
}

std::string_view joint_type_name(JointType type) {
  switch (type) {
    case JointType::kJ1:
      return "J1";
    case JointType::kJ2:
      return "J2";
    case JointType::kJ3:
      return "J3";
  }
  return "J?";
}

void validate_servo_params(const ServoParams& params, std::string_view where) {
  // each field on its own
  for (const Field& field : kFields) {
    check_field(field, from_si(field.unit, params.*field.member), where);
  }
  // fields that bound one another
  if (params.backdrive_efficiency > params.gear_efficiency) {
    fail(where, "backdrive_efficiency", params.backdrive_efficiency,
         "at most gear_efficiency = " + format_number(params.gear_efficiency));
  }
  if (params.derate_start_k >= params.winding_max_k) {
    fail(where, "derate_start_c", toml_value(params, "derate_start_c"),
         "below winding_max_c = " + format_number(toml_value(params, "winding_max_c")));
  }
  if (params.backlash_worn_rad < params.backlash_new_rad) {
    fail(where, "backlash_worn_rad", params.backlash_worn_rad,
         "at least backlash_new_rad = " + format_number(params.backlash_new_rad));
  }
  if (params.friction_worn_nm < params.friction_new_nm) {
    fail(where, "friction_worn_nm", params.friction_worn_nm,
         "at least friction_new_nm = " + format_number(params.friction_new_nm));
  }
  // each band's ends bracket its nominal value
  for (const char* name : {"gear_wear_life", "fatigue_safety_factor", "fatigue_strength_factor",
                           "bearing_life", "brush_life", "insulation_life"}) {
    const std::string base(name);
    const bool hours = base.find("life") != std::string::npos;
    const std::string key = hours ? base + "_h" : base;
    const std::string low = hours ? base + "_low_h" : base + "_low";
    const std::string high = hours ? base + "_high_h" : base + "_high";
    const double nominal = toml_value(params, key);
    if (toml_value(params, low) > nominal) {
      fail(where, low, toml_value(params, low), "at most " + key + " = " + format_number(nominal));
    }
    if (toml_value(params, high) < nominal) {
      fail(where, high, toml_value(params, high),
           "at least " + key + " = " + format_number(nominal));
    }
  }
  // the winding resistance must stay positive down to the coldest admissible ambient (-50 °C)
  const double resistance_at_minus_50c =
      1.0 + params.copper_tempco_per_k * (kZeroCelsiusK - 50.0 - params.resistance_ref_k);
  if (resistance_at_minus_50c <= 0.0) {
    fail(where, "copper_tempco_per_k", params.copper_tempco_per_k,
         "a coefficient that keeps the resistance positive at -50 °C");
  }
}

ServoTable::ServoTable(std::array<ServoParams, kJointTypeCount> types,
                       PerServo<JointType> servo_types, double ambient_k, std::string source)
    : types_(types), servo_types_(servo_types), ambient_k_(ambient_k), source_(std::move(source)) {
  for (int t = 0; t < kJointTypeCount; ++t) {
    validate_servo_params(
        types_[t], source_ + ": types." + std::string(joint_type_name(static_cast<JointType>(t))));
  }
  for (int i = 0; i < kServoCount; ++i) {
    const int t = static_cast<int>(servo_types_[i]);
    if (t < 0 || t >= kJointTypeCount) {
      throw std::invalid_argument(source_ + ": servos." + std::string(kServoNames[i]) +
                                  ": expected a joint type J1, J2 or J3");
    }
  }
  const double ambient_c = ambient_k_ - kZeroCelsiusK;
  if (!std::isfinite(ambient_c) || ambient_c < -40.0 || ambient_c > 80.0) {
    throw std::invalid_argument(source_ + ": bank.ambient_c = " + format_number(ambient_c) +
                                ": expected a number in [-40, 80]");
  }
}

const ServoParams& ServoTable::params(int servo) const {
  return types_.at(static_cast<std::size_t>(servo_types_.at(static_cast<std::size_t>(servo))));
}

const ServoParams& ServoTable::type_params(JointType type) const {
  return types_.at(static_cast<std::size_t>(type));
}

JointType ServoTable::joint_type(int servo) const {
  return servo_types_.at(static_cast<std::size_t>(servo));
}

namespace {

// the TOML document, or a syntax error naming the source and line
toml::table parse_toml(std::string_view toml_text, std::string_view source) {
  try {
    return toml::parse(toml_text, source);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(std::string(source) + ":" + std::to_string(e.source().begin.line) +
                                ": TOML syntax error: " + std::string(e.description()));
  }
}

// only the sections the layout defines
void check_sections(const toml::table& root, const std::string& src) {
  for (const auto& [key, node] : root) {
    const std::string_view k = key.str();
    if (k != "bank" && k != "common" && k != "types" && k != "servos") {
      throw std::invalid_argument(src + line_of(node) + ": unknown section '" + std::string(k) +
                                  "': expected bank, common, types or servos");
    }
  }
}

const toml::table& required_table(const toml::table& root, std::string_view name,
                                  const std::string& src) {
  const toml::table* table = root[name].as_table();
  if (table == nullptr) {
    throw std::invalid_argument(src + ": missing table [" + std::string(name) + "]");
  }
  return *table;
}

// a number read from `node`, naming `path` when it is not one
double number_at(const toml::node& node, const std::string& path, const std::string& src) {
  if (!node.is_number()) {
    throw std::invalid_argument(src + line_of(node) + ": " + path + ": expected a number");
  }
  // toml++ gives no double for an integer beyond 2^53, so an integer converts here
  return node.is_integer() ? static_cast<double>(*node.value<std::int64_t>())
                           : *node.value<double>();
}

// only the keys a parameter section may hold
void check_parameter_keys(const toml::table& table, const std::string& prefix,
                          const std::string& src) {
  std::set<std::string_view> known;
  for (const Field& field : kFields) known.insert(field.key);
  known.insert(kMaterialKey);
  for (const auto& [key, node] : table) {
    if (known.count(key.str()) == 0) {
      throw std::invalid_argument(src + line_of(node) + ": unknown key '" + prefix + "." +
                                  std::string(key.str()) + "'");
    }
  }
}

// bank-wide values: the ambient temperature [K]
double read_ambient_k(const toml::table& bank, const std::string& src) {
  for (const auto& [key, node] : bank) {
    if (key.str() != "ambient_c") {
      throw std::invalid_argument(src + line_of(node) + ": unknown key 'bank." +
                                  std::string(key.str()) + "': expected ambient_c");
    }
  }
  const toml::node* ambient_node = bank.get("ambient_c");
  if (ambient_node == nullptr) {
    throw std::invalid_argument(src +
                                ": missing key 'bank.ambient_c' (ambient temperature [°C], "
                                "expected a number in [-40, 80])");
  }
  return number_at(*ambient_node, "bank.ambient_c", src) + kZeroCelsiusK;
}

// the output stage's material of joint type `name`, a name from [types.name] or [common]
GearMaterial read_material(const std::string& name, const toml::table& own,
                           const toml::table& common, const std::string& src) {
  const std::string material_key(kMaterialKey);
  const toml::node* material = own.get(material_key);
  std::string material_path = "types." + name + "." + material_key;
  if (material == nullptr) {
    material = common.get(material_key);
    material_path = "common." + material_key;
  }
  if (material == nullptr) {
    throw std::invalid_argument(src + ": missing key 'types." + name + "." + material_key +
                                "' (nor common." + material_key +
                                "): expected \"pom\", \"pa66\", \"steel_case_carburized\" "
                                "or \"steel_through_hardened\"");
  }
  const auto material_name = material->value<std::string>();
  return parse_gear_material(material_name.value_or(""),
                             src + line_of(*material) + ": " + material_path);
}

// the parameters of joint type `name`: each key from [types.name], else from [common]
ServoParams read_joint_type(const std::string& name, const toml::table& types,
                            const toml::table& common, const std::string& src) {
  const toml::table* own = types[name].as_table();
  if (own == nullptr) {
    throw std::invalid_argument(src + ": missing table [types." + name + "]");
  }
  check_parameter_keys(*own, "types." + name, src);
  ServoParams params{};
  for (const Field& field : kFields) {
    const std::string key(field.key);
    const toml::node* node = own->get(key);
    std::string path = "types." + name + "." + key;
    if (node == nullptr) {
      node = common.get(key);
      path = "common." + key;
    }
    if (node == nullptr) {
      throw std::invalid_argument(src + ": missing key 'types." + name + "." + key +
                                  "' (nor common." + key + "): expected a number in " +
                                  range_text(field));
    }
    const double value = number_at(*node, path, src);
    check_field(field, value, src + line_of(*node) + ": " + path.substr(0, path.rfind('.')));
    params.*field.member = to_si(field.unit, value);
  }
  params.fatigue_material = read_material(name, *own, common, src);
  return params;
}

// the three joint types J1, J2, J3 (no other)
std::array<ServoParams, kJointTypeCount> read_joint_types(const toml::table& types,
                                                          const toml::table& common,
                                                          const std::string& src) {
  for (const auto& [key, node] : types) {
    if (!parse_joint_type(key.str())) {
      throw std::invalid_argument(src + line_of(node) + ": unknown joint type 'types." +
                                  std::string(key.str()) + "': expected J1, J2 or J3");
    }
  }
  std::array<ServoParams, kJointTypeCount> params{};
  for (int t = 0; t < kJointTypeCount; ++t) {
    params[t] = read_joint_type(std::string(joint_type_name(static_cast<JointType>(t))), types,
                                common, src);
  }
  return params;
}

// each servo's joint type, every servo named once
PerServo<JointType> read_servo_types(const toml::table& servos, const std::string& src) {
  for (const auto& [key, node] : servos) {
    if (!servo_index(key.str())) {
      throw std::invalid_argument(src + line_of(node) + ": unknown servo 'servos." +
                                  std::string(key.str()) + "': expected one of legLF1..legRH3");
    }
  }
  PerServo<JointType> servo_types{};
  for (int i = 0; i < kServoCount; ++i) {
    const std::string name(kServoNames[i]);
    const toml::node* node = servos.get(name);
    if (node == nullptr) {
      throw std::invalid_argument(src + ": missing key 'servos." + name +
                                  "': expected \"J1\", \"J2\" or \"J3\"");
    }
    const auto type = node->value<std::string>();
    const auto parsed = type ? parse_joint_type(*type) : std::nullopt;
    if (!parsed) {
      throw std::invalid_argument(src + line_of(*node) + ": servos." + name +
                                  ": expected \"J1\", \"J2\" or \"J3\"");
    }
    servo_types[i] = *parsed;
  }
  return servo_types;
}

}  // namespace

ServoTable parse_servo_table(std::string_view toml_text, std::string_view source) {
  const std::string src(source);
  const toml::table root = parse_toml(toml_text, source);
  check_sections(root, src);
  const toml::table& bank = required_table(root, "bank", src);
  const toml::table& types = required_table(root, "types", src);
  const toml::table& servos = required_table(root, "servos", src);
  const toml::table empty;
  const toml::table* common = root["common"].as_table();
  if (common == nullptr) common = &empty;
  check_parameter_keys(*common, "common", src);
  const double ambient_k = read_ambient_k(bank, src);
  const std::array<ServoParams, kJointTypeCount> params = read_joint_types(types, *common, src);
  const PerServo<JointType> servo_types = read_servo_types(servos, src);
  return ServoTable(params, servo_types, ambient_k, src);
}

ServoTable load_servo_table(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::invalid_argument(path.string() +
                                ": cannot open servo table (expected a TOML "
                                "file like robots/aibo_ers7/servos.toml)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_servo_table(text.str(), path.string());
}

}  // namespace wearlab::wear
