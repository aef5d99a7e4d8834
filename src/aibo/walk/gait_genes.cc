#include "aibo/walk/gait_genes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>

namespace wearlab::aibo {
namespace {

// safe ranges and steps: docs/genes.md gives the reason for every bound. initial_step is one
// twentieth of the safe width.
constexpr GeneInfo make_info(std::string_view id, std::string_view name, std::string_view key,
                             std::string_view unit, double lower, double upper) {
  return GeneInfo{id, name, key, unit, lower, upper, (upper - lower) / 20.0};
}

constexpr std::array<GeneInfo, kGeneCount> kGeneTable = {
    make_info("g01", "front shoulder height", "front_shoulder_height", "mm", 90.0, 105.0),
    make_info("g02", "back shoulder height", "back_shoulder_height", "mm", 100.0, 125.0),
    make_info("g03", "front step height", "front_step_height", "mm", 5.0, 40.0),
    make_info("g04", "back step height", "back_step_height", "mm", 5.0, 40.0),
    make_info("g05", "front step width", "front_step_width", "mm", 0.0, 30.0),
    make_info("g06", "back step width", "back_step_width", "mm", 0.0, 25.0),
    make_info("g07", "front step length", "front_step_length", "mm", 35.0, 66.0),
    make_info("g08", "back step length", "back_step_length", "mm", 10.0, 50.0),
    make_info("g09", "steps per second", "steps_per_second", "Hz", 1.0, 3.0),
    make_info("g10", "maximum forward speed", "maximum_forward_speed", "cm/cycle", 0.0, 14.5),
    make_info("g11", "front leg locus point x1", "front_leg_locus_point_x1", "%", 0.0, 30.0),
    make_info("g12", "front leg locus point y1", "front_leg_locus_point_y1", "%", 0.0, 30.0),
    make_info("g13", "front leg locus point x2", "front_leg_locus_point_x2", "%", 0.0, 50.0),
    make_info("g14", "front leg locus point y2", "front_leg_locus_point_y2", "%", 70.0, 130.0),
    make_info("g15", "back leg locus point x3", "back_leg_locus_point_x3", "%", 100.0, 130.0),
    make_info("g16", "back leg locus point y3", "back_leg_locus_point_y3", "%", 70.0, 130.0),
    make_info("g17", "back leg locus point x4", "back_leg_locus_point_x4", "%", 100.0, 125.0),
    make_info("g18", "back leg locus point y4", "back_leg_locus_point_y4", "%", 0.0, 30.0),
    make_info("g19", "front forward factor", "front_forward_factor", "1", 1.0, 4.0),
    make_info("g20", "back forward factor", "back_forward_factor", "1", 1.0, 4.0),
};

struct Preset {
  std::string_view name;
  std::array<double, kGeneCount> values;
};

// thesis-genNNN: the thesis's Table 4.3 static-reference individuals as logged in
// ../shared/data/thesis_laps.csv (rows thesis-gen002, -047, -050, -095), copied verbatim.
// default: the rUNSWift DEFAULT stance (aibo-ers7.md §3.1: hF 90, hB 110, hdF = hdB = 20,
// ffo 59, fso 10, bfo -50, bso 5) at 2 Hz and 12 cm per cycle (24 cm/s), with the locus corners
// and forward factors of thesis-gen002.
constexpr std::array<Preset, 5> kPresets = {{
    {"default", {90.0,  110.0, 20.0,   20.0,    10.0,    5.0,     59.0,    50.0,  2.0,   12.0,
                 0.230, 6.711, 22.065, 105.590, 117.120, 106.340, 113.937, 6.670, 1.931, 3.044}},
    {"thesis-gen002",
     {98.050, 118.087, 32.088, 8.150,   10.000,  0.000,   58.716,  31.660, 2.451, 13.164,
      0.230,  6.711,   22.065, 105.590, 117.120, 106.340, 113.937, 6.670,  1.931, 3.044}},
    {"thesis-gen047",
     {98.050, 118.087, 32.088, 8.150,   11.750,  0.000,   51.760,  29.910, 2.351, 13.164,
      0.630,  6.311,   22.065, 105.590, 114.820, 106.240, 113.937, 4.370,  1.781, 3.044}},
    {"thesis-gen050",
     {98.050, 121.387, 28.388, 9.900,   11.750,  0.000,   65.150,  29.910, 2.201, 13.314,
      0.230,  6.711,   22.065, 103.290, 117.120, 106.340, 111.637, 6.670,  1.931, 3.044}},
    {"thesis-gen095",
     {98.050, 118.087, 32.098, 8.150,   10.000,  0.000,  58.716,  29.910, 2.601, 13.164,
      0.630,  6.311,   24.365, 115.590, 119.820, 98.540, 116.237, 6.670,  1.931, 3.044}},
}};

std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string range_text(const GeneInfo& info) {
  return "[" + format_number(info.safe_lower) + ", " + format_number(info.safe_upper) + "] " +
         std::string(info.unit);
}

std::string where(std::string_view source_name, const toml::source_region& region) {
  std::ostringstream text;
  text << source_name;
  if (region.begin.line > 0) text << ':' << region.begin.line;
  return text.str();
}

}  // namespace

const std::array<GeneInfo, kGeneCount>& gene_table() {
  return kGeneTable;
}

const GeneInfo& gene_info(Gene gene) {
  return kGeneTable[gene_index(gene)];
}

int find_gene(std::string_view name) {
  for (int i = 0; i < kGeneCount; ++i) {
    const GeneInfo& info = kGeneTable[i];
    if (name == info.id || name == info.name || name == info.key) return i;
  }
  return -1;
}

GaitGenes::GaitGenes(const GeneVector& values) : values_(values) {
  for (int i = 0; i < kGeneCount; ++i) {
    if (!std::isfinite(values_[i])) {
      throw std::invalid_argument("gait genes: " + std::string(kGeneTable[i].id) + " (" +
                                  std::string(kGeneTable[i].name) + ") is " +
                                  format_number(values_[i]) + ", expected a finite number");
    }
  }
}

GaitGenes GaitGenes::from_vector(const Eigen::VectorXd& values) {
  if (values.size() != kGeneCount) {
    throw std::invalid_argument("gait genes: expected " + std::to_string(kGeneCount) +
                                " values, got " + std::to_string(values.size()));
  }
  return GaitGenes(GeneVector(values));
}

double GaitGenes::front_shoulder_height_m() const {
  return (*this)[Gene::kFrontShoulderHeight] * 1e-3;
}
double GaitGenes::back_shoulder_height_m() const {
  return (*this)[Gene::kBackShoulderHeight] * 1e-3;
}
double GaitGenes::front_step_height_m() const {
  return (*this)[Gene::kFrontStepHeight] * 1e-3;
}
double GaitGenes::back_step_height_m() const {
  return (*this)[Gene::kBackStepHeight] * 1e-3;
}
double GaitGenes::front_step_width_m() const {
  return (*this)[Gene::kFrontStepWidth] * 1e-3;
}
double GaitGenes::back_step_width_m() const {
  return (*this)[Gene::kBackStepWidth] * 1e-3;
}
double GaitGenes::front_forward_offset_m() const {
  return (*this)[Gene::kFrontStepLength] * 1e-3;
}
double GaitGenes::back_rearward_offset_m() const {
  return (*this)[Gene::kBackStepLength] * 1e-3;
}
double GaitGenes::cycle_frequency_hz() const {
  return (*this)[Gene::kStepsPerSecond];
}
double GaitGenes::advance_per_cycle_m() const {
  return (*this)[Gene::kMaximumForwardSpeed] * 1e-2;
}
double GaitGenes::commanded_speed_m_s() const {
  return cycle_frequency_hz() * advance_per_cycle_m();
}

ClampResult clamp_to_safe_range(const GaitGenes& genes) {
  GeneVector values = genes.values();
  std::array<bool, kGeneCount> clamped{};
  int count = 0;
  for (int i = 0; i < kGeneCount; ++i) {
    const double bounded =
        std::clamp(values[i], kGeneTable[i].safe_lower, kGeneTable[i].safe_upper);
    if (bounded != values[i]) {
      values[i] = bounded;
      clamped[i] = true;
      ++count;
    }
  }
  return ClampResult{GaitGenes(values), clamped, count};
}

bool within_safe_range(const GaitGenes& genes) {
  return clamp_to_safe_range(genes).clamped_count == 0;
}

GeneSearchSpace gene_search_space() {
  GeneSearchSpace space{Eigen::VectorXd(kGeneCount), Eigen::VectorXd(kGeneCount),
                        Eigen::VectorXd(kGeneCount)};
  for (int i = 0; i < kGeneCount; ++i) {
    space.lower[i] = kGeneTable[i].safe_lower;
    space.upper[i] = kGeneTable[i].safe_upper;
    space.initial_step[i] = kGeneTable[i].initial_step;
  }
  return space;
}

std::vector<std::string> gait_preset_names() {
  std::vector<std::string> names;
  for (const Preset& preset : kPresets) names.emplace_back(preset.name);
  return names;
}

GaitGenes gait_preset(std::string_view name) {
  for (const Preset& preset : kPresets) {
    if (preset.name == name) {
      return GaitGenes(Eigen::Map<const GeneVector>(preset.values.data()));
    }
  }
  std::string valid;
  for (const Preset& preset : kPresets) {
    valid += (valid.empty() ? "" : ", ") + std::string(preset.name);
  }
  throw std::invalid_argument("unknown gait preset '" + std::string(name) + "', expected one of " +
                              valid);
}

GaitGenes parse_gait_genes_toml(std::string_view text, std::string_view source_name,
                                bool require_safe_range) {
  // parse the document
  toml::table document;
  try {
    document = toml::parse(text, source_name);
  } catch (const toml::parse_error& error) {
    throw std::invalid_argument(where(source_name, error.source()) +
                                ": TOML syntax error: " + std::string(error.description()));
  }

  const toml::node* genes_node = document.get("genes");
  if (genes_node == nullptr) {
    throw std::invalid_argument(std::string(source_name) +
                                ": missing table [genes] with the twenty genes g01..g20");
  }
  const toml::table* genes_table = genes_node->as_table();
  if (genes_table == nullptr) {
    throw std::invalid_argument(where(source_name, genes_node->source()) +
                                ": key 'genes' must be a table [genes]");
  }

  // read every key of [genes] into its gene
  std::array<std::optional<double>, kGeneCount> read{};
  std::array<std::string, kGeneCount> read_as{};
  for (const auto& [key, node] : *genes_table) {
    const std::string key_text(key.str());
    const std::string at = where(source_name, node.source()) + ": genes." + key_text;
    const int index = find_gene(key_text);
    if (index < 0) {
      throw std::invalid_argument(at +
                                  ": unknown gene, expected g01..g20 or a Table 3.1 name "
                                  "such as front_shoulder_height");
    }
    const GeneInfo& info = kGeneTable[index];
    if (read[index].has_value()) {
      throw std::invalid_argument(at + ": gene " + std::string(info.id) + " is already given as '" +
                                  read_as[index] + "'");
    }
    if (!node.is_number()) {
      throw std::invalid_argument(at + ": expected a number in " + range_text(info));
    }
    // toml++ gives no double for an integer beyond 2^53, so an integer converts here
    const double value = node.is_integer() ? static_cast<double>(*node.value<std::int64_t>())
                                           : *node.value<double>();
    if (!std::isfinite(value)) {
      throw std::invalid_argument(at + ": value " + format_number(value) +
                                  " is not finite, expected a number in " + range_text(info));
    }
    if (require_safe_range && (value < info.safe_lower || value > info.safe_upper)) {
      throw std::invalid_argument(at + ": value " + format_number(value) +
                                  " is outside the safe range " + range_text(info));
    }
    read[index] = value;
    read_as[index] = key_text;
  }

  // all twenty must be there
  GeneVector values;
  for (int i = 0; i < kGeneCount; ++i) {
    if (!read[i].has_value()) {
      throw std::invalid_argument(where(source_name, genes_node->source()) + ": [genes] lacks " +
                                  std::string(kGeneTable[i].id) + " (" +
                                  std::string(kGeneTable[i].key) + "), expected a number in " +
                                  range_text(kGeneTable[i]));
    }
    values[i] = *read[i];
  }
  return GaitGenes(values);
}

GaitGenes load_gait_genes_toml(const std::filesystem::path& path, bool require_safe_range) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::invalid_argument(path.string() + ": cannot open the gait genes file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_gait_genes_toml(text.str(), path.string(), require_safe_range);
}

}  // namespace wearlab::aibo
