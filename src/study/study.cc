#include "study/study.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <ctime>
#include <exception>
#include <fstream>
#include <iomanip>
#include <map>
#include <mutex>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "study/folder_lock.h"
#include "study/journal.h"
#include "study/output_files.h"
#include "study/provenance.h"
#include "study/resume_provenance.h"
#include "study/study_report.h"

namespace wearlab::study {
namespace {

using Clock = std::chrono::steady_clock;

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  std::ostringstream out;
  if (s >= 3600)
    out << s / 3600 << "h" << std::setw(2) << std::setfill('0') << (s % 3600) / 60 << "m";
  else if (s >= 60)
    out << s / 60 << "m" << std::setw(2) << std::setfill('0') << s % 60 << "s";
  else
    out << s << "s";
  return out.str();
}

// indices into the learner-major list of runs, in the order they start; every run when `runs`
// is empty
std::vector<std::size_t> run_order(const StudySpec& spec, const std::vector<RunId>& runs) {
  const std::size_t count = spec.learners.size() * static_cast<std::size_t>(spec.seeds);
  std::vector<std::size_t> order;
  if (runs.empty()) {
    for (std::size_t i = 0; i < count; ++i) order.push_back(i);
    return order;
  }
  std::vector<bool> taken(count, false);
  for (const RunId& r : runs) {
    if (r.learner >= spec.learners.size() || r.seed < 1 || r.seed > spec.seeds) {
      throw std::invalid_argument("run (learner " + std::to_string(r.learner) + ", seed " +
                                  std::to_string(r.seed) + ") is not a run of study " + spec.name);
    }
    const std::size_t i =
        r.learner * static_cast<std::size_t>(spec.seeds) + static_cast<std::size_t>(r.seed - 1);
    if (taken[i]) {
      throw std::invalid_argument("run " + spec.learners[r.learner].label + " seed " +
                                  std::to_string(r.seed) + " asked for twice");
    }
    taken[i] = true;
    order.push_back(i);
  }
  return order;
}

// the provenance this session records in provenance.json: the recorded one when it matches (or
// when there is nothing to resume), else an error listing the changes, unless forced; a forced
// resume keeps a note of what changed
nlohmann::json settle_provenance(const std::filesystem::path& file, bool has_journals,
                                 const StudySpec& spec, const StudyOptions& options,
                                 std::ostream& log) {
  nlohmann::json current =
      resume_provenance(spec, options.version, options.git_commit, "/proc/self/exe");
  if (!has_journals) return current;
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    log << "wearlab study: " << file.string()
        << " is missing (a folder of an older wearlab); only the spec is compared\n";
    return current;
  }
  nlohmann::json recorded;
  try {
    recorded = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(file.string() + ": unreadable (" + e.what() +
                                "); expected the provenance JSON");
  }
  if (!recorded.is_object())
    throw std::invalid_argument(file.string() + ": expected a JSON object");
  const nlohmann::json compared = {{"inputs", recorded.value("inputs", nlohmann::json())},
                                   {"wearlab", recorded.value("wearlab", nlohmann::json())}};
  const std::vector<std::string> changes = provenance_changes(compared, current);
  if (changes.empty()) return recorded;
  std::string list;
  for (const std::string& c : changes) list += "\n  " + c;
  if (!options.force_resume) {
    throw std::invalid_argument(
        options.out_dir.string() + ": the study was begun with other inputs or another wearlab (" +
        file.string() + "):" + list +
        "\nresuming would mix them in one study; choose another --out, or pass --force-resume");
  }
  log << "wearlab study: --force-resume: resuming despite these changes:" << list << "\n";
  nlohmann::json forced = recorded.value("forced_resumes", nlohmann::json::array());
  forced.push_back({{"utc", utc_now()}, {"changes", changes}});
  current["forced_resumes"] = forced;
  return current;
}

// every (learner, seed) run of the spec, learner-major
std::vector<RunId> every_run(const StudySpec& spec) {
  std::vector<RunId> runs;
  for (std::size_t l = 0; l < spec.learners.size(); ++l) {
    for (int s = 1; s <= spec.seeds; ++s) runs.push_back({l, s});
  }
  return runs;
}

// a folder holds one study: refuse to overwrite it without --resume
void refuse_another_study(const StudyOptions& options, bool has_journals) {
  if (has_journals && !options.resume) {
    throw std::invalid_argument(
        options.out_dir.string() +
        ": already holds a study (continue it with --resume, or choose another --out)");
  }
}

