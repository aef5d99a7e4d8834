#pragma once
/// A trial trace CSV (aibo::write_trace_csv) read back by column name, for the trial viewer.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace wearlab::view {

/// The columns of a trace CSV: every field a finite number, one row per frame.
class TraceTable {
 public:
  /// Names in header order.
  const std::vector<std::string>& names() const { return names_; }
  /// Number of frames (data rows).
  std::size_t frames() const { return frames_; }
  /// The file the table was read from.
  const std::filesystem::path& source() const { return source_; }
  /// True when the header has column `name`.
  bool has(std::string_view name) const;
  /// The values of column `name`, one per frame.
  /// @throws std::invalid_argument "FILE:1: no column 'NAME' ..." when the header lacks it.
  const std::vector<double>& column(std::string_view name) const;

 private:
  friend TraceTable read_trace_table(const std::filesystem::path& path);
  std::filesystem::path source_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
  std::size_t frames_ = 0;
};

/// Reads a trace CSV (`io::split_csv`, no line breaks in fields): a header of unique, non-empty
/// names, then rows of as many finite numbers, with `time_s` (when present) strictly
/// increasing. Blank lines and a final newline are fine.
/// @throws std::invalid_argument naming FILE:LINE and the column for an unreadable file, an
///   empty or duplicate name, a row with the wrong number of fields, a field that is not a
///   finite number, time going backwards, or no rows at all.
TraceTable read_trace_table(const std::filesystem::path& path);

}  // namespace wearlab::view
