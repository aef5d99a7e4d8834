#include "view/trace_table.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "view_test_support.h"

namespace wearlab::view {
namespace {

using testing::write_file;

// the message of the std::invalid_argument `read_trace_table` throws for `text`
std::string error_of(const std::string& name, const std::string& text) {
  try {
    read_trace_table(write_file(name, text));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

// Columns come back by name with the values written, CR LF line ends and blank lines aside.
TEST(TraceTable, ReadsColumnsByName) {
  const TraceTable t =
      read_trace_table(write_file("ok.csv", "time_s,a_nm\r\n0.008,1.5\r\n\r\n0.016,-2e-3\r\n"));
  ASSERT_EQ(t.frames(), 2u);
  EXPECT_TRUE(t.has("a_nm"));
  EXPECT_FALSE(t.has("b"));
  EXPECT_EQ(t.column("time_s")[1], 0.016);
  EXPECT_EQ(t.column("a_nm")[0], 1.5);
  EXPECT_EQ(t.column("a_nm")[1], -0.002);
}

// A missing column is named with the file and the header line.
TEST(TraceTable, MissingColumnNamesFileLineAndColumn) {
  const std::filesystem::path p = write_file("missing.csv", "time_s\n0.1\n");
  const TraceTable t = read_trace_table(p);
  try {
    t.column("base_x_m");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(p.string() + ":1: no column 'base_x_m'"),
              std::string::npos)
        << e.what();
  }
}

// A field that is not a finite number is named by its line and column.
TEST(TraceTable, BadNumberNamesLineAndColumn) {
  const std::string e = error_of("bad.csv", "time_s,q_rad\n0.1,0.2\n0.2,abc\n");
  EXPECT_NE(e.find("bad.csv:3: column 'q_rad': 'abc' is not a finite number"), std::string::npos)
      << e;
  const std::string n = error_of("nan.csv", "time_s,q_rad\n0.1,nan\n");
  EXPECT_NE(n.find("nan.csv:2: column 'q_rad': 'nan'"), std::string::npos) << n;
}

// Rows of the wrong length, a repeated name, time going backwards and a header without rows are
// each an error naming the line.
TEST(TraceTable, RejectsMalformedFilesNamingTheLine) {
  EXPECT_NE(error_of("short.csv", "time_s,a\n0.1\n").find("short.csv:2: 1 fields, expected 2"),
            std::string::npos);
  EXPECT_NE(error_of("twice.csv", "a,a\n1,2\n").find("twice.csv:1: column 'a' appears twice"),
            std::string::npos);
  EXPECT_NE(error_of("back.csv", "time_s\n0.2\n0.1\n").find("back.csv:3: column 'time_s': 0.1 s"),
            std::string::npos);
  EXPECT_NE(error_of("empty.csv", "time_s\n").find("empty.csv:2: no frames"), std::string::npos);
  EXPECT_NE(error_of("nothing.csv", "").find("nothing.csv:1: empty file"), std::string::npos);
}

}  // namespace
}  // namespace wearlab::view
