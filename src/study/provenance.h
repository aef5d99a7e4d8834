// Provenance of a study for meta.json: host, build, library versions, the source tree's git
// state at run time, and SHA-256 digests of every input file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/study_spec.h"

namespace wearlab::study {

/// SHA-256 (FIPS 180-4) of `bytes`, as 64 lowercase hexadecimal digits.
std::string sha256_hex(std::string_view bytes);

/// SHA-256 of a file's bytes, as 64 lowercase hexadecimal digits.
/// Throws std::invalid_argument naming the file when it cannot be read.
std::string sha256_file_hex(const std::filesystem::path& path);

/// The `model name` of the first processor in the text of /proc/cpuinfo, or "unknown".
std::string cpu_model_from_cpuinfo(const std::string& cpuinfo_text);

/// PRETTY_NAME from the text of /etc/os-release, without its quotes, or "unknown".
std::string pretty_name_from_os_release(const std::string& os_release_text);

/// The git state of a source tree at the time of the call.
struct GitState {
  std::string commit = "unknown";  ///< `git rev-parse HEAD`, or "unknown"
  /// Whether `git status --porcelain` lists a change; empty when unknown.
  std::optional<bool> dirty;
  std::string note;  ///< why a field is unknown (empty when both are known)
};

/// Runs `git -C source_dir rev-parse HEAD` and `git -C source_dir status --porcelain`.
/// Never throws: when git or the repository is missing, `commit` is "unknown", `dirty` empty,
/// and `note` says why.
GitState git_state(const std::filesystem::path& source_dir);

/// {"name", "cpu_model", "cpu_count", "os", "kernel_release"} of the machine running the study.
nlohmann::json host_info();

/// {"compiler_id", "compiler_version", "compiler", "build_type", "cxx_flags", "build_type_flags",
/// "source_dir"}: how this binary was compiled (from CMake at configure time).
nlohmann::json build_info();

/// The version of every library the study code uses, as text, keyed by library name.
nlohmann::json library_versions();

/// {"path", "sha256"} of a file, or {"path", "error"} when it cannot be read.
nlohmann::json file_digest(const std::filesystem::path& path);

/// SHA-256 of the spec text and of every file it names (URDF, servos.toml, the params file,
/// the deviation reference and the history individuals, when set), keyed by role.
nlohmann::json input_digests(const StudySpec& spec);

/// The files `spec` reads, by role ("urdf", "servos", "params", "deviation_reference",
/// "history_individuals"), those it names only (an empty path is left out).
std::vector<std::pair<std::string, std::filesystem::path>> spec_input_files(const StudySpec& spec);

/// The source tree this binary was built from (CMake's PROJECT_SOURCE_DIR).
std::filesystem::path build_source_dir();

}  // namespace wearlab::study
