#pragma once
/// Combining finished job-array shards (`wearlab study SPEC --shard I/N`) into one study
/// folder whose CSVs are byte-identical to a single-machine run of the whole study.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "study/study.h"
#include "study/study_spec.h"

namespace wearlab::study {

/// Options of `merge_shards`.
struct MergeOptions {
  std::filesystem::path out_dir;  ///< the merged study folder (must hold no journal)
  std::vector<std::filesystem::path> shard_dirs;  ///< every shard's folder, 1/N..N/N in any order
  int jobs = 1;                                   ///< threads replaying the journals (>= 1)
  std::string git_commit = "unknown";             ///< recorded in meta.json
};

/// The text of a shard folder's spec.toml. Throws std::invalid_argument naming the folder
/// when it has none.
std::string shard_spec_text(const std::filesystem::path& shard_dir);

/// Checks that the shards are the N shards of `spec`, each finished, all of this binary's
/// provenance (the meta.json keys spec_sha256, seed, build_git_commit, build, libraries and
/// the digests of inputs_sha256), then copies their journals into `out_dir/runs` and writes the
/// study's files from them. Throws std::invalid_argument naming the shard folder, the key and both
/// values for a shard of another spec or provenance, a missing or repeated shard, an unfinished
/// shard and an `out_dir` that already holds journals; no journal or table is left in `out_dir`
/// then.
StudyOutcome merge_shards(const StudySpec& spec, const MergeOptions& options, std::ostream& log);

}  // namespace wearlab::study
