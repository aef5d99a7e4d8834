#include "cli/command_core.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "aibo/sim/simulated_robot.h"
#include "cli/cli_support.h"
#include "deal/random.h"
#include "wear/damage.h"
#include "wear/servo_params.h"
#include "wear/units.h"

namespace wearlab::cli {
namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

nlohmann::json plausibility_json(const aibo::Plausibility& p) {
  nlohmann::json out = nlohmann::json::object();
  aibo::visit_plausibility(p, [&out](const char* key, const auto& value) { out[key] = value; });
  return out;
}

// every warning kind by name: how often, and where first (null when never)
nlohmann::json world_warnings_json(const physics::WorldWarnings& warnings) {
  nlohmann::json out = nlohmann::json::object();
  for (int k = 0; k < physics::kWorldWarningCount; ++k) {
    const auto kind = static_cast<physics::WorldWarning>(k);
    const physics::WarningStats& w = warnings[kind];
    out[std::string(physics::world_warning_name(kind))] = {
        {"count", w.count},
        {"first_step", w.first_step < 0 ? nlohmann::json(nullptr) : nlohmann::json(w.first_step)},
        {"first_joint_index",
         w.first_joint < 0 ? nlohmann::json(nullptr) : nlohmann::json(w.first_joint)}};
  }
  return out;
}

nlohmann::json hours_json(double h) {
  return std::isfinite(h) ? nlohmann::json(h) : nlohmann::json(nullptr);
}

template <typename Names>
nlohmann::json name_or_null(int index, const Names& names) {
  return index < 0 ? nlohmann::json(nullptr) : nlohmann::json(std::string(names[index]));
}

}  // namespace

TrialRun walk_trial(const aibo::GaitGenes& genes, const TrialInputs& inputs,
                    std::vector<aibo::TraceFrame>* trace) {
  aibo::SimulatorParams params;
  if (!inputs.params_file.empty()) params = aibo::load_simulator_params(inputs.params_file);
  const std::filesystem::path urdf = inputs.urdf.empty() ? default_robot_dir() / "aibo_ers7.urdf"
                                                         : std::filesystem::path(inputs.urdf);
  const std::filesystem::path servos = inputs.servos.empty() ? default_robot_dir() / "servos.toml"
                                                             : std::filesystem::path(inputs.servos);
  const aibo::SimulatedRobotModel robot(urdf, servos, params, inputs.physics_time_step_s);
  aibo::TrialConditions conditions;
  if (inputs.seed) {
    deal::Rng rng(deal::derive_seed(*inputs.seed, "trial"));
    conditions = aibo::draw_conditions(aibo::TrialNoise{}, inputs.protocol.laps, rng);
  }
  wear::ServoBank bank(robot.servo_table());
  aibo::TrialResult result =
      aibo::run_trial(robot, genes, inputs.protocol, conditions, bank, inputs.wear_feedback, trace);
  return {std::move(result), aibo::clamp_to_safe_range(genes)};
}

nlohmann::json simulator_params_json(const aibo::SimulatorParams& params) {
  nlohmann::json out = nlohmann::json::object();
  for (const aibo::SimulatorParamEntry& e : aibo::simulator_param_entries(params))
    out[std::string(e.key)] = e.value;
  return out;
}

