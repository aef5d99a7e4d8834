// wearlab life: walks a gait and extrapolates its wear to hours of continuous walking until the
// first servo reaches the end of its median life (aibo/sim/service_life.h, docs/servo-model.md
// §8).
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "aibo/sim/service_life.h"
#include "aibo/sim/simulated_robot.h"
#include "cli/command_core.h"
#include "cli/commands.h"
#include "wear/damage.h"
#include "wear/servo_params.h"

namespace wearlab::cli {
namespace {

struct LifeOptions {
  GeneSource genes;
  std::string params_file;
  std::string servos;
  int trials = 3;
  bool json = false;
};

}  // namespace

void add_life_command(CLI::App& root, CommandStatus& status) {
  auto options = std::make_shared<LifeOptions>();
  CLI::App* cmd = root.add_subcommand(
      "life", "hours of continuous walking until the first servo reaches the end of its life");
  cmd->add_option("--genes", options->genes.genes_file,
                  "genes from a TOML file ([genes] g01 = ...)");
  cmd->add_option("--log", options->genes.log_file,
                  "genes from a row of a lap log (with --trial-id)");
  cmd->add_option("--trial-id", options->genes.trial_id, "the lap-log row to walk");
  cmd->add_option("--preset", options->genes.preset, "a named gait (default thesis-gen002)");
  cmd->add_option("--params", options->params_file, "calibrated simulator parameters (TOML)");
  cmd->add_option("--servos", options->servos,
                  "servo table (default: robots/aibo_ers7/servos.toml)");
  cmd->add_option("--trials", options->trials,
                  "trials walked back to back; the last one's wear rate is extrapolated")
      ->check(CLI::Range(1, 100));
  cmd->add_flag("--json", options->json, "machine-readable result on stdout");
  cmd->callback([options, &status] {
    const aibo::GaitGenes genes = load_genes(options->genes);
    aibo::SimulatorParams params;
    if (!options->params_file.empty()) params = aibo::load_simulator_params(options->params_file);
    const std::filesystem::path servos = options->servos.empty()
                                             ? default_robot_dir() / "servos.toml"
                                             : std::filesystem::path(options->servos);
    const aibo::SimulatedRobotModel robot(default_robot_dir() / "aibo_ers7.urdf", servos, params);
    const aibo::ServiceLifeRun run = aibo::walk_service_life(robot, genes, options->trials);
    const aibo::TrialResult& last = run.last;
    const double walk_s = last.sim_time_s;

    const nlohmann::json out = life_json(run);
    constexpr int kNominal = static_cast<int>(wear::Band::kNominal);
    const aibo::EndOfLife& nominal = run.life.first[kNominal];
    // the band's most-damage parameters give the fewest hours
    const double hours_low = run.life.first[static_cast<int>(wear::Band::kHigh)].hours;
    const double hours_high = run.life.first[static_cast<int>(wear::Band::kLow)].hours;
    if (options->json) {
      std::cout << out.dump(2) << "\n";
    } else {
      std::cout << std::fixed << std::setprecision(0)
                << "hours of continuous walking to the first end of life: " << nominal.hours
                << " h (band " << hours_low << " - " << hours_high << " h), "
                << out["first_servo"].dump() << " by " << out["first_mechanism"].dump() << "\n"
                << std::setprecision(1) << "(last of " << run.trials << " trials: " << walk_s
                << " s walked, " << last.speed_cm_s << " cm/s, "
                << aibo::trial_end_reason_name(last.end_reason) << ")\n";
    }
    status.exit_code = 0;
  });
}

}  // namespace wearlab::cli
