// Cost of one proposal of the learners that do real work per proposal: Bayesian optimisation
// at study sizes (a GP on up to 110 walked points over 20 genes, refitted every ask), CMA-ES,
// and DEAL (ask plus its divergent-threshold screen).
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "deal/learner_factory.h"
#include "deal/random.h"
#include "deal/test_functions.h"

namespace {

using wearlab::deal::Learner;

constexpr int kGenes = 20;

wearlab::deal::SearchSpace space() {
  return wearlab::deal::uniform_box(kGenes, -5.0, 5.0, 0.02);
}

// `count` points uniform in the box, with their (negated) sphere values
void random_points(int count, std::vector<Eigen::VectorXd>& points, std::vector<double>& values) {
  wearlab::deal::Rng rng(17);
  for (int i = 0; i < count; ++i) {
    Eigen::VectorXd x(kGenes);
    for (int g = 0; g < kGenes; ++g) {
      x[g] = wearlab::deal::uniform(rng, -5.0, 5.0);
    }
    points.push_back(x);
    values.push_back(-wearlab::deal::sphere(x));
  }
}

// one BO proposal with N points already walked (N = state.range(0)): hyperparameter fit with
// its restarts, then the expected-improvement search
void BM_BayesianOptimizationAsk(benchmark::State& state) {
  std::vector<Eigen::VectorXd> points;
  std::vector<double> values;
  random_points(static_cast<int>(state.range(0)), points, values);
  wearlab::deal::LearnerExtras extras;
  extras.initial_values = values;
  const auto prototype =
      wearlab::deal::make_learner("bayesian-optimization", {}, space(), points, 1, extras);
  for (auto _ : state) {
    state.PauseTiming();
    std::unique_ptr<Learner> bo = prototype->clone();
    state.ResumeTiming();
    benchmark::DoNotOptimize(bo->ask());
  }
}
BENCHMARK(BM_BayesianOptimizationAsk)
    ->Arg(12)
    ->Arg(30)
    ->Arg(60)
    ->Arg(110)
    ->Unit(benchmark::kMillisecond);

// one CMA-ES ask and tell in 20 genes (a full update every λ = 12 tells)
void BM_CmaesAskTell(benchmark::State& state) {
  auto es = wearlab::deal::make_learner("cmaes", {}, space(), {}, 1);
  for (auto _ : state) {
    const auto c = es->ask();
    es->screen(c);
    es->tell(c, -wearlab::deal::sphere(c.genes));
  }
}
BENCHMARK(BM_CmaesAskTell)->Unit(benchmark::kMicrosecond);

// one DEAL proposal and divergent-threshold screen in 20 genes
void BM_DealAskScreen(benchmark::State& state) {
  std::vector<Eigen::VectorXd> points;
  std::vector<double> values;
  random_points(19, points, values);
  wearlab::deal::LearnerExtras extras;
  extras.initial_values.assign(values.begin(), values.begin() + 12);
  extras.history = wearlab::deal::DealHistory::of_individuals(
      std::vector<Eigen::VectorXd>(points.begin() + 12, points.end()));
  auto deal = wearlab::deal::make_learner(
      "deal", {}, space(), std::vector<Eigen::VectorXd>(points.begin(), points.begin() + 12), 1,
      extras);
  for (auto _ : state) {
    const auto c = deal->ask();
    if (deal->screen(c).accepted) {
      deal->tell(c, -wearlab::deal::sphere(c.genes));
    }
  }
}
BENCHMARK(BM_DealAskScreen)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
