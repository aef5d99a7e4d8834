// wearlab plot: the figures of a study's output folder, drawn by studies/plot_study.py.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include <sys/wait.h>

#include "cli/commands.h"
#include "study/shell_command.h"

namespace wearlab::cli {
namespace {

constexpr const char* kPython = "/usr/bin/python3";

// runs the script on `dir`; an empty `formats` leaves the script's default (svg,pdf,png)
int run_plot_script(const std::filesystem::path& dir, const std::string& formats) {
  const std::filesystem::path script = data_dir() / "studies" / "plot_study.py";
  std::string command = std::string(kPython) + " " + study::shell_quote(script.string()) + " " +
                        study::shell_quote(dir.string());
  if (!formats.empty()) command += " --formats " + study::shell_quote(formats);
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 1;
}

}  // namespace

bool draw_study_figures(const std::filesystem::path& dir, std::ostream& log) {
  if (!std::filesystem::exists(kPython)) {
    log << "wearlab: " << kPython << " not found; figures skipped (wearlab plot " << dir.string()
        << " later)\n";
    return false;
  }
  const int code = run_plot_script(dir, "");
  if (code != 0) {
    log << "wearlab: plotting failed (exit code " << code << "); the CSVs are complete\n";
    return false;
  }
  return true;
}

void add_plot_command(CLI::App& root, CommandStatus& status) {
  auto dir = std::make_shared<std::string>();
  auto formats = std::make_shared<std::string>();
  CLI::App* cmd =
      root.add_subcommand("plot", "draw the figures of a study's output folder (SVG, PDF and PNG)");
  cmd->add_option("dir", *dir, "the study's output folder")->required();
  cmd->add_option("--formats", *formats,
                  "comma-separated figure formats from svg, pdf, png (default: all three)");
  cmd->callback([dir, formats, &status] {
    if (!std::filesystem::is_directory(*dir)) throw std::invalid_argument(*dir + ": not a folder");
    if (!std::filesystem::exists(std::filesystem::path(*dir) / "trials.csv")) {
      throw std::invalid_argument(*dir +
                                  ": no trials.csv (expected a finished study's output folder)");
    }
    if (!std::filesystem::exists(kPython)) {
      throw std::runtime_error(std::string(kPython) +
                               " not found (install python3-matplotlib and python3-pandas)");
    }
    const int code = run_plot_script(*dir, *formats);
    status.exit_code = code == 0 ? 0 : (code == 2 ? 2 : 1);
  });
}

}  // namespace wearlab::cli
