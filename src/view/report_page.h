#pragma once
/// The study report: one self-contained HTML page per study folder (`wearlab study` output):
/// the summary table, every figure inlined, the spec, meta.json, and per run a link to its
/// best trial's viewer page when one was written (docs/viewer.md).

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "view/csv_table.h"

namespace wearlab::view {

/// A figure of the study folder, inlined as a data URL.
struct StudyFigure {
  std::string name;   ///< file name stem (convergence, wear_heatmap, ...)
  std::string file;   ///< file name in the folder
  std::string mime;   ///< image/svg+xml or image/png
  std::string bytes;  ///< the file's content
};

/// What the report shows of a study folder.
struct StudyFolder {
  std::filesystem::path dir;
  CsvTable summary;                  ///< summary.csv
  CsvTable runs;                     ///< runs.csv (one row per run and target)
  CsvTable trials;                   ///< trials.csv
  std::string spec_text;             ///< spec.toml
  std::string meta_text;             ///< meta.json
  std::vector<StudyFigure> figures;  ///< each figure once: the SVG when there is one, else the PNG
};

/// Reads summary.csv, runs.csv, trials.csv, spec.toml, meta.json and the *.svg / *.png figures
/// (sorted by name) of a study folder.
/// @throws std::invalid_argument naming the file that is missing or unreadable.
StudyFolder read_study_folder(const std::filesystem::path& dir);

/// A run's incumbent at its end: the last evaluated trial whose measured speed is the run's
/// final best measured speed.
struct BestTrial {
  std::string learner;
  std::string seed;                ///< the run's seed index (runs.csv `seed`)
  std::uint64_t run_seed = 0;      ///< the run's derived seed (runs.csv `run_seed`)
  int trial = 0;                   ///< its trial number (trials.csv `trial`)
  std::string true_speed_cm_s;     ///< the run's best noise-free speed, as written [cm/s]
  std::string life_used_final;     ///< life used at the run's end, as written [-]
  std::array<double, 20> genes{};  ///< g01 .. g20
};

/// One BestTrial per run, in runs.csv order (a run listed once per target counts once).
/// @throws std::invalid_argument naming the file and line for a run whose best trial is not in
///   trials.csv, or a gene or seed that is not a number.
std::vector<BestTrial> best_trials(const StudyFolder& study);

/// The report page's HTML; `trial_pages[i]` is the href (relative to the report) of run i's
/// best-trial viewer page, or empty when none was written. Throws std::invalid_argument when
/// the sizes differ.
std::string report_page_html(const StudyFolder& study, const std::vector<BestTrial>& runs,
                             const std::vector<std::string>& trial_pages);

}  // namespace wearlab::view
