#include "study/mpi_runner.h"

#include <cstdlib>
#include <stdexcept>

#ifdef WEARLAB_HAVE_MPI
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <deque>
#include <fstream>
#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <thread>
#include <vector>

#include <unistd.h>

#include <mpi.h>

#include "study/output_files.h"
#include "study/shard.h"
#include "study/study_runner.h"
#endif

namespace wearlab::study {

std::string mpi_launcher_variable() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"}) {
    if (const char* value = std::getenv(name)) return std::string(name) + "=" + value;
  }
  return "";
}

#ifndef WEARLAB_HAVE_MPI

bool built_with_mpi() {
  return false;
}

MpiSession::MpiSession() {
  const std::string launcher = mpi_launcher_variable();
  const std::string how =
      launcher.empty() ? std::string() : " but was started by an MPI launcher (" + launcher + ")";
  throw std::invalid_argument(
      "this wearlab was built without MPI" + how +
      ": install libopenmpi-dev and openmpi-bin and configure with -DWEARLAB_MPI=ON, "
      "or run it without mpirun (use --shard I/N for job arrays)");
}

MpiSession::~MpiSession() = default;

StudyOutcome run_study_mpi(const MpiSession&, const StudySpec&, const StudyOptions&,
                           std::ostream&) {
  throw std::invalid_argument("this wearlab was built without MPI");
}

#else

namespace {

namespace fs = std::filesystem;

// how long the communication thread sleeps when nothing happened: Open MPI's blocking calls
// spin, which would steal a core from the trials, so every rank polls instead (a message
// waits at most this long; a trial takes hundreds of milliseconds)
constexpr std::chrono::milliseconds kPollSleep{10};

enum Tag : int {
  kTask = 1,   // 0 -> worker: slot, learner, seed; text = the run's journal so far
  kChunk = 2,  // worker -> 0: slot, new trials; x = best true speed; text = new journal bytes
  kDone = 3,   // worker -> 0: slot, finished (0/1)
  kFail = 4,   // worker -> 0: slot; text = what went wrong
  kHalt = 5,   // 0 -> worker: stop every run after its current trial
  kStop = 6,   // 0 -> worker: the study is over, leave
  kBye = 7,    // worker -> 0: left (every message of the worker was sent before)
};

// every message: three integers, a double, then bytes
struct Packet {
  std::int64_t slot = 0;
  std::int64_t a = 0;
  std::int64_t b = 0;
  double x = 0.0;
  std::string text;
};

constexpr std::size_t kHeaderBytes = 3 * sizeof(std::int64_t) + sizeof(double);

std::string encode(const Packet& p) {
  std::string bytes(kHeaderBytes, '\0');
  std::memcpy(bytes.data(), &p.slot, 8);
  std::memcpy(bytes.data() + 8, &p.a, 8);
  std::memcpy(bytes.data() + 16, &p.b, 8);
  std::memcpy(bytes.data() + 24, &p.x, 8);
  bytes += p.text;
  return bytes;
}

Packet decode(const std::string& bytes) {
  if (bytes.size() < kHeaderBytes) {
    throw std::runtime_error("MPI message of " + std::to_string(bytes.size()) +
                             " bytes: too short");
  }
  Packet p;
  std::memcpy(&p.slot, bytes.data(), 8);
  std::memcpy(&p.a, bytes.data() + 8, 8);
  std::memcpy(&p.b, bytes.data() + 16, 8);
  std::memcpy(&p.x, bytes.data() + 24, 8);
  p.text = bytes.substr(kHeaderBytes);
  return p;
}

struct Envelope {
  int peer = 0;  // destination or source rank
  int tag = 0;
  Packet packet;
};

std::string host_name() {
  char name[256] = {};
  ::gethostname(name, sizeof(name) - 1);
  return name;
}

// the bytes of a file from `offset` on ("" when it does not exist)
std::string read_bytes(const fs::path& path, std::size_t offset = 0) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(offset));
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// the messages every thread of a rank hands to its communication thread, and the MPI calls
// (made by that thread only)
class Postbox {
 public:
  void post(int peer, int tag, Packet packet) {
    std::lock_guard lock(mutex_);
    outbox_.push_back({peer, tag, std::move(packet)});
  }

