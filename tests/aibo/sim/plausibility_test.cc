#include "aibo/sim/plausibility.h"

#include <cmath>

#include <gtest/gtest.h>

namespace wearlab::aibo {
namespace {

// a walking frame with every paw in stance and in contact, at rest
PlausibilityFrame walking_frame() {
  PlausibilityFrame f;
  f.walking = true;
  f.intended_stance = {true, true, true, true};
  f.paw_contact = {true, true, true, true};
  f.no_load_speed_rad_s.fill(10.0);
  f.servo_steps = 96;
  return f;
}

// A paw in contact for 9 of its 10 intended-stance frames gives 0.9; the others 1.
TEST(Plausibility, StanceContactFractionCountsContactFrames) {
  std::vector<PlausibilityFrame> frames(10, walking_frame());
  frames[0].paw_contact[2] = false;  // LH lands one frame late
  EXPECT_DOUBLE_EQ(plausibility_of(frames, 2.0).stance_contact_fraction_min, 0.9);
}

// A paw on the ground in 3 of its 4 intended-swing walking frames drags at 0.75; swing frames
// while standing and stance frames do not count, and the largest paw is reported.
TEST(Plausibility, SwingContactFractionCountsDraggedSwingFrames) {
  std::vector<PlausibilityFrame> frames(6, walking_frame());
  for (int i = 0; i < 4; ++i) {
    frames[i].intended_stance[3] = false;  // RH swings for four frames
    frames[i].paw_contact[3] = i != 2;     // and leaves the ground in one of them
    frames[i].intended_stance[1] = false;  // RF swings cleanly
    frames[i].paw_contact[1] = false;
  }
  frames[5].walking = false;  // a standing frame with RH "in swing" and down
  frames[5].standing = true;
  frames[5].intended_stance[3] = false;
  EXPECT_DOUBLE_EQ(plausibility_of(frames, 2.0).swing_contact_fraction_max, 0.75);
  EXPECT_DOUBLE_EQ(plausibility_of(std::vector<PlausibilityFrame>(3, walking_frame()), 2.0)
                       .swing_contact_fraction_max,
                   0.0);
}

// A shin down in 2 of 5 walking frames is a non-paw contact fraction of 0.4, and carrying 3 N
// of the 16 + 16 + 16 + 16 + 16 N the ground pushes with over the walking frames, a load
// fraction of 6/80; a standing frame with the body down does not count.
TEST(Plausibility, NonPawContactCountsWalkingFramesAndTheirLoad) {
  std::vector<PlausibilityFrame> frames(6, walking_frame());
  for (int i = 0; i < 5; ++i) frames[i].ground_normal_force_n = 16.0;
  for (int i : {1, 3}) {
    frames[i].non_paw_contact = true;
    frames[i].non_paw_normal_force_n = 3.0;
  }
  frames[5].walking = false;
  frames[5].standing = true;
  frames[5].non_paw_contact = true;
  frames[5].non_paw_normal_force_n = 16.0;
  frames[5].ground_normal_force_n = 16.0;
  const Plausibility p = plausibility_of(frames, 2.0);
  EXPECT_DOUBLE_EQ(p.non_paw_contact_fraction, 0.4);
  EXPECT_DOUBLE_EQ(p.non_paw_load_fraction, 6.0 / 80.0);
  const Plausibility clean =
      plausibility_of(std::vector<PlausibilityFrame>(3, walking_frame()), 2.0);
  EXPECT_EQ(clean.non_paw_contact_fraction, 0.0);
  EXPECT_EQ(clean.non_paw_load_fraction, 0.0);
}

// Contact 1, 1, 0, 1, 1 within one stance is one touchdown too many; a new stance after a
// swing starts counting again.
TEST(Plausibility, BounceWithinStanceIsOneDoubleTouchdown) {
  std::vector<PlausibilityFrame> frames(5, walking_frame());
  frames[2].paw_contact[0] = false;
  PlausibilityFrame swing = walking_frame();
  swing.intended_stance[0] = false;
  swing.paw_contact[0] = false;
  frames.push_back(swing);
  frames.push_back(walking_frame());
  const Plausibility p = plausibility_of(frames, 2.0);
  EXPECT_EQ(p.double_touchdowns, 1);
}

// A paw that lands 3 mm late, then leaves the ground twice in its stance, its ball rising 0.3
// then 0.8 mm (frames 2-3) and 0.2 mm (frame 5), rose 0.8 mm at most: the height before its
// first touchdown is no double touchdown's. Nor is a swing's 5 mm: after it, a stance that
// lands and rises 0.1 mm once rose 0.1 mm. Without a double touchdown the rise is 0.
TEST(Plausibility, DoubleTouchdownRiseIsTheHighestLiftBetweenTwoTouchdowns) {
  // frames with paw RF's clearance as given [m], in contact where it is not above the ground
  auto stance = [](std::vector<double> clearance_m) {
    std::vector<PlausibilityFrame> frames(clearance_m.size(), walking_frame());
    for (std::size_t i = 0; i < clearance_m.size(); ++i) {
      frames[i].paw_clearance_m[1] = clearance_m[i];
      frames[i].paw_contact[1] = clearance_m[i] <= 0.0;
    }
    return frames;
  };
  const Plausibility p =
      plausibility_of(stance({0.003, -0.0007, 0.0003, 0.0008, -0.0004, 0.0002, -0.0006}), 2.0);
  EXPECT_EQ(p.double_touchdowns, 2);
  EXPECT_NEAR(p.double_touchdown_rise_mm_max, 0.8, 1e-9);

  PlausibilityFrame swing = walking_frame();
  swing.intended_stance[1] = false;
  swing.paw_contact[1] = false;
  swing.paw_clearance_m[1] = 0.005;
  std::vector<PlausibilityFrame> frames{swing, swing};
  for (const PlausibilityFrame& f : stance({-0.0005, 0.0001, -0.0005})) frames.push_back(f);
  const Plausibility after_swing = plausibility_of(frames, 2.0);
  EXPECT_EQ(after_swing.double_touchdowns, 1);
  EXPECT_NEAR(after_swing.double_touchdown_rise_mm_max, 0.1, 1e-9);
  EXPECT_EQ(plausibility_of(std::vector<PlausibilityFrame>(3, walking_frame()), 2.0)
                .double_touchdown_rise_mm_max,
            0.0);
}

// A paw whose contact point travels 1 mm per frame over 5 frames in contact slips 4 mm (the
// first frame's travel precedes the stance's first contact); the largest stance counts.
TEST(Plausibility, SlipIsContactPointTravelWhileInContact) {
  std::vector<PlausibilityFrame> frames(5, walking_frame());
  for (int i = 0; i < 5; ++i) frames[i].paw_contact_travel_m[1] = 0.001;
  EXPECT_NEAR(plausibility_of(frames, 2.0).slip_per_stance_mm_max, 4.0, 1e-9);
}

// A ball of radius 12 mm rolling 0.2 rad about y without slipping (its centre 2.4 mm along x)
// leaves its old contact point in place to second order: travel r·(θ − sin θ) by hand.
TEST(Plausibility, RollingBallContactPointDoesNotTravel) {
  const double r = 0.012, theta = 0.2;
  Eigen::Isometry3d from = Eigen::Isometry3d::Identity();
  from.translation() = Eigen::Vector3d(0.0, 0.0, r);
  Eigen::Isometry3d to = Eigen::Isometry3d::Identity();
  to.linear() = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()).toRotationMatrix();
  to.translation() = Eigen::Vector3d(r * theta, 0.0, r);
  // the old contact point, (0, 0, −r) in the ball, goes to x = rθ − r·sin θ, z = r − r·cos θ
  EXPECT_NEAR(contact_point_travel_m(from, to, r), r * (theta - std::sin(theta)), 1e-15);
  EXPECT_LT(contact_point_travel_m(from, to, r), 0.01 * r * theta);
}

// A ball sliding 3 mm along x and 4 mm along y without turning slips its centre's 5 mm.
TEST(Plausibility, SlidingBallContactPointTravelsWithItsCentre) {
  Eigen::Isometry3d from = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d to = Eigen::Isometry3d::Identity();
  to.translation() = Eigen::Vector3d(0.003, 0.004, 0.0);
  EXPECT_NEAR(contact_point_travel_m(from, to, 0.012), 0.005, 1e-15);
}

// Joint speed: the largest peak, the share of (frame, joint) samples over no-load, and the
// largest peak over its own joint's no-load speed: 9 rad/s against a warm motor's 6 rad/s is
// 1.5, more than the fastest joint's 12 against 10.
TEST(Plausibility, JointSpeedsAgainstNoLoadSpeed) {
  std::vector<PlausibilityFrame> frames(4, walking_frame());
  frames[1].joint_speed_peak_rad_s[3] = -12.0;  // over the 10 rad/s no-load speed
  frames[2].joint_speed_peak_rad_s[5] = 11.0;
  frames[3].joint_speed_peak_rad_s[7] = 9.0;
  const Plausibility p = plausibility_of(frames, 2.0);
  EXPECT_DOUBLE_EQ(p.joint_speed_max_rad_s, 12.0);
  EXPECT_DOUBLE_EQ(p.joint_speed_over_no_load_fraction, 2.0 / 48.0);
  EXPECT_DOUBLE_EQ(p.joint_speed_over_no_load_max, 1.2);
  frames[3].no_load_speed_rad_s[7] = 6.0;
  EXPECT_DOUBLE_EQ(plausibility_of(frames, 2.0).joint_speed_over_no_load_max, 1.5);
}

// Torque-limited share: clipped commands over all commands.
TEST(Plausibility, TorqueLimitedFractionIsClippedOverAllCommands) {
  std::vector<PlausibilityFrame> frames(2, walking_frame());
  frames[0].torque_limited_steps = 24;
  frames[1].torque_limited_steps = 0;
  EXPECT_DOUBLE_EQ(plausibility_of(frames, 2.0).torque_limited_fraction, 24.0 / 192.0);
}

// Stance sag: commanded less measured height, mean over standing frames only.
TEST(Plausibility, StanceSagIsMeanHeightShortfallWhileStanding) {
  PlausibilityFrame stand;
  stand.standing = true;
  stand.commanded_height_m = 0.100;
  std::vector<PlausibilityFrame> frames(3, stand);
  frames[0].body_height_m = 0.099;
  frames[1].body_height_m = 0.097;
  frames[2].body_height_m = 0.098;
  PlausibilityFrame walking = walking_frame();
  walking.body_height_m = 0.05;  // not standing: ignored
  frames.push_back(walking);
  EXPECT_NEAR(plausibility_of(frames, 2.0).stance_sag_mm, 2.0, 1e-9);
}

// Walk sag: commanded less measured height, mean over walking frames only.
TEST(Plausibility, WalkSagIsMeanHeightShortfallWhileWalking) {
  PlausibilityFrame walking = walking_frame();
  walking.commanded_height_m = 0.108;
  std::vector<PlausibilityFrame> frames(2, walking);
  frames[0].body_height_m = 0.105;
  frames[1].body_height_m = 0.103;
  PlausibilityFrame stand;
  stand.standing = true;
  stand.commanded_height_m = 0.108;
  stand.body_height_m = 0.108;  // not walking: ignored
  frames.push_back(stand);
  const Plausibility p = plausibility_of(frames, 2.0);
  EXPECT_NEAR(p.walk_sag_mm, 4.0, 1e-9);
  EXPECT_NEAR(p.stance_sag_mm, 0.0, 1e-9);
}

// Cost of transport: 10 J over 1 m walked by 2 kg under g = 10 m/s² is 0.5.
TEST(Plausibility, CostOfTransportIsEnergyOverWeightTimesDistance) {
  std::vector<PlausibilityFrame> frames(3, walking_frame());
  for (int i = 0; i < 3; ++i) {
    frames[i].base_xy_m[0] = 0.5 * i;
    frames[i].electrical_energy_j = 10.0 / 3.0;
  }
  EXPECT_NEAR(plausibility_of(frames, 2.0, 10.0).cost_of_transport, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(plausibility_of({}, 2.0).cost_of_transport, 0.0);
}

}  // namespace
}  // namespace wearlab::aibo
