#pragma once
/// A CSV file (RFC 4180 quoting) read as text fields by column name, for the study report.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace wearlab::view {

/// A header and rows of text fields, every row as long as the header.
struct CsvTable {
  std::filesystem::path source;     ///< the file read
  std::vector<std::string> header;  ///< column names
  std::vector<std::vector<std::string>> rows;

  /// Position of column `name`.
  /// @throws std::invalid_argument "FILE:1: no column 'NAME'" when the header lacks it.
  std::size_t index(std::string_view name) const;
};

/// Reads a CSV file (`io::split_csv`, line breaks allowed in quoted fields): fields separated by
/// commas, a field in double quotes may hold commas, line breaks and doubled quotes; blank
/// lines, a final newline and CR LF line ends are fine.
/// @throws std::invalid_argument naming FILE:LINE for an unreadable or empty file, an
///   unterminated quote, text after a closing quote, or a row with another number of fields
///   than the header.
CsvTable read_csv_table(const std::filesystem::path& path);

}  // namespace wearlab::view
