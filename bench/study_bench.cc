// Study throughput: physical trials per second of a short study with 1 and 2 jobs (the scaling
// ratio), and the learners' cost per proposal, to set against a trial's cost.
#include <filesystem>
#include <sstream>

#include <benchmark/benchmark.h>

#include "deal/learner_factory.h"
#include "deal/random.h"
#include "study/study.h"
#include "study/study_spec.h"

namespace {

namespace fs = std::filesystem;

// the quick study's learners on the thesis course, two seeds x eight trials each
constexpr const char* kSpec = R"(
[study]
name = "bench"
seed = 1
seeds = 2
budget = 8
population = 4
[[learner]]
name = "deal"
[[learner]]
name = "ga"
[[learner]]
name = "hill-climbing"
)";

void BM_StudyTrialsPerSecond(benchmark::State& state) {
  const int jobs = static_cast<int>(state.range(0));
  const wearlab::study::StudySpec spec =
      wearlab::study::parse_study_spec(kSpec, "bench.toml", WEARLAB_DATA_DIR);
  long trials = 0;
  for (auto _ : state) {
    const fs::path out =
        fs::temp_directory_path() / ("wearlab-study-bench-" + std::to_string(jobs));
    fs::remove_all(out);
    wearlab::study::StudyOptions options;
    options.out_dir = out;
    options.jobs = jobs;
    std::ostringstream log;
    const auto outcome = wearlab::study::run_study(spec, options, log);
    for (const auto& run : outcome.runs) {
      for (const auto& p : run.proposals) trials += p.trial ? 1 : 0;
    }
    fs::remove_all(out);
  }
  state.counters["trials_per_s"] =
      benchmark::Counter(static_cast<double>(trials), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StudyTrialsPerSecond)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

// ask + screen + tell of one learner on the 20-gene box, with a synthetic speed
void BM_LearnerProposal(benchmark::State& state, const char* name) {
  wearlab::deal::SearchSpace space = wearlab::deal::uniform_box(20, 0.0, 1.0, 0.05);
  std::vector<Eigen::VectorXd> population(12, Eigen::VectorXd::Constant(20, 0.5));
  wearlab::deal::DealHistory history =
      wearlab::deal::DealHistory::of_deviation_reference(Eigen::VectorXd::Constant(20, 0.01));
  auto learner = wearlab::deal::find_learner_kind(name) == wearlab::deal::LearnerKind::kDeal
                     ? wearlab::deal::make_learner(name, {}, space, population, 1, history)
                     : wearlab::deal::make_learner(name, {}, space, population, 1);
  wearlab::deal::Rng rng(7);
  for (auto _ : state) {
    const auto c = learner->ask();
    if (learner->screen(c).accepted) learner->tell(c, 30.0 + wearlab::deal::normal(rng));
  }
}
BENCHMARK_CAPTURE(BM_LearnerProposal, deal, "deal");
BENCHMARK_CAPTURE(BM_LearnerProposal, ga, "ga");
BENCHMARK_CAPTURE(BM_LearnerProposal, hill_climbing, "hill-climbing");

}  // namespace

BENCHMARK_MAIN();
