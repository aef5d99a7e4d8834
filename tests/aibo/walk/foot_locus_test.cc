#include "aibo/walk/foot_locus.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace wearlab::aibo {
namespace {

// a level locus: centre (0.10, 0.07, -0.09) m, stroke 60 mm forward, lift 30 mm, half the cycle
// in stance, forward factor 2 (rise 1/4, carry 1/2, lower 1/4 of the swing)
FootLocusParams level_params(LocusShape shape) {
  FootLocusParams p;
  p.stance_centre_m = Eigen::Vector3d(0.10, 0.07, -0.09);
  p.stroke_m = Eigen::Vector3d(0.06, 0.0, 0.0);
  p.up = Eigen::Vector3d::UnitZ();
  p.step_height_m = 0.03;
  p.duty_factor = 0.5;
  p.forward_factor = 2.0;
  p.shape = shape;
  p.corners = trapezoid_corners(gait_preset("thesis-gen002"));
  return p;
}

void expect_point(const Eigen::Vector3d& got, double x, double y, double z) {
  EXPECT_NEAR(got.x(), x, 1e-12);
  EXPECT_NEAR(got.y(), y, 1e-12);
  EXPECT_NEAR(got.z(), z, 1e-12);
}

// The rectangle passes through its four corners at the hand-computed phases.
TEST(FootLocus, RectangleCornersAtHandComputedPhases) {
  const FootLocus locus(level_params(LocusShape::kRectangular));
  expect_point(locus.position_m(0.0), 0.13, 0.07, -0.09);     // touchdown, front end
  expect_point(locus.position_m(0.25), 0.10, 0.07, -0.09);    // mid-stance
  expect_point(locus.position_m(0.5), 0.07, 0.07, -0.09);     // lift-off, rear end
  expect_point(locus.position_m(0.5625), 0.07, 0.07, -0.075); // half lifted
  expect_point(locus.position_m(0.625), 0.07, 0.07, -0.06);   // top rear corner
  expect_point(locus.position_m(0.75), 0.10, 0.07, -0.06);    // mid-carry
  expect_point(locus.position_m(0.875), 0.13, 0.07, -0.06);   // top front corner
  expect_point(locus.position_m(0.9375), 0.13, 0.07, -0.075); // half lowered
  expect_point(locus.position_m(1.0), 0.13, 0.07, -0.09);     // wraps to touchdown
  expect_point(locus.position_m(-0.75), 0.10, 0.07, -0.09);   // phase taken modulo 1
  EXPECT_TRUE(locus.in_stance(0.49));
  EXPECT_FALSE(locus.in_stance(0.5));
}

// In stance the paw moves backwards on the ground at step length / stance time:
// 0.06 m / (0.5 * 0.4 s) = 0.3 m/s.
TEST(FootLocus, StanceSpeedIsStrokeOverStanceTime) {
  const FootLocus locus(level_params(LocusShape::kRectangular));
  const double period_s = 0.4;
  EXPECT_NEAR(locus.stance_speed_m_s(period_s), 0.3, 1e-12);
  for (double phase = 0.0; phase < 0.45; phase += 0.05) {
    const Eigen::Vector3d velocity_m_s =
        (locus.position_m(phase + 0.05) - locus.position_m(phase)) / (0.05 * period_s);
    EXPECT_NEAR(velocity_m_s.x(), -0.3, 1e-9) << phase;
    EXPECT_NEAR(velocity_m_s.y(), 0.0, 1e-12);
    EXPECT_NEAR(velocity_m_s.z(), 0.0, 1e-12);
  }
}

// The forward factor sets the swing timing: with factor 4 the carry takes 4/6 of the swing.
TEST(FootLocus, ForwardFactorSharesSwingTime) {
  FootLocusParams p = level_params(LocusShape::kRectangular);
  p.forward_factor = 4.0;
  const FootLocus locus(p);
  // swing fraction 1/6 -> phase 0.5 + 0.5/6; 5/6 -> phase 0.5 + 2.5/6
  expect_point(locus.position_m(0.5 + 0.5 / 6.0), 0.07, 0.07, -0.06);
  expect_point(locus.position_m(0.5 + 2.5 / 6.0), 0.13, 0.07, -0.06);
}

// The trapezoid's corners come from genes g11..g18 as along = 1 - x/100, up = y/100.
TEST(FootLocus, TrapezoidCornersFromGenes) {
  const auto corners = trapezoid_corners(gait_preset("thesis-gen002"));
  EXPECT_NEAR(corners[0].along, 1.0 - 1.13937, 1e-12);  // P4 (x4, y4)
  EXPECT_NEAR(corners[0].up, 0.0667, 1e-12);
  EXPECT_NEAR(corners[1].along, 1.0 - 1.1712, 1e-12);   // P3 (x3, y3)
  EXPECT_NEAR(corners[1].up, 1.0634, 1e-12);
  EXPECT_NEAR(corners[2].along, 1.0 - 0.22065, 1e-12);  // P2 (x2, y2)
  EXPECT_NEAR(corners[2].up, 1.0559, 1e-12);
  EXPECT_NEAR(corners[3].along, 1.0 - 0.0023, 1e-12);   // P1 (x1, y1)
  EXPECT_NEAR(corners[3].up, 0.06711, 1e-12);
}

// The trapezoid passes P4 at the length-weighted time of the rise, P3 at the end of the rise
// (swing fraction 1/4) and P2 at the end of the carry (3/4).
TEST(FootLocus, TrapezoidPassesCornersAtHandComputedTimes) {
  const FootLocusParams p = level_params(LocusShape::kTrapezoidal);
  const FootLocus locus(p);
  const auto at = [&](const LocusPoint& c) {
    return Eigen::Vector3d(0.10 + (c.along - 0.5) * 0.06, 0.07, -0.09 + c.up * 0.03);
  };
  const LocusPoint p4 = p.corners[0];
  const LocusPoint p3 = p.corners[1];
  const LocusPoint p2 = p.corners[2];
  const double rise1_m = std::hypot(p4.along * 0.06, p4.up * 0.03);
  const double rise2_m = std::hypot((p3.along - p4.along) * 0.06, (p3.up - p4.up) * 0.03);
  const double s_p4 = 0.25 * rise1_m / (rise1_m + rise2_m);
  const auto phase = [](double swing_fraction) { return 0.5 + 0.5 * swing_fraction; };
  const Eigen::Vector3d got4 = locus.position_m(phase(s_p4));
  const Eigen::Vector3d got3 = locus.position_m(phase(0.25));
  const Eigen::Vector3d got2 = locus.position_m(phase(0.75));
  expect_point(got4, at(p4).x(), at(p4).y(), at(p4).z());
  expect_point(got3, at(p3).x(), at(p3).y(), at(p3).z());
  expect_point(got2, at(p2).x(), at(p2).y(), at(p2).z());
  EXPECT_EQ(locus.swing_path().size(), 6u);
}

// Both shapes are continuous closed paths: no jump between close phases, stance on the ground,
// swing never below it.
TEST(FootLocus, PathIsContinuousAndStaysAboveGround) {
  for (LocusShape shape : {LocusShape::kRectangular, LocusShape::kRoundedRectangle,
                           LocusShape::kTrapezoidal}) {
    const FootLocus locus(level_params(shape));
    const int n = 20000;
    // fastest paw motion is below 0.2 m of path per 1/8 of a cycle
    const double max_step_m = 0.2 * 8.0 / n;
    Eigen::Vector3d previous = locus.position_m(0.0);
    for (int k = 1; k <= n; ++k) {
      const double phase = double(k) / n;
      const Eigen::Vector3d now = locus.position_m(phase);
      EXPECT_LT((now - previous).norm(), max_step_m) << phase;
      const double height_m = now.z() - (-0.09);
      if (locus.in_stance(phase)) {
        EXPECT_NEAR(height_m, 0.0, 1e-12);
      } else {
        EXPECT_GE(height_m, -1e-12);
      }
      previous = now;
    }
    EXPECT_NEAR((previous - locus.position_m(0.0)).norm(), 0.0, 1e-12);
  }
}

// The rounded rectangle by hand (forward factor 2: rise over the first quarter of the swing,
// lowering over the last; carry over the whole swing at a trapezoidal speed with ramps of a
// quarter, peak 4/3 of the mean): at swing fraction 1/8 the paw is half lifted and carried
// 0.5 * (4/3) * (1/8)^2 / (1/4) = 1/24 of the stroke; at 1/2 it is at the top, mid-stroke.
TEST(FootLocus, RoundedRectangleAtHandComputedPoints) {
  const FootLocus locus(level_params(LocusShape::kRoundedRectangle));
  const auto phase = [](double swing_fraction) { return 0.5 + 0.5 * swing_fraction; };
  expect_point(locus.position_m(phase(0.0)), 0.07, 0.07, -0.09);                   // lift-off
  expect_point(locus.position_m(phase(0.125)), 0.07 + 0.06 / 24.0, 0.07, -0.075);   // rising
  expect_point(locus.position_m(phase(0.25)), 0.07 + 0.06 / 6.0, 0.07, -0.06);      // at the top
  expect_point(locus.position_m(phase(0.5)), 0.10, 0.07, -0.06);                    // mid-carry
  expect_point(locus.position_m(phase(0.875)), 0.13 - 0.06 / 24.0, 0.07, -0.075);   // lowering
  expect_point(locus.position_m(phase(1.0)), 0.13, 0.07, -0.09);                    // touchdown
}

// With no overlap the carry runs only along the top (swing fractions 1/4 .. 3/4), so the paw
// rises and lowers vertically as in the rectangle.
TEST(FootLocus, RoundedRectangleWithoutOverlapLiftsVertically) {
  FootLocusParams p = level_params(LocusShape::kRoundedRectangle);
  p.carry_overlap = 0.0;
  const FootLocus locus(p);
  expect_point(locus.position_m(0.5 + 0.5 * 0.2), 0.07, 0.07, -0.09 + 0.03 * 0.8);
  expect_point(locus.position_m(0.5 + 0.5 * 0.5), 0.10, 0.07, -0.06);
  expect_point(locus.position_m(0.5 + 0.5 * 0.8), 0.13, 0.07, -0.09 + 0.03 * 0.8);
}

// The rounded rectangle stays inside the rectangle the genes describe, and its forward carry
// is never faster than the rectangle's (the carry of the rectangle takes half the swing here,
// at twice the mean speed; the rounded one peaks at 4/3 of it).
TEST(FootLocus, RoundedRectangleStaysInsideTheRectangleAndCarriesSlower) {
  const FootLocus rounded(level_params(LocusShape::kRoundedRectangle));
  const FootLocus cornered(level_params(LocusShape::kRectangular));
  const int n = 4000;
  double rounded_peak = 0.0;
  double cornered_peak = 0.0;
  for (int k = 0; k < n; ++k) {
    const double a = 0.5 + 0.5 * k / n;
    const double b = 0.5 + 0.5 * (k + 1) / n;
    const LocusPoint p = rounded.locus_point(a);
    EXPECT_GE(p.along, -1e-12);
    EXPECT_LE(p.along, 1.0 + 1e-12);
    EXPECT_GE(p.up, -1e-12);
    EXPECT_LE(p.up, 1.0 + 1e-12);
    rounded_peak = std::max(rounded_peak, (rounded.locus_point(b).along - p.along) * n);
    cornered_peak = std::max(cornered_peak, (cornered.locus_point(b).along - cornered.locus_point(a).along) * n);
  }
  EXPECT_NEAR(rounded_peak, 4.0 / 3.0, 1e-3);
  EXPECT_NEAR(cornered_peak, 2.0, 1e-3);
}

// A pitched locus follows its stroke and up vectors, not the body axes.
TEST(FootLocus, TiltedLocusFollowsItsVectors) {
  FootLocusParams p = level_params(LocusShape::kRectangular);
  const double pitch = 0.2;
  p.up = Eigen::Vector3d(-std::sin(pitch), 0.0, std::cos(pitch));
  p.stroke_m = 0.06 * Eigen::Vector3d(std::cos(pitch), 0.0, std::sin(pitch));
  const FootLocus locus(p);
  const Eigen::Vector3d top_rear = locus.position_m(0.625);
  const Eigen::Vector3d expected = p.stance_centre_m - 0.5 * p.stroke_m + 0.03 * p.up;
  EXPECT_NEAR((top_rear - expected).norm(), 0.0, 1e-12);
  EXPECT_NEAR((locus.position_m(0.0) - locus.position_m(0.5)).dot(p.up), 0.0, 1e-12);
}

// Impossible descriptions are rejected.
TEST(FootLocus, InvalidDescriptionsAreRejected) {
  FootLocusParams p = level_params(LocusShape::kRectangular);
  p.duty_factor = 1.0;
  EXPECT_THROW(FootLocus{p}, std::invalid_argument);
  p = level_params(LocusShape::kRectangular);
  p.forward_factor = 0.0;
  EXPECT_THROW(FootLocus{p}, std::invalid_argument);
  p = level_params(LocusShape::kRectangular);
  p.step_height_m = -0.01;
  EXPECT_THROW(FootLocus{p}, std::invalid_argument);
  p = level_params(LocusShape::kRectangular);
  p.up = Eigen::Vector3d(0.0, 0.0, 2.0);
  EXPECT_THROW(FootLocus{p}, std::invalid_argument);
  p = level_params(LocusShape::kRoundedRectangle);
  p.carry_overlap = -0.1;
  EXPECT_THROW(FootLocus{p}, std::invalid_argument);
  p = level_params(LocusShape::kRoundedRectangle);
  p.carry_ramp = 0.6;
  EXPECT_THROW(FootLocus{p}, std::invalid_argument);
}

}  // namespace
}  // namespace wearlab::aibo
