#include "study/provenance.h"

#include <array>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <sys/utsname.h>
#include <unistd.h>

#include <LinearMath/btScalar.h>
#include <assimp/version.h>
#include <sundials/sundials_config.h>
#include <toml++/toml.h>
#include <CLI/Version.hpp>
#include <Eigen/Core>

#include "study/shell_command.h"

#ifndef WEARLAB_SOURCE_DIR
#error "WEARLAB_SOURCE_DIR must be defined by the build (src/study/CMakeLists.txt)"
#endif

namespace wearlab::study {
namespace {

// FIPS 180-4 §4.2.2: the first 32 bits of the fractional parts of the cube roots of the first
// 64 primes
constexpr std::array<std::uint32_t, 64> kRoundConstants = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

// FIPS 180-4 §5.3.3: the first 32 bits of the fractional parts of the square roots of the first
// 8 primes
constexpr std::array<std::uint32_t, 8> kInitialHash = {
    0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};

constexpr std::uint32_t rotr(std::uint32_t x, int n) {
  return (x >> n) | (x << (32 - n));
}

// FIPS 180-4 §6.2.2: one 64-byte block into the running hash
void compress(std::array<std::uint32_t, 8>& h, const unsigned char* block) {
  std::array<std::uint32_t, 64> w{};
  for (int t = 0; t < 16; ++t) {
    w[t] = (std::uint32_t{block[4 * t]} << 24) | (std::uint32_t{block[4 * t + 1]} << 16) |
           (std::uint32_t{block[4 * t + 2]} << 8) | std::uint32_t{block[4 * t + 3]};
  }
  for (int t = 16; t < 64; ++t) {
    const std::uint32_t s0 = rotr(w[t - 15], 7) ^ rotr(w[t - 15], 18) ^ (w[t - 15] >> 3);
    const std::uint32_t s1 = rotr(w[t - 2], 17) ^ rotr(w[t - 2], 19) ^ (w[t - 2] >> 10);
    w[t] = w[t - 16] + s0 + w[t - 7] + s1;
  }
  std::uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], k = h[7];
  for (int t = 0; t < 64; ++t) {
    const std::uint32_t big_s1 = rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25);
    const std::uint32_t ch = (e & f) ^ (~e & g);
    const std::uint32_t t1 = k + big_s1 + ch + kRoundConstants[t] + w[t];
    const std::uint32_t big_s0 = rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22);
    const std::uint32_t maj = (a & b) ^ (a & c) ^ (b & c);
    const std::uint32_t t2 = big_s0 + maj;
    k = g;
    g = f;
    f = e;
    e = d + t1;
    d = c;
    c = b;
    b = a;
    a = t1 + t2;
  }
  h[0] += a;
  h[1] += b;
  h[2] += c;
  h[3] += d;
  h[4] += e;
  h[5] += f;
  h[6] += g;
  h[7] += k;
}

std::string slurp_or_empty(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return {};
  const auto end = s.find_last_not_of(" \t\r\n");
  return s.substr(begin, end - begin + 1);
}

}  // namespace

std::string sha256_hex(std::string_view bytes) {
  std::array<std::uint32_t, 8> h = kInitialHash;
  const std::size_t full = bytes.size() / 64;
  for (std::size_t i = 0; i < full; ++i) {
    compress(h, reinterpret_cast<const unsigned char*>(bytes.data()) + 64 * i);
  }
  // FIPS 180-4 §5.1.1: a 1 bit, zeros to 448 mod 512 bits, then the message length in bits
  std::array<unsigned char, 128> tail{};
  const std::size_t rest = bytes.size() - 64 * full;
  for (std::size_t i = 0; i < rest; ++i) tail[i] = static_cast<unsigned char>(bytes[64 * full + i]);
  tail[rest] = 0x80;
  const std::size_t tail_blocks = rest + 1 + 8 <= 64 ? 1 : 2;
  const std::uint64_t bits = static_cast<std::uint64_t>(bytes.size()) * 8;
  for (int i = 0; i < 8; ++i)
    tail[64 * tail_blocks - 1 - i] = static_cast<unsigned char>(bits >> (8 * i));
  for (std::size_t b = 0; b < tail_blocks; ++b) compress(h, tail.data() + 64 * b);

  std::ostringstream out;
  out << std::hex << std::setfill('0');
  for (std::uint32_t word : h) out << std::setw(8) << word;
  return out.str();
}

std::string sha256_file_hex(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::invalid_argument(path.string() + ": cannot be read (expected a file to hash)");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::invalid_argument(path.string() + ": read error while hashing");
  return sha256_hex(text.str());
}

