#include "study/study.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "aibo/sim/trial.h"
#include "aibo/walk/gait_genes.h"
#include "deal/learner_factory.h"
#include "deal/random.h"
#include "study/folder_lock.h"
#include "study/journal.h"
#include "study/study_runner.h"
#include "study/study_spec.h"
#include "study_test_support.h"

namespace wearlab::study {
namespace {

namespace fs = std::filesystem;

using testing::count_lines;
using testing::kTinySpec;
using testing::slurp;
using testing::wait_for_journal_lines;

fs::path tmp(const std::string& name) {
  const fs::path p = fs::path(WEARLAB_TEST_TMP) / "study_runner" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

StudyOutcome run_tiny(const fs::path& out, int jobs) {
  const StudySpec spec = parse_study_spec(kTinySpec, "tiny.toml", WEARLAB_DATA_DIR);
  StudyOptions options;
  options.out_dir = out;
  options.jobs = jobs;
  std::ostringstream log;
  return run_study(spec, options, log);
}

const std::array<const char*, 4> kCsvFiles = {"trials.csv", "servos.csv", "runs.csv",
                                              "summary.csv"};

// the tiny study run once with two jobs, shared by the tests that only read it
class TinyStudy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // ctest runs each test in its own process, possibly at the same time: one folder each
    out_ = new fs::path(tmp("shared-" + std::to_string(getpid())));
    outcome_ = new StudyOutcome(run_tiny(*out_, 2));
  }
  static void TearDownTestSuite() {
    delete out_;
    delete outcome_;
  }
  static fs::path* out_;
  static StudyOutcome* outcome_;
};
fs::path* TinyStudy::out_ = nullptr;
StudyOutcome* TinyStudy::outcome_ = nullptr;

// every output file is written, with one row per proposal, per trial x servo, per run and
// target, per learner and target
TEST_F(TinyStudy, WritesEveryFile) {
  const fs::path& out = *out_;
  const StudyOutcome& outcome = *outcome_;
  ASSERT_TRUE(outcome.complete);
  int proposals = 0;
  int trials = 0;
  for (const RunRecord& run : outcome.runs) {
    proposals += static_cast<int>(run.proposals.size());
    for (const ProposalRecord& p : run.proposals) trials += p.trial ? 1 : 0;
  }
  EXPECT_EQ(trials, 4 * 5);
  EXPECT_EQ(count_lines(slurp(out / "trials.csv")), 1 + proposals);
  EXPECT_EQ(count_lines(slurp(out / "servos.csv")), 1 + 12 * trials);
  EXPECT_EQ(count_lines(slurp(out / "runs.csv")), 1 + 4 * 4);  // the four default targets
  EXPECT_EQ(count_lines(slurp(out / "summary.csv")), 1 + 2 * 4);
  EXPECT_NE(slurp(out / "meta.json").find("\"spec_sha256\""), std::string::npos);

  // pandas reads the tables with the columns of DESIGN.md (skipped where pandas is missing)
  if (fs::exists("/usr/bin/python3")) {
    const std::string command = std::string("/usr/bin/python3 ") + WEARLAB_DATA_DIR +
                                "/studies/check_csv.py " + out.string() + " --runs 4 > /dev/null";
    const int raw = std::system(command.c_str());
    const int code = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    EXPECT_TRUE(code == 0 || code == 77) << "check_csv.py exit code " << code;
  }
}

// a run's first trial carries the plausibility measures of the same trial walked by hand: the
// same genes, the conditions drawn from the run's seed, an unworn bank; trials.csv names them
TEST_F(TinyStudy, TrialCarriesThePlausibilityOfItsWalk) {
  const StudySpec spec = parse_study_spec(kTinySpec, "tiny.toml", WEARLAB_DATA_DIR);
  const StudyContext context(spec);
  const RunRecord& run = outcome_->runs.at(1);
  const ProposalRecord& first = run.proposals.at(0);
  ASSERT_EQ(first.trial, 1);
  ASSERT_TRUE(first.plausibility.has_value());
  deal::Rng noise(deal::derive_seed(context.run_seed(run.seed), "trial-1"));
  const aibo::TrialConditions conditions =
      aibo::draw_conditions(spec.noise, context.protocol().laps, noise);
  wear::ServoBank bank(context.robot().servo_table());
  const aibo::TrialResult by_hand = aibo::run_trial(
      context.robot(), aibo::GaitGenes::from_vector(first.genes), context.protocol(), conditions,
      bank, spec.wear_feedback ? aibo::WearFeedback::kOn : aibo::WearFeedback::kOff);
  EXPECT_EQ(first.speed_cm_s, by_hand.speed_cm_s);
  int measures = 0;
  aibo::visit_plausibility(by_hand.plausibility, [&](const char* key, const auto& value) {
    ++measures;
    aibo::visit_plausibility(*first.plausibility, [&](const char* k, const auto& recorded) {
      if (std::string_view(k) == key) {
        EXPECT_EQ(recorded, value) << key;
      }
    });
  });
  EXPECT_EQ(measures, 14);
  EXPECT_GT(first.plausibility->joint_speed_max_rad_s, 0.0);
  const std::string trials = slurp(*out_ / "trials.csv");
  EXPECT_NE(trials.substr(0, trials.find('\n')).find(",stance_contact_fraction_min,"),
            std::string::npos);
}

// [search] narrows the learners' box: the context's space carries the limits (steps within
// half the new width), and every proposal of a run, walked or not, lies inside them
TEST(StudyRunner, SearchLimitsKeepEveryProposalInsideTheNarrowedBox) {
  const std::string text =
      std::string(kTinySpec) + "[search]\ng09 = [2.3, 2.5]\ng10 = [12.0, 13.3]\n";
  const StudySpec spec = parse_study_spec(text, "tiny.toml", WEARLAB_DATA_DIR);
  const StudyContext context(spec);
  EXPECT_EQ(context.space().lower[8], 2.3);
  EXPECT_EQ(context.space().upper[8], 2.5);
  EXPECT_EQ(context.space().lower[9], 12.0);
  EXPECT_EQ(context.space().upper[9], 13.3);
  const aibo::GeneSearchSpace safe = aibo::gene_search_space();
  EXPECT_EQ(context.space().step[8], std::min(safe.initial_step[8], 0.5 * (2.5 - 2.3)));
  EXPECT_EQ(context.space().step[9], std::min(safe.initial_step[9], 0.5 * (13.3 - 12.0)));
  EXPECT_EQ(context.space().lower[0], safe.lower[0]);  // the other genes keep their safe box
  EXPECT_EQ(context.space().upper[0], safe.upper[0]);

  StudyOptions options;
  options.out_dir = tmp("search-limits-" + std::to_string(getpid()));
  options.jobs = 2;
  std::ostringstream log;
  const StudyOutcome outcome = run_study(spec, options, log);
  ASSERT_TRUE(outcome.complete);
  int proposals = 0;
  bool moved = false;
  for (const RunRecord& run : outcome.runs) {
    for (const ProposalRecord& p : run.proposals) {
      ++proposals;
      EXPECT_GE(p.genes[8], 2.3);
      EXPECT_LE(p.genes[8], 2.5);
      EXPECT_GE(p.genes[9], 12.0);
      EXPECT_LE(p.genes[9], 13.3);
      moved = moved || p.genes[8] != run.proposals.front().genes[8];
    }
  }
  EXPECT_GE(proposals, 4 * 5);
  EXPECT_TRUE(moved) << "no proposal searched g09 inside its narrowed range";
}

// the CSVs are byte-identical whatever the number of threads
TEST_F(TinyStudy, CsvBytesDoNotDependOnJobs) {
  const fs::path one = tmp("jobs1-" + std::to_string(getpid()));
  run_tiny(one, 1);
  for (const char* f : kCsvFiles) EXPECT_EQ(slurp(one / f), slurp(*out_ / f)) << f;
}

// a rejected candidate has no trial index and adds no wear; a walked one always adds some
TEST_F(TinyStudy, RejectedCandidatesAddNoWear) {
  int rejected = 0;
  for (const RunRecord& run : outcome_->runs) {
    double life_sum = 0.0;
    double life_max = 0.0;
    for (const ProposalRecord& p : run.proposals) {
      if (p.trial) {
        EXPECT_GT(p.life_used_sum, life_sum);
        EXPECT_GE(p.life_used_max, life_max);
      } else {
        ++rejected;
        EXPECT_FALSE(p.rejected_reason.empty());
        EXPECT_EQ(p.life_used_sum, life_sum);
        EXPECT_EQ(p.life_used_max, life_max);
      }
      life_sum = p.life_used_sum;
      life_max = p.life_used_max;
    }
  }
  EXPECT_GT(rejected, 0) << "DEAL's divergent threshold rejected nothing in the tiny study";
}

// a study killed with SIGKILL mid-run and resumed gives exactly the CSVs of an uninterrupted run
TEST_F(TinyStudy, KilledStudyResumesToTheSameBytes) {
  const fs::path& whole = *out_;

  const fs::path dir = tmp("killed");
  const fs::path spec = dir / "tiny.toml";
  std::ofstream(spec) << kTinySpec;
  const fs::path out = dir / "out";
  const std::string args =
      std::string(" study ") + spec.string() + " --out " + out.string() + " --jobs 2 --no-plot";

  // start, wait for the first journalled trials, then kill -9
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    execl(WEARLAB_BINARY, WEARLAB_BINARY, "study", spec.c_str(), "--out", out.c_str(), "--jobs",
          "2", "--no-plot", static_cast<char*>(nullptr));
    _exit(127);
  }
  const bool journalled = wait_for_journal_lines(out, 3);
  kill(pid, SIGKILL);
  int wstatus = 0;
  waitpid(pid, &wstatus, 0);
  ASSERT_TRUE(journalled) << "the study journalled no trial within the deadline";
  EXPECT_FALSE(fs::exists(out / "summary.csv")) << "the study finished before it was killed";

