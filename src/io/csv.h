#pragma once
/// CSV text split into records of unquoted fields (RFC 4180 quoting), the one tokenizer behind
/// every CSV file wearlab reads: lap logs and telemetry, study tables, trial traces. Each reader
/// applies its own rules (columns, numbers, blank lines) to the records.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace wearlab::io {

/// Whether a quoted field may hold a line break (RFC 4180 allows it).
enum class LineBreaksInFields {
  kAllowed,
  /// A quote still open at the end of a line is an error (a log written one row per line).
  kRefused,
};

/// One record: the line it starts on and its fields, unquoted.
struct CsvRecord {
  int line = 0;                     ///< 1-based line number of the record's first line
  std::vector<std::string> fields;  ///< at least one; a blank line is one empty field
  /// True for a blank line (one empty, unquoted field).
  bool blank() const;
};

/// Splits `text` into records. Fields are separated by commas; a field that starts with a
/// double quote runs to the matching quote, holding commas and doubled quotes ("" for ").
/// Lines end in LF or CR LF; a UTF-8 byte-order mark at the start is dropped; a final line
/// break adds no record. Blank lines are kept as records (`CsvRecord::blank`).
/// @param source  the file name the messages start with.
/// @throws std::invalid_argument "SOURCE:LINE: column N: ..." for text after a closing quote,
///   a quote left open at the end of the text, or (with kRefused) at the end of a line.
std::vector<CsvRecord> split_csv(std::string_view text, const std::string& source,
                                 LineBreaksInFields line_breaks);

/// `split_csv` of a whole file.
/// @throws std::invalid_argument "FILE: cannot open (expected a readable CSV file)", or as
///   `split_csv`.
std::vector<CsvRecord> read_csv_file(const std::filesystem::path& path,
                                     LineBreaksInFields line_breaks);

}  // namespace wearlab::io
