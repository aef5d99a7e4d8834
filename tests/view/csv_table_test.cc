#include "view/csv_table.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "view_test_support.h"

namespace wearlab::view {
namespace {

using testing::write_file;

// Quoted fields keep their commas, line breaks and doubled quotes; empty fields stay empty.
TEST(CsvTable, ReadsQuotedFieldsAsRfc4180Says) {
  const CsvTable t =
      read_csv_table(write_file("q.csv", "a,b,c\r\n1,\"x, \"\"y\"\"\",\n2,\"two\nlines\",z"));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][1], "x, \"y\"");
  EXPECT_EQ(t.rows[0][2], "");
  EXPECT_EQ(t.rows[1][1], "two\nlines");
  EXPECT_EQ(t.rows[1][2], "z");
  EXPECT_EQ(t.index("c"), 2u);
}

// A row of the wrong length names its line (counting the line break inside a quoted field), and
// a missing column names the header line.
TEST(CsvTable, ErrorsNameTheFileAndLine) {
  const std::filesystem::path p = write_file("bad.csv", "a,b\n\"1\n2\",3\n4\n");
  try {
    read_csv_table(p);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(p.string() + ":4: 1 fields, expected 2"),
              std::string::npos)
        << e.what();
  }
  const CsvTable t = read_csv_table(write_file("ok.csv", "a,b\n1,2\n"));
  EXPECT_THROW(t.index("nope"), std::invalid_argument);
  EXPECT_THROW(read_csv_table(write_file("open.csv", "a\n\"x\n")), std::invalid_argument);
}

}  // namespace
}  // namespace wearlab::view
