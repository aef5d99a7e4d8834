// `wearlab view` as a user runs it: exit codes and messages.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "cli_test_support.h"
#include "view/viewer_assets.h"

namespace wearlab::cli {
namespace {

using testing::Outcome;
using view::viewer_bundled;

const std::filesystem::path kDir = std::filesystem::path(WEARLAB_TEST_TMP) / "view_command";

Outcome run(const std::string& arguments) {
  return testing::run_wearlab(arguments, kDir);
}

// A trace with a bad number exits 2 naming the file, line and column; a missing file exits 2.
TEST(ViewCommand, BadTraceExitsTwoNamingFileLineAndColumn) {
  std::filesystem::create_directories(kDir);
  const std::filesystem::path bad = kDir / "bad.csv";
  std::ofstream(bad) << "time_s,base_x_m\n0.008,zero\n";
  const Outcome o = run("view " + bad.string() + " --out " + (kDir / "bad.html").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  if (viewer_bundled()) {
    EXPECT_NE(o.output.find(bad.string() + ":2: column 'base_x_m': 'zero' is not a finite number"),
              std::string::npos)
        << o.output;
  } else {
    EXPECT_NE(o.output.find("-DWEARLAB_VIEWER=AUTO or ON"), std::string::npos) << o.output;
  }
  EXPECT_FALSE(std::filesystem::exists(kDir / "bad.html"));
  EXPECT_EQ(run("view " + (kDir / "absent.csv").string() + " --out " + (kDir / "x.html").string())
                .exit_code,
            2);
}

// A trace lacking a column the page needs exits 2 naming that column.
TEST(ViewCommand, TraceWithoutJointColumnsExitsTwoNamingTheColumn) {
  if (!viewer_bundled()) GTEST_SKIP() << "three.js not bundled (WEARLAB_VIEWER off)";
  const std::filesystem::path p = kDir / "pose_only.csv";
  std::filesystem::create_directories(kDir);
  std::ofstream(p) << "time_s,base_x_m,base_y_m,base_z_m,base_qx,base_qy,base_qz,base_qw\n0.008,0,"
                      "0,0.1,0,0,0,1\n";
  const Outcome o = run("view " + p.string() + " --out " + (kDir / "pose.html").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find(p.string() + ":1: no column 'legLF1_q_rad'"), std::string::npos)
      << o.output;
}

}  // namespace
}  // namespace wearlab::cli