  const std::string resume = std::string(WEARLAB_BINARY) + args + " --resume > /dev/null 2>&1";
  ASSERT_EQ(std::system(resume.c_str()), 0);
  for (const char* f : kCsvFiles) EXPECT_EQ(slurp(whole / f), slurp(out / f)) << f;
}

// a bad learner setting fails before any trial, naming file:line, the learner and the setting,
// and leaves no journal behind
TEST(StudyRunner, BadSettingFailsBeforeAnyTrialNamingLine) {
  const fs::path out = tmp("bad");
  const StudySpec spec =
      parse_study_spec("[study]\nseeds = 1\n[[learner]]\nname = \"ga\"\nsettings = { warp = 2 }\n",
                       "bad.toml", WEARLAB_DATA_DIR);
  StudyOptions options;
  options.out_dir = out / "o";
  std::ostringstream log;
  try {
    run_study(spec, options, log);
    FAIL() << "an unknown setting was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bad.toml:3: key 'learner[0]'"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("warp"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out / "o" / "runs"));
}

// a folder prepared by a session stopped before its first trial, with an empty journal for
// `label`: resuming it replays nothing, so each test below costs no trial
StudyOptions stopped_options(const fs::path& out, const std::atomic<bool>* stop) {
  StudyOptions options;
  options.out_dir = out;
  options.jobs = 1;
  options.stop = stop;
  return options;
}