// a folder of an older wearlab, without provenance.json, is compared by its spec.toml alone
void refuse_another_spec(const StudySpec& spec, const StudyOptions& options, bool has_journals) {
  const std::filesystem::path spec_copy = options.out_dir / "spec.toml";
  if (!std::filesystem::exists(spec_copy) ||
      std::filesystem::exists(options.out_dir / "provenance.json")) {
    return;
  }
  std::ifstream in(spec_copy, std::ios::binary);
  const std::string previous((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
  if (has_journals && previous != spec.source_text) {
    throw std::invalid_argument(
        options.out_dir.string() +
        ": holds a study of a different spec (spec.toml differs); choose another --out");
  }
}

// every journal is read before anything is written: a corrupt line stops the study here
void check_journals(const StudySpec& spec, const StudyContext& context, const StudyOptions& options,
                    std::ostream& log) {
  for (const RunId& run : every_run(spec)) {
    const std::filesystem::path journal =
        journal_path(options.out_dir, spec, run.learner, run.seed);
    if (check_journal(journal, context.robot().servo_table())) {
      log << "wearlab study: " << journal.string()
          << ": the last line is torn (a write cut short); it is cut off and recomputed\n";
    }
  }
}

// the output folder made ready before any trial, or left as it was: one study, its provenance
// settled, every journal readable; then spec.toml and provenance.json written. Returns the
// provenance recorded.
nlohmann::json prepare_folder(const StudySpec& spec, const StudyContext& context,
                              const StudyOptions& options, std::ostream& log) {
  bool has_journals = false;
  for (const auto& entry : std::filesystem::directory_iterator(options.out_dir / "runs")) {
    has_journals = has_journals || entry.path().extension() == ".jsonl";
  }
  refuse_another_study(options, has_journals);
  const std::filesystem::path provenance_file = options.out_dir / "provenance.json";
  const nlohmann::json provenance =
      settle_provenance(provenance_file, has_journals, spec, options, log);
  refuse_another_spec(spec, options, has_journals);
  check_journals(spec, context, options, log);
  write_file_atomically(options.out_dir / "spec.toml", spec.source_text);
  write_file_atomically(provenance_file, provenance.dump(2) + "\n");
  return provenance;
}

// the runs of a study on a pool of worker threads, the progress shown on the calling thread
class RunPool {
 public:
  // `order`: the runs asked for, by index into every_run(spec), in the order they start
  RunPool(const StudySpec& spec, const StudyContext& context, const StudyOptions& options,
          std::vector<std::size_t> order)
      : spec_(spec),
        context_(context),
        options_(options),
        runs_(every_run(spec)),
        order_(std::move(order)),
        results_(runs_.size()) {
    for (const std::size_t i : order_)
      total_trials_ += budget_of(spec, spec.learners[runs_[i].learner]);
  }

  // runs them all (or until stopped), showing progress on `log` from `t0`; returns the records
  // by index into every_run (runs not asked for left empty). Rethrows the first failure.
  std::vector<RunRecord> run(std::ostream& log, Clock::time_point t0) {
    // stopped before the start (a merge's replay): the runs replay their journals and walk no
    // new trial, which the display's first check would leave to the threads' timing
    if (options_.stop != nullptr && options_.stop->load()) stop_all_ = true;
    std::vector<std::thread> pool;
    const int threads = std::min<int>(options_.jobs, static_cast<int>(order_.size()));
    for (int t = 0; t < threads; ++t) pool.emplace_back([this] { work(); });
    display(log, t0);
    for (std::thread& t : pool) t.join();
    if (failure_) std::rethrow_exception(failure_);
    return std::move(results_);
  }

  // the trials walked this session (after `run`)
  long trials_done() const { return trials_done_; }

 private:
  // a worker: the next run not yet started, until none is left or one has failed
  void work() {
    while (true) {
      const std::size_t n = next_.fetch_add(1);
      if (n >= order_.size() || failed_.load()) return;
      const std::size_t i = order_[n];
      try {
        run_one(i);
      } catch (const std::exception& e) {
        fail(runs_[i], e);
      }
    }
  }

  void run_one(std::size_t i) {
    const RunId run = runs_[i];
    const std::string& label = spec_.learners[run.learner].label;
    long new_trials = 0;
    const std::filesystem::path journal =
        journal_path(options_.out_dir, spec_, run.learner, run.seed);
    const auto on_trial = [&](const ProposalRecord& p) {
      ++new_trials;
      std::lock_guard lock(mutex_);
      ++trials_done_;
      double& best = best_true_[label];
      best = std::max(best, p.best_true_speed_cm_s);
      changed_.notify_all();
    };
    RunRecord record =
        options_.run_function
            ? options_.run_function(context_, run, journal, &stop_all_, on_trial)
            : execute_run(context_, run.learner, run.seed, journal, &stop_all_, on_trial);
    int trials = 0;
    double best = 0.0;
    for (const ProposalRecord& p : record.proposals) {
      if (p.trial) trials = *p.trial;
      best = std::max(best, p.best_true_speed_cm_s);
    }
    {
      std::lock_guard lock(resumed_mutex_);
      resumed_trials_ += trials - new_trials;
    }
    std::lock_guard lock(mutex_);
    if (record.finished) {
      ++runs_done_;
      std::ostringstream line;
      line << "run " << label << " seed " << run.seed << ": " << trials
           << " trials, best true speed " << std::fixed << std::setprecision(2) << best << " cm/s";
      finished_lines_.push_back(line.str());
    }
    double& shown = best_true_[label];
    shown = std::max(shown, best);
    results_[i] = std::move(record);
    changed_.notify_all();
  }

  // the other runs stop after their current trial; the error names the run
  void fail(const RunId& run, const std::exception& e) {
    stop_all_ = true;
    const std::string what = "run " + spec_.learners[run.learner].label + " seed " +
                             std::to_string(run.seed) + " failed: " + e.what();
    std::lock_guard lock(failure_mutex_);
    if (!failure_) {
      failure_ = dynamic_cast<const std::invalid_argument*>(&e) != nullptr
                     ? std::make_exception_ptr(std::invalid_argument(what))
                     : std::make_exception_ptr(std::runtime_error(what));
    }
    failed_ = true;
    changed_.notify_all();
  }

  // the display until every run is done, one fails, or the study is stopped: a live line on a
  // terminal, plain lines otherwise
  void display(std::ostream& log, Clock::time_point t0) {
    const bool tty = ::isatty(STDERR_FILENO) == 1;
    std::unique_lock lock(mutex_);
    std::size_t printed = 0;
    while (runs_done_ < static_cast<int>(order_.size()) && !failed_.load()) {
      changed_.wait_for(lock, std::chrono::milliseconds(500));
      if (options_.stop != nullptr && options_.stop->load()) {
        stop_all_ = true;  // every run stops after its current trial
        break;
      }
      const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
      const double rate = elapsed > 0 ? trials_done_ / elapsed : 0.0;
      long remaining;
      {
        std::lock_guard rl(resumed_mutex_);
        remaining = total_trials_ - trials_done_ - resumed_trials_;
      }
      const std::string left = duration_text(rate > 0 ? remaining / rate : NAN);
      if (tty) {
        log << live_line(rate, left) << std::flush;
      } else {
        for (; printed < finished_lines_.size(); ++printed) {
          log << "wearlab study: " << finished_lines_[printed] << " (" << runs_done_ << "/"
              << order_.size() << " runs, " << std::fixed << std::setprecision(1) << rate
              << " trials/s, " << left << " left)\n";
        }
      }
    }
    if (tty) log << "\n";
  }

  // the terminal's progress line (with the lock held)
  std::string live_line(double rate, const std::string& left) {
    std::ostringstream line;
    line << "\r\x1b[K[" << runs_done_ << "/" << order_.size() << " runs] " << std::fixed
         << std::setprecision(1) << rate << " trials/s, " << left << " left |";
    for (const auto& l : spec_.learners) {
      line << " " << l.label << " " << std::setprecision(1) << best_true_[l.label];
    }
    return line.str();
  }

  const StudySpec& spec_;
  const StudyContext& context_;
  const StudyOptions& options_;
  const std::vector<RunId> runs_;         // every run, learner-major
  const std::vector<std::size_t> order_;  // the runs asked for, by index into runs_
  long total_trials_ = 0;                 // the budgets of the runs asked for
  std::vector<RunRecord> results_;        // by index into runs_
  std::atomic<std::size_t> next_{0};      // the next index into order_ to start
  std::atomic<bool> stop_all_{false};     // every run stops after its current trial
  std::atomic<bool> failed_{false};
  std::mutex failure_mutex_;
  std::exception_ptr failure_;  // the first failure
  std::mutex resumed_mutex_;
  long resumed_trials_ = 0;  // trials the runs found in their journals
  // progress shared by the workers and the display, under mutex_
  std::mutex mutex_;
  std::condition_variable changed_;
  int runs_done_ = 0;
  long trials_done_ = 0;                     // new trials this session
  std::map<std::string, double> best_true_;  // per learner label
  std::vector<std::string> finished_lines_;  // finished-run lines for the plain log
};

// trials.csv, servos.csv, runs.csv and summary.csv, each written whole; returns the comparison
// table
std::string write_tables(const StudySpec& spec, const std::filesystem::path& out,
                         const std::vector<RunRecord>& runs) {
  const std::vector<RunMetrics> metrics = run_metrics(spec, runs);
  const std::vector<LearnerSummary> summaries = summarize(spec, metrics);
  write_file_atomically(out / "trials.csv", trials_csv(spec, runs));
  write_file_atomically(out / "servos.csv", servos_csv(spec, runs));
  write_file_atomically(out / "runs.csv", runs_csv(spec, metrics));
  write_file_atomically(out / "summary.csv", summary_csv(spec, summaries));
  return summary_table(spec, summaries);
}

// when and how long this session ran
struct Session {
  std::string started_utc;
  Clock::time_point t0;
  long trials = 0;  // new trials walked
};

// meta.json: the spec, the source tree and build, the seeds, the inputs, the host, the session
nlohmann::json meta_json(const StudySpec& spec, const StudyContext& context,
                         const StudyOptions& options, const nlohmann::json& provenance,
                         const Session& session) {
  nlohmann::json meta;
  meta["study"] = spec.name;
  meta["spec_file"] = spec.source_path.string();
  meta["spec"] = spec.source_text;
  meta["spec_sha256"] = sha256_hex(spec.source_text);
  // the source tree's state now, and the commit CMake saw when the binary was configured
  const GitState git = git_state(build_source_dir());
  meta["git_commit"] = git.commit;
  meta["git_dirty"] = git.dirty ? nlohmann::json(*git.dirty) : nlohmann::json("unknown");
  if (!git.note.empty()) meta["git_note"] = git.note;
  meta["build_git_commit"] = options.git_commit;
  meta["seed"] = spec.seed;
  nlohmann::json seeds = nlohmann::json::array();
  for (int s = 1; s <= spec.seeds; ++s)
    seeds.push_back({{"seed", s}, {"run_seed", context.run_seed(s)}});
  meta["seeds"] = seeds;
  meta["targets_cm_s"] = spec.targets_cm_s;
  meta["robot"] = {{"urdf", spec.urdf.string()},
                   {"servos", spec.servos.string()},
                   {"params", spec.params.string()},
                   {"mass_kg", context.robot().robot().total_mass_kg()}};
  meta["inputs_sha256"] = input_digests(spec);
  meta["resume_provenance"] = provenance;
  meta["host"] = host_info();
  meta["build"] = build_info();
  meta["libraries"] = library_versions();
  meta["jobs"] = options.jobs;
  meta["started_utc"] = session.started_utc;
  meta["finished_utc"] = utc_now();
  meta["wall_s"] = std::chrono::duration<double>(Clock::now() - session.t0).count();
  meta["trials_this_session"] = session.trials;
  for (const auto& [key, value] : options.meta_extra.items()) meta[key] = value;
  return meta;
}

}  // namespace

std::filesystem::path journal_path(const std::filesystem::path& out, const StudySpec& spec,
                                   std::size_t learner, int seed) {
  return out / "runs" / (spec.learners[learner].label + "-seed" + std::to_string(seed) + ".jsonl");
}

StudyOutcome run_study(const StudySpec& spec, const StudyOptions& options, std::ostream& log) {
  if (options.jobs < 1)
    throw std::invalid_argument("--jobs must be at least 1, got " + std::to_string(options.jobs));
  const StudyContext context(spec, options.external_learners);
  const std::filesystem::path runs_dir = options.out_dir / "runs";
  std::filesystem::create_directories(runs_dir);
  const FolderLock lock(options.out_dir);
  const nlohmann::json provenance = prepare_folder(spec, context, options, log);

  const std::vector<std::size_t> order = run_order(spec, options.runs);
  Session session{utc_now(), Clock::now()};
  RunPool pool(spec, context, options, order);
  StudyOutcome outcome;
  outcome.runs = pool.run(log, session.t0);
  outcome.complete = true;
  for (const std::size_t i : order) outcome.complete = outcome.complete && outcome.runs[i].finished;
  if (!outcome.complete) {
    log << "wearlab study: interrupted; every finished trial is kept in " << runs_dir.string()
        << " (continue with --resume)\n";
    return outcome;
  }

  // the tables (a shard, part of the runs, has none: they come from the merge)
  if (order.size() == outcome.runs.size()) {
    outcome.table = write_tables(spec, options.out_dir, outcome.runs);
  }
  session.trials = pool.trials_done();
  write_file_atomically(options.out_dir / "meta.json",
                        meta_json(spec, context, options, provenance, session).dump(2) + "\n");
  return outcome;
}

}  // namespace wearlab::study
