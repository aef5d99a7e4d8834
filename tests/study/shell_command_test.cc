#include "study/shell_command.h"

#include <string>

#include <gtest/gtest.h>

namespace wearlab::study {
namespace {

// a quoted word reaches the program unchanged, quotes, spaces and dollars included
TEST(ShellCommand, QuotedWordReachesTheProgramUnchanged) {
  const std::string word = "it's a $HOME `x` \"y\" \\ z";
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  std::string output;
  ASSERT_EQ(run_capture("printf %s " + shell_quote(word), output), 0);
  EXPECT_EQ(output, word);
}

// the exit code and the standard output come back; standard error is discarded
TEST(ShellCommand, CaptureReturnsExitCodeAndStdoutOnly) {
  std::string output = "stale";
  EXPECT_EQ(run_capture("echo out; echo err >&2; exit 3", output), 3);
  EXPECT_EQ(output, "out\n");
}

}  // namespace
}  // namespace wearlab::study