  // sends what was posted (non-blocking), completes earlier sends; true when anything moved
  bool pump() {
    std::deque<Envelope> out;
    {
      std::lock_guard lock(mutex_);
      out.swap(outbox_);
    }
    const bool moved = !out.empty();
    for (Envelope& e : out) {
      pending_.push_back({encode(e.packet), MPI_REQUEST_NULL});
      auto& [bytes, request] = pending_.back();
      if (bytes.size() > static_cast<std::size_t>(INT32_MAX))
        throw std::runtime_error("MPI message over 2 GiB");
      MPI_Isend(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, e.peer, e.tag,
                MPI_COMM_WORLD, &request);
    }
    for (auto it = pending_.begin(); it != pending_.end();) {
      int done = 0;
      MPI_Test(&it->second, &done, MPI_STATUS_IGNORE);
      it = done ? pending_.erase(it) : std::next(it);
    }
    return moved;
  }

  bool sent_everything() {
    std::lock_guard lock(mutex_);
    return outbox_.empty() && pending_.empty();
  }

  std::optional<Envelope> receive() {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (!flag) return std::nullopt;
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    std::string bytes(static_cast<std::size_t>(count), '\0');
    MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    return Envelope{status.MPI_SOURCE, status.MPI_TAG, decode(bytes)};
  }

 private:
  std::mutex mutex_;
  std::deque<Envelope> outbox_;
  std::list<std::pair<std::string, MPI_Request>> pending_;  // only the communication thread
};

// ---- rank 0 ------------------------------------------------------------------------------

// Rank 0: `ranks × threads` slots, the first `threads` its own. A run_study thread takes a
// free slot; on its own slot it runs the run itself, on another rank's it sends the run there
// and writes back the journal lines that come in.
class Coordinator {
 public:
  Coordinator(int ranks, int threads, const std::atomic<bool>* stop)
      : ranks_(ranks),
        threads_(threads),
        stop_(stop),
        busy_(static_cast<std::size_t>(ranks * threads), false),
        inboxes_(static_cast<std::size_t>(ranks * threads)) {}

  RunRecord run(const StudyContext& context, RunId run, const fs::path& journal,
                const std::function<void(const ProposalRecord&)>& on_trial) {
    const int slot = acquire();
    struct Release {
      Coordinator& c;
      int slot;
      ~Release() { c.release(slot); }
    } release{*this, slot};
    try {
      if (slot < threads_)
        return execute_run(context, run.learner, run.seed, journal, &halt_, on_trial);
      return run_elsewhere(context, run, journal, slot, on_trial);
    } catch (...) {
      failed_ = true;
      throw;
    }
  }

  // the communication thread: until finish() and every worker has left
  void communicate() {
    bool halted = false;
    bool stopping = false;
    int remaining = ranks_ - 1;
    while (true) {
      bool busy = postbox_.pump();
      if (!halted && (failed_.load() || (stop_ != nullptr && stop_->load()))) {
        halted = true;
        halt_ = true;
        for (int r = 1; r < ranks_; ++r) postbox_.post(r, kHalt, {});
      }
      if (!stopping && finishing_.load()) {
        stopping = true;
        for (int r = 1; r < ranks_; ++r) postbox_.post(r, kStop, {});
      }
      while (std::optional<Envelope> e = postbox_.receive()) {
        busy = true;
        if (e->tag == kBye) {
          --remaining;
          continue;
        }
        Inbox& inbox = inboxes_.at(static_cast<std::size_t>(e->packet.slot));
        std::lock_guard lock(inbox.mutex);
        inbox.messages.push_back(std::move(*e));
        inbox.changed.notify_all();
      }
      if (stopping && remaining == 0 && postbox_.sent_everything()) return;
      if (!busy) std::this_thread::sleep_for(kPollSleep);
    }
  }

  // asks every worker rank to leave; communicate() returns when they have
  void finish() { finishing_ = true; }

 private:
  struct Inbox {
    std::mutex mutex;
    std::condition_variable changed;
    std::deque<Envelope> messages;
  };

  int acquire() {
    std::lock_guard lock(slots_mutex_);
    const auto free = std::find(busy_.begin(), busy_.end(), false);
    if (free == busy_.end()) throw std::logic_error("more run_study threads than MPI slots");
    *free = true;
    return static_cast<int>(free - busy_.begin());
  }

  void release(int slot) {
    std::lock_guard lock(slots_mutex_);
    busy_[static_cast<std::size_t>(slot)] = false;
  }

