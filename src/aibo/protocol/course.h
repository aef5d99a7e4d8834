#pragma once
/// The thesis's course (§3.3.1) as geometry: two boxes facing each other across the track, the
/// robot set down in front of the first box, facing the second. A lap ends when the chest
/// infrared sensor reads the box ahead at the stop distance; between laps the robot turns on
/// the spot. The distance each lap walks follows from this geometry alone, the same for the
/// simulated and the real robot (docs/lap-log-format.md, "Lap distance").
///
/// Frame: x along the track from the robot's start (its body-frame origin) toward the second
/// box, y to the left, z up. The first box's facing side lies at x = -start_gap_m, the second
/// box's at x = box_gap_m - start_gap_m, both centred on y = 0.

#include <vector>

namespace wearlab::aibo {

/// Forward offset of the ERS-7's chest infrared sensor from the body-frame origin [m]
/// (aibo-ers7.md §1.2, [TK-KIN] "Chest IR: r=109.136, d=-3.384" mm).
inline constexpr double kChestIrForwardM = 0.109136;
/// Longest distance the ERS-7's chest infrared sensor reports [m] (aibo-ers7.md §2
/// [SONY-MI7 3.2.5]: 100–900 mm); nothing in range reads this.
inline constexpr double kChestIrMaxM = 0.9;
/// Height of the chest infrared sensor below the body-frame origin [m] (same source).
inline constexpr double kChestIrBelowM = 0.003384;

/// The course's geometry.
struct Course {
  double box_gap_m = 2.2;         ///< between the boxes' facing sides [m] (thesis §3.3.1)
  double box_width_m = 0.15;      ///< across the track [m] (thesis §3.3.1: 15 x 25 x 40 cm)
  double box_length_m = 0.25;     ///< along the track [m] (thesis §3.3.1)
  double box_height_m = 0.40;     ///< [m] (thesis §3.3.1)
  double start_gap_m = 0.2;       ///< first box's facing side to the body origin at the start [m]
                                  ///< (the loopback course: the robot set down 20 cm from the box)
  double stop_distance_m = 0.25;  ///< chest IR reading that ends a lap [m] (thesis §3.3.1: "an
                                  ///< end point which is 25 centimetres from each box")
  double chest_ir_forward_m = kChestIrForwardM;  ///< chest sensor ahead of the body origin [m]
  double turn_centre_forward_m = 0.0;  ///< centre of the turn on the spot ahead of the body
                                       ///< origin [m] (0: the robot turns about its origin)
};

/// Throws std::invalid_argument naming the field when the course has a non-positive size or
/// leaves no distance to walk in some lap.
void validate_course(const Course& course);

/// Distance [m] the body origin walks in lap `lap` (1-based): the first lap from the start to
/// where the chest sensor reads the stop distance, box_gap - start_gap - (stop + chest offset);
/// every later lap from that stop, turned half round about the turn centre, to the same stop
/// at the other box, box_gap - 2 (stop + chest offset) + 2 turn_centre_forward. Throws
/// std::invalid_argument for lap < 1.
double lap_distance_m(const Course& course, int lap);

/// Distance [m] the body origin walks in lap `lap` (1-based) when the robot, standing still
/// before the turn that starts it, read `standing_chest_m` [m] on its chest sensor: a robot
/// coasts past the stop reading while it blends to its stand pose, and the lap after the turn
/// is longer by what it coasted, box_gap - (standing_chest + chest offset) - (stop + chest
/// offset) + 2 turn_centre_forward. Lap 1 is lap_distance_m(course, 1). Throws
/// std::invalid_argument for lap < 1 or a reading that is not > 0.
double lap_distance_m(const Course& course, int lap, double standing_chest_m);

/// The distances of laps 1..laps [m].
std::vector<double> lap_distances_m(const Course& course, int laps);

/// `course` with the box gap whose first `laps` laps average `mean_lap_distance_m` [m] (the
/// lap log's one distance per row, docs/lap-log-format.md): the course a logged trial walked,
/// when the rest of its geometry is `course`'s. Throws std::invalid_argument for laps < 1 or a
/// course that leaves no distance to walk.
Course course_for_mean_lap_distance(const Course& course, int laps, double mean_lap_distance_m);

}  // namespace wearlab::aibo
