// `wearlab report` as a user runs it: exit codes and messages.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "cli_test_support.h"

namespace wearlab::cli {
namespace {

using testing::Outcome;

const std::filesystem::path kDir = std::filesystem::path(WEARLAB_TEST_TMP) / "report_command";

Outcome run(const std::string& arguments) {
  return testing::run_wearlab(arguments, kDir);
}

// A folder that is not a study's output exits 2 naming the file it lacks.
TEST(ReportCommand, FolderWithoutStudyFilesExitsTwo) {
  const std::filesystem::path empty = kDir / "not_a_study";
  std::filesystem::create_directories(empty);
  const Outcome o = run("report " + empty.string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find((empty / "summary.csv").string()), std::string::npos) << o.output;
}

}  // namespace
}  // namespace wearlab::cli
