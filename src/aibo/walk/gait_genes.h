#pragma once
/// The twenty genes of the DEAL thesis's trot (thesis Table 3.1; ../shared/data/README.md),
/// their units, meanings and safe ranges, the thesis's tolerant threshold (clamping to the safe
/// range, thesis §3.2.2, Figure 3.30), named presets, and genes read from TOML files.
///
/// The thesis gives no units. Genes are stored in the units the thesis's numbers are written in
/// (mm, Hz, cm per cycle, percent, dimensionless), so that a gene vector reads exactly like a row
/// of thesis_laps.csv; SI accessors convert. The reading of every gene is a reconstruction from
/// the UNSW walk (../shared/references/aibo-ers7.md §3) and the magnitudes of the thesis's
/// values; docs/genes.md gives the evidence and marks which readings are hypotheses.

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace wearlab::aibo {

/// Number of genes of one individual (thesis §3.2.1: "One individual contains twenty genes").
inline constexpr int kGeneCount = 20;

/// A gene vector (kGeneCount x 1), in the thesis's units (see GeneInfo::unit).
using GeneVector = Eigen::Matrix<double, kGeneCount, 1>;

/// The genes in the order of thesis Table 3.1 (g01 = 0 ... g20 = 19).
enum class Gene : int {
  kFrontShoulderHeight = 0,  ///< g01 [mm]
  kBackShoulderHeight,       ///< g02 [mm]
  kFrontStepHeight,          ///< g03 [mm]
  kBackStepHeight,           ///< g04 [mm]
  kFrontStepWidth,           ///< g05 [mm]
  kBackStepWidth,            ///< g06 [mm]
  kFrontStepLength,          ///< g07 [mm]
  kBackStepLength,           ///< g08 [mm]
  kStepsPerSecond,           ///< g09 [Hz]
  kMaximumForwardSpeed,      ///< g10 [cm per cycle]
  kFrontLocusX1,             ///< g11 [% of stroke]
  kFrontLocusY1,             ///< g12 [% of step height]
  kFrontLocusX2,             ///< g13 [% of stroke]
  kFrontLocusY2,             ///< g14 [% of step height]
  kBackLocusX3,              ///< g15 [% of stroke]
  kBackLocusY3,              ///< g16 [% of step height]
  kBackLocusX4,              ///< g17 [% of stroke]
  kBackLocusY4,              ///< g18 [% of step height]
  kFrontForwardFactor,       ///< g19 [-]
  kBackForwardFactor,        ///< g20 [-]
};

/// Index of a gene in a GeneVector.
constexpr int gene_index(Gene gene) {
  return static_cast<int>(gene);
}

/// Static description of one gene.
struct GeneInfo {
  std::string_view id;        ///< "g01" ... "g20" (the CSV column name)
  std::string_view name;      ///< long name of thesis Table 3.1 (data README spelling)
  std::string_view key;       ///< snake_case form of the long name, usable as a TOML key
  std::string_view unit;      ///< unit of the stored value ("mm", "Hz", "cm/cycle", "%", "1")
  double safe_lower = 0.0;    ///< lower end of the safe range [unit]
  double safe_upper = 0.0;    ///< upper end of the safe range [unit]
  double initial_step = 0.0;  ///< typical perturbation for a learner [unit]
};

/// The twenty genes' descriptions, in Table 3.1 order.
const std::array<GeneInfo, kGeneCount>& gene_table();

/// Description of one gene.
const GeneInfo& gene_info(Gene gene);

/// Index of the gene named `name` (id "g07", long name "front step length" or key
/// "front_step_length", case-sensitive); -1 if no gene has that name.
int find_gene(std::string_view name);

/// One individual: twenty finite gene values. An immutable value, validated at construction.
class GaitGenes {
 public:
  /// Throws std::invalid_argument naming the gene if a value is not finite.
  explicit GaitGenes(const GeneVector& values);
  /// Same, from a dynamic vector; throws std::invalid_argument unless it has kGeneCount entries.
  static GaitGenes from_vector(const Eigen::VectorXd& values);

  /// All values (kGeneCount x 1), thesis units.
  const GeneVector& values() const { return values_; }
  /// One value, thesis units.
  double operator[](Gene gene) const { return values_[gene_index(gene)]; }
  /// One value by index 0..19, thesis units.
  double value(int index) const { return values_[index]; }

  /// g01, g02: vertical height of the front J1 axis / hind J1 axis above the ground [m].
  double front_shoulder_height_m() const;
  double back_shoulder_height_m() const;
  /// g03, g04: height the front / hind paws are lifted in the swing [m].
  double front_step_height_m() const;
  double back_step_height_m() const;
  /// g05, g06: paw offset outward from the J1/J2 axis line, front / hind [m].
  double front_step_width_m() const;
  double back_step_width_m() const;
  /// g07: stroke centre forward of the front J1 axis [m] (UNSW ffo).
  double front_forward_offset_m() const;
  /// g08: stroke centre behind the hind J1 axis [m] (UNSW -bfo); positive means behind.
  double back_rearward_offset_m() const;
  /// g09: trot cycles per second [Hz] (one cycle = a stance and a swing of every leg).
  double cycle_frequency_hz() const;
  /// g10: forward body travel per trot cycle [m].
  double advance_per_cycle_m() const;
  /// Commanded forward speed g09 * g10 [m/s].
  double commanded_speed_m_s() const;

 private:
  GeneVector values_;
};

/// The outcome of the tolerant threshold (thesis §3.2.2, Figure 3.30).
struct ClampResult {
  GaitGenes genes;                         ///< the genes, each inside its safe range
  std::array<bool, kGeneCount> clamped{};  ///< true where a gene was moved to a bound
  int clamped_count = 0;                   ///< number of true entries of `clamped`
};

/// Moves every gene outside its safe range to the nearest bound and reports which ones moved.
ClampResult clamp_to_safe_range(const GaitGenes& genes);

/// True when every gene lies inside its safe range (bounds included).
bool within_safe_range(const GaitGenes& genes);

/// What a learner needs to search the genes: the safe box and typical step sizes, in thesis
/// units (each kGeneCount x 1).
struct GeneSearchSpace {
  Eigen::VectorXd lower;         ///< safe lower bounds
  Eigen::VectorXd upper;         ///< safe upper bounds
  Eigen::VectorXd initial_step;  ///< typical perturbation per gene
};

/// The genes' search space (gene_table()'s bounds and steps as vectors).
GeneSearchSpace gene_search_space();

/// Names of the presets: "default", "thesis-gen002", "thesis-gen047", "thesis-gen050",
/// "thesis-gen095".
std::vector<std::string> gait_preset_names();

/// A named preset; throws std::invalid_argument naming the bad name and the valid ones.
GaitGenes gait_preset(std::string_view name);

/// Genes from TOML text with a table `[genes]` holding all twenty genes, keyed by id
/// (`g01 = 98.05`), by snake_case key (`front_shoulder_height = 98.05`) or by quoted long name
/// (`"front shoulder height" = 98.05`). Throws std::invalid_argument naming `source_name`, the
/// line and the key for a syntax error, a missing, repeated or unknown gene, a non-numeric value,
/// or (when `require_safe_range`) a value outside the gene's safe range, which the message gives.
GaitGenes parse_gait_genes_toml(std::string_view text, std::string_view source_name,
                                bool require_safe_range = true);

/// Same, reading the file at `path` (a file that cannot be read is std::invalid_argument too).
GaitGenes load_gait_genes_toml(const std::filesystem::path& path, bool require_safe_range = true);

}  // namespace wearlab::aibo