// one hill-climbing run whose servo table is a copy in `dir`
StudySpec one_run_spec(const fs::path& dir) {
  fs::copy_file(fs::path(WEARLAB_DATA_DIR) / "robots/aibo_ers7/servos.toml", dir / "servos.toml");
  const std::string text = R"(
[study]
name = "one"
seeds = 1
budget = 3
population = 3
[protocol]
laps = 1
box_gap_m = 0.9
[[learner]]
name = "hill-climbing"
[robot]
servos = ")" + (dir / "servos.toml").string() +
                           "\"\n";
  return parse_study_spec(text, "one.toml", WEARLAB_DATA_DIR);
}

// resuming after the servo table changed is refused with the change listed and nothing written;
// --force-resume continues and records what changed in provenance.json
TEST(StudyRunner, ResumeRefusesChangedInputsUnlessForced) {
  const fs::path dir = tmp("provenance");
  const std::atomic<bool> stop{true};
  const StudySpec spec = one_run_spec(dir);
  std::ostringstream log;
  const fs::path out = dir / "out";
  EXPECT_FALSE(run_study(spec, stopped_options(out, &stop), log).complete);
  ASSERT_TRUE(fs::exists(out / "provenance.json"));
  std::ofstream(out / "runs" / "hill-climbing-seed1.jsonl").close();
  std::ofstream(dir / "servos.toml", std::ios::app) << "# an edit\n";

  const std::string recorded = slurp(out / "provenance.json");
  StudyOptions options = stopped_options(out, &stop);
  options.resume = true;
  try {
    run_study(spec, options, log);
    FAIL() << "a changed servo table was resumed";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("inputs.servos: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--force-resume"), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp(out / "provenance.json"), recorded);

  options.force_resume = true;
  run_study(spec, options, log);
  EXPECT_NE(slurp(out / "provenance.json").find("forced_resumes"), std::string::npos);
  options.force_resume = false;
  EXPECT_NO_THROW(run_study(spec, options, log))
      << "the forced session's inputs are the new record";
}

