#include "aibo/walk/foot_locus.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace wearlab::aibo {
namespace {

// a level locus: centre (0.10, 0.07, -0.09) m, stroke 60 mm forward, lift 30 mm, half the cycle
// in stance, forward factor 2 (rise 1/4, carry 1/2, lower 1/4 of the swing), the plain
// rectangle's corners
FootLocusParams level_params() {
  FootLocusParams p;
  p.stance_centre_m = Eigen::Vector3d(0.10, 0.07, -0.09);
  p.stroke_m = Eigen::Vector3d(0.06, 0.0, 0.0);
  p.up = Eigen::Vector3d::UnitZ();
  p.step_height_m = 0.03;
  p.duty_factor = 0.5;
  p.forward_factor = 2.0;
  return p;
}

// the same with no overlap: the paw runs along the corners' polygon itself
FootLocusParams polygon_params() {
  FootLocusParams p = level_params();
  p.carry_overlap = 0.0;
  return p;
}

void expect_point(const Eigen::Vector3d& got, double x, double y, double z) {
  EXPECT_NEAR(got.x(), x, 1e-12);
  EXPECT_NEAR(got.y(), y, 1e-12);
  EXPECT_NEAR(got.z(), z, 1e-12);
}

double swing_phase(double swing_fraction) {
  return 0.5 + 0.5 * swing_fraction;
}

// Without overlap the plain rectangle passes through its four corners at the hand-computed
// phases (the top corners at the ends of the rise and of the carry).
TEST(FootLocus, RectangleCornersAtHandComputedPhases) {
  const FootLocus locus(polygon_params());
  expect_point(locus.position_m(0.0), 0.13, 0.07, -0.09);      // touchdown, front end
  expect_point(locus.position_m(0.25), 0.10, 0.07, -0.09);     // mid-stance
  expect_point(locus.position_m(0.5), 0.07, 0.07, -0.09);      // lift-off, rear end
  expect_point(locus.position_m(0.5625), 0.07, 0.07, -0.075);  // half lifted
  expect_point(locus.position_m(0.625), 0.07, 0.07, -0.06);    // top rear corner
  expect_point(locus.position_m(0.75), 0.10, 0.07, -0.06);     // mid-carry
  expect_point(locus.position_m(0.875), 0.13, 0.07, -0.06);    // top front corner
  expect_point(locus.position_m(0.9375), 0.13, 0.07, -0.075);  // half lowered
  expect_point(locus.position_m(1.0), 0.13, 0.07, -0.09);      // wraps to touchdown
  expect_point(locus.position_m(-0.75), 0.10, 0.07, -0.09);    // phase taken modulo 1
  EXPECT_TRUE(locus.in_stance(0.49));
  EXPECT_FALSE(locus.in_stance(0.5));
}

// In stance the paw moves backwards on the ground at step length / stance time:
// 0.06 m / (0.5 * 0.4 s) = 0.3 m/s.
TEST(FootLocus, StanceSpeedIsStrokeOverStanceTime) {
  const FootLocus locus(level_params());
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
  FootLocusParams p = polygon_params();
  p.forward_factor = 4.0;
  const FootLocus locus(p);
  expect_point(locus.position_m(swing_phase(1.0 / 6.0)), 0.07, 0.07, -0.06);
  expect_point(locus.position_m(swing_phase(5.0 / 6.0)), 0.13, 0.07, -0.06);
}

// The corners come from genes g11..g18 in swing order as along = x/100, up = y/100.
TEST(FootLocus, LocusCornersFromGenes) {
  const LocusCorners corners = locus_corners(gait_preset("thesis-gen002"));
  EXPECT_NEAR(corners[0].along, 0.0023, 1e-12);  // P1 (x1 = g11, y1 = g12), lift-off
  EXPECT_NEAR(corners[0].up, 0.06711, 1e-12);
  EXPECT_NEAR(corners[1].along, 0.22065, 1e-12);  // P2 (x2 = g13, y2 = g14), upper rear
  EXPECT_NEAR(corners[1].up, 1.0559, 1e-12);
  EXPECT_NEAR(corners[2].along, 1.1712, 1e-12);  // P3 (x3 = g15, y3 = g16), upper front
  EXPECT_NEAR(corners[2].up, 1.0634, 1e-12);
  EXPECT_NEAR(corners[3].along, 1.13937, 1e-12);  // P4 (x4 = g17, y4 = g18), touchdown
  EXPECT_NEAR(corners[3].up, 0.0667, 1e-12);
  const LocusCorners plain = rectangle_corners();
  EXPECT_EQ(plain[1].along, 0.0);
  EXPECT_EQ(plain[1].up, 1.0);
  EXPECT_EQ(plain[3].along, 1.0);
  EXPECT_EQ(plain[3].up, 0.0);
}

// thesis-gen002's corners on the level locus, by hand. The middle of the stance edge,
// ((0.0023 + 1.13937) / 2, (0.06711 + 0.0667) / 2) = (0.570835, 0.066905), sits at the centre,
// so a corner (a, u) lies at x = 0.10 + (a - 0.570835) * 0.06, z = -0.09 + (u - 0.066905) * 0.03.
// Without overlap the paw passes P4 at touchdown, P1 at lift-off, P2 at the end of the rise and
// P3 at the end of the carry.
TEST(FootLocus, AdjustedRectangleCornersAtHandComputedPositions) {
  FootLocusParams p = polygon_params();
  p.corners = locus_corners(gait_preset("thesis-gen002"));
  const FootLocus locus(p);
  const std::array<Eigen::Vector3d, 4> corners = locus.corner_positions_m();
  expect_point(corners[0], 0.0658879, 0.07, -0.08999385);  // P1
  expect_point(corners[1], 0.0789889, 0.07, -0.06033015);  // P2
  expect_point(corners[2], 0.1360219, 0.07, -0.06010515);  // P3
  expect_point(corners[3], 0.1341121, 0.07, -0.09000615);  // P4
  expect_point(locus.position_m(0.0), 0.1341121, 0.07, -0.09000615);
  expect_point(locus.position_m(0.5), 0.0658879, 0.07, -0.08999385);
  expect_point(locus.position_m(swing_phase(0.25)), 0.0789889, 0.07, -0.06033015);
  expect_point(locus.position_m(swing_phase(0.75)), 0.1360219, 0.07, -0.06010515);
  // mid-stance is the centre; the stance edge is 113.707 % of the 60 mm stroke long
  expect_point(locus.position_m(0.25), 0.10, 0.07, -0.09);
  EXPECT_NEAR(locus.stance_speed_m_s(0.4), 1.13707 * 0.3, 1e-12);
  // with the overlap the paw still leaves from P1 and lands on P4
  p.carry_overlap = 1.0;
  const FootLocus rounded(p);
  expect_point(rounded.position_m(0.5), 0.0658879, 0.07, -0.08999385);
  expect_point(rounded.position_m(1.0), 0.1341121, 0.07, -0.09000615);
}

// Each of the eight corner coordinates moves the swing path, with and without overlap.
TEST(FootLocus, EveryCornerCoordinateMovesThePath) {
  for (double overlap : {0.0, 1.0}) {
    FootLocusParams base = level_params();
    base.carry_overlap = overlap;
    base.corners = locus_corners(gait_preset("thesis-gen002"));
    const FootLocus reference(base);
    for (int c = 0; c < 4; ++c) {
      for (int coordinate = 0; coordinate < 2; ++coordinate) {
        FootLocusParams p = base;
        (coordinate == 0 ? p.corners[c].along : p.corners[c].up) += 0.05;
        const FootLocus moved(p);
        double largest_m = 0.0;
        for (int k = 0; k < 200; ++k) {
          const double phase = k / 200.0;
          largest_m =
              std::max(largest_m, (moved.position_m(phase) - reference.position_m(phase)).norm());
        }
        EXPECT_GT(largest_m, 1e-4) << "corner P" << c + 1 << (coordinate == 0 ? " along" : " up")
                                   << ", overlap " << overlap;
      }
    }
  }
}

// The path is closed and continuous, with and without overlap and for the plain and the
// thesis's corners: no jump between close phases, stance on the stance edge, swing never below
// the lower of its two ends.
TEST(FootLocus, PathIsContinuousAndStaysAboveGround) {
  std::vector<FootLocusParams> cases;
  for (double overlap : {0.0, 1.0}) {
    for (bool thesis : {false, true}) {
      FootLocusParams p = level_params();
      p.carry_overlap = overlap;
      if (thesis) p.corners = locus_corners(gait_preset("thesis-gen095"));
      cases.push_back(p);
    }
  }
  for (const FootLocusParams& params : cases) {
    const FootLocus locus(params);
    const std::array<Eigen::Vector3d, 4> corners = locus.corner_positions_m();
    const double lowest_m = std::min(corners[0].z(), corners[3].z());
    const int n = 20000;
    // fastest paw motion is below 0.2 m of path per 1/8 of a cycle
    const double max_step_m = 0.2 * 8.0 / n;
    Eigen::Vector3d previous = locus.position_m(0.0);
    for (int k = 1; k <= n; ++k) {
      const double phase = double(k) / n;
      const Eigen::Vector3d now = locus.position_m(phase);
      EXPECT_LT((now - previous).norm(), max_step_m) << phase;
      if (locus.in_stance(phase)) {
        const double w = (phase - std::floor(phase)) / params.duty_factor;  // from P4 to P1
        EXPECT_NEAR((now - (corners[3] + w * (corners[0] - corners[3]))).norm(), 0.0, 1e-12);
      } else {
        EXPECT_GE(now.z(), lowest_m - 1e-12);
      }
      previous = now;
    }
    EXPECT_NEAR((previous - locus.position_m(0.0)).norm(), 0.0, 1e-12);
  }
}

// The plain rectangle with the default overlap, by hand (forward factor 2: rise over the first
// quarter of the swing, lowering over the last; carry over the whole swing at a trapezoidal speed
// with ramps of a quarter, peak 4/3 of the mean): at swing fraction 1/8 the paw is half lifted and
// carried 0.5 * (4/3) * (1/8)^2 / (1/4) = 1/24 of the stroke; at 1/2 it is at the top, mid-stroke.
TEST(FootLocus, OverlappedCarryAtHandComputedPoints) {
  const FootLocus locus(level_params());
  const auto phase = swing_phase;
  expect_point(locus.position_m(phase(0.0)), 0.07, 0.07, -0.09);                   // lift-off
  expect_point(locus.position_m(phase(0.125)), 0.07 + 0.06 / 24.0, 0.07, -0.075);  // rising
  expect_point(locus.position_m(phase(0.25)), 0.07 + 0.06 / 6.0, 0.07, -0.06);     // at the top
  expect_point(locus.position_m(phase(0.5)), 0.10, 0.07, -0.06);                   // mid-carry
  expect_point(locus.position_m(phase(0.875)), 0.13 - 0.06 / 24.0, 0.07, -0.075);  // lowering
  expect_point(locus.position_m(phase(1.0)), 0.13, 0.07, -0.09);                   // touchdown
}

// The overlapped carry stays inside the rectangle, and its forward carry is slower than the
// polygon's (the polygon's carry takes half the swing here, at a trapezoidal speed peaking at
// 4/3 of twice the mean; the overlapped one spreads it over the whole swing, peak 4/3).
TEST(FootLocus, OverlappedCarryStaysInsideTheRectangleAndCarriesSlower) {
  const FootLocus rounded(level_params());
  const FootLocus cornered(polygon_params());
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
    cornered_peak = std::max(cornered_peak,
                             (cornered.locus_point(b).along - cornered.locus_point(a).along) * n);
  }
  EXPECT_NEAR(rounded_peak, 4.0 / 3.0, 1e-3);
  EXPECT_NEAR(cornered_peak, 8.0 / 3.0, 2e-3);
}

