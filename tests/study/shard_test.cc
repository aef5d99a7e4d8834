#include "study/shard.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include "study/study_spec.h"

namespace wearlab::study {
namespace {

// three learners with budgets 10, 5 and 10 (the study's), two seeds each: six runs
constexpr const char* kSpec = R"(
[study]
name = "shards"
seed = 3
seeds = 2
budget = 10
population = 3
[[learner]]
name = "ga"
[[learner]]
name = "hill-climbing"
budget = 5
[[learner]]
name = "random-search"
)";

StudySpec spec() {
  return parse_study_spec(kSpec, "shards.toml", WEARLAB_DATA_DIR);
}

std::vector<std::pair<std::size_t, int>> pairs(const std::vector<RunId>& runs) {
  std::vector<std::pair<std::size_t, int>> out;
  for (const RunId& r : runs) out.emplace_back(r.learner, r.seed);
  return out;
}

// "I/N" reads back as written
TEST(Shard, ParsesIndexAndCount) {
  EXPECT_EQ(parse_shard("2/8"), (Shard{2, 8}));
  EXPECT_EQ(parse_shard("1/1"), (Shard{1, 1}));
  EXPECT_EQ(shard_text({3, 12}), "3/12");
}

// every malformed shard is refused, naming the text
TEST(Shard, RefusesMalformedText) {
  for (const char* bad : {"0/2", "3/2", "2", "2/", "/2", "a/2", "2/b", "-1/2", "1/2/3", "1 /2"}) {
    try {
      parse_shard(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

// longest first: the two 10-trial learners' runs in spec order, then hill-climbing's
TEST(Shard, OrdersRunsLongestFirstKeepingSpecOrderOnTies) {
  const std::vector<std::pair<std::size_t, int>> expected = {{0, 1}, {0, 2}, {2, 1},
                                                             {2, 2}, {1, 1}, {1, 2}};
  EXPECT_EQ(pairs(runs_longest_first(spec())), expected);
}

// dealt by hand: budgets 10,10,10,10,5,5 to the least-loaded shard, lowest index on a tie
TEST(Shard, DealsEachRunToTheLeastLoadedShard) {
  const StudySpec s = spec();
  // two shards: loads 10|0, 10|10, 20|10, 20|20, 25|20, 25|25
  EXPECT_EQ(pairs(shard_runs(s, {1, 2})),
            (std::vector<std::pair<std::size_t, int>>{{0, 1}, {2, 1}, {1, 1}}));
  EXPECT_EQ(pairs(shard_runs(s, {2, 2})),
            (std::vector<std::pair<std::size_t, int>>{{0, 2}, {2, 2}, {1, 2}}));
  // four shards: 10,10,10,10 then the two 5s to shards 1 and 2
  EXPECT_EQ(pairs(shard_runs(s, {1, 4})),
            (std::vector<std::pair<std::size_t, int>>{{0, 1}, {1, 1}}));
  EXPECT_EQ(pairs(shard_runs(s, {4, 4})), (std::vector<std::pair<std::size_t, int>>{{2, 2}}));
}

// for every N the shards are disjoint and together hold every run exactly once
TEST(Shard, ShardsPartitionTheRuns) {
  const StudySpec s = spec();
  for (int n = 1; n <= 6; ++n) {
    std::multiset<std::pair<std::size_t, int>> seen;
    for (int i = 1; i <= n; ++i) {
      for (const auto& p : pairs(shard_runs(s, {i, n}))) seen.insert(p);
    }
    const auto all = pairs(runs_longest_first(s));
    const std::multiset<std::pair<std::size_t, int>> every(all.begin(), all.end());
    EXPECT_EQ(seen, every) << n << " shards";
  }
}

// more shards than runs would leave a shard with nothing to do: refused
TEST(Shard, RefusesMoreShardsThanRuns) {
  EXPECT_THROW(shard_runs(spec(), {1, 7}), std::invalid_argument);
  EXPECT_THROW(shard_runs(spec(), {3, 2}), std::invalid_argument);
}

// select_shard sets the runs and the "shard" meta.json entry merge_shards reads
TEST(Shard, SelectShardSetsRunsAndMeta) {
  const StudySpec s = spec();
  StudyOptions options;
  select_shard(s, {2, 4}, options);
  EXPECT_EQ(pairs(options.runs), (std::vector<std::pair<std::size_t, int>>{{0, 2}, {1, 2}}));
  const nlohmann::json& meta = options.meta_extra.at("shard");
  EXPECT_EQ(meta.at("index"), 2);
  EXPECT_EQ(meta.at("count"), 4);
  EXPECT_EQ(
      meta.at("runs"),
      nlohmann::json::parse(R"([{"learner":"ga","seed":2},{"learner":"hill-climbing","seed":2}])"));
}

// run_study refuses a run the spec does not have, and a run asked for twice, before any trial
TEST(Shard, RunStudyRefusesRunsOutsideTheSpecOrTwice) {
  const std::filesystem::path out = std::filesystem::path(WEARLAB_TEST_TMP) / "shard" / "refused";
  std::filesystem::remove_all(out);
  std::ostringstream log;
  StudyOptions options;
  options.out_dir = out;
  options.runs = {{0, 3}};
  EXPECT_THROW(run_study(spec(), options, log), std::invalid_argument);
  options.runs = {{3, 1}};
  EXPECT_THROW(run_study(spec(), options, log), std::invalid_argument);
  options.runs = {{1, 2}, {0, 1}, {1, 2}};
  EXPECT_THROW(run_study(spec(), options, log), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(out / "runs" / "ga-seed1.jsonl"));
}

// `wearlab study --shard` with a malformed shard exits 2 (bad input) before any trial
TEST(Shard, CommandRefusesAMalformedShard) {
  const std::filesystem::path out = std::filesystem::path(WEARLAB_TEST_TMP) / "shard" / "command";
  std::filesystem::remove_all(out);
  const std::string command = std::string(WEARLAB_BINARY) + " study --out " + out.string() +
                              " --shard 3/2 --no-plot > /dev/null 2>&1";
  const int raw = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 2) << raw;
  EXPECT_FALSE(std::filesystem::exists(out / "runs"));
}

}  // namespace
}  // namespace wearlab::study
