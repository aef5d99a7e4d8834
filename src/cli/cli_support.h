#pragma once
/// Shared pieces of the `wearlab` subcommands: where the robot data lives, and how a
/// subcommand reports its outcome. Library code never includes this header.

#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "aibo/protocol/trial_protocol.h"
#include "aibo/walk/gait_genes.h"

namespace wearlab::cli {

/// Folder holding `robots/` and `studies/`: `$WEARLAB_DATA_DIR` if set, else the source tree
/// the binary was built from.
std::filesystem::path data_dir();

/// Default robot folder, `data_dir()/robots/aibo_ers7`.
std::filesystem::path default_robot_dir();

/// Where a subcommand's gait comes from: a genes TOML file, a row of a lap log, or a named
/// preset (at most one; none means the preset thesis-gen002).
struct GeneSource {
  std::string genes_file;  ///< --genes: a TOML file ([genes] g01 = ...)
  std::string log_file;    ///< --log: a lap log, with `trial_id`
  std::string trial_id;    ///< --trial-id: the lap-log row to walk
  std::string preset;      ///< --preset: a named gait (aibo::gait_preset)
};

/// The genes of `source`. Throws std::invalid_argument if more than one source is given, if
/// --log lacks --trial-id or --trial-id lacks --log, or if the file, row or preset is bad.
aibo::GaitGenes load_genes(const GeneSource& source);

/// An option's help text with the value it starts from: "text (value)".
std::string with_default(const std::string& text, double value);

/// The course's --box-gap-m and --start-gap-m on `cmd`, each starting from (and showing in its
/// help) the value `course` holds. `course` must outlive the parse.
void add_course_options(CLI::App& cmd, aibo::Course& course);

/// The trial protocol's options on `cmd`, the same for the simulated trial (`wearlab trial`)
/// and the real robot's driver (`wearlab aibo trial`): --laps, the course's options,
/// --lap-time-limit-s, --turn-rad-per-cycle, --turn-efficiency, --steering-trim and --no-vision,
/// each starting from (and showing in its help) the value `protocol` holds. `protocol` must outlive
/// the parse.
void add_protocol_options(CLI::App& cmd, aibo::TrialProtocol& protocol);

/// A subcommand's result: the exit code main() returns (0 ok, 2 bad input, 1 internal).
struct CommandStatus {
  int exit_code = 0;
};

}  // namespace wearlab::cli
