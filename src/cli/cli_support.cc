#include "cli/cli_support.h"

#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "aibo/validation/lap_log.h"

namespace wearlab::cli {

std::filesystem::path data_dir() {
  if (const char* env = std::getenv("WEARLAB_DATA_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return WEARLAB_DATA_DIR;
}

std::filesystem::path default_robot_dir() {
  return data_dir() / "robots" / "aibo_ers7";
}

aibo::GaitGenes load_genes(const GeneSource& source) {
  const int sources =
      !source.genes_file.empty() + !source.log_file.empty() + !source.preset.empty();
  if (sources > 1) throw std::invalid_argument("give one of --genes, --log/--trial-id or --preset");
  if (!source.genes_file.empty()) return aibo::load_gait_genes_toml(source.genes_file, false);
  if (!source.log_file.empty()) {
    if (source.trial_id.empty()) {
      throw std::invalid_argument("--log needs --trial-id (the row to walk)");
    }
    const aibo::LapLog log = aibo::read_lap_log(source.log_file);
    const aibo::LapLogRow& row = log.find(source.trial_id);
    aibo::GeneVector values;
    for (int g = 0; g < aibo::kGeneCount; ++g) values[g] = row.genes[g];
    return aibo::GaitGenes(values);
  }
  if (!source.trial_id.empty()) throw std::invalid_argument("--trial-id needs --log");
  return aibo::gait_preset(source.preset.empty() ? "thesis-gen002" : source.preset);
}

std::string with_default(const std::string& text, double value) {
  std::ostringstream out;
  out << text << " (" << value << ")";
  return out.str();
}

void add_course_options(CLI::App& cmd, aibo::Course& course) {
  cmd.add_option("--box-gap-m", course.box_gap_m,
                 with_default("distance between the boxes' facing sides [m]", course.box_gap_m));
  cmd.add_option(
      "--start-gap-m", course.start_gap_m,
      with_default("first box to the robot's body origin at the start [m]", course.start_gap_m));
}

void add_protocol_options(CLI::App& cmd, aibo::TrialProtocol& protocol) {
  cmd.add_option("--laps", protocol.laps, with_default("laps to walk", protocol.laps));
  add_course_options(cmd, protocol.course);
  cmd.add_option(
      "--lap-time-limit-s", protocol.lap_time_limit_s,
      with_default("abort a lap without a box after this long [s]", protocol.lap_time_limit_s));
  cmd.add_option("--turn-rad-per-cycle", protocol.turn_rad_per_cycle,
                 with_default("steering of the turn between laps [rad per trot cycle]",
                              protocol.turn_rad_per_cycle));
  cmd.add_option("--turn-efficiency", protocol.turn_efficiency,
                 with_default("achieved / commanded yaw of the turn, measured on your carpet",
                              protocol.turn_efficiency));
  cmd.add_option("--steering-trim", protocol.steering_trim_rad_per_cycle,
                 with_default("steering while walking a lap, against drift [rad per trot cycle]",
                              protocol.steering_trim_rad_per_cycle));
  cmd.add_flag_callback(
      "--no-vision", [&protocol] { protocol.vision = false; },
      "walk without the colour recognition's bearing of the box: laps by the steering trim, "
      "the turn by dead reckoning");
}

}  // namespace wearlab::cli
