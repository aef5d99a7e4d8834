#include "cli/cli_support.h"

#include <cstdlib>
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

}  // namespace wearlab::cli
