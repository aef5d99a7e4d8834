#include "aibo/protocol/course.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace wearlab::aibo {
namespace {

// Lap 1 runs from the start to the stop, later laps stop to stop (hand-computed on the
// loopback course: 2.2 - 0.2 - 0.25 - 0.109136 and 2.2 - 2 (0.25 + 0.109136)).
TEST(Course, LapDistancesMatchHandComputedGeometry) {
  const Course course;
  EXPECT_NEAR(lap_distance_m(course, 1), 1.640864, 1e-12);
  EXPECT_NEAR(lap_distance_m(course, 2), 1.481728, 1e-12);
  EXPECT_NEAR(lap_distance_m(course, 3), 1.481728, 1e-12);
  const std::vector<double> laps = lap_distances_m(course, 2);
  ASSERT_EQ(laps.size(), 2u);
  EXPECT_DOUBLE_EQ(laps[1], lap_distance_m(course, 2));
}

// Turning about a point c ahead of the body origin moves the origin 2c toward the box just
// reached, so every lap after a turn is 2c longer.
TEST(Course, TurnCentreAheadLengthensLaterLapsByTwiceItsOffset) {
  Course course;
  course.turn_centre_forward_m = 0.03;
  EXPECT_NEAR(lap_distance_m(course, 2) - lap_distance_m(Course{}, 2), 0.06, 1e-12);
  EXPECT_DOUBLE_EQ(lap_distance_m(course, 1), lap_distance_m(Course{}, 1));
}

// The course of a logged mean lap distance gives back that mean, and the loopback course's
// own mean (two laps of 1.640864 and 1.481728 m) gives back its 2.2 m gap.
TEST(Course, CourseForMeanLapDistanceRecoversTheGap) {
  const Course thesis = course_for_mean_lap_distance(Course{}, 2, 1.8);
  EXPECT_NEAR(0.5 * (lap_distance_m(thesis, 1) + lap_distance_m(thesis, 2)), 1.8, 1e-12);
  EXPECT_NEAR(course_for_mean_lap_distance(Course{}, 2, 0.5 * (1.640864 + 1.481728)).box_gap_m, 2.2,
              1e-12);
  EXPECT_NEAR(lap_distance_m(course_for_mean_lap_distance(Course{}, 1, 0.6), 1), 0.6, 1e-12);
  EXPECT_THROW(course_for_mean_lap_distance(Course{}, 0, 1.0), std::invalid_argument);
}

// A course that leaves nothing to walk, or with a non-positive size, is refused by name.
TEST(Course, RejectsCoursesWithoutALap) {
  Course c;
  c.box_gap_m = 0.6;  // lap 2: 0.6 - 0.718 < 0
  try {
    validate_course(c);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lap 2"), std::string::npos) << e.what();
  }
  c = {};
  c.box_width_m = 0.0;
  EXPECT_THROW(validate_course(c), std::invalid_argument);
  EXPECT_THROW(lap_distance_m(Course{}, 0), std::invalid_argument);
  EXPECT_NO_THROW(validate_course(Course{}));
}

}  // namespace
}  // namespace wearlab::aibo
