#include "deal/history_csv.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace wearlab::deal {

namespace {

std::vector<std::string> split_row(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  for (const char c : line) {
    if (c == ',') {
      fields.push_back(field);
      field.clear();
    } else if (c != '\r') {
      field += c;
    }
  }
  fields.push_back(field);
  return fields;
}

std::string where(const std::filesystem::path& path, int line) {
  return path.string() + ":" + std::to_string(line);
}

double parse_number(const std::string& text, const std::filesystem::path& path, int line,
                    const std::string& column) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value)) {
    throw std::invalid_argument(where(path, line) + ": column " + column + " = '" + text +
                                "', expected a finite number");
  }
  return value;
}

std::vector<std::vector<std::string>> read_rows(const std::filesystem::path& path,
                                                std::vector<std::string>& header) {
  std::ifstream in(path);
  if (!in) {
    throw std::invalid_argument(path.string() + ": cannot be opened, expected a CSV file");
  }
  std::string line;
  if (!std::getline(in, line)) {
    throw std::invalid_argument(where(path, 1) + ": empty file, expected a header row");
  }
  header = split_row(line);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    if (line.empty() || line == "\r") {
      continue;
    }
    rows.push_back(split_row(line));
    if (rows.back().size() != header.size()) {
      throw std::invalid_argument(where(path, static_cast<int>(rows.size()) + 1) + ": " +
                                  std::to_string(rows.back().size()) + " fields, expected " +
                                  std::to_string(header.size()));
    }
  }
  return rows;
}

bool is_gene_column(const std::string& name) {
  return name.size() >= 2 && name[0] == 'g' &&
         std::all_of(name.begin() + 1, name.end(),
                     [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });
}

}  // namespace

Eigen::VectorXd read_deviation_reference_csv(const std::filesystem::path& path) {
  std::vector<std::string> header;
  const auto rows = read_rows(path, header);
  const auto it = std::find(header.begin(), header.end(), "sigma_pop");
  if (it == header.end()) {
    throw std::invalid_argument(where(path, 1) +
                                ": no sigma_pop column, expected columns gene, "
                                "name, sigma_pop");
  }
  if (rows.empty()) {
    throw std::invalid_argument(where(path, 2) + ": no rows, expected one row per gene");
  }
  const auto column = static_cast<std::size_t>(it - header.begin());
  Eigen::VectorXd sigma(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const int line = static_cast<int>(r) + 2;
    sigma[static_cast<Eigen::Index>(r)] = parse_number(rows[r][column], path, line, "sigma_pop");
    if (sigma[static_cast<Eigen::Index>(r)] < 0.0) {
      throw std::invalid_argument(where(path, line) + ": sigma_pop = " + rows[r][column] +
                                  ", expected a standard deviation >= 0");
    }
  }
  return sigma;
}

DealHistory read_history_csv(const std::filesystem::path& path) {
  std::vector<std::string> header;
  const auto rows = read_rows(path, header);
  std::vector<std::size_t> genes;
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (is_gene_column(header[c])) {
      genes.push_back(c);
    }
  }
  if (genes.empty()) {
    throw std::invalid_argument(where(path, 1) + ": no gene columns, expected g01, g02, ...");
  }
  // genes in numeric order g01, g02, ...
  std::stable_sort(genes.begin(), genes.end(), [&](std::size_t a, std::size_t b) {
    return std::stoi(header[a].substr(1)) < std::stoi(header[b].substr(1));
  });
  const auto speed = std::find(header.begin(), header.end(), "speed_cm_s");
  DealHistory history;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const int line = static_cast<int>(r) + 2;
    Eigen::VectorXd x(static_cast<Eigen::Index>(genes.size()));
    for (std::size_t g = 0; g < genes.size(); ++g) {
      x[static_cast<Eigen::Index>(g)] =
          parse_number(rows[r][genes[g]], path, line, header[genes[g]]);
    }
    history.individuals.push_back(x);
    if (speed != header.end()) {
      history.speeds.push_back(parse_number(
          rows[r][static_cast<std::size_t>(speed - header.begin())], path, line, "speed_cm_s"));
    }
  }
  if (history.individuals.empty()) {
    throw std::invalid_argument(where(path, 2) + ": no rows, expected one individual per row");
  }
  return history;
}

}  // namespace wearlab::deal
