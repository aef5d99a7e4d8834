// Each learner against random search on a fixed test function, over paired seeds: a learner
// that cannot beat random search is broken, whatever else its own tests say. Uses the study's
// own one-sided paired Wilcoxon signed-rank test (study/statistics.h).

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "deal/function_optimization.h"
#include "study/statistics.h"

namespace wearlab::study {
namespace {

constexpr int kSeeds = 10;
constexpr int kBudget = 200;
constexpr int kDimension = 10;
constexpr double kAlpha = 0.05;

// the noise-free f of each seed's final best (sphere in 10-D on [-5, 5]^10, 200 evaluations;
// the same seed gives every learner the same start)
std::vector<double> final_values(const std::string& learner) {
  std::vector<double> out;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    deal::FunctionRunOptions o;
    o.learner = learner;
    o.function = "sphere";
    o.dimension = kDimension;
    o.budget = kBudget;
    o.seed = static_cast<std::uint64_t>(seed);
    o.step_fraction = 0.05;
    out.push_back(deal::run_on_test_function(o).best_value);
  }
  return out;
}

std::string show(const std::vector<double>& v) {
  std::ostringstream s;
  for (double x : v) s << x << " ";
  return s.str();
}

class LearnerVersusRandom : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() { random_ = new std::vector<double>(final_values("random-search")); }
  static void TearDownTestSuite() { delete random_; }
  static std::vector<double>* random_;
};
std::vector<double>* LearnerVersusRandom::random_ = nullptr;

// the learner's final f is lower than random search's on paired seeds: one-sided Wilcoxon
// (f_learner - f_random tends to be negative) with p < 0.05
TEST_P(LearnerVersusRandom, BeatsRandomSearchOnPairedSeeds) {
  const std::vector<double> learner = final_values(GetParam());
  const WilcoxonResult test = wilcoxon_signed_rank(learner, *random_, Alternative::kLess);
  EXPECT_LT(test.p_value, kAlpha) << GetParam() << ": " << show(learner)
                                  << "\nrandom-search: " << show(*random_);
}

INSTANTIATE_TEST_SUITE_P(EveryLearner, LearnerVersusRandom,
                         ::testing::Values("ga", "deal", "hill-climbing", "cmaes",
                                           "one-plus-one-es"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

// the test has power against a learner no better than random: random search against itself
// with other seeds is not significant (a sanity check that the threshold can fail)
TEST(LearnerVersusRandomControl, RandomSearchDoesNotBeatItself) {
  const std::vector<double> a = final_values("random-search");
  std::vector<double> b;
  for (int seed = kSeeds + 1; seed <= 2 * kSeeds; ++seed) {
    deal::FunctionRunOptions o;
    o.learner = "random-search";
    o.function = "sphere";
    o.dimension = kDimension;
    o.budget = kBudget;
    o.seed = static_cast<std::uint64_t>(seed);
    o.step_fraction = 0.05;
    b.push_back(deal::run_on_test_function(o).best_value);
  }
  EXPECT_GE(wilcoxon_signed_rank(a, b, Alternative::kLess).p_value, kAlpha) << show(a) << "\n"
                                                                            << show(b);
}

}  // namespace
}  // namespace wearlab::study
