#include "study/study.h"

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

// progress shared by the workers and the display
struct Progress {
  std::mutex mutex;
  std::condition_variable changed;
  int runs_done = 0;
  long trials_done = 0;                     // new trials this session
  std::map<std::string, double> best_true;  // per learner label
  std::vector<std::string> lines;           // finished-run lines for the plain log
};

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

  // a folder holds one study: refuse to mix specs, and to overwrite without --resume
  const std::filesystem::path spec_copy = options.out_dir / "spec.toml";
  bool has_journals = false;
  for (const auto& entry : std::filesystem::directory_iterator(runs_dir)) {
    has_journals = has_journals || entry.path().extension() == ".jsonl";
  }
  if (has_journals && !options.resume) {
    throw std::invalid_argument(
        options.out_dir.string() +
        ": already holds a study (continue it with --resume, or choose another --out)");
  }
  const std::filesystem::path provenance_file = options.out_dir / "provenance.json";
  const nlohmann::json provenance =
      settle_provenance(provenance_file, has_journals, spec, options, log);
  if (std::filesystem::exists(spec_copy) && !std::filesystem::exists(provenance_file)) {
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
  for (std::size_t l = 0; l < spec.learners.size(); ++l) {
    for (int s = 1; s <= spec.seeds; ++s) {
      const std::filesystem::path journal = journal_path(options.out_dir, spec, l, s);
      if (check_journal(journal, context.robot().servo_table())) {
        log << "wearlab study: " << journal.string()
            << ": the last line is torn (a write cut short); it is cut off and recomputed\n";
      }
    }
  }
  write_file_atomically(spec_copy, spec.source_text);
  write_file_atomically(provenance_file, provenance.dump(2) + "\n");

  // every (learner, seed) run, learner-major
  struct Task {
    std::size_t learner;
    int seed;
  };
  std::vector<Task> tasks;
  for (std::size_t l = 0; l < spec.learners.size(); ++l) {
    for (int s = 1; s <= spec.seeds; ++s) tasks.push_back({l, s});
  }
  // the runs asked for, by index into `tasks`, in the order they start
  const std::vector<std::size_t> order = run_order(spec, options.runs);
  long total_trials = 0;
  for (const std::size_t i : order)
    total_trials += budget_of(spec, spec.learners[tasks[i].learner]);

  const std::string started = utc_now();
  const auto t0 = Clock::now();
  std::vector<RunRecord> results(tasks.size());
  std::atomic<std::size_t> next_task{0};
  std::atomic<bool> failed{false};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  Progress progress;
  long resumed_trials = 0;
  std::mutex resumed_mutex;
  std::atomic<bool> stop_all{false};

  auto worker = [&] {
    while (true) {
      const std::size_t n = next_task.fetch_add(1);
      if (n >= order.size() || failed.load()) return;
      const std::size_t i = order[n];
      const Task task = tasks[i];
      const std::string& label = spec.learners[task.learner].label;
      try {
        long new_trials = 0;
        const std::filesystem::path journal =
            journal_path(options.out_dir, spec, task.learner, task.seed);
        const auto on_trial = [&](const ProposalRecord& p) {
          ++new_trials;
          std::lock_guard lock(progress.mutex);
          ++progress.trials_done;
          double& best = progress.best_true[label];
          best = std::max(best, p.best_true_speed_cm_s);
          progress.changed.notify_all();
        };
        RunRecord record =
            options.run_function
                ? options.run_function(context, {task.learner, task.seed}, journal, &stop_all,
                                       on_trial)
                : execute_run(context, task.learner, task.seed, journal, &stop_all, on_trial);
        int trials = 0;
        double best = 0.0;
        for (const ProposalRecord& p : record.proposals) {
          if (p.trial) trials = *p.trial;
          best = std::max(best, p.best_true_speed_cm_s);
        }
        {
          std::lock_guard lock(resumed_mutex);
          resumed_trials += trials - new_trials;
        }
        std::lock_guard lock(progress.mutex);
        if (record.finished) {
          ++progress.runs_done;
          std::ostringstream line;
          line << "run " << label << " seed " << task.seed << ": " << trials
               << " trials, best true speed " << std::fixed << std::setprecision(2) << best
               << " cm/s";
          progress.lines.push_back(line.str());
        }
        double& shown = progress.best_true[label];
        shown = std::max(shown, best);
        results[i] = std::move(record);
        progress.changed.notify_all();
      } catch (const std::exception& e) {
        // the other runs stop after their current trial; the error names the run
        stop_all = true;
        const std::string what =
            "run " + label + " seed " + std::to_string(task.seed) + " failed: " + e.what();
        std::lock_guard lock(failure_mutex);
        if (!failure) {
          failure = dynamic_cast<const std::invalid_argument*>(&e) != nullptr
                        ? std::make_exception_ptr(std::invalid_argument(what))
                        : std::make_exception_ptr(std::runtime_error(what));
        }
        failed = true;
        progress.changed.notify_all();
      }
    }
  };

  std::vector<std::thread> pool;
  const int threads = std::min<int>(options.jobs, static_cast<int>(order.size()));
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);

  // the display: a live line on a terminal, plain lines otherwise
  const bool tty = ::isatty(STDERR_FILENO) == 1;
  {
    std::unique_lock lock(progress.mutex);
    std::size_t printed = 0;
    while (progress.runs_done < static_cast<int>(order.size()) && !failed.load()) {
      progress.changed.wait_for(lock, std::chrono::milliseconds(500));
      if (options.stop != nullptr && options.stop->load()) {
        stop_all = true;  // every run stops after its current trial
        break;
      }
      const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
      const double rate = elapsed > 0 ? progress.trials_done / elapsed : 0.0;
      long remaining;
      {
        std::lock_guard rl(resumed_mutex);
        remaining = total_trials - progress.trials_done - resumed_trials;
      }
      if (tty) {
        std::ostringstream line;
        line << "\r\x1b[K[" << progress.runs_done << "/" << order.size() << " runs] " << std::fixed
             << std::setprecision(1) << rate << " trials/s, "
             << duration_text(rate > 0 ? remaining / rate : NAN) << " left |";
        for (const auto& l : spec.learners) {
          line << " " << l.label << " " << std::setprecision(1) << progress.best_true[l.label];
        }
        log << line.str() << std::flush;
      } else {
        for (; printed < progress.lines.size(); ++printed) {
          log << "wearlab study: " << progress.lines[printed] << " (" << progress.runs_done << "/"
              << order.size() << " runs, " << std::fixed << std::setprecision(1) << rate
              << " trials/s, " << duration_text(rate > 0 ? remaining / rate : NAN) << " left)\n";
        }
      }
    }
    if (tty) log << "\n";
  }
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);

  StudyOutcome outcome;
  outcome.complete = true;
  for (const std::size_t i : order) outcome.complete = outcome.complete && results[i].finished;
  outcome.runs = std::move(results);
  if (!outcome.complete) {
    log << "wearlab study: interrupted; every finished trial is kept in " << runs_dir.string()
        << " (continue with --resume)\n";
    return outcome;
  }

  // the tables, written whole (a shard, part of the runs, has none: they come from the merge)
  if (order.size() == tasks.size()) {
    const std::vector<RunMetrics> metrics = run_metrics(spec, outcome.runs);
    const std::vector<LearnerSummary> summaries = summarize(spec, metrics);
    write_file_atomically(options.out_dir / "trials.csv", trials_csv(spec, outcome.runs));
    write_file_atomically(options.out_dir / "servos.csv", servos_csv(spec, outcome.runs));
    write_file_atomically(options.out_dir / "runs.csv", runs_csv(spec, metrics));
    write_file_atomically(options.out_dir / "summary.csv", summary_csv(spec, summaries));
    outcome.table = summary_table(spec, summaries);
  }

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
  meta["started_utc"] = started;
  meta["finished_utc"] = utc_now();
  meta["wall_s"] = std::chrono::duration<double>(Clock::now() - t0).count();
  meta["trials_this_session"] = progress.trials_done;
  for (const auto& [key, value] : options.meta_extra.items()) meta[key] = value;
  write_file_atomically(options.out_dir / "meta.json", meta.dump(2) + "\n");
  return outcome;
}

}  // namespace wearlab::study
