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

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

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

}  // namespace

std::array<LocusPoint, 4> trapezoid_corners(const GaitGenes& genes) {
  const auto corner = [&](Gene x, Gene y) {
    return LocusPoint{1.0 - genes[x] / 100.0, genes[y] / 100.0};
  };
  return {corner(Gene::kBackLocusX4, Gene::kBackLocusY4),
          corner(Gene::kBackLocusX3, Gene::kBackLocusY3),
          corner(Gene::kFrontLocusX2, Gene::kFrontLocusY2),
          corner(Gene::kFrontLocusX1, Gene::kFrontLocusY1)};
}

FootLocus::FootLocus(const FootLocusParams& params) : params_(params) {
  // validate the description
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
    throw std::invalid_argument("foot locus: carry_overlap " + std::to_string(params.carry_overlap) +
                                " must lie in [0, 1]");
  }
  if (!(params.carry_ramp > 0.0 && params.carry_ramp <= 0.5)) {
    throw std::invalid_argument("foot locus: carry_ramp " + std::to_string(params.carry_ramp) +
                                " must lie in (0, 0.5]");
  }
  if (!finite(params.stance_centre_m) || !finite(params.stroke_m) || !finite(params.up) ||
      std::abs(params.up.norm() - 1.0) > 1e-9) {
    throw std::invalid_argument("foot locus: centre, stroke and a unit up vector must be finite");
  }

  // swing path: rise (lift-off .. first top corner), top, fall (second top corner .. touchdown)
  int top_begin = 1;
  int top_end = 2;
  path_.push_back({0.0, 0.0});
  if (params.shape != LocusShape::kTrapezoidal) {
    path_.push_back({0.0, 1.0});
    path_.push_back({1.0, 1.0});
  } else {
    for (const LocusPoint& p : params.corners) {
      if (!std::isfinite(p.along) || !std::isfinite(p.up)) {
        throw std::invalid_argument("foot locus: trapezoid corners must be finite");
      }
      path_.push_back(p);
    }
    top_begin = 2;
    top_end = 3;
  }
  path_.push_back({1.0, 0.0});

  // stage times: rise and fall 1 each, the forward carry forward_factor (in swing fractions)
  const double total = 2.0 + params.forward_factor;
  const std::array<double, 3> stage_start = {0.0, 1.0 / total, (1.0 + params.forward_factor) / total};
  const std::array<double, 3> stage_length = {1.0 / total, params.forward_factor / total, 1.0 / total};
  const std::array<int, 4> stage_vertex = {0, top_begin, top_end, static_cast<int>(path_.size()) - 1};

  // within a stage the paw moves at constant speed along the path
  const double stroke_m = params.stroke_m.norm();
  const auto segment_m = [&](int i) {
    const double d_along = (path_[i + 1].along - path_[i].along) * stroke_m;
    const double d_up = (path_[i + 1].up - path_[i].up) * params.step_height_m;
    return std::hypot(d_along, d_up);
  };
  vertex_time_.assign(path_.size(), 0.0);
  for (int stage = 0; stage < 3; ++stage) {
    const int first = stage_vertex[stage];
    const int last = stage_vertex[stage + 1];
    double length_m = 0.0;
    for (int i = first; i < last; ++i) length_m += segment_m(i);
    double walked_m = 0.0;
    for (int i = first; i < last; ++i) {
      vertex_time_[i] = stage_start[stage] + stage_length[stage] * (length_m > 0.0
                                                                        ? walked_m / length_m
                                                                        : double(i - first) / (last - first));
      walked_m += segment_m(i);
    }
  }
  vertex_time_.back() = 1.0;
}

LocusPoint FootLocus::locus_point(double leg_phase) const {
  const double phase = wrap_phase(leg_phase);
  const double duty = params_.duty_factor;

  // stance: from the touchdown end back to the lift-off end at constant speed
  if (phase < duty) return LocusPoint{1.0 - phase / duty, 0.0};

  // swing fraction
  const double s = (phase - duty) / (1.0 - duty);

  // rounded rectangle: the rectangle's lift and lowering, with the forward carry spread over
  // them at a trapezoidal speed
  if (params_.shape == LocusShape::kRoundedRectangle) {
    const double rise = 1.0 / (2.0 + params_.forward_factor);
    const double up = std::min({1.0, s / rise, (1.0 - s) / rise});
    const double carry_begin = (1.0 - params_.carry_overlap) * rise;
    const double carry_length = 1.0 - 2.0 * carry_begin;
    return LocusPoint{trapezoidal_profile((s - carry_begin) / carry_length, params_.carry_ramp), up};
  }

  // otherwise piecewise linear between the path's vertices
  for (std::size_t i = 0; i + 1 < path_.size(); ++i) {
    const double t0 = vertex_time_[i];
    const double t1 = vertex_time_[i + 1];
    if (s <= t1) {
      const double w = t1 > t0 ? (s - t0) / (t1 - t0) : 1.0;
      return LocusPoint{path_[i].along + w * (path_[i + 1].along - path_[i].along),
                        path_[i].up + w * (path_[i + 1].up - path_[i].up)};
    }
  }
  return path_.back();
}

Eigen::Vector3d FootLocus::position_m(double leg_phase) const {
  const LocusPoint p = locus_point(leg_phase);
  return params_.stance_centre_m + (p.along - 0.5) * params_.stroke_m +
         (p.up * params_.step_height_m) * params_.up;
}

bool FootLocus::in_stance(double leg_phase) const {
  return wrap_phase(leg_phase) < params_.duty_factor;
}

double FootLocus::stance_speed_m_s(double cycle_period_s) const {
  return params_.stroke_m.norm() / (params_.duty_factor * cycle_period_s);
}

}  // namespace wearlab::aibo
