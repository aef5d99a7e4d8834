#pragma once
/// Running a whole study: the thread pool, progress display, output files and meta.json.

#include <atomic>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "study/study_runner.h"
#include "study/study_spec.h"

namespace wearlab::study {

/// Options of a whole study.
struct StudyOptions {
  std::filesystem::path out_dir;   ///< the output folder
  int jobs = 1;                    ///< worker threads (>= 1)
  bool resume = false;             ///< continue the journals already in out_dir
  std::string git_commit = "unknown";  ///< recorded in meta.json
  const std::atomic<bool>* stop = nullptr;  ///< set to interrupt (Ctrl-C)
  ExternalLearners external_learners;      ///< caller-built learners by spec name (Python)
};

/// Outcome of `run_study`.
struct StudyOutcome {
  bool complete = false;           ///< every run reached its budget
  std::vector<RunRecord> runs;     ///< in spec order: learner-major, then seed
  std::string table;               ///< the comparison table (empty when incomplete)
};

/// Runs every run of the study on `options.jobs` threads and writes the output folder
/// (DESIGN.md): trials.csv, servos.csv, runs.csv, summary.csv, meta.json. The CSVs depend only
/// on the spec. Progress goes to `log` (a live line on a terminal, plain lines otherwise).
/// Throws std::invalid_argument for a bad spec (before any trial), and when out_dir already
/// holds journals and `resume` is false.
StudyOutcome run_study(const StudySpec& spec, const StudyOptions& options, std::ostream& log);

}  // namespace wearlab::study
