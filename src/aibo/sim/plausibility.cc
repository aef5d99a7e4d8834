#include "aibo/sim/plausibility.h"

#include <algorithm>
#include <cmath>

namespace wearlab::aibo {
namespace {

// one paw's contact record over its intended stances
struct StanceAccount {
  long stance_frames = 0;
  long contact_frames = 0;
  long swing_frames = 0;
  long swing_contact_frames = 0;
  int touchdowns = 0;   // in the current stance
  double slip_m = 0.0;  // in the current stance
  double rise_m = 0.0;  // since the paw last left the ground in the current stance
  bool in_stance = false;
  bool was_in_contact = false;
};

// closes a stance: its extra touchdowns and its slip
void close_stance(StanceAccount& a, Plausibility& out) {
  out.double_touchdowns += std::max(0, a.touchdowns - 1);
  out.slip_per_stance_mm_max = std::max(out.slip_per_stance_mm_max, 1000.0 * a.slip_m);
  a.touchdowns = 0;
  a.slip_m = 0.0;
  a.rise_m = 0.0;
  a.in_stance = false;
}

void account_paws(const std::vector<PlausibilityFrame>& frames, Plausibility& out) {
  std::array<StanceAccount, 4> paws{};
  for (const PlausibilityFrame& f : frames) {
    for (int leg = 0; leg < 4; ++leg) {
      StanceAccount& a = paws[leg];
      const bool stance = f.walking && f.intended_stance[leg];
      if (!stance) {
        if (a.in_stance) close_stance(a, out);
        if (f.walking) {
          ++a.swing_frames;
          if (f.paw_contact[leg]) ++a.swing_contact_frames;
        }
        a.was_in_contact = f.paw_contact[leg];
        continue;
      }
      const bool contact = f.paw_contact[leg];
      if (!a.in_stance) {
        a.in_stance = true;
        a.was_in_contact = false;  // a paw already down at stance start counts as a touchdown
      }
      ++a.stance_frames;
      if (contact) ++a.contact_frames;
      if (!contact) a.rise_m = std::max(a.rise_m, f.paw_clearance_m[leg]);
      if (contact && !a.was_in_contact) {
        ++a.touchdowns;
        if (a.touchdowns > 1) {
          out.double_touchdown_rise_mm_max =
              std::max(out.double_touchdown_rise_mm_max, 1000.0 * a.rise_m);
        }
        a.rise_m = 0.0;
      }
      if (contact && a.was_in_contact) a.slip_m += f.paw_contact_travel_m[leg];
      a.was_in_contact = contact;
    }
  }
  out.stance_contact_fraction_min = 1.0;
  for (StanceAccount& a : paws) {
    if (a.in_stance) close_stance(a, out);
    if (a.stance_frames > 0) {
      out.stance_contact_fraction_min = std::min(
          out.stance_contact_fraction_min, double(a.contact_frames) / double(a.stance_frames));
    }
    if (a.swing_frames > 0) {
      out.swing_contact_fraction_max = std::max(
          out.swing_contact_fraction_max, double(a.swing_contact_frames) / double(a.swing_frames));
    }
  }
}

void account_non_paw_contact(const std::vector<PlausibilityFrame>& frames, Plausibility& out) {
  long walking = 0;
  long touching = 0;
  double non_paw_n = 0.0;
  double all_n = 0.0;
  for (const PlausibilityFrame& f : frames) {
    if (!f.walking) continue;
    ++walking;
    touching += f.non_paw_contact ? 1 : 0;
    non_paw_n += f.non_paw_normal_force_n;
    all_n += f.ground_normal_force_n;
  }
  out.non_paw_contact_fraction = walking > 0 ? double(touching) / double(walking) : 0.0;
  out.non_paw_load_fraction = all_n > 0.0 ? non_paw_n / all_n : 0.0;
}

void account_joints(const std::vector<PlausibilityFrame>& frames, Plausibility& out) {
  long samples = 0;
  long over = 0;
  long servo_steps = 0;
  long limited = 0;
  for (const PlausibilityFrame& f : frames) {
    for (int j = 0; j < wear::kServoCount; ++j) {
      const double speed = std::abs(f.joint_speed_peak_rad_s[j]);
      out.joint_speed_max_rad_s = std::max(out.joint_speed_max_rad_s, speed);
      over += speed > f.no_load_speed_rad_s[j] ? 1 : 0;
      if (f.no_load_speed_rad_s[j] > 0.0) {
        out.joint_speed_over_no_load_max =
            std::max(out.joint_speed_over_no_load_max, speed / f.no_load_speed_rad_s[j]);
      }
      ++samples;
    }
    servo_steps += f.servo_steps;
    limited += f.torque_limited_steps;
  }
  out.joint_speed_over_no_load_fraction = samples > 0 ? double(over) / double(samples) : 0.0;
  out.torque_limited_fraction = servo_steps > 0 ? double(limited) / double(servo_steps) : 0.0;
}

void account_body(const std::vector<PlausibilityFrame>& frames, double mass_kg, double g,
                  Plausibility& out) {
  double sag_sum_m = 0.0;
  long standing = 0;
  double walk_sag_sum_m = 0.0;
  long walking = 0;
  double energy_j = 0.0;
  double walked_m = 0.0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const PlausibilityFrame& f = frames[i];
    if (f.standing) {
      sag_sum_m += f.commanded_height_m - f.body_height_m;
      ++standing;
    }
    if (f.walking) {
      walk_sag_sum_m += f.commanded_height_m - f.body_height_m;
      ++walking;
    }
    energy_j += f.electrical_energy_j;
    if (i > 0 && f.walking) {
      walked_m += std::hypot(f.base_xy_m[0] - frames[i - 1].base_xy_m[0],
                             f.base_xy_m[1] - frames[i - 1].base_xy_m[1]);
    }
  }
  out.stance_sag_mm = standing > 0 ? 1000.0 * sag_sum_m / double(standing) : 0.0;
  out.walk_sag_mm = walking > 0 ? 1000.0 * walk_sag_sum_m / double(walking) : 0.0;
  out.cost_of_transport = walked_m > 0.0 ? energy_j / (mass_kg * g * walked_m) : 0.0;
}

}  // namespace

double contact_point_travel_m(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to,
                              double radius_m) {
  // the lowest point in `from`, fixed in the ball, followed to `to`
  const Eigen::Vector3d local = from.linear().transpose() * Eigen::Vector3d(0.0, 0.0, -radius_m);
  const Eigen::Vector3d travel = to * local - from * local;
  return std::hypot(travel.x(), travel.y());
}

Plausibility plausibility_of(const std::vector<PlausibilityFrame>& frames, double mass_kg,
                             double gravity_m_s2) {
  Plausibility out;
  account_paws(frames, out);
  account_non_paw_contact(frames, out);
  account_joints(frames, out);
  account_body(frames, mass_kg, gravity_m_s2, out);
  return out;
}

}  // namespace wearlab::aibo
