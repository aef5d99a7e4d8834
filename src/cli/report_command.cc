// wearlab report: a study's output folder as one self-contained HTML page, with viewer pages of
// each run's best trial when --trials is given.
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "aibo/sim/simulated_robot.h"
#include "aibo/sim/trial.h"
#include "cli/command_core.h"
#include "cli/commands.h"
#include "deal/random.h"
#include "study/output_files.h"
#include "study/study_spec.h"
#include "view/report_page.h"
#include "wear/servo_bank.h"

namespace wearlab::cli {
namespace {

struct ReportOptions {
  std::string dir;
  std::string out;
  bool trials = false;
};

// a file name for a run's page: letters, digits, '.', '_', '-' kept, anything else '_'
std::string run_file_stem(const view::BestTrial& b) {
  std::string stem = b.learner + "-seed" + b.seed;
  for (char& c : stem) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '_' || c == '-';
    if (!safe) c = '_';
  }
  return stem;
}

// walks each run's best genes again on a new robot, under the conditions its run seed draws,
// and writes the trace and its viewer page to `trials_dir`; returns the pages' hrefs
std::vector<std::string> write_best_trial_pages(const std::filesystem::path& study_dir,
                                                const std::vector<view::BestTrial>& runs,
                                                const std::filesystem::path& trials_dir) {
  const study::StudySpec spec = study::load_study_spec(study_dir / "spec.toml", data_dir());
  aibo::SimulatorParams params;
  if (!spec.params.empty()) params = aibo::load_simulator_params(spec.params);
  const aibo::SimulatedRobotModel robot(spec.urdf, spec.servos, params);
  std::filesystem::create_directories(trials_dir);
  std::vector<std::string> hrefs;
  for (const view::BestTrial& b : runs) {
    Eigen::VectorXd genes(aibo::kGeneCount);
    for (int g = 0; g < aibo::kGeneCount; ++g) genes[g] = b.genes[g];
    deal::Rng rng(deal::derive_seed(b.run_seed, "trial"));
    const aibo::TrialConditions conditions =
        aibo::draw_conditions(spec.noise, spec.protocol.laps, rng);
    wear::ServoBank bank(robot.servo_table());
    std::vector<aibo::TraceFrame> trace;
    const aibo::TrialResult result = aibo::run_trial(
        robot, aibo::GaitGenes::from_vector(genes), spec.protocol, conditions, bank,
        spec.wear_feedback ? aibo::WearFeedback::kOn : aibo::WearFeedback::kOff, &trace);
    const std::string stem = run_file_stem(b);
    const std::filesystem::path csv = trials_dir / (stem + ".trace.csv");
    aibo::write_trace_csv(csv, trace);
    write_trial_page(csv, trials_dir / (stem + ".html"), spec.urdf.string(), spec.protocol.course,
                     trial_json(result),
                     "wearlab study " + spec.name + ": best trial of " + b.learner + " seed " +
                         b.seed + " (trial " + std::to_string(b.trial) +
                         ", walked again on a new robot)");
    hrefs.push_back(trials_dir.filename().string() + "/" + stem + ".html");
    std::cerr << "wearlab report: " << b.learner << " seed " << b.seed << ": " << result.speed_cm_s
              << " cm/s -> " << (trials_dir / (stem + ".html")).string() << "\n";
  }
  return hrefs;
}

}  // namespace

void add_report_command(CLI::App& root, CommandStatus& status) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* cmd = root.add_subcommand("report",
                                      "write a study's output folder as one self-contained HTML "
                                      "page (tables, figures, spec, meta)");
  cmd->add_option("dir", o->dir, "the study's output folder (wearlab study --out)")->required();
  cmd->add_option("--out", o->out, "the HTML page to write (default: DIR/report.html)");
  cmd->add_flag(
      "--trials", o->trials,
      "also walk each run's best gait again and write its viewer page into trials/ next to the "
      "report, linked from the runs table (about 2 s per run)");
  cmd->callback([o, &status] {
    if (o->trials) require_viewer();
    const std::filesystem::path dir(o->dir);
    const std::filesystem::path out =
        o->out.empty() ? dir / "report.html" : std::filesystem::path(o->out);
    const view::StudyFolder study = view::read_study_folder(dir);
    const std::vector<view::BestTrial> runs = view::best_trials(study);
    std::vector<std::string> pages(runs.size());
    if (o->trials) pages = write_best_trial_pages(dir, runs, out.parent_path() / "trials");
    study::write_file_atomically(out, view::report_page_html(study, runs, pages));
    std::cout << "wrote " << out.string() << " (" << study.figures.size() << " figures, "
              << runs.size() << " runs"
              << (o->trials ? ", each with its best trial's viewer page" : "") << ")\n";
    status.exit_code = 0;
  });
}

}  // namespace wearlab::cli
