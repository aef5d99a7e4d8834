#include "study/mpi_runner.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "study/study.h"
#include "study/study_spec.h"
#include "study_test_support.h"

namespace wearlab::study {
namespace {

namespace fs = std::filesystem;

using testing::count_lines;
using testing::kTinySpec;
using testing::slurp;
using testing::wait_for_journal_lines;

const std::array<const char*, 4> kCsvFiles = {"trials.csv", "servos.csv", "runs.csv",
                                              "summary.csv"};

// mpirun's arguments for `ranks` ranks on this machine only, over loopback
std::vector<std::string> mpirun(int ranks) {
  return {WEARLAB_MPIEXEC,
          "--allow-run-as-root",
          "--oversubscribe",
          "--mca",
          "btl_tcp_if_include",
          "lo",
          "--mca",
          "oob_tcp_if_include",
          "lo",
          "-n",
          std::to_string(ranks)};
}

std::vector<std::string> study_args(const fs::path& spec, const fs::path& out) {
  return {WEARLAB_BINARY, "study", spec.string(), "--out", out.string(), "--no-plot"};
}

std::string shell_line(const std::vector<std::string>& args) {
  std::string line;
  for (const std::string& a : args) line += "'" + a + "' ";
  return line;
}

// runs a command line; its exit code (-1 when it did not exit)
int run(const std::vector<std::string>& args, const std::string& redirect = "> /dev/null 2>&1") {
  const int raw = std::system((shell_line(args) + redirect).c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

// a process's state letter and parent, from /proc/PID/stat; state '\0' when it is gone
struct ProcessState {
  char state = '\0';
  pid_t parent = 0;
};

ProcessState process_state(const std::string& pid) {
  const std::string stat = slurp(fs::path("/proc") / pid / "stat");
  const std::size_t close = stat.rfind(')');  // the command name may hold spaces
  ProcessState p;
  if (close == std::string::npos) return p;
  std::istringstream fields(stat.substr(close + 1));
  fields >> p.state >> p.parent;
  return p;
}

// the processes whose parent is `parent`
std::vector<pid_t> children_of(pid_t parent) {
  std::vector<pid_t> children;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    if (process_state(name).parent == parent)
      children.push_back(static_cast<pid_t>(std::stol(name)));
  }
  return children;
}

// a process that has not yet exited (a zombie has)
bool running(pid_t pid) {
  const char state = process_state(std::to_string(pid)).state;
  return state != '\0' && state != 'Z' && state != 'X';
}

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// an Open MPI launch is recognised by its size variable, and no variable means no launcher
TEST(MpiLauncher, NamesTheVariableTheLauncherSet) {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"}) unsetenv(name);
  EXPECT_EQ(mpi_launcher_variable(), "");
  setenv("OMPI_COMM_WORLD_SIZE", "4", 1);
  EXPECT_EQ(mpi_launcher_variable(), "OMPI_COMM_WORLD_SIZE=4");
  unsetenv("OMPI_COMM_WORLD_SIZE");
  setenv("PMI_SIZE", "16", 1);
  EXPECT_EQ(mpi_launcher_variable(), "PMI_SIZE=16");
  unsetenv("PMI_SIZE");
}

// the tiny study on one thread in this process: the bytes every MPI run must give
class MpiStudy : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!built_with_mpi())
      GTEST_SKIP() << "wearlab was built without MPI (WEARLAB_MPI): MPI tests skipped";
    if (std::string(WEARLAB_MPIEXEC).empty() || !fs::exists(WEARLAB_MPIEXEC)) {
      GTEST_SKIP() << "no mpirun (install openmpi-bin): MPI tests skipped";
    }
    // ctest runs each test in its own process, possibly at the same time: one folder each
    root_ = fs::path(WEARLAB_TEST_TMP) / "mpi_runner" / std::to_string(getpid());
    fs::remove_all(root_);
    fs::create_directories(root_);
    spec_ = root_ / "tiny.toml";
    std::ofstream(spec_) << kTinySpec;
    StudyOptions options;
    options.out_dir = root_ / "one-thread";
    std::ostringstream log;
    ASSERT_TRUE(run_study(parse_study_spec(kTinySpec, "tiny.toml", WEARLAB_DATA_DIR), options, log)
                    .complete);
  }
  void TearDown() override {
    if (!root_.empty()) fs::remove_all(root_);
  }

  void expect_same_csvs(const fs::path& out) {
    for (const char* f : kCsvFiles) EXPECT_EQ(slurp(out / f), slurp(root_ / "one-thread" / f)) << f;
  }

