#include "view/csv_table.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace wearlab::view {

std::size_t CsvTable::index(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  throw std::invalid_argument(source.string() + ":1: no column '" + std::string(name) + "'");
}

CsvTable read_csv_table(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path.string() + ": cannot read the file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  CsvTable table;
  table.source = path;
  std::vector<std::vector<std::string>> records;
  std::vector<int> record_lines;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false;
  bool field_started = false;
  int line = 1;
  int record_line = 1;
  auto end_record = [&] {
    record.push_back(field);
    field.clear();
    field_started = false;
    if (!(record.size() == 1 && record[0].empty())) {
      records.push_back(record);
      record_lines.push_back(record_line);
    }
    record.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line;
        field += c;
      }
    } else if (c == '"' && !field_started) {
      quoted = true;
      field_started = true;
    } else if (c == ',') {
      record.push_back(field);
      field.clear();
      field_started = false;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      end_record();
      ++line;
      record_line = line;
    } else {
      field += c;
      field_started = true;
    }
  }
  if (quoted) {
    throw std::invalid_argument(path.string() + ":" + std::to_string(record_line) +
                                ": unterminated quoted field");
  }
  if (field_started || !record.empty()) end_record();
  if (records.empty())
    throw std::invalid_argument(path.string() + ":1: empty file, expected a header row");
  table.header = records.front();
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != table.header.size()) {
      throw std::invalid_argument(path.string() + ":" + std::to_string(record_lines[r]) + ": " +
                                  std::to_string(records[r].size()) + " fields, expected " +
                                  std::to_string(table.header.size()) + " as in the header");
    }
    table.rows.push_back(records[r]);
  }
  return table;
}

}  // namespace wearlab::view
