#pragma once
// Helpers shared by the command tests: run the wearlab binary as a user does.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "aibo/protocol/trial_protocol.h"

namespace wearlab::cli::testing {

struct Outcome {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// runs `wearlab <arguments>` with stdout and stderr captured in a file of the folder `scratch`,
// one file per call and test process, so that tests run in parallel (ctest -j) never write one
// file together
inline Outcome run_wearlab(const std::string& arguments, const std::filesystem::path& scratch) {
  static int calls = 0;
  std::filesystem::create_directories(scratch);
  const std::filesystem::path log =
      scratch / ("output-" + std::to_string(::getpid()) + "-" + std::to_string(++calls) + ".txt");
  const std::string command =
      std::string(WEARLAB_BINARY) + " " + arguments + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ostringstream text;
  {
    std::ifstream in(log);
    text << in.rdbuf();
  }
  std::filesystem::remove(log);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

// the value each option's help line shows in brackets, "--name TYPE  text (value)", by option
inline std::map<std::string, double> help_defaults(const std::string& help) {
  std::map<std::string, double> defaults;
  const std::regex line(R"(^\s*(--[a-z-]+) [A-Z]+ .*\(([-0-9.e]+)\)\s*$)");
  std::istringstream in(help);
  for (std::string text; std::getline(in, text);) {
    std::smatch m;
    if (std::regex_match(text, m, line)) defaults[m[1]] = std::stod(m[2]);
  }
  return defaults;
}

// expects the help of a command that walks the trial protocol to show TrialProtocol's defaults
// for the seven options cli::add_protocol_options defines
inline void expect_protocol_defaults(const std::string& help) {
  const std::map<std::string, double> shown = help_defaults(help);
  const aibo::TrialProtocol p;
  const std::map<std::string, double> expected = {
      {"--laps", p.laps},
      {"--box-gap-m", p.course.box_gap_m},
      {"--start-gap-m", p.course.start_gap_m},
      {"--lap-time-limit-s", p.lap_time_limit_s},
      {"--turn-rad-per-cycle", p.turn_rad_per_cycle},
      {"--turn-efficiency", p.turn_efficiency},
      {"--steering-trim", p.steering_trim_rad_per_cycle},
  };
  for (const auto& [name, value] : expected) {
    ASSERT_TRUE(shown.contains(name)) << name << " shows no default in\n" << help;
    EXPECT_DOUBLE_EQ(shown.at(name), value) << name;
  }
}

}  // namespace wearlab::cli::testing
