// One contract over every learner, built through the factory: stays in bounds, is
// deterministic under a seed, resumes by replay to the identical state, improves on a noisy
// sphere, and rejects impossible settings.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "deal/function_optimization.h"
#include "deal/learner_factory.h"
#include "deal/test_functions.h"

namespace wearlab::deal {
namespace {

constexpr int kGenes = 6;

SearchSpace contract_space() {
  return uniform_box(kGenes, -5.0, 5.0, 0.02);
}

std::vector<Eigen::VectorXd> contract_population(const std::string& name) {
  Rng rng(derive_seed(99, name));
  const int size = (name == "deal" || name == "deal-wear" || name == "ga") ? 12 : 1;
  std::vector<Eigen::VectorXd> pop;
  for (int i = 0; i < size; ++i) {
    Eigen::VectorXd x(kGenes);
    for (int g = 0; g < kGenes; ++g) {
      x[g] = uniform(rng, -5.0, 5.0);
    }
    pop.push_back(x);
  }
  return pop;
}

SettingsList contract_settings(const std::string& name) {
  if (name == "deal") {
    return {{"diversity_reference", 4}};
  }
  if (name == "deal-wear") {
    return {{"diversity_reference", 4}, {"wear_min_trials", 6}};
  }
  if (name == "bayesian-optimization") {
    return {{"restarts", 2}, {"fit_iterations", 15}, {"acquisition_samples", 200}};
  }
  return {};
}

std::unique_ptr<Learner> build(const std::string& name, std::uint64_t seed) {
  LearnerExtras extras;
  if (name == "deal" || name == "deal-wear") {
    DealHistory h;
    h.individuals = contract_population("history");
    Rng rng(5);
    for (int i = 0; i < 7; ++i) {
      Eigen::VectorXd x(kGenes);
      for (int g = 0; g < kGenes; ++g) {
        x[g] = uniform(rng, -5.0, 5.0);
      }
      h.individuals.push_back(x);
    }
    extras.history = h;
  }
  return make_learner(name, contract_settings(name), contract_space(), contract_population(name),
                      seed, extras);
}

// the smallest valid history
DealHistory two_individual_history() {
  return DealHistory::of_individuals(
      {Eigen::VectorXd::Zero(kGenes), Eigen::VectorXd::Ones(kGenes)});
}

// one recorded step of a run
struct Step {
  Candidate candidate;
  bool accepted = false;
  double value = 0.0;
  double cost = 0.0;  // robot life used by the trial [-]
};

// a trial's cost: wear growing with the first gene, so a wear-aware learner's screen acts
double contract_cost(const Eigen::VectorXd& genes) {
  return 0.01 * (1.0 + genes[0] + 5.0);
}

// runs `steps` proposals on the noisy sphere, recording them
std::vector<Step> drive(Learner& learner, int steps, std::uint64_t noise_seed) {
  const TestFunction f = parse_test_function("noisy-sphere");
  Rng noise(noise_seed);
  std::vector<Step> record;
  for (int k = 0; k < steps; ++k) {
    Step s;
    s.candidate = learner.ask();
    s.accepted = learner.screen(s.candidate).accepted;
    if (s.accepted) {
      s.value = -f.measure(s.candidate.genes, noise);
      s.cost = contract_cost(s.candidate.genes);
      learner.tell(s.candidate, s.value, s.cost);
    }
    record.push_back(s);
  }
  return record;
}

class LearnerContract : public ::testing::TestWithParam<std::string> {};

// every candidate lies inside the box, and the factory builds the learner it was asked for
TEST_P(LearnerContract, StaysInBounds) {
  auto learner = build(GetParam(), 1);
  EXPECT_EQ(learner->name(), GetParam());
  const SearchSpace space = contract_space();
  for (const Step& s : drive(*learner, 80, 2)) {
    ASSERT_TRUE(space.contains(s.candidate.genes)) << "candidate " << s.candidate.id;
  }
}

// two learners with the same seed propose the same candidates and reach the same state
TEST_P(LearnerContract, DeterministicUnderASeed) {
  auto a = build(GetParam(), 7);
  auto b = build(GetParam(), 7);
  const auto ra = drive(*a, 60, 3);
  const auto rb = drive(*b, 60, 3);
  for (std::size_t k = 0; k < ra.size(); ++k) {
    ASSERT_EQ(ra[k].candidate.genes, rb[k].candidate.genes) << "candidate " << k;
    ASSERT_EQ(ra[k].accepted, rb[k].accepted);
  }
  EXPECT_EQ(a->state(), b->state());
}

// a fresh learner fed the recorded (ask, screen, tell) sequence, costs included, reaches the
// identical state and proposes the identical next candidate; so does a clone
TEST_P(LearnerContract, ResumesByReplayToIdenticalState) {
  auto original = build(GetParam(), 11);
  const auto record = drive(*original, 50, 4);
  auto copy = original->clone();
  auto resumed = build(GetParam(), 11);
  for (const Step& s : record) {
    const Candidate c = resumed->ask();
    ASSERT_EQ(c.genes, s.candidate.genes) << "candidate " << s.candidate.id;
    ASSERT_EQ(resumed->screen(c).accepted, s.accepted);
    if (s.accepted) {
      resumed->tell(c, s.value, s.cost);
    }
  }
  EXPECT_EQ(resumed->state(), original->state());
  EXPECT_EQ(copy->state(), original->state());
  const Candidate next = original->ask();
  EXPECT_EQ(resumed->ask().genes, next.genes);
  EXPECT_EQ(copy->ask().genes, next.genes);
}

// run as `wearlab optimize` runs it, the learner ends below the best start on a noisy sphere
TEST_P(LearnerContract, ImprovesOnANoisySphere) {
  FunctionRunOptions o;
  o.learner = GetParam();
  o.settings = contract_settings(GetParam());
  o.function = "noisy-sphere";
  o.dimension = kGenes;
  o.budget = 120;
  o.seed = 21;
  const FunctionRunResult r = run_on_test_function(o);
  double start = INFINITY;
  for (const auto& row : r.trace) {
    if (row.origin == "initial") {
      start = std::min(start, row.value);
    }
  }
  ASSERT_TRUE(std::isfinite(start));
  EXPECT_LT(r.best_value, start);
  EXPECT_EQ(r.evaluations, 120);
}

// an unknown setting key and an impossible value are errors that name them
TEST_P(LearnerContract, RejectsImpossibleSettings) {
  const std::string name = GetParam();
  SettingsList bad = contract_settings(name);
  bad.emplace_back("no_such_setting", 1.0);
  try {
    make_learner(name, bad, contract_space(), {}, 1, two_individual_history());
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_setting"), std::string::npos) << e.what();
  }
  // one impossible value per learner (random search has no settings at all)
  const SettingsList impossible =
      name == "deal" || name == "ga" ? SettingsList{{"population_size", 1}}
      : name == "deal-wear"       ? SettingsList{{"wear_quantile", 1.5}, {"diversity_reference", 4}}
      : name == "hill-climbing"   ? SettingsList{{"sweep_length", 0}}
      : name == "cmaes"           ? SettingsList{{"sigma0", -0.1}}
      : name == "one-plus-one-es" ? SettingsList{{"sigma0", 2}}
      : name == "policy-gradient" ? SettingsList{{"policies_per_iteration", 1}}
      : name == "bayesian-optimization" ? SettingsList{{"xi", -1}}
                                        : SettingsList{};
  if (impossible.empty()) {
    return;
  }
  try {
    make_learner(name, impossible, contract_space(), {}, 1, two_individual_history());
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(impossible.front().first), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(EveryLearner, LearnerContract, ::testing::ValuesIn(learner_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string s;
                           for (const char c : info.param) {
                             s += c == '-' ? '_' : c;
                           }
                           return s;
                         });

}  // namespace
}  // namespace wearlab::deal
