#include "aibo/walk/foot_locus.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace wearlab::aibo {
namespace {

double wrap_phase(double phase) {
  const double wrapped = phase - std::floor(phase);
  return wrapped >= 1.0 ? 0.0 : wrapped;
}

bool finite(const Eigen::Vector3d& v) {
  return v.allFinite();
}

// position 0 -> 1 over x in [0, 1] at a trapezoidal speed: constant acceleration for the
// first `ramp` of the time, constant speed 1 / (1 - ramp), constant deceleration at the end
double trapezoidal_profile(double x, double ramp) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double peak = 1.0 / (1.0 - ramp);
  if (x < ramp) return 0.5 * peak * x * x / ramp;
  if (x > 1.0 - ramp) return 1.0 - 0.5 * peak * (1.0 - x) * (1.0 - x) / ramp;
  return peak * (x - 0.5 * ramp);
}

LocusPoint corner_from_percent(double x_percent, double y_percent) {
  return LocusPoint{x_percent / 100.0, y_percent / 100.0};
}

}  // namespace

LocusCorners rectangle_corners() {
  return {LocusPoint{0.0, 0.0}, LocusPoint{0.0, 1.0}, LocusPoint{1.0, 1.0}, LocusPoint{1.0, 0.0}};
}

LocusCorners locus_corners(const GaitGenes& genes) {
  return {corner_from_percent(genes[Gene::kFrontLocusX1], genes[Gene::kFrontLocusY1]),
          corner_from_percent(genes[Gene::kFrontLocusX2], genes[Gene::kFrontLocusY2]),
          corner_from_percent(genes[Gene::kBackLocusX3], genes[Gene::kBackLocusY3]),
          corner_from_percent(genes[Gene::kBackLocusX4], genes[Gene::kBackLocusY4])};
}

FootLocus::FootLocus(const FootLocusParams& params) : params_(params) {
  if (!(params.duty_factor > 0.0 && params.duty_factor < 1.0)) {
    throw std::invalid_argument("foot locus: duty_factor " + std::to_string(params.duty_factor) +
                                " must lie in (0, 1)");
  }
  if (!(params.forward_factor > 0.0) || !std::isfinite(params.forward_factor)) {
    throw std::invalid_argument("foot locus: forward_factor " +
                                std::to_string(params.forward_factor) + " must be > 0");
  }
  if (!(params.step_height_m >= 0.0) || !std::isfinite(params.step_height_m)) {
    throw std::invalid_argument("foot locus: step_height_m " +
                                std::to_string(params.step_height_m) + " must be >= 0");
  }
  if (!(params.carry_overlap >= 0.0 && params.carry_overlap <= 1.0)) {
    throw std::invalid_argument("foot locus: carry_overlap " +
                                std::to_string(params.carry_overlap) + " must lie in [0, 1]");
  }
  if (!(params.carry_ramp > 0.0 && params.carry_ramp <= 0.5)) {
    throw std::invalid_argument("foot locus: carry_ramp " + std::to_string(params.carry_ramp) +
                                " must lie in (0, 0.5]");
  }
  if (!finite(params.stance_centre_m) || !finite(params.stroke_m) || !finite(params.up) ||
      std::abs(params.up.norm() - 1.0) > 1e-9) {
    throw std::invalid_argument("foot locus: centre, stroke and a unit up vector must be finite");
  }
  for (const LocusPoint& corner : params.corners) {
    if (!std::isfinite(corner.along) || !std::isfinite(corner.up)) {
      throw std::invalid_argument("foot locus: the corners must be finite");
    }
  }
  const double lift_off_along = params.corners[0].along;
  const double touchdown_along = params.corners[3].along;
  if (!(touchdown_along > lift_off_along)) {
    throw std::invalid_argument("foot locus: the touchdown corner P4 (along " +
                                std::to_string(touchdown_along) +
                                ") must lie ahead of the lift-off corner P1 (along " +
                                std::to_string(lift_off_along) + ")");
  }
}

LocusPoint FootLocus::locus_point(double leg_phase) const {
  const double phase = wrap_phase(leg_phase);
  const double duty = params_.duty_factor;
  const LocusPoint& p1 = params_.corners[0];
  const LocusPoint& p2 = params_.corners[1];
  const LocusPoint& p3 = params_.corners[2];
  const LocusPoint& p4 = params_.corners[3];

  // stance: along the bottom edge from the touchdown corner P4 back to the lift-off corner P1
  if (phase < duty) {
    const double w = phase / duty;
    return LocusPoint{p4.along + w * (p1.along - p4.along), p4.up + w * (p1.up - p4.up)};
  }

  // swing: each edge's displacement runs on its own clock. The rear edge P1 -> P2 over the
  // rise, the front edge P3 -> P4 over the lowering (both at constant speed, times 1 : g19 : 1);
  // the top edge P2 -> P3 at a trapezoidal speed over the carry widened by the overlap
  const double s = (phase - duty) / (1.0 - duty);
  const double rise = rise_fraction();
  const double rear = std::min(1.0, s / rise);
  const double front = std::max(0.0, (s - (1.0 - rise)) / rise);
  const double carry_begin = (1.0 - params_.carry_overlap) * rise;
  const double top =
      trapezoidal_profile((s - carry_begin) / (1.0 - 2.0 * carry_begin), params_.carry_ramp);
  return LocusPoint{
      p1.along + rear * (p2.along - p1.along) + top * (p3.along - p2.along) +
          front * (p4.along - p3.along),
      p1.up + rear * (p2.up - p1.up) + top * (p3.up - p2.up) + front * (p4.up - p3.up)};
}

Eigen::Vector3d FootLocus::point_m(const LocusPoint& point) const {
  // the middle of the stance edge sits at the stance centre
  const LocusPoint& p1 = params_.corners[0];
  const LocusPoint& p4 = params_.corners[3];
  const double along = point.along - 0.5 * (p1.along + p4.along);
  const double up = point.up - 0.5 * (p1.up + p4.up);
  return params_.stance_centre_m + along * params_.stroke_m +
         (up * params_.step_height_m) * params_.up;
}

Eigen::Vector3d FootLocus::position_m(double leg_phase) const {
  return point_m(locus_point(leg_phase));
}

std::array<Eigen::Vector3d, 4> FootLocus::corner_positions_m() const {
  std::array<Eigen::Vector3d, 4> out;
  for (int i = 0; i < 4; ++i) out[i] = point_m(params_.corners[i]);
  return out;
}

bool FootLocus::in_stance(double leg_phase) const {
  return wrap_phase(leg_phase) < params_.duty_factor;
}

double FootLocus::stance_speed_m_s(double cycle_period_s) const {
  const double along = params_.corners[3].along - params_.corners[0].along;
  return along * params_.stroke_m.norm() / (params_.duty_factor * cycle_period_s);
}

}  // namespace wearlab::aibo
