#include "aibo/protocol/course.h"

#include <stdexcept>
#include <string>

namespace wearlab::aibo {
namespace {

double stop_to_face_m(const Course& c) {
  return c.stop_distance_m + c.chest_ir_forward_m;
}

}  // namespace

void validate_course(const Course& c) {
  const auto require = [](bool ok, const std::string& what, double value) {
    if (!ok) {
      throw std::invalid_argument("course: " + what + ", got " + std::to_string(value));
    }
  };
  require(c.box_gap_m > 0.0, "box_gap_m must be > 0", c.box_gap_m);
  require(c.box_width_m > 0.0, "box_width_m must be > 0", c.box_width_m);
  require(c.box_length_m > 0.0, "box_length_m must be > 0", c.box_length_m);
  require(c.box_height_m > 0.0, "box_height_m must be > 0", c.box_height_m);
  require(c.start_gap_m > 0.0, "start_gap_m must be > 0", c.start_gap_m);
  require(c.stop_distance_m > 0.0, "stop_distance_m must be > 0", c.stop_distance_m);
  require(c.chest_ir_forward_m >= 0.0, "chest_ir_forward_m must be >= 0", c.chest_ir_forward_m);
  require(lap_distance_m(c, 1) > 0.0,
          "box_gap_m must exceed start_gap_m + stop_distance_m + chest_ir_forward_m (lap 1 m)",
          lap_distance_m(c, 1));
  require(lap_distance_m(c, 2) > 0.0,
          "box_gap_m must exceed 2 (stop_distance_m + chest_ir_forward_m - turn_centre_forward_m)"
          " (lap 2 m)",
          lap_distance_m(c, 2));
}

double lap_distance_m(const Course& c, int lap) {
  if (lap < 1)
    throw std::invalid_argument("course: lap " + std::to_string(lap) + ", expected >= 1");
  if (lap == 1) return c.box_gap_m - c.start_gap_m - stop_to_face_m(c);
  return c.box_gap_m - 2.0 * stop_to_face_m(c) + 2.0 * c.turn_centre_forward_m;
}

double lap_distance_m(const Course& c, int lap, double standing_chest_m) {
  if (!(standing_chest_m > 0.0)) {
    throw std::invalid_argument("course: standing chest reading " +
                                std::to_string(standing_chest_m) + " m, expected > 0");
  }
  if (lap == 1) return lap_distance_m(c, 1);
  return lap_distance_m(c, lap) - (standing_chest_m - c.stop_distance_m);
}

Course course_for_mean_lap_distance(const Course& course, int laps, double mean_lap_distance_m) {
  if (laps < 1)
    throw std::invalid_argument("course: laps " + std::to_string(laps) + ", expected >= 1");
  // mean = G - [S + (D + c) + (laps - 1) (2 (D + c) - 2 t)] / laps, solved for the gap G
  const double later_m = 2.0 * stop_to_face_m(course) - 2.0 * course.turn_centre_forward_m;
  Course out = course;
  out.box_gap_m = mean_lap_distance_m +
                  (course.start_gap_m + stop_to_face_m(course) + (laps - 1) * later_m) / laps;
  validate_course(out);
  return out;
}

std::vector<double> lap_distances_m(const Course& course, int laps) {
  std::vector<double> out;
  for (int lap = 1; lap <= laps; ++lap) out.push_back(lap_distance_m(course, lap));
  return out;
}

}  // namespace wearlab::aibo
