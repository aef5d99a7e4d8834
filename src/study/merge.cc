#include "study/merge.h"

#include <atomic>
#include <fstream>
#include <ostream>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "study/provenance.h"
#include "study/shard.h"

namespace wearlab::study {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path.string() + ": cannot be read");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// the input files' digests by role, without their paths (shards may see the spec elsewhere)
json digests_only(const json& inputs) {
  json out = json::object();
  for (const auto& [role, digest] : inputs.items()) {
    out[role] =
        digest.contains("sha256") ? digest.at("sha256") : digest.value("error", json("unreadable"));
  }
  return out;
}

// the meta.json keys every shard must share with this binary: what made its numbers (the
// source tree's state at run time, `git_commit` and `git_dirty`, is not: the tree may move
// while the same binary runs; each shard's is kept in merged_from)
const char* const kSameEverywhere[] = {"spec_sha256", "seed", "build_git_commit", "build",
                                       "libraries"};

void require_same(const fs::path& dir, const std::string& key, const json& value,
                  const std::string& other_name, const json& other) {
  if (value == other) return;
  throw std::invalid_argument(dir.string() + ": meta.json '" + key + "' is " + value.dump() +
                              " but " + other_name + " has " + other.dump() +
                              "; shards of different specs, inputs or builds cannot be merged");
}

struct ShardFolder {
  fs::path dir;
  json meta;
  Shard shard;
};

ShardFolder read_shard(const StudySpec& spec, const fs::path& dir) {
  if (shard_spec_text(dir) != spec.source_text) {
    throw std::invalid_argument(dir.string() + ": spec.toml differs from " +
                                spec.source_path.string() +
                                ": a shard of another study cannot be merged");
  }
  const fs::path meta_path = dir / "meta.json";
  if (!fs::exists(meta_path)) {
    throw std::invalid_argument(dir.string() +
                                ": no meta.json: the shard has not finished (finish it with the "
                                "same --shard I/N and --resume)");
  }
  ShardFolder folder;
  folder.dir = dir;
  try {
    folder.meta = json::parse(read_text(meta_path));
  } catch (const json::exception& e) {
    throw std::invalid_argument(meta_path.string() + ": not JSON: " + e.what());
  }
  if (!folder.meta.contains("shard")) {
    throw std::invalid_argument(meta_path.string() +
                                ": has no 'shard': the folder is not a shard of a study");
  }
  const json& s = folder.meta.at("shard");
  folder.shard = {s.at("index").get<int>(), s.at("count").get<int>()};
  const json expected = shard_meta(spec, folder.shard);
  require_same(dir, "shard.runs", s.at("runs"), "this binary's shard " + shard_text(folder.shard),
               expected.at("runs"));
  for (const auto& run : expected.at("runs")) {
    const fs::path journal = dir / "runs" /
                             (run.at("learner").get<std::string>() + "-seed" +
                              std::to_string(run.at("seed").get<int>()) + ".jsonl");
    if (!fs::exists(journal)) {
      throw std::invalid_argument(dir.string() + ": shard " + shard_text(folder.shard) +
                                  " has no journal " + journal.filename().string() +
                                  ": the shard is incomplete");
    }
  }
  return folder;
}

// a merge goes into a new folder
void refuse_folder_with_journals(const fs::path& out_dir) {
  const fs::path runs_dir = out_dir / "runs";
  if (!fs::exists(runs_dir)) return;
  for (const auto& entry : fs::directory_iterator(runs_dir)) {
    if (entry.path().extension() == ".jsonl") {
      throw std::invalid_argument(out_dir.string() +
                                  ": already holds a study; merge into a new folder");
    }
  }
}

