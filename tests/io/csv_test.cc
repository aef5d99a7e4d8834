#include "io/csv.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace wearlab::io {
namespace {

using Fields = std::vector<std::string>;

std::vector<CsvRecord> split(const std::string& text,
                             LineBreaksInFields breaks = LineBreaksInFields::kRefused) {
  return split_csv(text, "t.csv", breaks);
}

// the message of the error split_csv throws for `text`, or "" when it throws none
std::string error_of(const std::string& text, LineBreaksInFields breaks) {
  try {
    split(text, breaks);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// Plain fields split at commas, each record numbered by its line; a final line break adds no
// record, and CR LF ends a line as LF does.
TEST(Csv, SplitsFieldsAndNumbersLines) {
  const std::vector<CsvRecord> r = split("a,b,c\r\n1,,3\n");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].line, 1);
  EXPECT_EQ(r[0].fields, (Fields{"a", "b", "c"}));
  EXPECT_EQ(r[1].line, 2);
  EXPECT_EQ(r[1].fields, (Fields{"1", "", "3"}));
}

// A quoted field holds commas and doubled quotes, unquoted; a byte-order mark is dropped; the
// last line needs no line break, and a CR ending the text ends it.
TEST(Csv, QuotedFieldsHoldCommasAndDoubledQuotes) {
  const std::vector<CsvRecord> r = split("\xEF\xBB\xBFx,\"a, \"\"b\"\"\"\ny,\"\"\r");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].fields, (Fields{"x", "a, \"b\""}));
  EXPECT_EQ(r[1].fields, (Fields{"y", ""}));
}

// A blank line is kept as a blank record (one empty field) for the reader to judge; a line
// holding one comma is not blank.
TEST(Csv, BlankLinesAreKeptAsBlankRecords) {
  const std::vector<CsvRecord> r = split("a\n\n,\nb\n");
  ASSERT_EQ(r.size(), 4u);
  EXPECT_TRUE(r[1].blank());
  EXPECT_EQ(r[1].line, 2);
  EXPECT_FALSE(r[2].blank());
  EXPECT_EQ(r[2].fields, (Fields{"", ""}));
  EXPECT_EQ(r[3].line, 4);
}

// With line breaks allowed a quoted field spans lines, and the next record's number counts
// them; refused, the same text is an error naming the line and column.
TEST(Csv, LineBreaksInQuotesAreAllowedOrRefused) {
  const std::string text = "a,\"one\ntwo\"\nb,c\n";
  const std::vector<CsvRecord> r = split(text, LineBreaksInFields::kAllowed);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].fields, (Fields{"a", "one\ntwo"}));
  EXPECT_EQ(r[1].line, 3);
  EXPECT_EQ(error_of(text, LineBreaksInFields::kRefused),
            "t.csv:1: column 2: unterminated quote (fields may not span lines)");
}

// Text after a closing quote, and a quote still open at the end, are errors naming the place.
TEST(Csv, MalformedQuotesNameLineAndColumn) {
  EXPECT_EQ(error_of("a\nb,\"c\"d\n", LineBreaksInFields::kAllowed),
            "t.csv:2: column 2: text after a closing quote (expected a comma)");
  EXPECT_EQ(error_of("a\n\"b", LineBreaksInFields::kAllowed),
            "t.csv:2: column 1: unterminated quote (expected a closing \")");
  EXPECT_EQ(error_of("a\n\"b", LineBreaksInFields::kRefused),
            "t.csv:2: column 1: unterminated quote (fields may not span lines)");
}

// Empty text has no records; a missing file is an error naming it.
TEST(Csv, EmptyTextHasNoRecordsAndAMissingFileIsNamed) {
  EXPECT_TRUE(split("").empty());
  try {
    read_csv_file("/nonexistent/x.csv", LineBreaksInFields::kRefused);
    FAIL() << "a missing file was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/x.csv: cannot open (expected a readable CSV file)");
  }
}

}  // namespace
}  // namespace wearlab::io
