#pragma once
/// The foot locus of one leg: where the paw-ball centre is, in the body frame, at each phase of
/// the trot cycle. There is one locus type, the thesis's rectangular locus with its four
/// corners adjusted by genes g11..g18 ("Parameter loci adjustment (eleven to eighteen) follows
/// the rectangular locus type", thesis §3.2.1; UNSW NormalWalk's four corner points,
/// ../shared/references/aibo-ers7.md §3.1). The corners are numbered in the order the swing
/// visits them: it lifts from P1 (lower rear) along the rear edge to P2 (upper rear), carries
/// forward along the top edge to P3 (upper front) and lowers along the front edge to P4 (lower
/// front); the stance runs along the bottom edge from P4 back to P1. The only smoothing is in
/// time: the top edge's motion overlaps the rise and the lowering, at a trapezoidal speed, so
/// that the servos need not stop at the two top corners (docs/genes.md, "The locus").
///
/// Locus coordinates: `along` is the fraction of the nominal stroke forward of its rear end;
/// `up` is the fraction of the step height upwards. The plain rectangle has its corners at
/// (0, 0), (0, 1), (1, 1), (1, 0). The locus is placed so that the middle of its stance edge
/// (P1 + P4) / 2 is the stance centre on the ground: the paw's home position, where it stands.
/// The phase of a leg runs over [0, 1): stance from touchdown at phase 0 to lift-off at phase
/// duty_factor, then swing back to touchdown at phase 1.

#include <array>

#include <Eigen/Core>

#include "aibo/walk/gait_genes.h"

namespace wearlab::aibo {

/// A point in locus coordinates (see the file comment).
struct LocusPoint {
  double along = 0.0;  ///< fraction of the nominal stroke from its rear end [-]
  double up = 0.0;     ///< fraction of the step height above the ground [-]
};

/// The locus's four corners in swing order: P1 (lift-off, lower rear), P2 (upper rear), P3
/// (upper front), P4 (touchdown, lower front).
using LocusCorners = std::array<LocusPoint, 4>;

/// The plain rectangle's corners: (0, 0), (0, 1), (1, 1), (1, 0).
LocusCorners rectangle_corners();

/// The corners adjusted by genes g11..g18: P1 (x1 = g11, y1 = g12), P2 (x2 = g13, y2 = g14),
/// P3 (x3 = g15, y3 = g16), P4 (x4 = g17, y4 = g18). A gene x is a percentage of the nominal
/// stroke forward of its rear end, a gene y a percentage of the step height: along = x/100,
/// up = y/100 (docs/genes.md).
LocusCorners locus_corners(const GaitGenes& genes);

/// Description of one leg's locus (body-frame vectors [m]).
struct FootLocusParams {
  /// middle of the stance edge (the paw's home position), on the ground [m]
  Eigen::Vector3d stance_centre_m = Eigen::Vector3d::Zero();
  /// nominal stroke, rear end -> front end [m]
  Eigen::Vector3d stroke_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  ///< world up, unit vector
  double step_height_m = 0.0;                     ///< swing lift at up = 1 [m]
  double duty_factor = 0.5;  ///< fraction of the cycle in stance, in (0, 1) [-]
  /// swing time carrying forward / time lifting (= time lowering) [-]
  double forward_factor = 2.0;
  LocusCorners corners = rectangle_corners();  ///< P1, P2, P3, P4 (swing order)
  /// The share of the rise (and of the lowering) during which the top edge's forward motion
  /// already (still) runs, in [0, 1]: 0 keeps the path on the corners' polygon, 1 starts the
  /// forward carry at lift-off and ends it at touchdown [-].
  double carry_overlap = 1.0;
  /// The share of the carry spent accelerating (and the same share decelerating) at constant
  /// acceleration, in (0, 0.5] [-].
  double carry_ramp = 0.25;
};

/// One leg's locus: an immutable description, validated at construction.
class FootLocus {
 public:
  /// Throws std::invalid_argument for a duty factor outside (0, 1), a forward factor <= 0,
  /// a negative step height, a non-unit `up`, a touchdown corner P4 not ahead of the lift-off
  /// corner P1, or non-finite numbers.
  explicit FootLocus(const FootLocusParams& params);

  /// The description.
  const FootLocusParams& params() const { return params_; }

  /// Paw-ball centre in the body frame [m] at `leg_phase` (any real; taken modulo 1).
  Eigen::Vector3d position_m(double leg_phase) const;
  /// The locus coordinates at `leg_phase`.
  LocusPoint locus_point(double leg_phase) const;
  /// Body-frame position [m] of a point in locus coordinates.
  Eigen::Vector3d point_m(const LocusPoint& point) const;
  /// Body-frame positions [m] of the corners P1, P2, P3, P4.
  std::array<Eigen::Vector3d, 4> corner_positions_m() const;
  /// True during stance (phase modulo 1 in [0, duty_factor)).
  bool in_stance(double leg_phase) const;
  /// Speed of the paw along the stroke during stance, for a cycle of `cycle_period_s` [m/s]:
  /// (along(P4) - along(P1)) * |stroke| / (duty_factor * cycle_period_s).
  double stance_speed_m_s(double cycle_period_s) const;
  /// Swing fraction at which the rise ends and the carry along the top edge begins,
  /// 1 / (2 + forward_factor) [-]; the lowering begins at 1 minus it.
  double rise_fraction() const { return 1.0 / (2.0 + params_.forward_factor); }

 private:
  FootLocusParams params_;
};

}  // namespace wearlab::aibo