// every shard: this spec, finished, one of 1/N..N/N exactly once, all of one provenance
void check_shards(const StudySpec& spec, const MergeOptions& options,
                  const std::vector<ShardFolder>& shards) {
  const ShardFolder& first = shards.front();
  const json mine = {{"spec_sha256", sha256_hex(spec.source_text)},
                     {"seed", spec.seed},
                     {"build_git_commit", options.git_commit},
                     {"build", build_info()},
                     {"libraries", library_versions()}};
  std::set<int> seen;
  for (const ShardFolder& s : shards) {
    for (const char* key : kSameEverywhere) {
      require_same(s.dir, key, s.meta.value(key, json()), "this binary", mine.at(key));
    }
    require_same(s.dir, "inputs_sha256",
                 digests_only(s.meta.value("inputs_sha256", json::object())), "this binary",
                 digests_only(input_digests(spec)));
    if (s.shard.count != first.shard.count) {
      throw std::invalid_argument(s.dir.string() + ": is shard " + shard_text(s.shard) + " but " +
                                  first.dir.string() + " is shard " + shard_text(first.shard) +
                                  ": shards of different splits cannot be merged");
    }
    if (!seen.insert(s.shard.index).second) {
      throw std::invalid_argument(s.dir.string() + ": shard " + shard_text(s.shard) +
                                  " is given twice");
    }
  }
  for (int i = 1; i <= first.shard.count; ++i) {
    if (seen.count(i) == 0) {
      throw std::invalid_argument("merge: shard " + shard_text({i, first.shard.count}) +
                                  " is missing (give every shard folder)");
    }
  }
}

// the shards' journals, copied whole into out_dir; returns meta.json's `merged_from`
json copy_journals(const StudySpec& spec, const fs::path& out_dir,
                   const std::vector<ShardFolder>& shards) {
  fs::create_directories(out_dir / "runs");
  json merged_from = json::array();
  for (const ShardFolder& s : shards) {
    for (const RunId& r : shard_runs(spec, s.shard)) {
      const fs::path from = journal_path(s.dir, spec, r.learner, r.seed);
      fs::copy_file(from, journal_path(out_dir, spec, r.learner, r.seed));
    }
    json entry = {{"dir", fs::absolute(s.dir).string()}, {"shard", shard_text(s.shard)}};
    for (const char* key : {"host", "jobs", "started_utc", "finished_utc", "wall_s",
                            "trials_this_session", "git_commit", "git_dirty"}) {
      if (s.meta.contains(key)) entry[key] = s.meta.at(key);
    }
    merged_from.push_back(entry);
  }
  return merged_from;
}

// the copied journals replayed as a resumed study that walks no new trial: the tables and
// meta.json; a run that stops before its budget removes the copies and throws
StudyOutcome replay_journals(const StudySpec& spec, const MergeOptions& options,
                             const json& merged_from, std::ostream& log) {
  std::atomic<bool> no_new_trial{true};
  StudyOptions study;
  study.out_dir = options.out_dir;
  study.jobs = options.jobs;
  study.resume = true;
  study.git_commit = options.git_commit;
  study.stop = &no_new_trial;
  study.meta_extra = {{"merged_from", merged_from}};
  StudyOutcome outcome = run_study(spec, study, log);
  if (!outcome.complete) {
    std::string unfinished;
    for (const RunRecord& r : outcome.runs) {
      if (!r.finished)
        unfinished += " " + spec.learners[r.learner].label + "-seed" + std::to_string(r.seed);
    }
    fs::remove_all(options.out_dir / "runs");
    throw std::invalid_argument("merge: the shards' journals of" + unfinished +
                                " stop before their budget: a shard is incomplete (resume it)");
  }
  return outcome;
}

}  // namespace

std::string shard_spec_text(const fs::path& shard_dir) {
  const fs::path spec = shard_dir / "spec.toml";
  if (!fs::exists(spec)) {
    throw std::invalid_argument(shard_dir.string() + ": no spec.toml: not a study folder");
  }
  return read_text(spec);
}

StudyOutcome merge_shards(const StudySpec& spec, const MergeOptions& options, std::ostream& log) {
  if (options.shard_dirs.empty()) throw std::invalid_argument("merge: no shard folder given");
  refuse_folder_with_journals(options.out_dir);
  std::vector<ShardFolder> shards;
  for (const fs::path& dir : options.shard_dirs) shards.push_back(read_shard(spec, dir));
  check_shards(spec, options, shards);
  // the journals, copied whole, then replayed: no trial is walked again
  const json merged_from = copy_journals(spec, options.out_dir, shards);
  return replay_journals(spec, options, merged_from, log);
}

}  // namespace wearlab::study
