#include "study/journal.h"

#include <algorithm>
#include <array>
#include <concepts>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <span>
#include <stdexcept>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "aibo/sim/plausibility.h"
#include "aibo/walk/gait_genes.h"

namespace wearlab::study {
namespace {

using nlohmann::json;

// a line written by another version of the format: refused wherever it is, never taken for a
// torn line (a torn line is a cut JSON text, so it never parses)
class VersionMismatch : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// ---- the field lists: each record's keys, written once, used by the writer and the reader --

// `Record` or `const Record`: a field list serves the writer (const) and the reader
template <class T, class Record>
concept RecordOf = std::same_as<std::remove_const_t<T>, Record>;

// a walked proposal's summary of one servo (its joint and joint type are not written: they
// follow from the servo's index and the servo table)
template <RecordOf<aibo::ServoTrialSummary> Summary, class Visit>
void visit_fields(Summary& s, Visit&& visit) {
  visit("winding_peak_c", s.winding_peak_c);
  visit("housing_peak_c", s.housing_peak_c);
  visit("energy_j", s.energy_j);
  visit("peak_torque_nm", s.peak_torque_nm);
  visit("life_gear_wear", s.life_gear_wear);
  visit("life_gear_fatigue", s.life_gear_fatigue);
  visit("life_bearing", s.life_bearing);
  visit("life_brush", s.life_brush);
  visit("life_insulation", s.life_insulation);
  visit("life_used", s.life_used);
}

// the full state of one servo (the damage and the counters flattened into it)
template <RecordOf<wear::ServoState> State, class Visit>
void visit_fields(State& s, Visit&& visit) {
  visit("winding_k", s.winding_k);
  visit("housing_k", s.housing_k);
  visit("gear_wear", s.damage.gear_wear);
  visit("gear_fatigue", s.damage.gear_fatigue);
  visit("gear_fatigue_low", s.damage.gear_fatigue_low);
  visit("gear_fatigue_high", s.damage.gear_fatigue_high);
  visit("bearing", s.damage.bearing);
  visit("brush", s.damage.brush);
  visit("insulation", s.damage.insulation);
  visit("electrical_energy_j", s.electrical_energy_j);
  visit("heat_lost_j", s.heat_lost_j);
  visit("work_j", s.work_j);
  visit("last_torque_nm", s.last_torque_nm);
  visit("peak_winding_k", s.peak_winding_k);
  visit("first_derating_s", s.first_derating_s);
  visit("first_over_temperature_s", s.first_over_temperature_s);
  visit("derating_events", s.counters.derating_events);
  visit("over_temperature_events", s.counters.over_temperature_events);
  visit("runaway_intervals", s.counters.runaway_intervals);
  visit("solver_failures", s.counters.solver_failures);
  visit("bad_inputs", s.counters.bad_inputs);
  visit("fatigue_closed", s.fatigue_closed);
  visit("rainflow", s.rainflow);
}

// a walked trial's plausibility measures, under their keys in `wearlab trial --json`
template <RecordOf<aibo::Plausibility> Plausibility, class Visit>
void visit_fields(Plausibility& p, Visit&& visit) {
  aibo::visit_plausibility(p, visit);
}

template <RecordOf<wear::ServoBankState> Bank, class Visit>
void visit_fields(Bank& b, Visit&& visit) {
  visit("time_s", b.time_s);
  visit("ambient_k", b.ambient_k);
  visit("servos", b.servos);
}

// a proposal; its servo summaries and the bank after its trial are written beside these (their
// presence depends on whether it was walked)
template <RecordOf<ProposalRecord> Record, class Visit>
void visit_fields(Record& r, Visit&& visit) {
  visit("candidate", r.candidate);
  visit("trial", r.trial);
  visit("phase", r.phase);
  visit("origin", r.origin);
  visit("clamped", r.clamped);
  visit("rejected_reason", r.rejected_reason);
  visit("genes", r.genes);
  visit("speed_cm_s", r.speed_cm_s);
  visit("true_speed_cm_s", r.true_speed_cm_s);
  visit("best_speed_cm_s", r.best_speed_cm_s);
  visit("best_true_speed_cm_s", r.best_true_speed_cm_s);
  visit("end_reason", r.end_reason);
  visit("energy_j", r.energy_j);
  visit("life_used_max", r.life_used_max);
  visit("life_used_max_low", r.life_used_max_low);
  visit("life_used_max_high", r.life_used_max_high);
  visit("life_used_sum", r.life_used_sum);
  visit("winding_peak_c", r.winding_peak_c);
}

// ---- writing: a value as JSON (NaN and infinities dump as null) ----------------------------

json json_value(const wear::PerServo<wear::ServoState>& servos);

json json_value(double v) {
  return v;
}
json json_value(long v) {
  return v;
}
json json_value(int v) {
  return v;
}
json json_value(bool v) {
  return v;
}
json json_value(const std::string& v) {
  return v;
}
json json_value(StudyPhase v) {
  return std::string(study_phase_name(v));
}
// a walked trial's end reason, or "" for a proposal that was not walked
json json_value(const std::optional<aibo::TrialEndReason>& v) {
  return v ? std::string(aibo::trial_end_reason_name(*v)) : std::string();
}
json json_value(const std::optional<double>& v) {
  return v ? json(*v) : json(nullptr);
}
json json_value(const std::optional<int>& v) {
  return v ? json(*v) : json(nullptr);
}
json json_value(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}
template <std::size_t N>
json json_value(const std::array<double, N>& v) {
  return v;
}
json json_value(const wear::RainflowCounter& v) {
  return v.stack();
}

// the record as a JSON object with one key per field
template <class Record>
json write_fields(const Record& record) {
  json out = json::object();
  visit_fields(record,
               [&out](const char* key, const auto& value) { out[key] = json_value(value); });
  return out;
}

json json_value(const wear::PerServo<wear::ServoState>& servos) {
  json out = json::array();
  for (const wear::ServoState& s : servos) out.push_back(write_fields(s));
  return out;
}

// ---- reading: checked, so that a line from a fuzzer or a disk fault throws, never crashes --

constexpr std::int64_t kMaxCount = std::numeric_limits<std::int64_t>::max() / 4;

// a number; null stands for NaN and infinities, which JSON cannot hold (the writer writes null)
double number(const json& j) {
  if (j.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!j.is_number()) throw std::invalid_argument("expected a number, got " + j.dump());
  return j.get<double>();
}

std::int64_t integer(const json& j, std::int64_t lo, std::int64_t hi) {
  if (!j.is_number_integer()) throw std::invalid_argument("expected an integer, got " + j.dump());
  if (j.is_number_unsigned() && j.get<std::uint64_t>() > static_cast<std::uint64_t>(hi)) {
    throw std::invalid_argument("integer " + j.dump() + " out of range");
  }
  const std::int64_t v = j.get<std::int64_t>();
  if (v < lo || v > hi) throw std::invalid_argument("integer " + j.dump() + " out of range");
  return v;
}

const json& array_of(const json& j, std::size_t min_size, const char* what) {
  if (!j.is_array() || j.size() < min_size) {
    throw std::invalid_argument(std::string(what) + ": expected an array of at least " +
                                std::to_string(min_size) + " values");
  }
  return j;
}

const json& object_of(const json& j, const char* what) {
  if (!j.is_object()) throw std::invalid_argument(std::string(what) + ": expected an object");
  return j;
}

std::vector<double> numbers(const json& j, const char* what) {
  std::vector<double> out;
  for (const json& v : array_of(j, 0, what)) out.push_back(number(v));
  return out;
}

std::vector<double> numbers(const json& j, std::size_t count, const char* what) {
  std::vector<double> out = numbers(j, what);
  if (out.size() != count) {
    throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(count) +
                                " values, got " + std::to_string(out.size()));
  }
  return out;
}

void read_value(const json& j, wear::PerServo<wear::ServoState>& servos);

void read_value(const json& j, double& v) {
  v = number(j);
}
// counters and the candidate index
void read_value(const json& j, long& v) {
  v = integer(j, 0, kMaxCount);
}
// a count of events within one trial
void read_value(const json& j, int& v) {
  v = static_cast<int>(integer(j, 0, std::numeric_limits<int>::max()));
}
void read_value(const json& j, bool& v) {
  if (!j.is_boolean()) throw std::invalid_argument("expected true or false, got " + j.dump());
  v = j.get<bool>();
}
void read_value(const json& j, std::string& v) {
  if (!j.is_string()) throw std::invalid_argument("expected a string, got " + j.dump());
  v = j.get<std::string>();
}
void read_value(const json& j, StudyPhase& v) {
  std::string name;
  read_value(j, name);
  v = parse_study_phase(name);
}
void read_value(const json& j, std::optional<aibo::TrialEndReason>& v) {
  std::string name;
  read_value(j, name);
  v = name.empty() ? std::nullopt : std::optional(aibo::parse_trial_end_reason(name));
}
void read_value(const json& j, std::optional<double>& v) {
  v = j.is_null() ? std::nullopt : std::optional<double>(number(j));
}
// the 1-based trial index; null for a rejected proposal
void read_value(const json& j, std::optional<int>& v) {
  if (j.is_null()) {
    v.reset();
    return;
  }
  v = static_cast<int>(integer(j, 1, std::numeric_limits<int>::max()));
}
void read_value(const json& j, Eigen::VectorXd& v) {
  const std::vector<double> genes = numbers(j, aibo::kGeneCount, "genes");
  v = Eigen::Map<const Eigen::VectorXd>(genes.data(), static_cast<Eigen::Index>(genes.size()));
}
template <std::size_t N>
void read_value(const json& j, std::array<double, N>& v) {
  const std::vector<double> values = numbers(j, N, "fatigue_closed");
  std::copy(values.begin(), values.end(), v.begin());
}
void read_value(const json& j, wear::RainflowCounter& v) {
  v = wear::RainflowCounter(numbers(j, "rainflow"));
}

// fills every field of `record` from the object `j`; an error names the key
template <class Record>
void read_fields(const json& j, Record& record, const char* what) {
  object_of(j, what);
  visit_fields(record, [&j](const char* key, auto& value) {
    const auto it = j.find(key);
    if (it == j.end()) throw std::invalid_argument(std::string("missing key '") + key + "'");
    try {
      read_value(*it, value);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string(key) + ": " + e.what());
    }
  });
}

