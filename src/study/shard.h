#pragma once
/// Job-array shards: a study's runs cut into N disjoint, deterministic slices, so that N
/// independent jobs (a Slurm array, a shell loop) each run one slice into a folder of their
/// own, later combined by merge_shards (study/merge.h). Also the longest-first order the MPI
/// scheduler hands runs out in.

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/study.h"
#include "study/study_spec.h"

namespace wearlab::study {

/// The `index`-th (1-based) of `count` slices of a study's runs.
struct Shard {
  int index = 1;
  int count = 1;
  bool operator==(const Shard&) const = default;
};

/// Parses "I/N" with 1 <= I <= N. Throws std::invalid_argument naming the text and what was
/// expected.
Shard parse_shard(std::string_view text);

/// "I/N".
std::string shard_text(Shard shard);

/// Every run of the study, longest expected first: by trial budget, descending; equal budgets
/// in spec order (learner-major, then seed).
std::vector<RunId> runs_longest_first(const StudySpec& spec);

/// The runs of `shard`, in the order they start. Runs are dealt longest first, each to the
/// shard with the fewest budgeted trials so far (the lowest index on a tie), so the N shards
/// are disjoint, together hold every run, and carry nearly equal trial counts. Throws
/// std::invalid_argument when the shard has no run (more shards than runs) or is malformed.
std::vector<RunId> shard_runs(const StudySpec& spec, Shard shard);

/// meta.json's "shard": {"index", "count", "runs": [{"learner": label, "seed": s}, ...]}.
nlohmann::json shard_meta(const StudySpec& spec, Shard shard);

/// Makes `options` run only `shard`: its runs, and its "shard" in meta.json (which
/// merge_shards reads).
void select_shard(const StudySpec& spec, Shard shard, StudyOptions& options);

}  // namespace wearlab::study
