// `wearlab servo` end to end: the command runs the model, writes its CSV and JSON summary,
// and maps bad input to exit code 2.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

struct Result {
  int exit_code = -1;
  std::string out;
};

// runs `wearlab <args>`, capturing stdout (stderr is discarded)
Result run_wearlab(const std::string& args) {
  const std::string command = std::string(WEARLAB_BINARY) + " " + args + " 2>/dev/null";
  Result result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string temp_path(const std::string& name) {
  std::filesystem::create_directories(WEARLAB_TEST_TMP);
  return std::string(WEARLAB_TEST_TMP) + "/" + name;
}

// a constant hold writes one CSV row per sample and a JSON summary with the contract's keys
TEST(ServoCommand, ConstantLoadWritesCsvAndJson) {
  const std::string csv = temp_path("servo_constant.csv");
  const Result r = run_wearlab(
      "servo --torque-nm 0.8 --speed-rad-s 0 --duration-s 60 --joint J2 "
      "--out " +
      csv + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["duration_s"].get<double>(), 60.0, 1e-9);
  EXPECT_GT(j["winding_peak_c"].get<double>(), 25.0);
  EXPECT_GT(j["energy_j"].get<double>(), 0.0);
  EXPECT_GT(j["life_used_max"].get<double>(), 0.0);
  ASSERT_EQ(j["servos"].size(), 1u);
  EXPECT_EQ(j["servos"][0]["servo"], "legLF2");

  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("time_s,servo,joint_type,torque_nm,speed_rad_s,current_a,", 0), 0u);
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 601);  // t = 0 and every 0.1 s
}

// a profile CSV drives the servos it names
TEST(ServoCommand, ProfileDrivesNamedServos) {
  const std::string profile = temp_path("servo_profile.csv");
  std::ofstream(profile)
      << "time_s,joint,torque_nm,speed_rad_s\n"
         "0,legLF1,0.5,1.0\n0,legRH3,0.3,-1.0\n0.5,legLF1,0.6,1.0\n2,legLF1,0,0\n";
  const Result r = run_wearlab("servo --profile " + profile + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["duration_s"].get<double>(), 2.0, 1e-12);
  ASSERT_EQ(j["servos"].size(), 2u);
  EXPECT_EQ(j["servos"][1]["servo"], "legRH3");
}

// bad input (missing options, an unknown joint, a malformed profile or servo file) exits with 2
TEST(ServoCommand, BadInputExitsWithTwo) {
  EXPECT_EQ(run_wearlab("servo --torque-nm 1").exit_code, 2);
  EXPECT_EQ(
      run_wearlab("servo --torque-nm 1 --speed-rad-s 0 --duration-s 1 --joint legXX").exit_code, 2);
  const std::string profile = temp_path("servo_bad_profile.csv");
  std::ofstream(profile) << "time_s,joint,torque_nm,speed_rad_s\n0,legLF1,abc,1\n";
  EXPECT_EQ(run_wearlab("servo --profile " + profile).exit_code, 2);
  const std::string servos = temp_path("servo_bad.toml");
  std::ofstream(servos) << "[bank]\nambient_c = 25\n";
  EXPECT_EQ(run_wearlab("servo --profile " + profile + " --servos " + servos).exit_code, 2);
}

}  // namespace