  RunRecord run_elsewhere(const StudyContext& context, RunId run, const fs::path& journal, int slot,
                          const std::function<void(const ProposalRecord&)>& on_trial) {
    const int rank = slot / threads_;
    const std::string& label = context.spec().learners[run.learner].label;
    // the journal so far, without a torn last line (a crash mid-write), which would otherwise
    // sit between the old lines and the new
    std::string existing = read_bytes(journal);
    const std::size_t whole =
        existing.rfind('\n') == std::string::npos ? 0 : existing.rfind('\n') + 1;
    if (whole != existing.size()) {
      existing.resize(whole);
      fs::resize_file(journal, whole);
    }
    postbox_.post(
        rank, kTask,
        {slot, static_cast<std::int64_t>(run.learner), run.seed, 0.0, std::move(existing)});

    Inbox& inbox = inboxes_[static_cast<std::size_t>(slot)];
    bool finished = false;
    while (true) {
      Envelope e;
      {
        std::unique_lock lock(inbox.mutex);
        inbox.changed.wait(lock, [&] { return !inbox.messages.empty(); });
        e = std::move(inbox.messages.front());
        inbox.messages.pop_front();
      }
      if (e.tag == kChunk) {
        std::string_view bytes = e.packet.text;
        if (!bytes.empty() && bytes.back() == '\n') bytes.remove_suffix(1);
        if (!e.packet.text.empty()) append_line_durably(journal, bytes);
        ProposalRecord progress;
        progress.best_true_speed_cm_s = e.packet.x;
        for (std::int64_t t = 0; t < e.packet.a && on_trial; ++t) on_trial(progress);
      } else if (e.tag == kDone) {
        finished = e.packet.a != 0;
        break;
      } else if (e.tag == kFail) {
        throw std::runtime_error(e.packet.text);
      }
    }
    // the record, from the journal now complete here (a replay: no trial is walked)
    const std::atomic<bool> no_new_trial{true};
    RunRecord record = execute_run(context, run.learner, run.seed, journal, &no_new_trial);
    if (finished && !record.finished) {
      throw std::runtime_error(
          "rank " + std::to_string(rank) + ": run " + label + " seed " + std::to_string(run.seed) +
          ": finished there, but its journal on rank 0 stops before the budget");
    }
    return record;
  }

  const int ranks_;
  const int threads_;
  const std::atomic<bool>* stop_;
  std::atomic<bool> halt_{false};
  std::atomic<bool> failed_{false};
  std::atomic<bool> finishing_{false};
  std::mutex slots_mutex_;
  std::vector<bool> busy_;
  std::vector<Inbox> inboxes_;
  Postbox postbox_;
};

// ---- the other ranks -------------------------------------------------------------------------

// A worker rank: `threads` threads, each running the runs rank 0 sends to its slot with a
// scratch journal of its own, sending rank 0 every new journal byte after each trial. Without
// a context (the study would not load here) it answers every run with `context_error`.
class Worker {
 public:
  Worker(const StudySpec& spec, const StudyContext* context, std::string context_error, int rank,
         int threads, const std::atomic<bool>* stop)
      : spec_(spec),
        context_(context),
        context_error_(std::move(context_error)),
        rank_(rank),
        threads_(threads),
        stop_(stop),
        queues_(static_cast<std::size_t>(threads)) {
    const char* tmp = std::getenv("TMPDIR");
    scratch_ = fs::path(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") /
               ("wearlab-rank" + std::to_string(rank) + "-" + std::to_string(::getpid()));
  }

  void serve() {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads_; ++t) pool.emplace_back([this, t] { work(t); });
    bool stopping = false;
    while (!stopping) {
      bool busy = postbox_.pump();
      if (stop_ != nullptr && stop_->load()) halt_ = true;
      while (std::optional<Envelope> e = postbox_.receive()) {
        busy = true;
        if (e->tag == kHalt) halt_ = true;
        if (e->tag == kStop) stopping = true;
        if (e->tag == kTask) {
          Queue& q = queues_.at(static_cast<std::size_t>(e->packet.slot % threads_));
          std::lock_guard lock(q.mutex);
          q.tasks.push_back(std::move(e->packet));
          q.changed.notify_all();
        }
      }
      if (!busy) std::this_thread::sleep_for(kPollSleep);
    }
    halt_ = true;
    for (Queue& q : queues_) {
      std::lock_guard lock(q.mutex);
      q.leave = true;
      q.changed.notify_all();
    }
    // the threads end their runs (after at most one trial) while their messages still go out
    while (threads_done_.load() < threads_) {
      postbox_.pump();
      std::this_thread::sleep_for(kPollSleep);
    }
    for (std::thread& t : pool) t.join();
    postbox_.post(0, kBye, {});
    while (!postbox_.sent_everything()) {
      postbox_.pump();
      std::this_thread::sleep_for(kPollSleep);
    }
    std::error_code ignored;
    fs::remove_all(scratch_, ignored);
  }

 private:
  struct Queue {
    std::mutex mutex;
    std::condition_variable changed;
    std::deque<Packet> tasks;
    bool leave = false;
  };

