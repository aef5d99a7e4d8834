#pragma once
/// Registration of the `wearlab` subcommands. Each `add_*_command` adds one subcommand to
/// `root` and sets its callback; the callback throws std::invalid_argument for bad input
/// (exit code 2) and any other exception for an internal failure (exit code 1), and may set
/// `status.exit_code` itself.

#include <filesystem>
#include <iosfwd>

#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "aibo/protocol/course.h"
#include "cli/cli_support.h"

namespace wearlab::cli {

void add_trial_command(CLI::App& root, CommandStatus& status);
void add_servo_command(CLI::App& root, CommandStatus& status);
void add_life_command(CLI::App& root, CommandStatus& status);
void add_optimize_command(CLI::App& root, CommandStatus& status);
void add_study_command(CLI::App& root, CommandStatus& status);
void add_plot_command(CLI::App& root, CommandStatus& status);
void add_validate_command(CLI::App& root, CommandStatus& status);
void add_calibrate_command(CLI::App& root, CommandStatus& status);
void add_aibo_command(CLI::App& root, CommandStatus& status);
void add_robot_command(CLI::App& root, CommandStatus& status);
void add_view_command(CLI::App& root, CommandStatus& status);
void add_report_command(CLI::App& root, CommandStatus& status);

/// Draws the figures of a study folder with studies/plot_study.py (/usr/bin/python3); returns
/// false, saying why on `log`, when plotting is not available or fails.
bool draw_study_figures(const std::filesystem::path& dir, std::ostream& log);

/// Throws std::invalid_argument, saying how to enable it, when this build has no trial viewer.
void require_viewer();

/// Writes the trial viewer page `out` (docs/viewer.md) for the trace CSV `trace_csv`, drawing
/// the robot of `urdf` (empty: the default robot) on `course`, with `summary` (a `wearlab trial
/// --json` object, or null) above it. Throws std::invalid_argument for a bad trace or URDF, and
/// when this build has no viewer (saying how to enable it).
void write_trial_page(const std::filesystem::path& trace_csv, const std::filesystem::path& out,
                      const std::string& urdf, const aibo::Course& course,
                      const nlohmann::json& summary, const std::string& title);

}  // namespace wearlab::cli
