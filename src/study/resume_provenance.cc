#include "study/resume_provenance.h"

#include <set>
#include <stdexcept>

#include "study/provenance.h"

namespace wearlab::study {
namespace {

using nlohmann::json;

std::string digest_or_error(const std::filesystem::path& path) {
  try {
    return sha256_file_hex(path);
  } catch (const std::invalid_argument& e) {
    return std::string("unreadable: ") + e.what();
  }
}

// a value as shown in a change line: digests shortened to 12 hex digits
std::string shown(const json& v) {
  if (v.is_null()) return "(absent)";
  std::string s = v.is_string() ? v.get<std::string>() : v.dump();
  if (s.size() == 64 && s.find_first_not_of("0123456789abcdef") == std::string::npos)
    s = s.substr(0, 12);
  return s;
}

void compare(const json& a, const json& b, const std::string& prefix,
             std::vector<std::string>& out) {
  if (a.is_object() && b.is_object()) {
    std::set<std::string> keys;
    for (const auto& [k, v] : a.items()) keys.insert(k);
    for (const auto& [k, v] : b.items()) keys.insert(k);
    for (const std::string& k : keys) {
      compare(a.contains(k) ? a.at(k) : json(), b.contains(k) ? b.at(k) : json(),
              prefix.empty() ? k : prefix + "." + k, out);
    }
    return;
  }
  if (a != b) out.push_back(prefix + ": " + shown(a) + " → " + shown(b));
}

}  // namespace

json resume_provenance(const StudySpec& spec, const std::string& version,
                       const std::string& build_git_commit,
                       const std::filesystem::path& executable) {
  json inputs;
  inputs["spec"] = sha256_hex(spec.source_text);
  for (const auto& [role, path] : spec_input_files(spec)) inputs[role] = digest_or_error(path);
  return {{"inputs", inputs},
          {"wearlab",
           {{"version", version},
            {"build_git_commit", build_git_commit},
            {"executable_sha256", digest_or_error(executable)}}}};
}

std::vector<std::string> provenance_changes(const json& recorded, const json& current) {
  std::vector<std::string> changes;
  compare(recorded, current, "", changes);
  return changes;
}

}  // namespace wearlab::study
