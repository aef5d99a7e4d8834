// wearlab study: a wear-vs-convergence study (DESIGN.md, "A study's output folder").
#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>
#include <thread>

#include "cli/commands.h"
#include "quick_spec.h"
#include "study/merge.h"
#include "study/mpi_runner.h"
#include "study/shard.h"
#include "study/study.h"
#include "study/study_spec.h"

namespace wearlab::cli {
namespace {

// the one process-wide flag a signal handler may set: Ctrl-C stops the study after each run's
// current trial, with every finished trial kept on disk
std::atomic<bool> interrupted{false};

extern "C" void on_study_interrupt(int) {
  interrupted.store(true);
}

struct StudyCommandOptions {
  std::string spec;
  std::string out;
  int jobs = 0;
  bool resume = false;
  bool force_resume = false;
  bool no_plot = false;
  std::string shard;
  std::vector<std::string> merge;
};

// the tables, where they were written, and the figures
void report(const StudyCommandOptions& o, const std::filesystem::path& out,
            const study::StudyOutcome& outcome) {
  std::cout << outcome.table;
  std::cout << "wrote " << (out / "trials.csv").string()
            << ", servos.csv, runs.csv, summary.csv, meta.json\n";
  if (!o.no_plot && draw_study_figures(out, std::cerr)) {
    std::cout << "figures in " << out.string() << " (SVG, PDF and PNG)\n";
  }
}

// option combinations refused before the spec is read
void check_merge_options(const StudyCommandOptions& o, const std::string& launcher) {
  if (!o.merge.empty() && (!o.shard.empty() || o.resume)) {
    throw std::invalid_argument("--merge takes neither --shard nor --resume");
  }
  if (!o.merge.empty() && !launcher.empty()) {
    throw std::invalid_argument("--merge runs as one process, not under an MPI launcher (" +
                                launcher + ")");
  }
}

// the spec given, else the first shard's for --merge, else the embedded quick study
study::StudySpec load_spec(const StudyCommandOptions& o, const std::filesystem::path& base) {
  if (!o.spec.empty()) return study::load_study_spec(o.spec, base);
  if (!o.merge.empty()) {
    return study::parse_study_spec(study::shard_spec_text(o.merge.front()),
                                   (std::filesystem::path(o.merge.front()) / "spec.toml").string(),
                                   base);
  }
  return study::parse_study_spec(kQuickStudyToml, "studies/quick.toml (embedded)", base);
}

// the output folder and the threads
study::StudyOptions folder_and_jobs(const StudyCommandOptions& o, const study::StudySpec& spec,
                                    const std::string& launcher) {
  study::StudyOptions options;
  options.out_dir = o.out.empty() ? std::filesystem::path("wearlab-out") / spec.name
                                  : std::filesystem::path(o.out);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  // under MPI --jobs is threads per rank, one unless given (ranks are placed one per core)
  options.jobs = o.jobs > 0 ? o.jobs : launcher.empty() ? static_cast<int>(cores) : 1;
  if (o.jobs < 0)
    throw std::invalid_argument("--jobs must be at least 1, got " + std::to_string(o.jobs));
  return options;
}

// --merge: the shard folders combined into the output folder; returns the exit code
int merge(const StudyCommandOptions& o, const study::StudySpec& spec,
          const study::StudyOptions& options) {
  study::MergeOptions merge;
  merge.out_dir = options.out_dir;
  merge.shard_dirs.assign(o.merge.begin(), o.merge.end());
  merge.jobs = options.jobs;
  merge.git_commit = WEARLAB_GIT_COMMIT;
  std::cerr << "wearlab study: merging " << o.merge.size() << " shards of " << spec.name << " -> "
            << options.out_dir.string() << "\n";
  report(o, options.out_dir, study::merge_shards(spec, merge, std::cerr));
  return 0;
}

// resuming, the build's identity, and Ctrl-C stopping the study after each run's current trial
void set_session(const StudyCommandOptions& o, study::StudyOptions& options) {
  if (o.force_resume && !o.resume) throw std::invalid_argument("--force-resume needs --resume");
  options.resume = o.resume;
  options.force_resume = o.force_resume;
  options.version = WEARLAB_VERSION;
  options.git_commit = WEARLAB_GIT_COMMIT;
  options.stop = &interrupted;
  std::signal(SIGINT, on_study_interrupt);
  std::signal(SIGTERM, on_study_interrupt);
}

// "N learners x S seeds, B trials per run[, shard I/N]"
std::string study_size(const StudyCommandOptions& o, const study::StudySpec& spec) {
  return std::to_string(spec.learners.size()) + " learners x " + std::to_string(spec.seeds) +
         " seeds, " + std::to_string(spec.budget) + " trials per run" +
         (o.shard.empty() ? "" : ", shard " + o.shard);
}

// under mpirun/srun: every rank runs this; rank 0 alone prints and writes. Returns the exit code
int run_under_mpi(const StudyCommandOptions& o, const study::StudySpec& spec,
                  const study::StudyOptions& options) {
  const study::MpiSession session;
  if (session.rank() == 0) {
    std::cerr << "wearlab study: " << spec.name << " — " << study_size(o, spec) << ", "
              << session.size() << " MPI ranks x " << options.jobs << " threads -> "
              << options.out_dir.string() << "\n";
  }
  const study::StudyOutcome outcome = study::run_study_mpi(session, spec, options, std::cerr);
  const int exit_code = session.rank() != 0 || outcome.complete ? 0 : 130;
  if (session.rank() != 0 || !outcome.complete) return exit_code;
  if (!o.shard.empty()) {
    std::cout << "shard " << o.shard << " done in " << options.out_dir.string() << "\n";
  } else {
    report(o, options.out_dir, outcome);
  }
  return exit_code;
}

// the thread pool of this process; returns the exit code (130: interrupted)
int run_here(const StudyCommandOptions& o, const study::StudySpec& spec,
             const study::StudyOptions& options) {
  std::cerr << "wearlab study: " << spec.name << " — " << study_size(o, spec) << ", "
            << options.jobs << " jobs -> " << options.out_dir.string() << "\n";
  const study::StudyOutcome outcome = study::run_study(spec, options, std::cerr);
  if (!outcome.complete) return 130;
  if (!o.shard.empty()) {
    std::cout << "shard " << o.shard << " done in " << options.out_dir.string()
              << " (combine every shard with wearlab study --out DIR --merge SHARD_DIR...)\n";
    return 0;
  }
  report(o, options.out_dir, outcome);
  return 0;
}

}  // namespace

void add_study_command(CLI::App& root, CommandStatus& status) {
  auto o = std::make_shared<StudyCommandOptions>();
  CLI::App* cmd = root.add_subcommand(
      "study", "run a study: learners x seeds x trial budget, in parallel, resumable");
  cmd->add_option("spec", o->spec, "study spec (TOML); default: the embedded studies/quick.toml");
  cmd->add_option("--out", o->out, "output folder (default: wearlab-out/<study name>)");
  cmd->add_option("--jobs", o->jobs,
                  "worker threads (default: all cores; under mpirun: threads per rank, default 1)");
  cmd->add_flag("--resume", o->resume, "continue the study already in the output folder");
  cmd->add_flag("--force-resume", o->force_resume,
                "with --resume: continue even when the inputs or the wearlab binary changed "
                "(recorded in provenance.json)");
  cmd->add_flag("--no-plot", o->no_plot, "do not draw the figures at the end");
  cmd->add_option("--shard", o->shard,
                  "run only the I-th of N disjoint slices of the runs (I/N, for job arrays; "
                  "combine with --merge)");
  cmd->add_option(
         "--merge", o->merge,
         "combine the finished shard folders given into --out (SPEC: theirs, when not given)")
      ->expected(1, -1);
  cmd->callback([o, &status] {
    const std::filesystem::path base = data_dir();
    const std::string launcher = study::mpi_launcher_variable();
    check_merge_options(*o, launcher);
    const study::StudySpec spec = load_spec(*o, base);
    study::StudyOptions options = folder_and_jobs(*o, spec, launcher);
    if (!o->merge.empty()) {
      status.exit_code = merge(*o, spec, options);
      return;
    }
    if (!o->shard.empty()) study::select_shard(spec, study::parse_shard(o->shard), options);
    set_session(*o, options);
    status.exit_code =
        launcher.empty() ? run_here(*o, spec, options) : run_under_mpi(*o, spec, options);
  });
}

}  // namespace wearlab::cli
