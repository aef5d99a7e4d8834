#include "aibo/urbi/urbi_protocol.h"

#include <array>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

namespace wearlab::aibo {
namespace {

// A value reply gives its timestamp, tag and payload text.
TEST(UrbiProtocol, ParsesTaggedValueReply) {
  std::string error;
  const auto reply = parse_urbi_reply("[00012345:f17] 30.500000", &error);
  ASSERT_TRUE(reply) << error;
  EXPECT_EQ(reply->timestamp_ms, 12345);
  EXPECT_EQ(reply->tag, "f17");
  EXPECT_EQ(reply->kind, UrbiReplyKind::kValue);
  EXPECT_EQ(reply->text, "30.500000");
}

// System (`***`) and error (`!!!`) messages are told apart and lose their mark.
TEST(UrbiProtocol, ParsesSystemAndErrorMessages) {
  const auto system = parse_urbi_reply("[00000000:notag] *** URBI Kernel version 1.0");
  ASSERT_TRUE(system);
  EXPECT_EQ(system->kind, UrbiReplyKind::kSystem);
  EXPECT_EQ(system->text, "URBI Kernel version 1.0");
  const auto error = parse_urbi_reply("[00000042:f3] !!! unknown device legXX1\r");
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind, UrbiReplyKind::kError);
  EXPECT_EQ(error->tag, "f3");
  EXPECT_EQ(error->text, "unknown device legXX1");
}

// A list payload parses to its numbers, in order.
TEST(UrbiProtocol, ParsesNumberList) {
  const auto reply = parse_urbi_reply("[00000008:f1] [1.500000,-2.250000, 1e-3,0]");
  ASSERT_TRUE(reply);
  const auto values = parse_urbi_number_list(reply->text);
  ASSERT_TRUE(values);
  ASSERT_EQ(values->size(), 4u);
  EXPECT_DOUBLE_EQ((*values)[0], 1.5);
  EXPECT_DOUBLE_EQ((*values)[1], -2.25);
  EXPECT_DOUBLE_EQ((*values)[2], 0.001);
  EXPECT_DOUBLE_EQ((*values)[3], 0.0);
  EXPECT_TRUE(parse_urbi_number_list("[]").value().empty());
}

// Each kind of malformed reply is refused with a message quoting the line and the column.
TEST(UrbiProtocol, RejectsMalformedRepliesNamingLineAndColumn) {
  struct Case {
    const char* line;
    const char* column;
  };
  const std::array<Case, 10> cases = {{
      {"00012345:f1] 1.0", "column 1"},           // no '['
      {"[:f1] 1.0", "column 2"},                  // no timestamp
      {"[0001x345:f1] 1.0", "column 6"},          // text in the timestamp
      {"[00012345:] 1.0", "column 11"},           // no tag
      {"[00012345:f1]1.0", "column 14"},          // no space after ']'
      {"[00012345:f1] ", "column 15"},            // no payload
      {"[00012345:f1] hello", "column 15"},       // payload is not a value
      {"[00012345:f1] [1.0,,2.0]", "column 15"},  // broken list
      {"[00012345:f1] nan", "column 15"},         // not finite
      {"[0001\x01"
       "2345:f1] 1.0",
       "column 6"},  // control byte
  }};
  for (const auto& c : cases) {
    std::string error;
    EXPECT_FALSE(parse_urbi_reply(c.line, &error)) << c.line;
    EXPECT_NE(error.find("URBI reply \""), std::string::npos) << error;
    EXPECT_NE(error.find(c.column), std::string::npos) << c.line << " -> " << error;
  }
}

// The error message quotes the offending line itself (escaped, shortened when long).
TEST(UrbiProtocol, ErrorQuotesTheLine) {
  std::string error;
  EXPECT_FALSE(parse_urbi_reply("garbage\x7f", &error));
  EXPECT_NE(error.find("\"garbage\\x7f\""), std::string::npos) << error;
  const std::string long_line(200, 'x');
  EXPECT_FALSE(parse_urbi_reply(long_line, &error));
  EXPECT_NE(error.find(std::string(80, 'x') + "...\""), std::string::npos) << error;
}

// A number payload must be exactly one finite number.
TEST(UrbiProtocol, NumberPayloadIsStrict) {
  EXPECT_DOUBLE_EQ(parse_urbi_number("-12.750000").value(), -12.75);
  EXPECT_FALSE(parse_urbi_number("12.5 "));
  EXPECT_FALSE(parse_urbi_number("1.2.3"));
  EXPECT_FALSE(parse_urbi_number("inf"));
  EXPECT_FALSE(parse_urbi_number(""));
  EXPECT_FALSE(parse_urbi_number_list("[1.0] x"));
  EXPECT_FALSE(parse_urbi_number_list("[1.0"));
}

// Joint targets go out in degrees, in URBI joint order, as one parallel assignment.
TEST(UrbiProtocol, FormatsJointTargetsInDegrees) {
  wear::PerServo<double> targets{};
  targets[0] = std::numbers::pi / 6.0;    // 30 deg
  targets[11] = -std::numbers::pi / 4.0;  // -45 deg
  const std::string text = format_urbi_joint_targets(targets);
  EXPECT_EQ(text.rfind("legLF1.val = 30.000000 & legLF2.val = 0.000000 & ", 0), 0u) << text;
  EXPECT_NE(text.find("& legRH3.val = -45.000000;"), std::string::npos) << text;
  EXPECT_EQ(text.back(), ';');
}

// What the driver formats, the robot side parses back to the same statements and values.
TEST(UrbiProtocol, CommandsRoundTrip) {
  wear::PerServo<double> targets{};
  for (int j = 0; j < wear::kServoCount; ++j) targets[j] = 0.01 * (j + 1);
  const std::string line = format_urbi_motors(true) + " " + format_urbi_joint_targets(targets) +
                           " " + format_urbi_read("f9", {{"legLF1", "val"}, {"accelZ", "val"}});
  std::string error;
  const auto statements = parse_urbi_commands(line, &error);
  ASSERT_TRUE(statements) << error;
  ASSERT_EQ(statements->size(), 3u);
  EXPECT_EQ((*statements)[0].kind, UrbiStatementKind::kMotors);
  EXPECT_TRUE((*statements)[0].motors_on);
  const auto& assign = (*statements)[1];
  ASSERT_EQ(assign.kind, UrbiStatementKind::kAssign);
  ASSERT_EQ(assign.assigns.size(), 12u);
  for (int j = 0; j < wear::kServoCount; ++j) {
    EXPECT_EQ(assign.assigns[j].first.device, wear::kServoNames[j]);
    EXPECT_EQ(assign.assigns[j].first.attribute, "val");
    EXPECT_NEAR(assign.assigns[j].second, 0.01 * (j + 1) * 180.0 / std::numbers::pi, 1e-6);
  }
  const auto& read = (*statements)[2];
  EXPECT_EQ(read.kind, UrbiStatementKind::kRead);
  EXPECT_EQ(read.tag, "f9");
  EXPECT_TRUE(read.read_list);
  ASSERT_EQ(read.reads.size(), 2u);
  EXPECT_EQ(read.reads[1].device, "accelZ");
}

// Single reads, tags on any statement, stopall and motors off parse; blank lines give nothing.
TEST(UrbiProtocol, ParsesOtherStatementForms) {
  const auto st = parse_urbi_commands("  x: legRF2.val ;stopall; off1: motors off;").value();
  ASSERT_EQ(st.size(), 3u);
  EXPECT_EQ(st[0].kind, UrbiStatementKind::kRead);
  EXPECT_FALSE(st[0].read_list);
  EXPECT_EQ(st[0].tag, "x");
  EXPECT_EQ(st[0].reads.at(0).device, "legRF2");
  EXPECT_EQ(st[1].kind, UrbiStatementKind::kStopAll);
  EXPECT_EQ(st[2].kind, UrbiStatementKind::kMotors);
  EXPECT_FALSE(st[2].motors_on);
  EXPECT_EQ(st[2].tag, "off1");
  EXPECT_TRUE(parse_urbi_commands("   ").value().empty());
}

// Broken commands are refused with the line and the column of the fault.
TEST(UrbiProtocol, RejectsMalformedCommands) {
  struct Case {
    const char* line;
    const char* column;
  };
  const std::array<Case, 5> cases = {{
      {"motors on", "column 10"},                     // no ';'
      {"motors maybe;", "column 13"},                 // neither on nor off
      {"legLF1.val = ;", "column 14"},                // no number
      {"legLF1.val = 1 & legLF2 = 2;", "column 25"},  // no attribute
      {"f1: [legLF1.val legLF2.val];", "column 17"},  // no ',' in the list
  }};
  for (const auto& c : cases) {
    std::string error;
    EXPECT_FALSE(parse_urbi_commands(c.line, &error)) << c.line;
    EXPECT_NE(error.find(std::string("URBI command ") + quote_urbi_line(c.line)), std::string::npos)
        << error;
    EXPECT_NE(error.find(c.column), std::string::npos) << c.line << " -> " << error;
  }
}

// Replies are formatted as URBI prints them: 8-digit timestamp, tag, marks for messages.
TEST(UrbiProtocol, FormatsReplies) {
  EXPECT_EQ(format_urbi_reply(1234, "f1", UrbiReplyKind::kValue, format_urbi_number(2.5)),
            "[00001234:f1] 2.500000\n");
  EXPECT_EQ(format_urbi_reply(7, "notag", UrbiReplyKind::kSystem, "hello"),
            "[00000007:notag] *** hello\n");
  EXPECT_EQ(format_urbi_reply(7, "error", UrbiReplyKind::kError, "bad"),
            "[00000007:error] !!! bad\n");
  EXPECT_EQ(format_urbi_list({1.0, -0.5}), "[1.000000,-0.500000]");
  EXPECT_THROW(format_urbi_read("1bad", {{"legLF1", "val"}}), std::invalid_argument);
  EXPECT_THROW(format_urbi_read("ok", {}), std::invalid_argument);
}

// The watchdog script parses as the statements the loopback robot runs: the heartbeat, the
// watchdog with its age limit in ms, `stop tag`, and empty statements (a resynchronising `;`).
TEST(UrbiProtocol, ParsesWatchdogScriptAndEmptyStatements) {
  const std::string line = "; " + format_urbi_heartbeat("beat") + " " +
                           format_urbi_watchdog("dog", "beat", 1.0) + " stop dog; ;";
  EXPECT_EQ(line, "; beat = time(); dog: at (time() - beat > 1000.000000) motors off; stop dog; ;");
  std::string error;
  const auto st = parse_urbi_commands(line, &error);
  ASSERT_TRUE(st) << error;
  ASSERT_EQ(st->size(), 3u);
  EXPECT_EQ((*st)[0].kind, UrbiStatementKind::kHeartbeat);
  EXPECT_EQ((*st)[0].heartbeat, "beat");
  EXPECT_EQ((*st)[1].kind, UrbiStatementKind::kWatchdog);
  EXPECT_EQ((*st)[1].tag, "dog");
  EXPECT_EQ((*st)[1].heartbeat, "beat");
  EXPECT_EQ((*st)[1].watchdog_ms, 1000.0);
  EXPECT_EQ((*st)[2].kind, UrbiStatementKind::kStopTag);
  EXPECT_EQ((*st)[2].stop_tag, "dog");
  // a watchdog whose action is not `motors off` is not one
  EXPECT_FALSE(parse_urbi_commands("dog: at (time() - beat > 1000) motors on;", &error));
  EXPECT_NE(error.find("the watchdog"), std::string::npos) << error;
  EXPECT_FALSE(parse_urbi_commands("beat = 3;", &error));
  EXPECT_NE(error.find("the heartbeat"), std::string::npos) << error;
}

}  // namespace
}  // namespace wearlab::aibo