void read_value(const json& j, wear::PerServo<wear::ServoState>& servos) {
  if (!j.is_array() || j.size() != servos.size()) {
    throw std::invalid_argument("bank.servos: expected " + std::to_string(servos.size()) +
                                " servos");
  }
  for (std::size_t i = 0; i < servos.size(); ++i) read_fields(j[i], servos[i], "bank servo");
}

// a walked proposal's twelve servo summaries (none for a rejected one), joints from the table
std::vector<aibo::ServoTrialSummary> servo_summaries(const json& j, std::size_t expected,
                                                     const wear::ServoTable& table) {
  const json& servos = array_of(j, 0, "servos");
  if (servos.size() != expected) {
    throw std::invalid_argument("servos: expected " + std::to_string(expected) +
                                " summaries, got " + std::to_string(servos.size()));
  }
  std::vector<aibo::ServoTrialSummary> out(expected);
  for (std::size_t i = 0; i < expected; ++i) {
    aibo::ServoTrialSummary& s = out[i];
    s.joint = std::string(wear::kServoNames[i]);
    s.joint_type = std::string(wear::joint_type_name(table.joint_type(static_cast<int>(i))));
    read_fields(servos[i], s, "servo summary");
  }
  return out;
}

// ---- version 1: no "v" key, servo summaries and servo states as arrays by position ----------