nlohmann::json trial_json(const aibo::TrialResult& r) {
  nlohmann::json servos = nlohmann::json::array();
  for (const auto& s : r.servos) {
    servos.push_back({{"servo", s.joint},
                      {"joint_type", s.joint_type},
                      {"winding_peak_c", s.winding_peak_c},
                      {"housing_peak_c", s.housing_peak_c},
                      {"energy_j", s.energy_j},
                      {"peak_torque_nm", s.peak_torque_nm},
                      {"life_gear_wear", s.life_gear_wear},
                      {"life_gear_fatigue", s.life_gear_fatigue},
                      {"life_bearing", s.life_bearing},
                      {"life_brush", s.life_brush},
                      {"life_insulation", s.life_insulation},
                      {"life_used", s.life_used}});
  }
  return {{"speed_cm_s", r.speed_cm_s},
          {"true_speed_cm_s", r.true_speed_cm_s},
          {"lap_times_s", r.lap_times_s},
          {"lap_distances_m", r.lap_distances_m},
          {"laps_completed", r.laps_completed},
          {"fell", r.fell()},
          {"fell_in_lap", r.fell_in_lap},
          {"timed_out", r.timed_out()},
          {"blew_up", r.blew_up()},
          {"end_reason", std::string(aibo::trial_end_reason_name(r.end_reason))},
          {"distance_m", r.distance_m},
          {"sim_time_s", r.sim_time_s},
          {"lateral_drift_m", r.lateral_drift_m},
          {"energy_j", r.energy_j},
          {"mechanical_work_j", r.mechanical_work_j},
          {"clamped_genes", r.clamped_genes},
          {"unreachable_targets", r.unreachable_targets},
          {"torque_limited_share", r.torque_limited_share},
          {"available_torque_min_nm", r.available_torque_min_nm},
          {"life_used_max", r.life_used_max},
          {"life_used_sum", r.life_used_sum},
          {"winding_peak_c", r.winding_peak_c},
          {"plausibility", plausibility_json(r.plausibility)},
          {"realtime_factor", r.realtime_factor},
          {"world_warnings", world_warnings_json(r.world_warnings)},
          {"servos", servos}};
}

nlohmann::json life_json(const aibo::ServiceLifeRun& run) {
  constexpr int kNominal = static_cast<int>(wear::Band::kNominal);
  nlohmann::json per_servo = nlohmann::json::array();
  for (int s = 0; s < wear::kServoCount; ++s) {
    nlohmann::json hours_by_mechanism;
    for (int m = 0; m < wear::kMechanismCount; ++m) {
      hours_by_mechanism[std::string(wear::kMechanismNames[m])] =
          hours_json(run.life.hours[s][kNominal][m]);
    }
    per_servo.push_back({{"servo", std::string(wear::kServoNames[s])},
                         {"hours_to_end_of_life", hours_by_mechanism}});
  }
  const aibo::EndOfLife& nominal = run.life.first[kNominal];
  // the band's most-damage parameters give the fewest hours
  const double hours_low = run.life.first[static_cast<int>(wear::Band::kHigh)].hours;
  const double hours_high = run.life.first[static_cast<int>(wear::Band::kLow)].hours;
  return {{"hours_to_first_end_of_life", hours_json(nominal.hours)},
          {"hours_to_first_end_of_life_low", hours_json(hours_low)},
          {"hours_to_first_end_of_life_high", hours_json(hours_high)},
          {"first_servo", name_or_null(nominal.servo, wear::kServoNames)},
          {"first_mechanism", name_or_null(nominal.mechanism, wear::kMechanismNames)},
          {"walked_s", run.last.sim_time_s},
          {"speed_cm_s", run.last.speed_cm_s},
          {"end_reason", std::string(aibo::trial_end_reason_name(run.last.end_reason))},
          {"trials", run.trials},
          {"servos", per_servo}};
}

nlohmann::json servo_summary_json(const wear::ServoBank& bank, int servo) {
  const wear::ServoState& s = bank.servo(servo);
  nlohmann::json j;
  j["servo"] = wear::kServoNames[servo];
  j["joint_type"] = wear::joint_type_name(bank.table().joint_type(servo));
  j["winding_peak_c"] = s.peak_winding_k - wear::kZeroCelsiusK;
  j["winding_c"] = s.winding_k - wear::kZeroCelsiusK;
  j["housing_c"] = s.housing_k - wear::kZeroCelsiusK;
  j["energy_j"] = s.electrical_energy_j;
  j["work_j"] = s.work_j;
  j["heat_lost_j"] = s.heat_lost_j;
  j["life_used"] = s.damage.life_used();
  for (int m = 0; m < wear::kMechanismCount; ++m) {
    j["life_" + std::string(wear::kMechanismNames[m])] =
        s.damage.of(static_cast<wear::Mechanism>(m));
  }
  j["backlash_rad"] = bank.backlash_rad(servo);
  j["friction_nm"] = bank.friction_nm(servo);
  j["derating_events"] = s.counters.derating_events;
  j["over_temperature_events"] = s.counters.over_temperature_events;
  j["runaway_intervals"] = s.counters.runaway_intervals;
  j["solver_failures"] = s.counters.solver_failures;
  return j;
}

