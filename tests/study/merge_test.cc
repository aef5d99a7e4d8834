#include "study/merge.h"

#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "study/shard.h"
#include "study/study.h"
#include "study/study_spec.h"
#include "study_test_support.h"

namespace wearlab::study {
namespace {

namespace fs = std::filesystem;

// two learners x two seeds x three trials on a one-lap course: four runs, twelve trials
constexpr const char* kSpec = R"(
[study]
name = "merge"
seed = 11
seeds = 2
budget = 3
population = 3
rest_s = 5.0
[protocol]
laps = 1
box_gap_m = 0.9
[[learner]]
name = "deal"
[[learner]]
name = "hill-climbing"
)";

const std::array<const char*, 4> kCsvFiles = {"trials.csv", "servos.csv", "runs.csv",
                                              "summary.csv"};

StudySpec spec() {
  return parse_study_spec(kSpec, "merge.toml", WEARLAB_DATA_DIR);
}

using testing::slurp;

void put(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// the study's two shards, each in a folder of its own
class MergeStudy : public ::testing::Test {
 protected:
  void SetUp() override {
    // ctest runs each test in its own process, possibly at the same time: one folder each
    root_ = fs::path(WEARLAB_TEST_TMP) / "merge" / std::to_string(getpid());
    fs::remove_all(root_);
    std::ostringstream log;
    for (int i = 1; i <= 2; ++i) {
      StudyOptions options;
      options.out_dir = shard_dir(i);
      select_shard(spec(), {i, 2}, options);
      const StudyOutcome outcome = run_study(spec(), options, log);
      ASSERT_TRUE(outcome.complete);
      ASSERT_FALSE(fs::exists(shard_dir(i) / "trials.csv")) << "a shard wrote the study's tables";
    }
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path shard_dir(int i) const { return root_ / ("shard" + std::to_string(i)); }

  // merges the given shards into root/merged; the refusal's message, or "" when it merged
  std::string merge(const std::vector<fs::path>& shards) {
    MergeOptions options;
    options.out_dir = root_ / "merged";
    options.shard_dirs = shards;
    std::ostringstream log;
    try {
      merge_shards(spec(), options, log);
    } catch (const std::invalid_argument& e) {
      EXPECT_FALSE(fs::exists(root_ / "merged" / "runs" / "deal-seed1.jsonl"))
          << "a refused merge left journals";
      EXPECT_FALSE(fs::exists(root_ / "merged" / "trials.csv")) << "a refused merge wrote tables";
      return e.what();
    }
    return "";
  }

  fs::path root_;
};

// shard 2/2 and shard 1/2, merged, give the bytes of the whole study on one thread
TEST_F(MergeStudy, ShardsMergeToTheBytesOfOneRun) {
  StudyOptions whole;
  whole.out_dir = root_ / "whole";
  std::ostringstream log;
  run_study(spec(), whole, log);
  ASSERT_EQ(merge({shard_dir(2), shard_dir(1)}), "");
  for (const char* f : kCsvFiles)
    EXPECT_EQ(slurp(root_ / "merged" / f), slurp(root_ / "whole" / f)) << f;
  const nlohmann::json meta = nlohmann::json::parse(slurp(root_ / "merged" / "meta.json"));
  ASSERT_EQ(meta.at("merged_from").size(), 2u);
  EXPECT_EQ(meta.at("merged_from")[0].at("shard"), "2/2");
  EXPECT_EQ(meta.at("trials_this_session"), 0) << "the merge walked trials";
}

// a shard whose spec.toml is another study's is refused, naming its folder
TEST_F(MergeStudy, RefusesAShardOfAnotherSpec) {
  put(shard_dir(2) / "spec.toml", slurp(shard_dir(2) / "spec.toml") + "# another study\n");
  const std::string why = merge({shard_dir(1), shard_dir(2)});
  EXPECT_NE(why.find(shard_dir(2).string() + ": spec.toml differs"), std::string::npos) << why;
}

// a shard made by another build is refused, naming the key and both values
TEST_F(MergeStudy, RefusesAShardOfAnotherBuild) {
  nlohmann::json meta = nlohmann::json::parse(slurp(shard_dir(1) / "meta.json"));
  meta["build_git_commit"] = "0123abc";
  put(shard_dir(1) / "meta.json", meta.dump(2));
  const std::string why = merge({shard_dir(1), shard_dir(2)});
  EXPECT_NE(why.find("'build_git_commit' is \"0123abc\""), std::string::npos) << why;
}

// a shard with another robot file (its digest differs) is refused
TEST_F(MergeStudy, RefusesAShardOfOtherInputs) {
  nlohmann::json meta = nlohmann::json::parse(slurp(shard_dir(2) / "meta.json"));
  meta["inputs_sha256"]["urdf"]["sha256"] = std::string(64, '0');
  put(shard_dir(2) / "meta.json", meta.dump(2));
  const std::string why = merge({shard_dir(1), shard_dir(2)});
  EXPECT_NE(why.find("'inputs_sha256'"), std::string::npos) << why;
}

// a shard that never finished (no meta.json) is refused
TEST_F(MergeStudy, RefusesAnUnfinishedShard) {
  fs::remove(shard_dir(1) / "meta.json");
  const std::string why = merge({shard_dir(1), shard_dir(2)});
  EXPECT_NE(why.find("has not finished"), std::string::npos) << why;
}

// a journal cut short after the shard finished is found by the replay and refused
TEST_F(MergeStudy, RefusesAShardWhoseJournalStopsShort) {
  const fs::path journal = shard_dir(2) / "runs" / "hill-climbing-seed2.jsonl";
  ASSERT_TRUE(fs::exists(journal)) << "shard 2/2 should hold hill-climbing seed 2";
  std::string text = slurp(journal);
  text.erase(text.rfind('\n', text.size() - 2) + 1);
  put(journal, text);
  const std::string why = merge({shard_dir(1), shard_dir(2)});
  EXPECT_NE(why.find("hill-climbing-seed2 stop before their budget"), std::string::npos) << why;
}

// the same shard twice, or a shard left out, is refused naming the shard
TEST_F(MergeStudy, RefusesARepeatedOrMissingShard) {
  EXPECT_NE(merge({shard_dir(1), shard_dir(1)}).find("shard 1/2 is given twice"),
            std::string::npos);
  EXPECT_NE(merge({shard_dir(1)}).find("shard 2/2 is missing"), std::string::npos);
}

// a folder that already holds a study is not merged into
TEST_F(MergeStudy, RefusesAnOutputFolderHoldingAStudy) {
  MergeOptions options;
  options.out_dir = shard_dir(1);
  options.shard_dirs = {shard_dir(1), shard_dir(2)};
  std::ostringstream log;
  EXPECT_THROW(merge_shards(spec(), options, log), std::invalid_argument);
}

}  // namespace
}  // namespace wearlab::study
