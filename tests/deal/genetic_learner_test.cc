#include "deal/genetic_learner.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace wearlab::deal {
namespace {

SearchSpace box(int n) {
  return uniform_box(n, 0.0, 100.0, 1.0);
}

// [0, 100]^n with every step 1, so the mutation constants are ±1, ..., ±6
SearchSpace unit_step_box(int n) {
  return uniform_box(n, 0.0, 100.0, 0.01);
}

// a population whose member i has every gene equal to 10 (i + 1)
std::vector<Eigen::VectorXd> striped_population(int size, int n) {
  std::vector<Eigen::VectorXd> pop;
  for (int i = 0; i < size; ++i) {
    pop.push_back(Eigen::VectorXd::Constant(n, 5.0 * (i + 1)));
  }
  return pop;
}

std::vector<double> speeds(int size) {
  std::vector<double> v;
  for (int i = 0; i < size; ++i) {
    v.push_back(20.0 + i);
  }
  return v;
}

std::string error_of(const GaSettings& s, int n) {
  try {
    GeneticLearner(s, box(n), {}, {}, 1);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// without mutation every child is parent one | parent two | parent one of two distinct members
TEST(GeneticLearner, ChildrenAreCrossoversOfTwoMembers) {
  GaSettings s;
  s.mutation_probability = 0.0;
  const int n = 8;
  GeneticLearner ga(s, box(n), striped_population(12, n), speeds(12), 3);
  for (int k = 0; k < 200; ++k) {
    const Candidate c = ga.ask();
    ASSERT_EQ(c.origin, "offspring");
    ASSERT_TRUE(ga.screen(c).accepted);
    // three runs of constant value: outer ends equal, middle different
    const double one = c.genes[0];
    ASSERT_EQ(c.genes[n - 1], one);
    int changes = 0;
    for (int g = 1; g < n; ++g) {
      changes += c.genes[g] != c.genes[g - 1] ? 1 : 0;
    }
    ASSERT_EQ(changes, 2);
    ga.tell(c, 0.0);  // slower than everyone: the population stays
  }
}

// the initial individuals without values are asked first, then offspring
TEST(GeneticLearner, AsksInitialPopulationFirst) {
  const int n = 5;
  GeneticLearner ga(GaSettings{}, box(n), striped_population(12, n), {}, 1);
  for (int i = 0; i < 12; ++i) {
    const Candidate c = ga.ask();
    EXPECT_EQ(c.origin, "initial");
    EXPECT_EQ(c.genes, striped_population(12, n)[static_cast<std::size_t>(i)]);
    ASSERT_TRUE(ga.screen(c).accepted);
    ga.tell(c, 30.0 + i);
  }
  EXPECT_EQ(ga.ask().origin, "offspring");
  EXPECT_EQ(ga.best().value, 41.0);
}

// a child faster than the slowest replaces it; a slower one does not
TEST(GeneticLearner, FasterChildReplacesTheSlowest) {
  const int n = 5;
  GeneticLearner ga(GaSettings{}, box(n), striped_population(12, n), speeds(12), 4);
  Candidate c = ga.ask();
  ga.screen(c);
  ga.tell(c, 19.0);
  EXPECT_EQ(ga.fitness().minCoeff(), 20.0);
  c = ga.ask();
  ga.screen(c);
  ga.tell(c, 25.5);
  EXPECT_EQ(ga.fitness()[0], 25.5);
  EXPECT_EQ(ga.population()[0], c.genes);
}

// "faster than the fastest" replaces only on a new best; "always" replaces regardless;
// inheriting the replaced fitness keeps the old value in the slot
TEST(GeneticLearner, ReplacementRulesAreSelectable) {
  const int n = 5;
  GaSettings best_only;
  best_only.replacement = 1;
  GeneticLearner a(best_only, box(n), striped_population(12, n), speeds(12), 4);
  Candidate c = a.ask();
  a.screen(c);
  a.tell(c, 25.0);
  EXPECT_EQ(a.fitness()[0], 20.0);
  c = a.ask();
  a.screen(c);
  a.tell(c, 40.0);
  EXPECT_EQ(a.fitness()[0], 40.0);

  GaSettings always;
  always.replacement = 2;
  GeneticLearner b(always, box(n), striped_population(12, n), speeds(12), 4);
  c = b.ask();
  b.screen(c);
  b.tell(c, 1.0);
  EXPECT_EQ(b.fitness()[0], 1.0);

  GaSettings inherit;
  inherit.inherit_replaced_fitness = true;
  GeneticLearner d(inherit, box(n), striped_population(12, n), speeds(12), 4);
  c = d.ask();
  d.screen(c);
  d.tell(c, 30.0);
  EXPECT_EQ(d.population()[0], c.genes);
  EXPECT_EQ(d.fitness()[0], 20.0);
}

// impossible settings are errors naming the setting and its value
TEST(GeneticLearner, ImpossibleSettingsAreNamed) {
  GaSettings s;
  s.population_size = 1;
  EXPECT_NE(error_of(s, 5).find("population_size = 1"), std::string::npos);
  s = GaSettings{};
  s.mutation_probability = 1.5;
  EXPECT_NE(error_of(s, 5).find("mutation_probability = 1.5"), std::string::npos);
  s = GaSettings{};
  s.mutation_constant_count = 7;
  EXPECT_NE(error_of(s, 5).find("mutation_constant_count = 7"), std::string::npos);
  DealSettings d;
  EXPECT_THROW(d.validate(11), std::invalid_argument);  // twelve of eleven genes
  d.diversity_reference = 21;
  try {
    d.validate(20);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("diversity_reference = 21"), std::string::npos);
  }
  EXPECT_THROW(parse_ga_settings({{"populaton_size", 12}}), std::invalid_argument);
}

// DEAL accepts a child exactly when its divergence count reaches the diversity reference,
// and a rejected child leaves the population unchanged
TEST(GeneticLearner, DealScreensByTheDivergentThreshold) {
  const int n = 6;
  DealSettings s;
  s.diversity_reference = 3;
  s.ga.mutation_probability = 1.0;
  DealHistory h;
  h.individuals = {Eigen::VectorXd::Constant(n, 40.0), Eigen::VectorXd::Constant(n, 50.0),
                   Eigen::VectorXd::Constant(n, 60.0)};
  GeneticLearner deal(s, h, box(n), striped_population(12, n), speeds(12), 8);
  const HistoryStatistics stats = deal.history_statistics();
  EXPECT_EQ(stats.count, 3);
  int accepted = 0;
  int rejected = 0;
  for (int k = 0; k < 300; ++k) {
    const auto before = deal.population();
    const Candidate c = deal.ask();
    const ScreenResult r = deal.screen(c);
    const int count = divergence_count(stats, c.genes);
    ASSERT_EQ(r.accepted, count >= 3);
    if (r.accepted) {
      ++accepted;
      deal.tell(c, 10.0);
    } else {
      ++rejected;
      EXPECT_NE(r.reason.find(std::to_string(count) + " of 6 genes"), std::string::npos);
      EXPECT_EQ(deal.population(), before);
    }
  }
  EXPECT_GT(accepted, 0);
  EXPECT_GT(rejected, 0);
  EXPECT_EQ(deal.rejected(), rejected);
}

// the tolerant threshold keeps every child inside the safe region, flagging clamped ones
TEST(GeneticLearner, DealClampsChildrenIntoTheSafeRegion) {
  const int n = 6;
  DealSettings s;
  s.diversity_reference = 1;
  s.ga.mutation_constant_scale = 5.0;
  DealHistory h;
  h.individuals = striped_population(7, n);
  h.safe_lower = Eigen::VectorXd::Constant(n, 20.0);
  h.safe_upper = Eigen::VectorXd::Constant(n, 40.0);
  GeneticLearner deal(s, h, box(n), striped_population(12, n), speeds(12), 2);
  int clamped = 0;
  for (int k = 0; k < 200; ++k) {
    const Candidate c = deal.ask();
    ASSERT_GE(c.genes.minCoeff(), 20.0);
    ASSERT_LE(c.genes.maxCoeff(), 40.0);
    clamped += c.clamped ? 1 : 0;
    if (deal.screen(c).accepted) {
      deal.tell(c, 0.0);
    }
  }
  EXPECT_GT(clamped, 0);
}

// the default safe region is the history's μ ± max(3 σ_ref, a quarter of the box): with
// history genes 49 and 51 (μ 50, σ_ref 1) in a [0, 100] box it is [25, 75]; a population at
// 70-92 makes children the GA walks unclamped (all within [64, 98]) but DEAL clamps to 75
TEST(GeneticLearner, DealClampsAChildTheGaWouldNot) {
  const int n = 6;
  std::vector<Eigen::VectorXd> pop;
  for (int i = 0; i < 12; ++i) {
    pop.push_back(Eigen::VectorXd::Constant(n, 70.0 + 2.0 * i));
  }
  DealSettings s;
  s.diversity_reference = 1;
  s.screening = false;
  const DealHistory h = DealHistory::of_individuals(
      {Eigen::VectorXd::Constant(n, 49.0), Eigen::VectorXd::Constant(n, 51.0)});
  GeneticLearner deal(s, h, unit_step_box(n), pop, speeds(12), 5);
  GeneticLearner ga(s.ga, unit_step_box(n), pop, speeds(12), 5);
  EXPECT_EQ(deal.region_lower(), Eigen::VectorXd::Constant(n, 25.0));
  EXPECT_EQ(deal.region_upper(), Eigen::VectorXd::Constant(n, 75.0));
  int deal_clamped = 0;
  for (int k = 0; k < 50; ++k) {
    const Candidate g = ga.ask();
    const Candidate d = deal.ask();
    ASSERT_FALSE(g.clamped) << "GA child " << k;
    ASSERT_LE(d.genes.maxCoeff(), 75.0);
    deal_clamped += d.clamped ? 1 : 0;
    ga.screen(g);
    ga.tell(g, 0.0);
    ASSERT_TRUE(deal.screen(d).accepted);
    deal.tell(d, 0.0);
  }
  EXPECT_GT(deal_clamped, 0);
}

// a gene whose σ_ref is 0 keeps a searchable safe region of half-width
// tolerant_min_fraction × the box width, and the region never leaves the box
TEST(GeneticLearner, DealSafeRegionHasAMinimumWidthInsideTheBox) {
  const int n = 3;
  DealSettings s;
  s.diversity_reference = 1;
  s.tolerant_min_fraction = 0.1;
  const DealHistory h = DealHistory::of_individuals(
      {Eigen::Vector3d(10.0, 50.0, 95.0), Eigen::Vector3d(10.0, 50.0, 85.0)});
  GeneticLearner deal(s, h, box(n), striped_population(12, n), speeds(12), 1);
  // gene 1: σ 0 → 10 ± 10; gene 2: σ 0 → 50 ± 10; gene 3: μ 90, σ 5 → 90 ± 15, capped at 100
  EXPECT_EQ(deal.region_lower(), Eigen::Vector3d(0.0, 40.0, 75.0));
  EXPECT_EQ(deal.region_upper(), Eigen::Vector3d(20.0, 60.0, 100.0));
}

// where the history is wide (genes 30 and 70: σ_ref 20) and the population sits at its mean
// (50 ± 5.5), no child can reach |x − μ| > σ_ref √(3/2) ≈ 24.5 in any gene (the mutation
// constants are at most ±6), so DEAL must reject every child; each verdict is checked
// against σ_tmp computed directly from history ∪ {child} (Equation 3.2)
TEST(GeneticLearner, DealRejectsChildrenThatCannotDiverge) {
  const int n = 6;
  std::vector<Eigen::VectorXd> pop;
  for (int i = 0; i < 12; ++i) {
    pop.push_back(Eigen::VectorXd::Constant(n, 44.5 + i));
  }
  DealSettings s;
  s.diversity_reference = 1;
  const std::vector<Eigen::VectorXd> history = {Eigen::VectorXd::Constant(n, 30.0),
                                                Eigen::VectorXd::Constant(n, 70.0)};
  GeneticLearner deal(s, DealHistory::of_individuals(history), unit_step_box(n), pop, speeds(12),
                      6);
  const Eigen::VectorXd sigma_ref = population_deviation(history);
  int rejected = 0;
  for (int k = 0; k < 100; ++k) {
    const Candidate c = deal.ask();
    std::vector<Eigen::VectorXd> with_child = history;
    with_child.push_back(c.genes);
    const Eigen::VectorXd sigma_tmp = population_deviation(with_child);
    const int count = static_cast<int>((sigma_tmp.array() > sigma_ref.array()).count());
    const ScreenResult r = deal.screen(c);
    ASSERT_EQ(r.accepted, count >= 1);
    rejected += r.accepted ? 0 : 1;
    if (r.accepted) {
      deal.tell(c, 0.0);
    }
  }
  EXPECT_EQ(rejected, 100);
  // with the screen off, the same DEAL walks every child
  s.screening = false;
  GeneticLearner open(s, DealHistory::of_individuals(history), unit_step_box(n), pop, speeds(12),
                      6);
  for (int k = 0; k < 100; ++k) {
    const Candidate c = open.ask();
    ASSERT_TRUE(open.screen(c).accepted);
    open.tell(c, 0.0);
  }
  EXPECT_EQ(open.rejected(), 0);
}

// with the screen off and the safe region the whole box, DEAL proposes exactly the GA's
// children: "DEAL's settings without screening" is the GA
TEST(GeneticLearner, DealWithoutScreeningOrRegionIsTheGa) {
  const int n = 6;
  DealSettings s;
  s.diversity_reference = 1;
  s.screening = false;
  s.tolerant_min_fraction = 1.0;
  const DealHistory h = DealHistory::of_individuals(striped_population(7, n));
  GeneticLearner deal(s, h, box(n), striped_population(12, n), speeds(12), 9);
  GeneticLearner ga(s.ga, box(n), striped_population(12, n), speeds(12), 9);
  for (int k = 0; k < 60; ++k) {
    const Candidate d = deal.ask();
    const Candidate g = ga.ask();
    ASSERT_EQ(d.genes, g.genes) << "child " << k;
    deal.screen(d);
    ga.screen(g);
    deal.tell(d, 10.0 + k);
    ga.tell(g, 10.0 + k);
  }
}

// DEAL continuing from a GA phase: built with 12 individuals and their known speeds, its
// first ask is an offspring (no re-walk), and best() is the fastest known one from the start
TEST(GeneticLearner, DealContinuesFromAGaPhaseWithoutReWalking) {
  const int n = 6;
  DealSettings s;
  s.diversity_reference = 1;
  const DealHistory h = DealHistory::of_individuals(striped_population(7, n));
  std::vector<double> values = speeds(12);
  values[4] = 50.0;
  GeneticLearner deal(s, h, box(n), striped_population(12, n), values, 3);
  EXPECT_TRUE(deal.best().evaluated);
  EXPECT_EQ(deal.best().value, 50.0);
  EXPECT_EQ(deal.best().genes, striped_population(12, n)[4]);
  const Candidate c = deal.ask();
  EXPECT_EQ(c.origin, "offspring");
  EXPECT_EQ(c.id, 0);
  EXPECT_EQ(deal.told(), 0);
}

// a history of one individual is an error naming the count, not a silent GA
TEST(GeneticLearner, DealRejectsAHistoryOfOneIndividual) {
  const int n = 6;
  DealSettings s;
  s.diversity_reference = 1;
  try {
    GeneticLearner(s, DealHistory::of_individuals({Eigen::VectorXd::Constant(n, 5.0)}), box(n),
                   striped_population(12, n), speeds(12), 1);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("1 static-reference individual"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace wearlab::deal
