#include "view/csv_table.h"

#include <stdexcept>

#include "io/csv.h"

namespace wearlab::view {

std::size_t CsvTable::index(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  throw std::invalid_argument(source.string() + ":1: no column '" + std::string(name) + "'");
}

CsvTable read_csv_table(const std::filesystem::path& path) {
  CsvTable table;
  table.source = path;
  std::vector<io::CsvRecord> records;
  for (io::CsvRecord& r : io::read_csv_file(path, io::LineBreaksInFields::kAllowed)) {
    if (!r.blank()) records.push_back(std::move(r));
  }
  if (records.empty())
    throw std::invalid_argument(path.string() + ":1: empty file, expected a header row");
  table.header = records.front().fields;
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].fields.size() != table.header.size()) {
      throw std::invalid_argument(path.string() + ":" + std::to_string(records[r].line) + ": " +
                                  std::to_string(records[r].fields.size()) + " fields, expected " +
                                  std::to_string(table.header.size()) + " as in the header");
    }
    table.rows.push_back(std::move(records[r].fields));
  }
  return table;
}

}  // namespace wearlab::view