// a study stopped before it starts (a merge's replay) replays its journals and walks no new
// trial: a journal one trial short stays as it is and its run unfinished
TEST(StudyRunner, StudyStoppedBeforeItStartsWalksNoNewTrial) {
  const fs::path dir = tmp("stopped-before");
  const StudySpec spec = one_run_spec(dir);
  std::ostringstream log;
  const fs::path out = dir / "out";
  const std::atomic<bool> go{false};
  ASSERT_TRUE(run_study(spec, stopped_options(out, &go), log).complete);
  const fs::path journal = out / "runs" / "hill-climbing-seed1.jsonl";
  std::string text = slurp(journal);
  text.erase(text.rfind('\n', text.size() - 2) + 1);
  std::ofstream(journal, std::ios::binary) << text;
  const std::atomic<bool> stop{true};
  StudyOptions options = stopped_options(out, &stop);
  options.resume = true;
  const StudyOutcome outcome = run_study(spec, options, log);
  EXPECT_FALSE(outcome.complete);
  EXPECT_EQ(slurp(journal), text);
}

// a corrupt journal line before the last stops a resume naming file:line, with nothing written
TEST(StudyRunner, CorruptJournalLineStopsResumeNamingFileAndLine) {
  const fs::path dir = tmp("corrupt");
  const std::atomic<bool> stop{true};
  const StudySpec spec = one_run_spec(dir);
  std::ostringstream log;
  const fs::path out = dir / "out";
  run_study(spec, stopped_options(out, &stop), log);
  const fs::path journal = out / "runs" / "hill-climbing-seed1.jsonl";
  std::ofstream(journal) << "{\"candidate\": 0}\nnot json\n";
  const auto before = fs::last_write_time(out / "spec.toml");
  StudyOptions options = stopped_options(out, &stop);
  options.resume = true;
  try {
    run_study(spec, options, log);
    FAIL() << "a corrupt journal was resumed";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(journal.string() + ":1:"), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp(journal), "{\"candidate\": 0}\nnot json\n");
  EXPECT_EQ(fs::last_write_time(out / "spec.toml"), before);
}

// while one process owns the output folder, a second is refused naming the owner's pid
TEST(StudyRunner, SecondProcessOnAFolderIsRefused) {
  const fs::path out = tmp("locked");
  const FolderLock held(out);
  try {
    run_tiny(out, 1);
    FAIL() << "a held folder was used";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pid " + std::to_string(getpid())), std::string::npos)
        << e.what();
  }
}

