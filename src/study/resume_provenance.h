#pragma once
/// What a resumed study must share with the session that began it: the SHA-256 of the spec and
/// of every file it names (URDF, servos.toml, params, the data files), the wearlab version and
/// build commit, and the SHA-256 of the executable. Recorded in the output folder's
/// provenance.json when a study starts; `--resume` compares and refuses a mismatch.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/study_spec.h"

namespace wearlab::study {

/// {"inputs": {role: sha256 or "unreadable: ..."}, "wearlab": {"version", "build_git_commit",
/// "executable_sha256"}}. The roles are those of input_digests (spec, urdf, servos, params,
/// deviation_reference, history_individuals).
nlohmann::json resume_provenance(const StudySpec& spec, const std::string& version,
                                 const std::string& build_git_commit,
                                 const std::filesystem::path& executable);

/// One line per value that differs between two resume_provenance records, as
/// "inputs.urdf: sha256 1a2b3c4d5e6f → 9f8e7d6c5b4a" (12 digits shown); empty when they agree.
/// Keys present in only one record count as changed ("(absent)").
std::vector<std::string> provenance_changes(const nlohmann::json& recorded,
                                            const nlohmann::json& current);

}  // namespace wearlab::study