  fs::path root_;
  fs::path spec_;
};

// two ranks of two threads give the CSVs of one thread, and meta.json says how it ran
TEST_F(MpiStudy, TwoRanksGiveTheBytesOfOneThread) {
  const fs::path out = root_ / "two";
  ASSERT_EQ(run(mpirun(2) + study_args(spec_, out) + std::vector<std::string>{"--jobs", "2"}), 0);
  expect_same_csvs(out);
  const nlohmann::json meta = nlohmann::json::parse(slurp(out / "meta.json"));
  EXPECT_EQ(meta.at("mpi_ranks"), 2);
  EXPECT_EQ(meta.at("threads_per_rank"), 2);
}

// three ranks on two cores (oversubscribed) give the CSVs of one thread
TEST_F(MpiStudy, ThreeRanksGiveTheBytesOfOneThread) {
  const fs::path out = root_ / "three";
  ASSERT_EQ(run(mpirun(3) + study_args(spec_, out)), 0);
  expect_same_csvs(out);
  EXPECT_EQ(nlohmann::json::parse(slurp(out / "meta.json")).at("mpi_ranks"), 3);
}

// an MPI job killed with SIGKILL mid-study, resumed with --resume, gives the CSVs of one thread
TEST_F(MpiStudy, KilledJobResumesToTheSameBytes) {
  const fs::path out = root_ / "killed";
  const std::vector<std::string> args = mpirun(2) + study_args(spec_, out);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  // wait for the first journalled trials (of either rank: rank 0 writes them all), then kill -9
  const bool journalled = wait_for_journal_lines(out, 3);
  // the whole job at once, as a node failure would: mpirun and the ranks it started
  const std::vector<pid_t> ranks = children_of(pid);
  kill(pid, SIGKILL);
  for (const pid_t rank : ranks) kill(rank, SIGKILL);
  int wstatus = 0;
  waitpid(pid, &wstatus, 0);
  ASSERT_TRUE(journalled) << "the MPI job journalled no trial within the deadline";
  EXPECT_EQ(ranks.size(), 2u) << "mpirun -n 2 should have started two ranks";
  EXPECT_FALSE(fs::exists(out / "summary.csv")) << "the study finished before it was killed";
  for (const pid_t rank : ranks) {
    while (running(rank)) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }

  ASSERT_EQ(run(args + std::vector<std::string>{"--resume"}), 0);
  expect_same_csvs(out);
}

// a run that fails on a worker rank stops the job, and rank 0 names the rank, the run and why
TEST_F(MpiStudy, FailingRankStopsTheJobNamingTheRun) {
  const fs::path out = root_ / "failing";
  // rank 1's scratch folder cannot be made: every run it is given fails
  const std::vector<std::string> other_rank = {":", "-n", "1", "env",
                                               "TMPDIR=/dev/null/no-such-folder"};
  const std::vector<std::string> args =
      mpirun(1) + study_args(spec_, out) + other_rank + study_args(spec_, out);
  const fs::path log = root_ / "failing.log";
  EXPECT_NE(run(args, "> /dev/null 2> '" + log.string() + "'"), 0);
  const std::string text = slurp(log);
  const std::regex named(
      R"(rank 1 \([^)]*\): run (deal|hill-climbing) seed [12]: .*no-such-folder)");
  EXPECT_TRUE(std::regex_search(text, named)) << text;
  EXPECT_FALSE(fs::exists(out / "summary.csv"));
}

// a spec that fails to load ends the MPI job with its error and exit code 2, rather than
// leaving rank 0 waiting for ranks that gave up
TEST(MpiSpec, BadSpecEndsTheJobWithItsError) {
  if (!built_with_mpi() || std::string(WEARLAB_MPIEXEC).empty())
    GTEST_SKIP() << "no MPI: MPI tests skipped";
  const fs::path dir =
      fs::path(WEARLAB_TEST_TMP) / "mpi_runner" / ("bad-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "bad.toml")
      << "[study]\nname = \"bad\"\nseeds = 1\nbudget = 3\n[[learner]]\nname = \"nope\"\n";
  const fs::path log = dir / "log";
  const std::vector<std::string> args = std::vector<std::string>{"timeout", "60"} + mpirun(2) +
                                        study_args(dir / "bad.toml", dir / "out");
  const int code = run(args, "> /dev/null 2> '" + log.string() + "'");
  EXPECT_NE(code, 124) << "the MPI job hung";
  EXPECT_NE(code, 0);
  EXPECT_NE(slurp(log).find("unknown learner 'nope'"), std::string::npos) << slurp(log);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wearlab::study
