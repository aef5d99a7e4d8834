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
  bool force_resume = false;       ///< resume even when the provenance differs (see run_study)
  std::string version = "unknown";     ///< wearlab's version, compared on resume
  std::string git_commit = "unknown";  ///< recorded in meta.json
  const std::atomic<bool>* stop = nullptr;  ///< set to interrupt (Ctrl-C)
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
/// One process owns out_dir at a time (a FolderLock on out_dir/lock).
/// Throws std::invalid_argument, before any trial and with nothing in out_dir changed, for a bad
/// spec; when another process holds the folder; when out_dir already holds journals and `resume`
/// is false; when the provenance recorded in out_dir/provenance.json (resume_provenance) differs
/// from this session's and `force_resume` is false (the message lists every change); and for a
/// journal line other than a torn last one that does not parse (naming file:line). When a run
/// fails, the other runs stop after their current trial and the error names the run.
StudyOutcome run_study(const StudySpec& spec, const StudyOptions& options, std::ostream& log);

}  // namespace wearlab::study
