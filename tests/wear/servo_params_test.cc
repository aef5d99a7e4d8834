#include "wear/servo_params.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "faulhaber_example.h"

namespace wearlab::wear {
namespace {

const std::string kShippedPath = std::string(WEARLAB_DATA_DIR) + "/robots/aibo_ers7/servos.toml";

std::string shipped_text() {
  std::ifstream in(kShippedPath);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// replaces the first line starting with `key =` (after indentation) by `replacement`
std::string with_line(const std::string& text, const std::string& key,
                      const std::string& replacement) {
  const auto pos = text.find("\n" + key + " =");
  EXPECT_NE(pos, std::string::npos) << key;
  const auto end = text.find('\n', pos + 1);
  return text.substr(0, pos + 1) + replacement + text.substr(end);
}

// the message of the std::invalid_argument `parse` throws, or "" if it does not throw
template <typename F>
std::string error_of(F parse) {
  try {
    parse();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// the shipped file loads, and servo k's type is J(k mod 3 + 1), as the URBI order implies
TEST(ServoParams, ShippedTableMapsServosToJointTypes) {
  const ServoTable table = load_servo_table(kShippedPath);
  for (int i = 0; i < kServoCount; ++i) {
    EXPECT_EQ(table.joint_type(i), static_cast<JointType>(i % 3)) << kServoNames[i];
  }
  EXPECT_NEAR(table.ambient_k(), 298.15, 1e-12);
  EXPECT_DOUBLE_EQ(table.params(0).gear_ratio, 150.27);  // NAO's ratio A (servos.toml)
  EXPECT_DOUBLE_EQ(table.params(4).gear_ratio, 150.27);
  EXPECT_DOUBLE_EQ(table.params(0).gear_wear_life_s, 1000.0 * 3600.0);
  EXPECT_DOUBLE_EQ(table.params(0).winding_max_k, 125.0 + 273.15);
}

// a key missing from both [types.J1] and [common] is named with its expected range
TEST(ServoParams, MissingKeyIsNamed) {
  const std::string text = with_line(shipped_text(), "gear_ratio", "# removed");
  const std::string message = error_of([&] { parse_servo_table(text, "servos.toml"); });
  EXPECT_NE(message.find("servos.toml"), std::string::npos) << message;
  EXPECT_NE(message.find("types.J1.gear_ratio"), std::string::npos) << message;
  EXPECT_NE(message.find("[1, 100000]"), std::string::npos) << message;
}

// an out-of-range value names its key (where it was given), its line, value and range
TEST(ServoParams, OutOfRangeValueNamesKeyLineAndRange) {
  const std::string text = with_line(shipped_text(), "gear_efficiency", "gear_efficiency = 1.5");
  const std::string message = error_of([&] { parse_servo_table(text, "servos.toml"); });
  EXPECT_NE(message.find("common.gear_efficiency = 1.5"), std::string::npos) << message;
  EXPECT_NE(message.find("(0, 1]"), std::string::npos) << message;
  EXPECT_NE(message.find("servos.toml:"), std::string::npos) << message;
}

// an integer beyond 2^53 (toml++ has no exact double for it) is range-checked like any number
// (the reader crashed on it as the genes reader did in fuzz_gait_genes' finding)
TEST(ServoParams, IntegerBeyondDoublePrecisionIsRangeChecked) {
  const std::string text =
      with_line(shipped_text(), "gear_efficiency", "gear_efficiency = 96367088888888448");
  const std::string message = error_of([&] { parse_servo_table(text, "servos.toml"); });
  EXPECT_NE(message.find("common.gear_efficiency"), std::string::npos) << message;
  EXPECT_NE(message.find("(0, 1]"), std::string::npos) << message;
}

// values that bound one another are checked against each other
TEST(ServoParams, DerateStartMustLieBelowLimit) {
  const std::string text = with_line(shipped_text(), "derate_start_c", "derate_start_c = 130.0");
  const std::string message = error_of([&] { parse_servo_table(text, "servos.toml"); });
  EXPECT_NE(message.find("derate_start_c = 130"), std::string::npos) << message;
  EXPECT_NE(message.find("winding_max_c = 125"), std::string::npos) << message;
}

// a misspelt key is rejected rather than silently ignored
TEST(ServoParams, UnknownKeyIsRejected) {
  const std::string text = with_line(shipped_text(), "gear_efficiency", "gear_eficiency = 0.6");
  const std::string message = error_of([&] { parse_servo_table(text, "servos.toml"); });
  EXPECT_NE(message.find("unknown key 'common.gear_eficiency'"), std::string::npos) << message;
}

// a string where a number belongs is named
TEST(ServoParams, NonNumberIsNamed) {
  const std::string text = with_line(shipped_text(), "tau_winding_s", "tau_winding_s = \"fast\"");
  const std::string message = error_of([&] { parse_servo_table(text, "servos.toml"); });
  EXPECT_NE(message.find("common.tau_winding_s: expected a number"), std::string::npos) << message;
}

// a servo mapped to a type that does not exist is named
TEST(ServoParams, UnknownServoTypeIsNamed) {
  const std::string text = with_line(shipped_text(), "legRH2", "legRH2 = \"J4\"");
  const std::string message = error_of([&] { parse_servo_table(text, "servos.toml"); });
  EXPECT_NE(message.find("servos.legRH2"), std::string::npos) << message;
  EXPECT_NE(message.find("J1"), std::string::npos) << message;
}

// a TOML syntax error carries its line number
TEST(ServoParams, SyntaxErrorNamesLine) {
  const std::string message =
      error_of([] { parse_servo_table("[bank]\nambient_c = = 25\n", "bad.toml"); });
  EXPECT_NE(message.find("bad.toml:2"), std::string::npos) << message;
}

// a missing file is named
TEST(ServoParams, MissingFileIsNamed) {
  const std::string message = error_of([] { load_servo_table("/nonexistent/servos.toml"); });
  EXPECT_NE(message.find("/nonexistent/servos.toml"), std::string::npos) << message;
}

// parameters built in code are validated too, with the same key names
TEST(ServoParams, TableConstructorValidates) {
  ServoParams p = testing::faulhaber_1524sr_example();
  EXPECT_NO_THROW(testing::uniform_table(p, 298.15));
  p.backdrive_efficiency = 0.7;
  const std::string message = error_of([&] { testing::uniform_table(p, 298.15); });
  EXPECT_NE(message.find("backdrive_efficiency = 0.7"), std::string::npos) << message;
  EXPECT_NE(message.find("gear_efficiency = 0.6"), std::string::npos) << message;
}

// names of joint types translate both ways
TEST(ServoParams, JointTypeNamesRoundTrip) {
  EXPECT_EQ(parse_joint_type("J3"), JointType::kJ3);
  EXPECT_EQ(joint_type_name(JointType::kJ2), "J2");
  EXPECT_FALSE(parse_joint_type("j1"));
}

}  // namespace
}  // namespace wearlab::wear
