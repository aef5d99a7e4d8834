#pragma once
/// The foot locus of one leg: where the paw-ball centre is, in the body frame, at each phase of
/// the trot cycle. A locus is a closed path in a plane standing on the ground: a stance edge on
/// the ground, along which the paw moves backwards at constant speed (so the body moves
/// forwards), and a swing path that lifts the paw by the step height and carries it forward to
/// the next touchdown (thesis §2.3.2, Figure 2.19; UNSW NormalWalk's rectangle,
/// ../shared/references/aibo-ers7.md §3.1). docs/genes.md describes the shapes.
///
/// Locus coordinates: `along` is the fraction of the stroke from the rear (lift-off) end of the
/// stance edge (0) to its front (touchdown) end (1); `up` is the fraction of the step height
/// above the ground. The phase of a leg runs over [0, 1): stance from touchdown at phase 0 to
/// lift-off at phase duty_factor, then swing back to touchdown at phase 1.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "aibo/walk/gait_genes.h"

namespace wearlab::aibo {

/// The locus shapes.
enum class LocusShape {
  kRectangular,  ///< lift vertically, carry forward at the step height, lower vertically
  kRoundedRectangle,  ///< the rectangle with its top corners cut: the carry overlaps lift and lowering
  kTrapezoidal,  ///< the four corner points of genes g11..g18
};

/// A point in locus coordinates (see the file comment).
struct LocusPoint {
  double along = 0.0;  ///< fraction of the stroke from the lift-off end [-]
  double up = 0.0;     ///< fraction of the step height above the ground [-]
};

/// The four swing corners of the trapezoidal locus from genes g11..g18, in path order (from
/// lift-off to touchdown): P4 (x4, y4), P3 (x3, y3), P2 (x2, y2), P1 (x1, y1). A gene x is a
/// percentage of the stroke measured backwards from the touchdown end, a gene y a percentage of
/// the step height: along = 1 - x/100, up = y/100 (docs/genes.md, a hypothesis).
std::array<LocusPoint, 4> trapezoid_corners(const GaitGenes& genes);

/// Description of one leg's locus (body-frame vectors [m]).
struct FootLocusParams {
  Eigen::Vector3d stance_centre_m = Eigen::Vector3d::Zero();  ///< paw-ball centre at mid-stance
  Eigen::Vector3d stroke_m = Eigen::Vector3d::Zero();  ///< lift-off end -> touchdown end, on the ground
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();       ///< world up, unit vector
  double step_height_m = 0.0;     ///< swing lift at up = 1 [m]
  double duty_factor = 0.5;       ///< fraction of the cycle in stance, in (0, 1) [-]
  double forward_factor = 2.0;    ///< swing time carrying forward / time lifting (= time lowering) [-]
  LocusShape shape = LocusShape::kRectangular;
  std::array<LocusPoint, 4> corners{};  ///< trapezoid swing corners in path order (trapezoid only)
  /// Rounded rectangle only: the share of the rise (and of the lowering) during which the paw
  /// already (still) moves forward, in [0, 1]: 0 starts the carry at the top rear corner, 1 at
  /// lift-off [-].
  double carry_overlap = 1.0;
  /// Rounded rectangle only: the share of the carry spent accelerating (and the same share
  /// decelerating) at constant acceleration, in (0, 0.5] [-].
  double carry_ramp = 0.25;
};

/// One leg's locus: an immutable description, validated at construction.
class FootLocus {
 public:
  /// Throws std::invalid_argument for a duty factor outside (0, 1), a forward factor <= 0,
  /// a negative step height, a non-unit `up`, or non-finite numbers.
  explicit FootLocus(const FootLocusParams& params);

  /// The description.
  const FootLocusParams& params() const { return params_; }

  /// Paw-ball centre in the body frame [m] at `leg_phase` (any real; taken modulo 1).
  Eigen::Vector3d position_m(double leg_phase) const;
  /// The locus coordinates at `leg_phase`.
  LocusPoint locus_point(double leg_phase) const;
  /// True during stance (phase modulo 1 in [0, duty_factor)).
  bool in_stance(double leg_phase) const;
  /// Speed of the paw along the stance edge for a cycle of `cycle_period_s` [m/s]:
  /// |stroke| / (duty_factor * cycle_period_s).
  double stance_speed_m_s(double cycle_period_s) const;
  /// The swing path's vertices in locus coordinates, from lift-off (0, 0) to touchdown (1, 0).
  const std::vector<LocusPoint>& swing_path() const { return path_; }

 private:
  FootLocusParams params_;
  std::vector<LocusPoint> path_;     // swing vertices, lift-off .. touchdown
  std::vector<double> vertex_time_;  // swing fraction at which the paw passes each vertex
};

}  // namespace wearlab::aibo