// a run that fails (here: its journal disagrees with its learner) stops the others after their
// current trial, even with an interrupt flag given, and the error names the failing run
TEST(StudyRunner, FailingRunStopsTheOthersWithinOneTrial) {
  const fs::path dir = tmp("failing");
  const StudySpec spec = parse_study_spec(
      "[study]\nname = \"f\"\nseeds = 1\nbudget = 40\npopulation = 3\n[protocol]\nlaps = "
      "1\nbox_gap_m = 0.9\n"
      "[[learner]]\nname = \"hill-climbing\"\n[[learner]]\nname = \"random-search\"\n",
      "f.toml", WEARLAB_DATA_DIR);
  const fs::path out = dir / "out";
  fs::create_directories(out / "runs");
  ProposalRecord wrong;
  wrong.origin = "initial";
  wrong.rejected_reason = "rejected";
  wrong.genes = Eigen::VectorXd::Zero(20);
  std::ofstream(out / "runs" / "random-search-seed1.jsonl")
      << journal_line(wrong, wear::ServoBankState{}) << "\n";
  const std::atomic<bool> interrupt{false};
  StudyOptions options = stopped_options(out, &interrupt);
  options.jobs = 2;
  options.resume = true;
  std::ostringstream log;
  try {
    run_study(spec, options, log);
    FAIL() << "a disagreeing journal was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("run random-search seed 1 failed"), std::string::npos)
        << e.what();
  }
  const std::string other = slurp(out / "runs" / "hill-climbing-seed1.jsonl");
  EXPECT_LE(count_lines(other), 2) << "the other run went on after the failure";
}

// a phase's name (the journal's and trials.csv's) reads back to the phase; any other name is
// refused naming it and the expected ones
TEST(StudyRunner, StudyPhaseNamesReadBackAndOtherNamesAreRefused) {
  EXPECT_EQ(study_phase_name(StudyPhase::kHistory), "history");
  EXPECT_EQ(study_phase_name(StudyPhase::kLearning), "learning");
  for (const StudyPhase phase : {StudyPhase::kHistory, StudyPhase::kLearning}) {
    EXPECT_EQ(parse_study_phase(study_phase_name(phase)), phase);
  }
  try {
    parse_study_phase("History");
    FAIL() << "a phase 'History' was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'History'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("history or learning"), std::string::npos) << e.what();
  }
}

// without --resume a folder that holds a study is refused rather than overwritten
TEST(StudyRunner, RefusesToOverwriteWithoutResume) {
  const fs::path out = tmp("twice");
  fs::create_directories(out / "runs");
  std::ofstream(out / "runs" / "deal-seed1.jsonl") << "{}\n";
  EXPECT_THROW(run_tiny(out, 2), std::invalid_argument);
}

// DEAL with its history paid for: a GA walks 4 trials, then DEAL continues from the GA's final
// population with their known speeds; nothing the GA walked is walked again, and the incumbent
// carries over the switch (neither its measured nor its true speed drops)
TEST(StudyRunner, FirstPhaseDealContinuesWithoutRewalkOrReset) {
  const StudySpec spec = parse_study_spec(R"(
[study]
name = "phase"
seed = 5
seeds = 1
budget = 7
population = 3
rest_s = 5.0
[protocol]
laps = 1
box_gap_m = 0.9
[history]
first_phase_trials = 4
[[learner]]
name = "deal"
history = "first-phase"
)",
                                          "phase.toml", WEARLAB_DATA_DIR);
  const StudyContext context(spec);
  const fs::path journal = tmp("first-phase") / "deal-seed1.jsonl";
  const RunRecord run = execute_run(context, 0, 1, journal, nullptr);
  ASSERT_TRUE(run.finished);
  std::vector<const ProposalRecord*> history;
  const ProposalRecord* first_learning = nullptr;
  for (const ProposalRecord& p : run.proposals) {
    if (p.phase == StudyPhase::kHistory && p.trial) history.push_back(&p);
    if (p.phase == StudyPhase::kLearning && first_learning == nullptr) first_learning = &p;
  }
  ASSERT_EQ(history.size(), 4u);
  ASSERT_NE(first_learning, nullptr);
  EXPECT_NE(first_learning->origin, "initial");
  for (const ProposalRecord* h : history) {
    EXPECT_FALSE((h->genes.array() == first_learning->genes.array()).all())
        << "DEAL re-walks the first phase's trial " << *h->trial;
  }
  const ProposalRecord& last_history = *history.back();
  EXPECT_GE(first_learning->best_speed_cm_s, last_history.best_speed_cm_s);
  EXPECT_GE(first_learning->best_true_speed_cm_s, last_history.best_true_speed_cm_s);
  // the learning phase spends exactly the rest of the budget
  int trials = 0;
  for (const ProposalRecord& p : run.proposals) trials += p.trial ? 1 : 0;
  EXPECT_EQ(trials, 7);
}

