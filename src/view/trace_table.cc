#include "view/trace_table.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace wearlab::view {
namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(
        line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return fields;
}

}  // namespace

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

TraceTable read_trace_table(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path.string() + ": cannot read the trace");
  TraceTable t;
  t.source_ = path;
  const std::string where = path.string() + ":";
  std::string line;
  if (!std::getline(in, line))
    throw std::invalid_argument(where + "1: empty file, expected a header row");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  t.names_ = split_fields(line);
  for (std::size_t i = 0; i < t.names_.size(); ++i) {
    if (t.names_[i].empty()) {
      throw std::invalid_argument(where + "1: column " + std::to_string(i + 1) + " has no name");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (t.names_[j] == t.names_[i]) {
        throw std::invalid_argument(where + "1: column '" + t.names_[i] + "' appears twice");
      }
    }
  }
  t.columns_.resize(t.names_.size());
  std::size_t time_column = t.names_.size();
  for (std::size_t i = 0; i < t.names_.size(); ++i) {
    if (t.names_[i] == "time_s") time_column = i;
  }
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> fields = split_fields(line);
    if (fields.size() != t.names_.size()) {
      throw std::invalid_argument(where + std::to_string(line_number) + ": " +
                                  std::to_string(fields.size()) + " fields, expected " +
                                  std::to_string(t.names_.size()) + " as in the header");
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const std::string& f = fields[i];
      double v = 0.0;
      const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
      if (ec != std::errc() || end != f.data() + f.size() || f.empty() || !std::isfinite(v)) {
        throw std::invalid_argument(where + std::to_string(line_number) + ": column '" +
                                    t.names_[i] + "': '" + f + "' is not a finite number");
      }
      if (i == time_column && !t.columns_[i].empty() && v <= t.columns_[i].back()) {
        throw std::invalid_argument(where + std::to_string(line_number) + ": column 'time_s': " +
                                    f + " s, expected more than the previous row's time");
      }
      t.columns_[i].push_back(v);
    }
    ++t.frames_;
  }
  if (t.frames_ == 0) throw std::invalid_argument(where + "2: no frames after the header");
  return t;
}

}  // namespace wearlab::view