// A pitched locus follows its stroke and up vectors, not the body axes.
TEST(FootLocus, TiltedLocusFollowsItsVectors) {
  FootLocusParams p = polygon_params();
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
  FootLocusParams p = level_params();
  p.duty_factor = 1.0;
  EXPECT_THROW(FootLocus{p}, std::invalid_argument);
  p = level_params();
  p.forward_factor = 0.0;
  EXPECT_THROW(FootLocus{p}, std::invalid_argument);
  p = level_params();
  p.step_height_m = -0.01;
  EXPECT_THROW(FootLocus{p}, std::invalid_argument);
  p = level_params();
  p.up = Eigen::Vector3d(0.0, 0.0, 2.0);
  EXPECT_THROW(FootLocus{p}, std::invalid_argument);
  p = level_params();
  p.carry_overlap = -0.1;
  EXPECT_THROW(FootLocus{p}, std::invalid_argument);
  p = level_params();
  p.carry_ramp = 0.6;
  EXPECT_THROW(FootLocus{p}, std::invalid_argument);
  p = level_params();
  p.corners[3].along = p.corners[0].along;  // touchdown not ahead of lift-off
  EXPECT_THROW(FootLocus{p}, std::invalid_argument);
}

}  // namespace
}  // namespace wearlab::aibo