  void work(int thread) {
    Queue& q = queues_[static_cast<std::size_t>(thread)];
    while (true) {
      Packet task;
      {
        std::unique_lock lock(q.mutex);
        q.changed.wait(lock, [&] { return q.leave || !q.tasks.empty(); });
        if (q.tasks.empty()) break;
        task = std::move(q.tasks.front());
        q.tasks.pop_front();
      }
      run_one(task);
    }
    ++threads_done_;
  }

  void run_one(const Packet& task) {
    const auto learner = static_cast<std::size_t>(task.a);
    const int seed = static_cast<int>(task.b);
    const std::int64_t slot = task.slot;
    std::string label = "learner-";
    label += std::to_string(learner);
    if (learner < spec_.learners.size()) label = spec_.learners[learner].label;
    const fs::path journal = scratch_ / (label + "-seed" + std::to_string(seed) + ".jsonl");
    try {
      if (context_ == nullptr) throw std::invalid_argument(context_error_);
      fs::create_directories(scratch_);
      write_file_atomically(journal, task.text);
      std::size_t sent = task.text.size();
      std::int64_t trials = 0;
      double best_true = 0.0;
      // the journal's new lines (each written whole before on_trial is called, and at the end)
      const auto flush = [&] {
        std::string bytes = read_bytes(journal, sent);
        if (bytes.empty() && trials == 0) return;
        sent += bytes.size();
        postbox_.post(0, kChunk, {slot, trials, 0, best_true, std::move(bytes)});
        trials = 0;
      };
      const RunRecord record =
          execute_run(*context_, learner, seed, journal, &halt_, [&](const ProposalRecord& p) {
            ++trials;
            best_true = std::max(best_true, p.best_true_speed_cm_s);
            flush();
          });
      flush();
      postbox_.post(0, kDone, {slot, record.finished ? 1 : 0, 0, 0.0, {}});
      fs::remove(journal);
    } catch (const std::exception& e) {
      postbox_.post(0, kFail,
                    {slot, 0, 0, 0.0,
                     "rank " + std::to_string(rank_) + " (" + host_name() + "): run " + label +
                         " seed " + std::to_string(seed) + ": " + e.what()});
    }
  }

  const StudySpec& spec_;
  const StudyContext* context_;
  const std::string context_error_;
  const int rank_;
  const int threads_;
  const std::atomic<bool>* stop_;
  fs::path scratch_;
  std::atomic<bool> halt_{false};
  std::atomic<int> threads_done_{0};
  std::vector<Queue> queues_;
  Postbox postbox_;
};

}  // namespace

bool built_with_mpi() {
  return true;
}

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  if (provided < MPI_THREAD_SERIALIZED) {
    MPI_Finalize();
    throw std::runtime_error("MPI gives thread level " + std::to_string(provided) +
                             ", below MPI_THREAD_SERIALIZED, which the study runner needs");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  MPI_Finalize();
}

StudyOutcome run_study_mpi(const MpiSession& session, const StudySpec& spec,
                           const StudyOptions& options, std::ostream& log) {
  if (options.jobs < 1)
    throw std::invalid_argument("--jobs must be at least 1, got " + std::to_string(options.jobs));
  if (session.rank() != 0) {
    // a rank that cannot load the study still serves rank 0 (which, loading the same spec,
    // most likely fails first and sends everyone home), so that every rank reaches MPI_Finalize
    std::unique_ptr<StudyContext> context;
    std::string why;
    try {
      context = std::make_unique<StudyContext>(spec);
    } catch (const std::exception& e) {
      why = e.what();
    }
    Worker worker(spec, context.get(), why, session.rank(), options.jobs, options.stop);
    worker.serve();
    return {};
  }
  Coordinator coordinator(session.size(), options.jobs, options.stop);
  std::thread communication([&] { coordinator.communicate(); });
  struct Finish {
    Coordinator& c;
    std::thread& t;
    ~Finish() {
      c.finish();
      t.join();
    }
  } finish{coordinator, communication};

  StudyOptions ranked = options;
  ranked.jobs = session.size() * options.jobs;
  if (ranked.runs.empty()) ranked.runs = runs_longest_first(spec);
  ranked.run_function = [&](const StudyContext& context, RunId run, const fs::path& journal,
                            const std::atomic<bool>*,
                            const std::function<void(const ProposalRecord&)>& on_trial) {
    return coordinator.run(context, run, journal, on_trial);
  };
  ranked.meta_extra["mpi_ranks"] = session.size();
  ranked.meta_extra["threads_per_rank"] = options.jobs;
  return run_study(spec, ranked, log);
}

#endif

}  // namespace wearlab::study