// the keys of version 1's arrays, in their positions
constexpr std::array<const char*, 10> kV1SummaryKeys = {
    "winding_peak_c",    "housing_peak_c", "energy_j",   "peak_torque_nm",  "life_gear_wear",
    "life_gear_fatigue", "life_bearing",   "life_brush", "life_insulation", "life_used"};
constexpr std::array<const char*, 23> kV1ServoStateKeys = {
    "winding_k",         "housing_k",
    "gear_wear",         "gear_fatigue",
    "bearing",           "brush",
    "insulation",        "electrical_energy_j",
    "heat_lost_j",       "work_j",
    "last_torque_nm",    "peak_winding_k",
    "first_derating_s",  "first_over_temperature_s",
    "derating_events",   "over_temperature_events",
    "runaway_intervals", "solver_failures",
    "bad_inputs",        "gear_fatigue_low",
    "gear_fatigue_high", "fatigue_closed",
    "rainflow"};
// the servo state of the first journals of version 1 ended before the fatigue band
constexpr std::size_t kV1ServoStateMinimum = 19;

// the first values of `array` under the keys of their positions, one per key
json named(const json& array, std::span<const char* const> keys) {
  json out = json::object();
  for (std::size_t i = 0; i < keys.size(); ++i) out[keys[i]] = array[i];
  return out;
}

json servo_state_from_v1(const json& j) {
  const json& a = array_of(j, kV1ServoStateMinimum, "bank servo");
  if (a.size() >= kV1ServoStateKeys.size()) return named(a, kV1ServoStateKeys);
  // a journal from before the fatigue band and the rainflow residue: they start from zero
  json out = named(a, std::span(kV1ServoStateKeys).first(kV1ServoStateMinimum));
  out["gear_fatigue_low"] = 0.0;
  out["gear_fatigue_high"] = 0.0;
  out["fatigue_closed"] = std::array<double, wear::kBandCount>{};
  out["rainflow"] = json::array();
  return out;
}

