#include "view/trace_table.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "io/csv.h"

namespace wearlab::view {

bool TraceTable::has(std::string_view name) const {
  for (const std::string& n : names_) {
    if (n == name) return true;
  }
  return false;
}

const std::vector<double>& TraceTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) return columns_[i];
  }
  throw std::invalid_argument(source_.string() + ":1: no column '" + std::string(name) +
                              "' (expected a trace written by `wearlab trial --trace`)");
}

namespace {

// the header's names: none empty, none twice
void check_names(const std::vector<std::string>& names, const std::string& where) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty()) {
      throw std::invalid_argument(where + "1: column " + std::to_string(i + 1) + " has no name");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (names[j] == names[i]) {
        throw std::invalid_argument(where + "1: column '" + names[i] + "' appears twice");
      }
    }
  }
}

}  // namespace

TraceTable read_trace_table(const std::filesystem::path& path) {
  const std::vector<io::CsvRecord> records =
      io::read_csv_file(path, io::LineBreaksInFields::kRefused);
  TraceTable t;
  t.source_ = path;
  const std::string where = path.string() + ":";
  if (records.empty()) throw std::invalid_argument(where + "1: empty file, expected a header row");
  t.names_ = records.front().fields;
  check_names(t.names_, where);
  t.columns_.resize(t.names_.size());
  std::size_t time_column = t.names_.size();
  for (std::size_t i = 0; i < t.names_.size(); ++i) {
    if (t.names_[i] == "time_s") time_column = i;
  }
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].blank()) continue;
    const std::vector<std::string>& fields = records[r].fields;
    const std::string at = where + std::to_string(records[r].line) + ": ";
    if (fields.size() != t.names_.size()) {
      throw std::invalid_argument(at + std::to_string(fields.size()) + " fields, expected " +
                                  std::to_string(t.names_.size()) + " as in the header");
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const std::string& f = fields[i];
      double v = 0.0;
      const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
      if (ec != std::errc() || end != f.data() + f.size() || f.empty() || !std::isfinite(v)) {
        throw std::invalid_argument(at + "column '" + t.names_[i] + "': '" + f +
                                    "' is not a finite number");
      }
      if (i == time_column && !t.columns_[i].empty() && v <= t.columns_[i].back()) {
        throw std::invalid_argument(at + "column 'time_s': " + f +
                                    " s, expected more than the previous row's time");
      }
      t.columns_[i].push_back(v);
    }
    ++t.frames_;
  }
  if (t.frames_ == 0) throw std::invalid_argument(where + "2: no frames after the header");
  return t;
}

}  // namespace wearlab::view
