// wearlab life: walks a gait and extrapolates its wear to hours of continuous walking until the
// first servo reaches the end of its median life (docs/servo-model.md §8).
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

#include "aibo/walk/gait_genes.h"
#include "aibo/validation/lap_log.h"
#include "aibo/sim/simulated_robot.h"
#include "aibo/sim/trial.h"
#include "cli/commands.h"
#include "wear/damage.h"
#include "wear/servo_bank.h"

namespace wearlab::cli {
namespace {

constexpr double kSecondsPerHour = 3600.0;

struct LifeOptions {
  std::string genes_file;
  std::string log_file;
  std::string trial_id;
  std::string preset;
  std::string params_file;
  std::string servos;
  int trials = 3;
  bool json = false;
};

aibo::GaitGenes life_genes(const LifeOptions& o) {
  const int sources = !o.genes_file.empty() + !o.log_file.empty() + !o.preset.empty();
  if (sources > 1) throw std::invalid_argument("give one of --genes, --log/--trial-id or --preset");
  if (!o.genes_file.empty()) return aibo::load_gait_genes_toml(o.genes_file, false);
  if (!o.log_file.empty()) {
    if (o.trial_id.empty()) throw std::invalid_argument("--log needs --trial-id (the row to walk)");
    const aibo::LapLog log = aibo::read_lap_log(o.log_file);
    const aibo::LapLogRow& row = log.find(o.trial_id);
    aibo::GeneVector values;
    for (int g = 0; g < aibo::kGeneCount; ++g) values[g] = row.genes[g];
    return aibo::GaitGenes(values);
  }
  if (!o.trial_id.empty()) throw std::invalid_argument("--trial-id needs --log");
  return aibo::gait_preset(o.preset.empty() ? "thesis-gen002" : o.preset);
}

// hours until `used` reaches 1 at the rate `delta` per `walk_s` seconds
double hours_left(double used, double delta, double walk_s) {
  if (!(delta > 0.0)) return std::numeric_limits<double>::infinity();
  return std::max(0.0, 1.0 - used) * walk_s / delta / kSecondsPerHour;
}

struct FirstEnd {
  double hours = std::numeric_limits<double>::infinity();
  int servo = -1;
  int mechanism = -1;
};

}  // namespace

void add_life_command(CLI::App& root, CommandStatus& status) {
  auto options = std::make_shared<LifeOptions>();
  CLI::App* cmd = root.add_subcommand(
      "life", "hours of continuous walking until the first servo reaches the end of its life");
  cmd->add_option("--genes", options->genes_file, "genes from a TOML file ([genes] g01 = ...)");
  cmd->add_option("--log", options->log_file, "genes from a row of a lap log (with --trial-id)");
  cmd->add_option("--trial-id", options->trial_id, "the lap-log row to walk");
  cmd->add_option("--preset", options->preset, "a named gait (default thesis-gen002)");
  cmd->add_option("--params", options->params_file, "calibrated simulator parameters (TOML)");
  cmd->add_option("--servos", options->servos,
                  "servo table (default: robots/aibo_ers7/servos.toml)");
  cmd->add_option("--trials", options->trials,
                  "trials walked back to back; the last one's wear rate is extrapolated")
      ->check(CLI::Range(1, 100));
  cmd->add_flag("--json", options->json, "machine-readable result on stdout");
  cmd->callback([options, &status] {
    const aibo::GaitGenes genes = life_genes(*options);
    aibo::SimulatorParams params;
    if (!options->params_file.empty()) params = aibo::load_simulator_params(options->params_file);
    const std::filesystem::path servos = options->servos.empty()
                                             ? default_robot_dir() / "servos.toml"
                                             : std::filesystem::path(options->servos);
    const aibo::SimulatedRobotModel robot(default_robot_dir() / "aibo_ers7.urdf", servos, params);
    const aibo::TrialProtocol protocol;
    const aibo::TrialConditions conditions;

    // walk back to back from a new robot, so the last trial starts warm
    wear::ServoBank bank(robot.servo_table());
    wear::ServoBankState before = bank.snapshot();
    aibo::TrialResult last;
    for (int k = 0; k < options->trials; ++k) {
      before = bank.snapshot();
      last = aibo::run_trial(robot, genes, protocol, conditions, bank, true, nullptr);
    }
    const double walk_s = last.sim_time_s;
    const wear::ServoBankState after = bank.snapshot();

    // per servo, per mechanism and per band: hours until that life is spent
    std::array<FirstEnd, wear::kBandCount> first{};
    nlohmann::json per_servo = nlohmann::json::array();
    for (int s = 0; s < wear::kServoCount; ++s) {
      const wear::ServoParams& p = robot.servo_table().params(s);
      nlohmann::json hours_by_mechanism;
      for (int b = 0; b < wear::kBandCount; ++b) {
        const auto band = static_cast<wear::Band>(b);
        const wear::Damage d0 = wear::banded_damage(p, before.servos[s].damage, band);
        const wear::Damage d1 = wear::banded_damage(p, after.servos[s].damage, band);
        for (int m = 0; m < wear::kMechanismCount; ++m) {
          const auto mech = static_cast<wear::Mechanism>(m);
          const double h = hours_left(d1.of(mech), d1.of(mech) - d0.of(mech), walk_s);
          if (band == wear::Band::kNominal) {
            hours_by_mechanism[std::string(wear::kMechanismNames[m])] =
                std::isfinite(h) ? nlohmann::json(h) : nlohmann::json(nullptr);
          }
          if (h < first[b].hours) first[b] = {h, s, m};
        }
      }
      per_servo.push_back({{"servo", std::string(wear::kServoNames[s])},
                           {"hours_to_end_of_life", hours_by_mechanism}});
    }
    const FirstEnd& nominal = first[static_cast<int>(wear::Band::kNominal)];
    const auto name_or_null = [](int index, auto names) {
      return index < 0 ? nlohmann::json(nullptr) : nlohmann::json(std::string(names[index]));
    };
    const auto hours_json = [](double h) {
      return std::isfinite(h) ? nlohmann::json(h) : nlohmann::json(nullptr);
    };
    // the band's most-damage parameters give the fewest hours
    const double hours_low = first[static_cast<int>(wear::Band::kHigh)].hours;
    const double hours_high = first[static_cast<int>(wear::Band::kLow)].hours;
    const nlohmann::json out = {
        {"hours_to_first_end_of_life", hours_json(nominal.hours)},
        {"hours_to_first_end_of_life_low", hours_json(hours_low)},
        {"hours_to_first_end_of_life_high", hours_json(hours_high)},
        {"first_servo", name_or_null(nominal.servo, wear::kServoNames)},
        {"first_mechanism", name_or_null(nominal.mechanism, wear::kMechanismNames)},
        {"walked_s", walk_s},
        {"speed_cm_s", last.speed_cm_s},
        {"end_reason", last.end_reason},
        {"trials", options->trials},
        {"servos", per_servo}};
    if (options->json) {
      std::cout << out.dump(2) << "\n";
    } else {
      std::cout << std::fixed << std::setprecision(0)
                << "hours of continuous walking to the first end of life: " << nominal.hours
                << " h (band " << hours_low << " - " << hours_high << " h), "
                << out["first_servo"].dump() << " by " << out["first_mechanism"].dump() << "\n"
                << std::setprecision(1) << "(last of " << options->trials << " trials: " << walk_s
                << " s walked, " << last.speed_cm_s << " cm/s, " << last.end_reason << ")\n";
    }
    status.exit_code = 0;
  });
}

}  // namespace wearlab::cli
