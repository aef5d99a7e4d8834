#include "deal/learner.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "deal/random_search.h"

namespace wearlab::deal {
namespace {

// the protocol is ask → screen → tell: telling before screening, asking twice, or telling a
// different candidate are logic errors; a non-finite value is bad input
TEST(Learner, EnforcesAskScreenTellOrder) {
  const SearchSpace space = uniform_box(2, 0.0, 1.0, 0.1);
  RandomSearch rs(RandomSearchSettings{}, space, {}, {}, 1);
  Candidate c = rs.ask();
  EXPECT_THROW(rs.tell(c, 1.0), std::logic_error);
  EXPECT_THROW(rs.ask(), std::logic_error);
  ASSERT_TRUE(rs.screen(c).accepted);
  EXPECT_THROW(rs.ask(), std::logic_error);
  Candidate other = c;
  other.id = 5;
  EXPECT_THROW(rs.tell(other, 1.0), std::logic_error);
  EXPECT_THROW(rs.tell(c, std::nan("")), std::invalid_argument);
  rs.tell(c, 2.0);
  EXPECT_EQ(rs.told(), 1);
  EXPECT_EQ(rs.best().value, 2.0);
  EXPECT_EQ(rs.best().genes, c.genes);
}

// a trial's cost must be a finite life used >= 0; a rejected cost leaves the candidate
// awaiting its value, and a learner that ignores cost ends as with the two-argument tell
TEST(Learner, ValidatesTheCostOfATrial) {
  const SearchSpace space = uniform_box(2, 0.0, 1.0, 0.1);
  RandomSearch with_cost(RandomSearchSettings{}, space, {}, {}, 1);
  RandomSearch without(RandomSearchSettings{}, space, {}, {}, 1);
  const Candidate c = with_cost.ask();
  ASSERT_TRUE(with_cost.screen(c).accepted);
  EXPECT_THROW(with_cost.tell(c, 1.0, -0.1), std::invalid_argument);
  EXPECT_THROW(with_cost.tell(c, 1.0, std::nan("")), std::invalid_argument);
  EXPECT_THROW(with_cost.tell(c, 1.0, INFINITY), std::invalid_argument);
  with_cost.tell(c, 1.0, 0.25);
  const Candidate d = without.ask();
  without.screen(d);
  without.tell(d, 1.0);
  EXPECT_EQ(with_cost.state(), without.state());
}

// initial individuals are checked: outside the box, wrong size, or a value count mismatch
TEST(Learner, ValidatesTheInitialPopulation) {
  const SearchSpace space = uniform_box(2, 0.0, 1.0, 0.1);
  EXPECT_THROW(RandomSearch({}, space, {Eigen::Vector2d(0.5, 2.0)}, {}, 1), std::invalid_argument);
  EXPECT_THROW(RandomSearch({}, space, {Eigen::Vector3d::Zero()}, {}, 1), std::invalid_argument);
  EXPECT_THROW(RandomSearch({}, space, {Eigen::Vector2d::Zero()}, {1.0, 2.0}, 1),
               std::invalid_argument);
  // known values are not asked again and count for the best
  RandomSearch rs({}, space, {Eigen::Vector2d(0.2, 0.3)}, {4.0}, 1);
  EXPECT_EQ(rs.best().value, 4.0);
  EXPECT_EQ(rs.ask().origin, "sample");
}

}  // namespace
}  // namespace wearlab::deal