// a line of version 1 rewritten as version 2 (its values untouched, to be checked as any)
json upgrade_v1(json j) {
  if (j.contains("servos") && j["servos"].is_array()) {
    for (json& s : j["servos"]) {
      s = named(array_of(s, kV1SummaryKeys.size(), "servo summary"), kV1SummaryKeys);
    }
  }
  // journals older still had no damage band: the nominal life stands for both ends
  for (const char* key : {"life_used_max_low", "life_used_max_high"}) {
    if (!j.contains(key) && j.contains("life_used_max")) j[key] = j["life_used_max"];
  }
  if (j.contains("bank") && j["bank"].is_object() && j["bank"].contains("servos") &&
      j["bank"]["servos"].is_array()) {
    for (json& s : j["bank"]["servos"]) s = servo_state_from_v1(s);
  }
  return j;
}

// the line in the current version: version 1 upgraded, another version refused
json current_version(json j) {
  object_of(j, "journal line");
  const auto v = j.find("v");
  if (v == j.end()) return upgrade_v1(std::move(j));
  if (*v != kJournalVersion) {
    throw VersionMismatch(
        "journal format version " + v->dump() + ", but this wearlab reads versions 1 and " +
        std::to_string(kJournalVersion) +
        " (a journal of a newer wearlab? resume it with the wearlab that wrote it)");
  }
  return j;
}

JournalEntry entry_from_json(const json& j, const wear::ServoTable& table) {
  JournalEntry e;
  ProposalRecord& r = e.record;
  read_fields(j, r, "journal line");
  const std::size_t expected_servos = r.trial ? static_cast<std::size_t>(wear::kServoCount) : 0;
  r.servos = servo_summaries(j.at("servos"), expected_servos, table);
  if (j.contains("bank") != r.trial.has_value()) {
    throw std::invalid_argument(r.trial ? "bank: missing for a walked proposal"
                                        : "bank: present for a rejected proposal");
  }
  if (j.contains("bank")) {
    e.bank.emplace();
    read_fields(j.at("bank"), *e.bank, "bank");
  }
  // a walked proposal's plausibility; a journal from before it was recorded has none
  if (j.contains("plausibility")) {
    if (!r.trial) throw std::invalid_argument("plausibility: present for a rejected proposal");
    r.plausibility.emplace();
    try {
      read_fields(j.at("plausibility"), *r.plausibility, "plausibility");
    } catch (const std::invalid_argument& err) {
      throw std::invalid_argument(std::string("plausibility: ") + err.what());
    }
  }
  return e;
}

std::string slurp(const std::filesystem::path& path, bool& exists) {
  std::ifstream in(path, std::ios::binary);
  exists = static_cast<bool>(in);
  if (!exists) return {};
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

std::string journal_line(const ProposalRecord& r, const wear::ServoBankState& bank) {
  json j = write_fields(r);
  j["v"] = kJournalVersion;
  json servos = json::array();
  for (const aibo::ServoTrialSummary& s : r.servos) servos.push_back(write_fields(s));
  j["servos"] = servos;
  if (r.plausibility) j["plausibility"] = write_fields(*r.plausibility);
  if (r.trial) j["bank"] = write_fields(bank);
  return j.dump();
}

JournalEntry parse_journal_line(std::string_view line, const wear::ServoTable& table) {
  try {
    return entry_from_json(current_version(json::parse(line)), table);
  } catch (const json::exception& e) {
    throw std::invalid_argument(e.what());
  }
}

JournalContents parse_journal(std::string_view text, const std::string& source_name,
                              const wear::ServoTable& table) {
  JournalContents contents;
  std::size_t pos = 0;
  int line_number = 0;
  while (pos < text.size()) {
    ++line_number;
    const std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) {  // no newline: a write cut short
      contents.torn_tail = true;
      break;
    }
    const std::string where = source_name + ":" + std::to_string(line_number) + ": ";
    try {
      contents.entries.push_back(parse_journal_line(text.substr(pos, end - pos), table));
    } catch (const VersionMismatch& e) {
      throw std::invalid_argument(where + e.what());
    } catch (const std::invalid_argument& e) {
      if (end + 1 == text.size()) {  // the last line: torn
        contents.torn_tail = true;
        break;
      }
      throw std::invalid_argument(
          where + "corrupt journal line (" + e.what() +
          "); only a torn last line is recomputed, so the journal is left as it is");
    }
    pos = end + 1;
    contents.good_bytes = pos;
  }
  return contents;
}

JournalContents read_and_trim_journal(const std::filesystem::path& path,
                                      const wear::ServoTable& table) {
  bool exists = false;
  const std::string text = slurp(path, exists);
  if (!exists) return {};
  JournalContents contents = parse_journal(text, path.string(), table);
  if (contents.torn_tail) std::filesystem::resize_file(path, contents.good_bytes);
  return contents;
}

bool check_journal(const std::filesystem::path& path, const wear::ServoTable& table) {
  bool exists = false;
  const std::string text = slurp(path, exists);
  return exists && parse_journal(text, path.string(), table).torn_tail;
}

}  // namespace wearlab::study
