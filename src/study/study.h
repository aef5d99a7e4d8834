#pragma once
/// Running a whole study: the thread pool, progress display, output files and meta.json.

#include <atomic>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/study_runner.h"
#include "study/study_spec.h"

namespace wearlab::study {

/// One run of a study: a learner (index into the spec's learners) and a 1-based seed index.
struct RunId {
  std::size_t learner = 0;
  int seed = 1;
  bool operator==(const RunId&) const = default;
};

/// How one run is executed: `execute_run`'s signature (the default), or a stand-in that has the
/// run done elsewhere (an MPI rank) and returns its record, the journal at `journal` complete.
using RunFunction = std::function<RunRecord(
    const StudyContext& context, RunId run, const std::filesystem::path& journal,
    const std::atomic<bool>* stop, const std::function<void(const ProposalRecord&)>& on_trial)>;

/// Options of a whole study.
struct StudyOptions {
  std::filesystem::path out_dir;       ///< the output folder
  int jobs = 1;                        ///< worker threads (>= 1)
  bool resume = false;                 ///< continue the journals already in out_dir
  bool force_resume = false;           ///< resume even when the provenance differs (see run_study)
  std::string version = "unknown";     ///< wearlab's version, compared on resume
  std::string git_commit = "unknown";  ///< recorded in meta.json
  const std::atomic<bool>* stop = nullptr;  ///< set to interrupt (Ctrl-C)
  ExternalLearners external_learners;       ///< caller-built learners by spec name (Python)
  /// The runs to do, in the order they start; empty: every run, learner-major. When they are
  /// not every run of the spec (a shard), no CSV is written, only meta.json.
  std::vector<RunId> runs;
  /// Executes one run; empty: `execute_run` on this machine.
  RunFunction run_function;
  /// Keys added to meta.json (e.g. the shard, the MPI ranks), replacing any of the same name.
  nlohmann::json meta_extra = nlohmann::json::object();
};

/// Outcome of `run_study`.
struct StudyOutcome {
  bool complete = false;        ///< every run asked for reached its budget
  std::vector<RunRecord> runs;  ///< in spec order: learner-major, then seed (runs not in
                                ///< `StudyOptions::runs` are left empty and unfinished)
  std::string table;            ///< the comparison table (empty when incomplete)
};

/// The journal of a run in a study folder: out/runs/<label>-seed<seed>.jsonl.
std::filesystem::path journal_path(const std::filesystem::path& out, const StudySpec& spec,
                                   std::size_t learner, int seed);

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