std::string cpu_model_from_cpuinfo(const std::string& cpuinfo_text) {
  std::istringstream lines(cpuinfo_text);
  std::string line;
  while (std::getline(lines, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    if (trim(line.substr(0, colon)) == "model name") {
      const std::string value = trim(line.substr(colon + 1));
      return value.empty() ? "unknown" : value;
    }
  }
  return "unknown";
}

std::string pretty_name_from_os_release(const std::string& os_release_text) {
  std::istringstream lines(os_release_text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("PRETTY_NAME=", 0) != 0) continue;
    std::string value = trim(line.substr(12));
    if (value.size() >= 2 && (value.front() == '"' || value.front() == '\'') &&
        value.back() == value.front()) {
      value = value.substr(1, value.size() - 2);
    }
    return value.empty() ? "unknown" : value;
  }
  return "unknown";
}

GitState git_state(const std::filesystem::path& source_dir) {
  GitState state;
  const std::string git = "git -C " + shell_quote(source_dir.string());
  std::string output;
  const int head = run_capture(git + " rev-parse HEAD", output);
  if (head != 0) {
    state.note = "`git rev-parse HEAD` in " + source_dir.string() + " failed (exit " +
                 std::to_string(head) + "): git missing or not a repository";
    return state;
  }
  state.commit = trim(output);
  const int status = run_capture(git + " status --porcelain", output);
  if (status != 0) {
    state.note = "`git status --porcelain` in " + source_dir.string() + " failed (exit " +
                 std::to_string(status) + ")";
    return state;
  }
  state.dirty = !trim(output).empty();
  return state;
}

nlohmann::json host_info() {
  std::array<char, 256> name{};
  const bool named = ::gethostname(name.data(), name.size() - 1) == 0;
  struct utsname uts {};
  const bool has_uts = ::uname(&uts) == 0;
  return {{"name", named ? std::string(name.data()) : std::string("unknown")},
          {"cpu_model", cpu_model_from_cpuinfo(slurp_or_empty("/proc/cpuinfo"))},
          {"cpu_count", std::thread::hardware_concurrency()},
          {"os", pretty_name_from_os_release(slurp_or_empty("/etc/os-release"))},
          {"kernel_release", has_uts ? std::string(uts.release) : std::string("unknown")},
          {"machine", has_uts ? std::string(uts.machine) : std::string("unknown")}};
}

nlohmann::json build_info() {
  return {{"compiler_id", WEARLAB_CXX_COMPILER_ID},
          {"compiler_version", WEARLAB_CXX_COMPILER_VERSION},
          {"compiler", __VERSION__},
          {"build_type", WEARLAB_BUILD_TYPE},
          {"cxx_flags", WEARLAB_CXX_FLAGS},
          {"build_type_flags", WEARLAB_BUILD_TYPE_FLAGS},
          {"cxx_standard", __cplusplus},
          {"source_dir", WEARLAB_SOURCE_DIR}};
}

nlohmann::json library_versions() {
  const auto dotted = [](auto major, auto minor, auto patch) {
    return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
  };
  return {
      {"bullet", std::to_string(btGetVersion() / 100) + "." + std::to_string(btGetVersion() % 100)},
      {"sundials", SUNDIALS_VERSION},
      {"eigen", dotted(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
      {"urdfdom", WEARLAB_URDFDOM_VERSION},
      {"urdfdom_headers", WEARLAB_URDFDOM_HEADERS_VERSION},
      {"assimp", dotted(aiGetVersionMajor(), aiGetVersionMinor(), aiGetVersionPatch())},
      {"tomlplusplus", dotted(TOML_LIB_MAJOR, TOML_LIB_MINOR, TOML_LIB_PATCH)},
      {"nlohmann_json", dotted(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                               NLOHMANN_JSON_VERSION_PATCH)},
      {"cli11", CLI11_VERSION}};
}

nlohmann::json file_digest(const std::filesystem::path& path) {
  try {
    return {{"path", path.string()}, {"sha256", sha256_file_hex(path)}};
  } catch (const std::invalid_argument& e) {
    return {{"path", path.string()}, {"error", e.what()}};
  }
}

nlohmann::json input_digests(const StudySpec& spec) {
  nlohmann::json digests;
  digests["spec"] = {{"path", spec.source_path.string()}, {"sha256", sha256_hex(spec.source_text)}};
  for (const auto& [role, path] : spec_input_files(spec)) digests[role] = file_digest(path);
  return digests;
}

std::vector<std::pair<std::string, std::filesystem::path>> spec_input_files(const StudySpec& spec) {
  std::vector<std::pair<std::string, std::filesystem::path>> files;
  const std::pair<const char*, const std::filesystem::path*> roles[] = {
      {"urdf", &spec.urdf},
      {"servos", &spec.servos},
      {"params", &spec.params},
      {"deviation_reference", &spec.deviation_reference},
      {"history_individuals", &spec.history_individuals}};
  for (const auto& [role, path] : roles) {
    if (!path->empty()) files.emplace_back(role, *path);
  }
  return files;
}

std::filesystem::path build_source_dir() {
  return WEARLAB_SOURCE_DIR;
}

}  // namespace wearlab::study
