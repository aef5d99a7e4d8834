#pragma once
/// What the study tests share: the tiny study spec, reading a file whole, counting its lines,
/// and waiting until a running study has journalled some trials.

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

namespace wearlab::study::testing {

/// Two learners x two seeds x five trials on a one-lap course of 0.3 m (box gap 0.9 m), a few
/// seconds of simulation in all.
inline constexpr const char* kTinySpec = R"(
[study]
name = "tiny"
seed = 5
seeds = 2
budget = 5
population = 3
rest_s = 5.0
[protocol]
laps = 1
box_gap_m = 0.9
[[learner]]
name = "deal"
[[learner]]
name = "hill-climbing"
)";

/// The bytes of the file at `p` (empty when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The number of newline-terminated lines in `text`.
inline int count_lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

/// Waits, polling every 20 ms for up to 120 s, until the journals in `out`/runs hold at least
/// `lines` lines together. Returns whether they did.
inline bool wait_for_journal_lines(const std::filesystem::path& out, int lines) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!std::filesystem::exists(out / "runs")) continue;
    int written = 0;
    for (const auto& e : std::filesystem::directory_iterator(out / "runs"))
      written += count_lines(slurp(e.path()));
    if (written >= lines) return true;
  }
  return false;
}

}  // namespace wearlab::study::testing
