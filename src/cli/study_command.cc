// wearlab study: a wear-vs-convergence study (DESIGN.md, "A study's output folder").
#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>
#include <thread>

#include "cli/commands.h"
#include "quick_spec.h"
#include "study/study.h"
#include "study/study_spec.h"

namespace wearlab::cli {
namespace {

// the one process-wide flag a signal handler may set: Ctrl-C stops the study after each run's
// current trial, with every finished trial kept on disk
std::atomic<bool> interrupted{false};

extern "C" void on_study_interrupt(int) { interrupted.store(true); }

struct StudyCommandOptions {
  std::string spec;
  std::string out;
  int jobs = 0;
  bool resume = false;
  bool force_resume = false;
  bool no_plot = false;
};

}  // namespace

void add_study_command(CLI::App& root, CommandStatus& status) {
  auto o = std::make_shared<StudyCommandOptions>();
  CLI::App* cmd = root.add_subcommand("study", "run a study: learners x seeds x trial budget, in parallel, resumable");
  cmd->add_option("spec", o->spec, "study spec (TOML); default: the embedded studies/quick.toml");
  cmd->add_option("--out", o->out, "output folder (default: wearlab-out/<study name>)");
  cmd->add_option("--jobs", o->jobs, "worker threads (default: all cores)");
  cmd->add_flag("--resume", o->resume, "continue the study already in the output folder");
  cmd->add_flag("--force-resume", o->force_resume,
                "with --resume: continue even when the inputs or the wearlab binary changed (recorded in provenance.json)");
  cmd->add_flag("--no-plot", o->no_plot, "do not draw the figures at the end");
  cmd->callback([o, &status] {
    const std::filesystem::path base = data_dir();
    const study::StudySpec spec =
        o->spec.empty() ? study::parse_study_spec(kQuickStudyToml, "studies/quick.toml (embedded)", base)
                        : study::load_study_spec(o->spec, base);
    study::StudyOptions options;
    options.out_dir = o->out.empty() ? std::filesystem::path("wearlab-out") / spec.name : std::filesystem::path(o->out);
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    options.jobs = o->jobs > 0 ? o->jobs : static_cast<int>(cores);
    if (o->jobs < 0) throw std::invalid_argument("--jobs must be at least 1, got " + std::to_string(o->jobs));
    if (o->force_resume && !o->resume) throw std::invalid_argument("--force-resume needs --resume");
    options.resume = o->resume;
    options.force_resume = o->force_resume;
    options.version = WEARLAB_VERSION;
    options.git_commit = WEARLAB_GIT_COMMIT;
    options.stop = &interrupted;
    std::signal(SIGINT, on_study_interrupt);
    std::signal(SIGTERM, on_study_interrupt);

    std::cerr << "wearlab study: " << spec.name << " — " << spec.learners.size() << " learners x "
              << spec.seeds << " seeds, " << spec.budget << " trials per run, " << options.jobs
              << " jobs -> " << options.out_dir.string() << "\n";
    const study::StudyOutcome outcome = study::run_study(spec, options, std::cerr);
    if (!outcome.complete) {
      status.exit_code = 130;
      return;
    }
    std::cout << outcome.table;
    std::cout << "wrote " << (options.out_dir / "trials.csv").string() << ", servos.csv, runs.csv, summary.csv, meta.json\n";
    if (!o->no_plot && draw_study_figures(options.out_dir, std::cerr)) {
      std::cout << "figures in " << options.out_dir.string() << " (SVG, PDF and PNG)\n";
    }
    status.exit_code = 0;
  });
}

}  // namespace wearlab::cli
