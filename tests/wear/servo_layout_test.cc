// Tests of src/wear/servo_layout.h: the servo names, their count and their order.
#include "wear/servo_layout.h"

#include <gtest/gtest.h>

#include <string>

namespace wearlab::wear {
namespace {

// every name is "leg" + leg + joint, legs LF RF LH RH and joints 1..3 in URBI order
TEST(ServoLayout, NamesFollowUrbiLegThenJointOrder) {
  const char* legs[] = {"LF", "RF", "LH", "RH"};
  for (int leg = 0; leg < 4; ++leg) {
    for (int joint = 1; joint <= 3; ++joint) {
      const std::string name = "leg" + std::string(legs[leg]) + std::to_string(joint);
      EXPECT_EQ(kServoNames[3 * leg + joint - 1], name);
    }
  }
}

// a name and its index translate both ways; anything else has no index
TEST(ServoLayout, ServoIndexInvertsTheNameList) {
  for (int i = 0; i < kServoCount; ++i) EXPECT_EQ(servo_index(kServoNames[i]), i);
  static_assert(servo_index("legRH3") == 11);
  EXPECT_FALSE(servo_index("legLF4"));
  EXPECT_FALSE(servo_index("leglf1"));
  EXPECT_FALSE(servo_index(""));
}

}  // namespace
}  // namespace wearlab::wear