nlohmann::json servo_json(const wear::ServoBank& bank, const std::vector<int>& used,
                          const std::string& servos_file, double start_s) {
  double peak_c = -wear::kZeroCelsiusK;
  double energy_j = 0.0;
  double used_max = 0.0;
  double used_sum = 0.0;
  nlohmann::json servos = nlohmann::json::array();
  for (int i : used) {
    const wear::ServoState& s = bank.servo(i);
    peak_c = std::max(peak_c, s.peak_winding_k - wear::kZeroCelsiusK);
    energy_j += s.electrical_energy_j;
    used_max = std::max(used_max, s.damage.life_used());
    used_sum += s.damage.life_used();
    servos.push_back(servo_summary_json(bank, i));
  }
  nlohmann::json j;
  j["servos_file"] = servos_file;
  j["duration_s"] = bank.time_s();
  j["start_s"] = start_s;
  j["ambient_c"] = bank.ambient_k() - wear::kZeroCelsiusK;
  j["winding_peak_c"] = peak_c;
  j["energy_j"] = energy_j;
  j["life_used_max"] = used_max;
  j["life_used_sum"] = used_sum;
  j["servos"] = servos;
  return j;
}

int resolve_joint(const std::string& name, const wear::ServoTable& table) {
  if (const auto index = wear::servo_index(name)) return *index;
  if (const auto type = wear::parse_joint_type(name)) {
    for (int i = 0; i < wear::kServoCount; ++i) {
      if (table.joint_type(i) == *type) return i;
    }
  }
  throw std::invalid_argument(
      "--joint " + name + ": expected a servo name legLF1 .. legRH3 or a joint type J1, J2, J3");
}

void set_ambient_c(wear::ServoBank& bank, double ambient_c) {
  if (!std::isfinite(ambient_c) || ambient_c < -40.0 || ambient_c > 80.0) {
    throw std::invalid_argument("--ambient-c " + number(ambient_c) +
                                ": expected a temperature in [-40, 80]");
  }
  bank.set_ambient_k(ambient_c + wear::kZeroCelsiusK);
  wear::ServoBankState state = bank.snapshot();
  for (wear::ServoState& s : state.servos) {
    s.winding_k = s.housing_k = s.peak_winding_k = state.ambient_k;
  }
  bank.restore(state);
}

void run_constant_load(wear::ServoBank& bank, int servo, double torque_nm, double speed_rad_s,
                       double duration_s, double sample_s,
                       const std::function<void(const wear::ServoBank&)>& on_sample) {
  if (!std::isfinite(torque_nm) || !std::isfinite(speed_rad_s)) {
    throw std::invalid_argument("--torque-nm, --speed-rad-s: expected finite numbers");
  }
  if (!(duration_s > 0.0) || !std::isfinite(duration_s)) {
    throw std::invalid_argument("--duration-s " + number(duration_s) +
                                ": expected a finite duration > 0");
  }
  if (!(sample_s > 0.0) || !std::isfinite(sample_s)) {
    throw std::invalid_argument("--sample-s " + number(sample_s) + ": expected a period > 0");
  }
  std::array<double, wear::kServoCount> torque{};
  std::array<double, wear::kServoCount> speed{};
  torque[static_cast<std::size_t>(servo)] = torque_nm;
  speed[static_cast<std::size_t>(servo)] = speed_rad_s;
  if (on_sample) on_sample(bank);
  while (bank.time_s() < duration_s * (1.0 - 1e-12)) {
    bank.advance(std::min(sample_s, duration_s - bank.time_s()), torque, speed);
    if (on_sample) on_sample(bank);
  }
}

}  // namespace wearlab::cli