// a wear-aware DEAL is told each trial's life used: its wear screen rejects children, and the
// journal replays to the same screening (the costs told on replay are the ones told live)
TEST(StudyRunner, WearAwareDealIsToldTheLifeEachTrialUsed) {
  const StudySpec spec = parse_study_spec(R"(
[study]
name = "wear"
seed = 5
seeds = 1
budget = 9
population = 3
rest_s = 5.0
[protocol]
laps = 1
box_gap_m = 0.9
[[learner]]
name = "deal-wear"
settings = { wear_min_trials = 3, wear_neighbours = 1, diversity_reference = 1 }
)",
                                          "wear.toml", WEARLAB_DATA_DIR);
  const StudyContext context(spec);
  const fs::path journal = tmp("deal-wear") / "deal-wear-seed1.jsonl";
  const RunRecord run = execute_run(context, 0, 1, journal, nullptr);
  ASSERT_TRUE(run.finished);
  int wear_rejections = 0;
  for (const ProposalRecord& p : run.proposals) {
    wear_rejections += p.rejected_reason.rfind("wear screen", 0) == 0 ? 1 : 0;
  }
  EXPECT_GT(wear_rejections, 0);
  const RunRecord replayed = execute_run(context, 0, 1, journal, nullptr);
  ASSERT_EQ(replayed.proposals.size(), run.proposals.size());
  for (std::size_t i = 0; i < run.proposals.size(); ++i) {
    EXPECT_EQ(replayed.proposals[i].rejected_reason, run.proposals[i].rejected_reason) << i;
  }
}

// an external learner that is the factory's random search, built by the caller, walks exactly
// the factory learner's run: the same initial population, proposals, noise and wear
TEST(StudyRunner, ExternalLearnerRunsOnTheFactoryLearnersTerms) {
  StudySpec spec = parse_study_spec(R"(
[study]
name = "external"
seed = 5
seeds = 1
budget = 5
population = 2
rest_s = 5.0
[protocol]
laps = 1
box_gap_m = 0.9
[[learner]]
name = "random-search"
)",
                                    "external.toml", WEARLAB_DATA_DIR);
  // the caller's learner joins the parsed spec, as wearlab.run_with adds it (the spec file's
  // parser knows only the factory's names)
  LearnerEntry entry;
  entry.name = "mine";
  entry.label = "mine";
  spec.learners.push_back(entry);
  int built = 0;
  ExternalLearners external;
  external["mine"] = [&built](const deal::SearchSpace& space,
                              const std::vector<Eigen::VectorXd>& population, std::uint64_t seed) {
    ++built;
    return deal::make_learner("random-search", {}, space, population, seed);
  };
  const StudyContext context(spec, external);
  const fs::path dir = tmp("external");
  const RunRecord factory = execute_run(context, 0, 1, dir / "random-search-seed1.jsonl", nullptr);
  const RunRecord mine = execute_run(context, 1, 1, dir / "mine-seed1.jsonl", nullptr);
  EXPECT_EQ(built, 1);
  ASSERT_TRUE(mine.finished);
  ASSERT_EQ(mine.proposals.size(), factory.proposals.size());
  for (std::size_t i = 0; i < mine.proposals.size(); ++i) {
    EXPECT_TRUE((mine.proposals[i].genes.array() == factory.proposals[i].genes.array()).all()) << i;
    EXPECT_EQ(mine.proposals[i].speed_cm_s, factory.proposals[i].speed_cm_s) << i;
    EXPECT_EQ(mine.proposals[i].life_used_max, factory.proposals[i].life_used_max) << i;
  }
  // without the caller's learner the spec's unknown name fails before any trial
  EXPECT_THROW(StudyContext{spec}, std::invalid_argument);
}

}  // namespace
}  // namespace wearlab::study
