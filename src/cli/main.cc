// wearlab: one program, many subcommands (DESIGN.md, "The command-line contract").
#include <exception>
#include <iostream>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "cli/commands.h"

int main(int argc, char** argv) {
  using namespace wearlab::cli;
  CLI::App app{"wearlab: how much does learning to walk wear a robot out?"};
  app.set_version_flag("--version", std::string(WEARLAB_VERSION) + " (" WEARLAB_GIT_COMMIT ")");
  app.require_subcommand(1);
  CommandStatus status;

  add_trial_command(app, status);
  add_servo_command(app, status);
  add_life_command(app, status);
  add_optimize_command(app, status);
  add_study_command(app, status);
  add_plot_command(app, status);
  add_validate_command(app, status);
  add_calibrate_command(app, status);
  add_aibo_command(app, status);
  add_robot_command(app, status);
  add_view_command(app, status);
  add_report_command(app, status);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "wearlab: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "wearlab: internal error: " << e.what() << "\n";
    return 1;
  }
  return status.exit_code;
}
