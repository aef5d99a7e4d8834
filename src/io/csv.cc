#include "io/csv.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace wearlab::io {
namespace {

// where a problem lies: "SOURCE:LINE: column N: "
std::string place(const std::string& source, int line, std::size_t column) {
  return source + ":" + std::to_string(line) + ": column " + std::to_string(column) + ": ";
}

// the state of the tokenizer between characters
struct Splitter {
  const std::string& source;
  LineBreaksInFields line_breaks;
  std::vector<CsvRecord> records;
  CsvRecord record;
  std::string field;
  int line = 1;
  bool quoted = false;      // inside a quoted field
  bool was_quoted = false;  // the current field was quoted and its quote is closed

  void end_field() {
    record.fields.push_back(field);
    field.clear();
    was_quoted = false;
  }
  void end_record() {
    end_field();
    records.push_back(std::move(record));
    record = CsvRecord{};
    ++line;
    record.line = line;
  }
  // one character outside quotes; `next` is the following one, `last` says there is none
  void plain(char c, char next, bool last, std::size_t& i) {
    if (c == ',') {
      end_field();
    } else if (c == '\r' && last) {
      // a CR ending the text ends its last line
    } else if (c == '\n' || (c == '\r' && next == '\n')) {
      if (c == '\r') ++i;
      end_record();
    } else if (c == '"' && field.empty() && !was_quoted) {
      quoted = true;
      was_quoted = true;
    } else if (was_quoted) {
      throw std::invalid_argument(place(source, line, record.fields.size() + 1) +
                                  "text after a closing quote (expected a comma)");
    } else {
      field.push_back(c);
    }
  }
  // one character inside quotes
  void in_quotes(char c, char next, std::size_t& i) {
    if (c == '"' && next == '"') {
      field.push_back('"');
      ++i;
    } else if (c == '"') {
      quoted = false;
    } else if (c == '\n' && line_breaks == LineBreaksInFields::kRefused) {
      throw std::invalid_argument(place(source, line, record.fields.size() + 1) +
                                  "unterminated quote (fields may not span lines)");
    } else {
      if (c == '\n') ++line;
      field.push_back(c);
    }
  }
};

}  // namespace

bool CsvRecord::blank() const {
  return fields.size() == 1 && fields[0].empty();
}

std::vector<CsvRecord> split_csv(std::string_view text, const std::string& source,
                                 LineBreaksInFields line_breaks) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte-order mark
  Splitter s{source, line_breaks, {}, {}, {}};
  s.record.line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const bool last = i + 1 == text.size();
    const char next = last ? '\0' : text[i + 1];
    if (s.quoted) {
      s.in_quotes(text[i], next, i);
    } else {
      s.plain(text[i], next, last, i);
    }
  }
  if (s.quoted) {
    throw std::invalid_argument(place(source, s.record.line, s.record.fields.size() + 1) +
                                (line_breaks == LineBreaksInFields::kRefused
                                     ? "unterminated quote (fields may not span lines)"
                                     : "unterminated quote (expected a closing \")"));
  }
  // the text after the last line break, unless there is none
  if (!s.field.empty() || s.was_quoted || !s.record.fields.empty()) s.end_record();
  return std::move(s.records);
}

std::vector<CsvRecord> read_csv_file(const std::filesystem::path& path,
                                     LineBreaksInFields line_breaks) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::invalid_argument(path.string() + ": cannot open (expected a readable CSV file)");
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return split_csv(buffer.str(), path.string(), line_breaks);
}

}  // namespace wearlab::io
