#include "physics/stand_check.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "physics_test_support.h"

namespace wearlab::physics {
namespace {

using testing::data_path;
using testing::robot_path;

// the package folder of the mesh robot's package:// meshes
LoadOptions with_packages() {
  return LoadOptions{.package_paths = {robot_path("packages")}};
}

// a stand held: healthy, no step warning, and the base sank by less than 5 % of its start
// height
void expect_stands(const StandReport& stand) {
  EXPECT_TRUE(stand.healthy) << stand.problem;
  EXPECT_FALSE(stand.step_warnings.any());
  EXPECT_GT(stand.base_height_start_m, 0.0);
  EXPECT_GT(stand.base_height_end_m, 0.95 * stand.base_height_start_m)
      << stand.base_height_start_m << " -> " << stand.base_height_end_m;
  EXPECT_EQ(stand.steps, 2000);
  EXPECT_GT(stand.steps_per_s, 0.0);
}

// the gains follow their closed form: kp = 20 M g h, kd = sqrt(kp M) h, A = 2 kd dt
TEST(StandCheck, GainsFollowTheirClosedForm) {
  const StandGains gains = stand_gains(10.0, 0.4, 0.001);
  EXPECT_NEAR(gains.stiffness_nm_rad, 20.0 * 10.0 * 9.81 * 0.4, 1e-9);
  EXPECT_NEAR(gains.damping_nm_s_rad, std::sqrt(784.8 * 10.0) * 0.4, 1e-9);
  EXPECT_NEAR(gains.armature_kg_m2, 2.0 * std::sqrt(7848.0) * 0.4 * 0.001, 1e-12);
  // a start height below 5 cm counts as 5 cm
  EXPECT_NEAR(stand_gains(1.0, 0.01, 0.001).stiffness_nm_rad, 20.0 * 9.81 * 0.05, 1e-12);
}

// the test quadruped starts with its paws 2 mm above the floor: 0.045 + 2 x 0.08 + 0.012 + 0.002
TEST(StandCheck, StartsWithTheLowestPointJustAboveTheFloor) {
  const RobotModel model = load_robot_model(data_path("quadruped.urdf"));
  const StandReport stand = run_stand(model);
  EXPECT_NEAR(stand.base_height_start_m, 0.045 + 0.16 + 0.012 + 0.002, 1e-9);
  expect_stands(stand);
}

// a placeholder root and a sensor with invalid inertias, both fixed to the trunk, stand
TEST(StandCheck, SensorQuadrupedStands) {
  const RobotModel model = load_robot_model(robot_path("sensor_quadruped.urdf"));
  expect_stands(run_stand(model));
}

// massless hip links repaired as placeholders stand
TEST(StandCheck, RepairedPlaceholderQuadrupedStands) {
  const RobotModel model = load_robot_model(robot_path("placeholder_quadruped.urdf"),
                                            LoadOptions{.repair_placeholder_inertia = true});
  expect_stands(run_stand(model));
}

// the mesh robot stands: its trunk hull around the thighs is filtered out; the filter is what
// makes it stand
TEST(StandCheck, MeshQuadrupedStandsOnlyWithTheOverlapFilter) {
  const RobotModel model = load_robot_model(robot_path("mesh_quadruped.urdf"), with_packages());
  const StandReport stand = run_stand(model);
  expect_stands(stand);
  EXPECT_EQ(stand.world_warnings.size(), 4u);
  StandOptions unfiltered;
  unfiltered.settings.exclude_overlapping_pairs = false;
  const StandReport pushed = run_stand(model, unfiltered);
  EXPECT_TRUE(!pushed.healthy || pushed.base_height_end_m < 0.95 * pushed.base_height_start_m ||
              pushed.base_height_end_m > 1.05 * pushed.base_height_start_m)
      << pushed.base_height_start_m << " -> " << pushed.base_height_end_m;
}

// a 63 kg robot with 0.35 m leg segments and bent knees stands
TEST(StandCheck, HeavyLongLeggedQuadrupedStands) {
  const RobotModel model = load_robot_model(robot_path("heavy_quadruped.urdf"));
  EXPECT_NEAR(model.total_mass_kg(), 40.0 + 4 * (1.5 + 3.0 + 1.0 + 0.2), 1e-9);
  const StandReport stand = run_stand(model);
  expect_stands(stand);
  // knees bent by 1 rad: hip to foot 2 x 0.35 cos(0.5), plus the foot radius and clearance
  EXPECT_NEAR(stand.base_height_start_m, 0.7 * std::cos(0.5) + 0.035 + 0.002, 1e-9);
}

// options out of range are refused
TEST(StandCheck, BadOptionsThrow) {
  const RobotModel model = load_robot_model(data_path("box.urdf"));
  StandOptions options;
  options.duration_s = 0.0;
  EXPECT_THROW(run_stand(model, options), std::invalid_argument);
}

}  // namespace
}  // namespace wearlab::physics
