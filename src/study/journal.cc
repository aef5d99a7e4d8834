#include "study/journal.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "aibo/walk/gait_genes.h"

namespace wearlab::study {
namespace {

using nlohmann::json;

// ---- checked reads: a journal line from a fuzzer or a disk fault must throw, never crash --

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

std::vector<double> numbers(const json& j, const char* what) {
  std::vector<double> out;
  for (const json& v : array_of(j, 0, what)) out.push_back(number(v));
  return out;
}

constexpr std::int64_t kMaxCount = std::numeric_limits<std::int64_t>::max() / 4;

// ---- servo state <-> journal -------------------------------------------------------------

json optional_json(const std::optional<double>& v) {
  return v ? json(*v) : json(nullptr);
}

std::optional<double> optional_from(const json& j) {
  if (j.is_null()) return std::nullopt;
  return number(j);
}

json bank_to_json(const wear::ServoBankState& state) {
  json servos = json::array();
  for (const wear::ServoState& s : state.servos) {
    const wear::ServoCounters& c = s.counters;
    servos.push_back({s.winding_k,
                      s.housing_k,
                      s.damage.gear_wear,
                      s.damage.gear_fatigue,
                      s.damage.bearing,
                      s.damage.brush,
                      s.damage.insulation,
                      s.electrical_energy_j,
                      s.heat_lost_j,
                      s.work_j,
                      s.last_torque_nm,
                      s.peak_winding_k,
                      optional_json(s.first_derating_s),
                      optional_json(s.first_over_temperature_s),
                      c.derating_events,
                      c.over_temperature_events,
                      c.runaway_intervals,
                      c.solver_failures,
                      c.bad_inputs,
                      s.damage.gear_fatigue_low,
                      s.damage.gear_fatigue_high,
                      s.fatigue_closed,
                      s.rainflow.stack()});
  }
  return {{"time_s", state.time_s}, {"ambient_k", state.ambient_k}, {"servos", servos}};
}

wear::ServoBankState bank_from_json(const json& j) {
  if (!j.is_object()) throw std::invalid_argument("bank: expected an object");
  wear::ServoBankState state;
  state.time_s = number(j.at("time_s"));
  state.ambient_k = number(j.at("ambient_k"));
  const json& servos = j.at("servos");
  if (!servos.is_array() || servos.size() != state.servos.size()) {
    throw std::invalid_argument("bank.servos: expected " + std::to_string(state.servos.size()) +
                                " servos");
  }
  for (std::size_t i = 0; i < state.servos.size(); ++i) {
    const json& a = array_of(servos[i], 19, "bank servo");
    wear::ServoState& s = state.servos[i];
    s.winding_k = number(a[0]);
    s.housing_k = number(a[1]);
    s.damage.gear_wear = number(a[2]);
    s.damage.gear_fatigue = number(a[3]);
    s.damage.bearing = number(a[4]);
    s.damage.brush = number(a[5]);
    s.damage.insulation = number(a[6]);
    s.electrical_energy_j = number(a[7]);
    s.heat_lost_j = number(a[8]);
    s.work_j = number(a[9]);
    s.last_torque_nm = number(a[10]);
    s.peak_winding_k = number(a[11]);
    s.first_derating_s = optional_from(a[12]);
    s.first_over_temperature_s = optional_from(a[13]);
    s.counters.derating_events = integer(a[14], 0, kMaxCount);
    s.counters.over_temperature_events = integer(a[15], 0, kMaxCount);
    s.counters.runaway_intervals = integer(a[16], 0, kMaxCount);
    s.counters.solver_failures = integer(a[17], 0, kMaxCount);
    s.counters.bad_inputs = integer(a[18], 0, kMaxCount);
    // the fatigue band and the rainflow residue (absent from journals of older versions)
    if (a.size() > 22) {
      s.damage.gear_fatigue_low = number(a[19]);
      s.damage.gear_fatigue_high = number(a[20]);
      const std::vector<double> closed = numbers(a[21], "fatigue_closed");
      if (closed.size() != s.fatigue_closed.size()) {
        throw std::invalid_argument("fatigue_closed: expected " +
                                    std::to_string(s.fatigue_closed.size()) + " values");
      }
      std::copy(closed.begin(), closed.end(), s.fatigue_closed.begin());
      s.rainflow = wear::RainflowCounter(numbers(a[22], "rainflow"));
    }
  }
  return state;
}

// ---- proposals <-> journal -----------------------------------------------------------------

json servo_summary_to_json(const aibo::ServoTrialSummary& s) {
  return json::array({s.winding_peak_c, s.housing_peak_c, s.energy_j, s.peak_torque_nm,
                      s.life_gear_wear, s.life_gear_fatigue, s.life_bearing, s.life_brush,
                      s.life_insulation, s.life_used});
}

aibo::ServoTrialSummary servo_summary_from_json(const json& j, int servo,
                                                const wear::ServoTable& table) {
  const json& a = array_of(j, 10, "servo summary");
  aibo::ServoTrialSummary s;
  s.joint = std::string(wear::kServoNames[servo]);
  s.joint_type = std::string(wear::joint_type_name(table.joint_type(servo)));
  s.winding_peak_c = number(a[0]);
  s.housing_peak_c = number(a[1]);
  s.energy_j = number(a[2]);
  s.peak_torque_nm = number(a[3]);
  s.life_gear_wear = number(a[4]);
  s.life_gear_fatigue = number(a[5]);
  s.life_bearing = number(a[6]);
  s.life_brush = number(a[7]);
  s.life_insulation = number(a[8]);
  s.life_used = number(a[9]);
  return s;
}

std::string text(const json& j) {
  if (!j.is_string()) throw std::invalid_argument("expected a string, got " + j.dump());
  return j.get<std::string>();
}

bool boolean(const json& j) {
  if (!j.is_boolean()) throw std::invalid_argument("expected true or false, got " + j.dump());
  return j.get<bool>();
}

JournalEntry record_from_json(const json& j, const wear::ServoTable& table) {
  if (!j.is_object()) throw std::invalid_argument("expected a JSON object");
  JournalEntry e;
  ProposalRecord& r = e.record;
  r.candidate = integer(j.at("candidate"), 0, kMaxCount);
  if (!j.at("trial").is_null())
    r.trial = static_cast<int>(integer(j.at("trial"), 1, std::numeric_limits<int>::max()));
  r.phase = text(j.at("phase"));
  r.origin = text(j.at("origin"));
  r.clamped = boolean(j.at("clamped"));
  r.rejected_reason = text(j.at("rejected_reason"));
  const std::vector<double> genes = numbers(j.at("genes"), "genes");
  if (genes.size() != static_cast<std::size_t>(aibo::kGeneCount)) {
    throw std::invalid_argument("genes: expected " + std::to_string(aibo::kGeneCount) +
                                " values, got " + std::to_string(genes.size()));
  }
  r.genes =
      Eigen::Map<const Eigen::VectorXd>(genes.data(), static_cast<Eigen::Index>(genes.size()));
  r.speed_cm_s = number(j.at("speed_cm_s"));
  r.true_speed_cm_s = number(j.at("true_speed_cm_s"));
  r.best_speed_cm_s = number(j.at("best_speed_cm_s"));
  r.best_true_speed_cm_s = number(j.at("best_true_speed_cm_s"));
  r.fell = boolean(j.at("fell"));
  r.end_reason = text(j.at("end_reason"));
  r.energy_j = number(j.at("energy_j"));
  r.life_used_max = number(j.at("life_used_max"));
  r.life_used_max_low =
      j.contains("life_used_max_low") ? number(j.at("life_used_max_low")) : r.life_used_max;
  r.life_used_max_high =
      j.contains("life_used_max_high") ? number(j.at("life_used_max_high")) : r.life_used_max;
  r.life_used_sum = number(j.at("life_used_sum"));
  r.winding_peak_c = number(j.at("winding_peak_c"));
  const json& servos = array_of(j.at("servos"), 0, "servos");
  const std::size_t expected_servos = r.trial ? static_cast<std::size_t>(wear::kServoCount) : 0;
  if (servos.size() != expected_servos) {
    throw std::invalid_argument("servos: expected " + std::to_string(expected_servos) +
                                " summaries, got " + std::to_string(servos.size()));
  }
  int servo = 0;
  for (const json& s : servos) r.servos.push_back(servo_summary_from_json(s, servo++, table));
  if (j.contains("bank") != r.trial.has_value()) {
    throw std::invalid_argument(r.trial ? "bank: missing for a walked proposal"
                                        : "bank: present for a rejected proposal");
  }
  if (j.contains("bank")) e.bank = bank_from_json(j.at("bank"));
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
  json j = {{"candidate", r.candidate},
            {"trial", r.trial ? json(*r.trial) : json(nullptr)},
            {"phase", r.phase},
            {"origin", r.origin},
            {"clamped", r.clamped},
            {"rejected_reason", r.rejected_reason},
            {"genes", std::vector<double>(r.genes.data(), r.genes.data() + r.genes.size())},
            {"speed_cm_s", r.speed_cm_s},
            {"true_speed_cm_s", r.true_speed_cm_s},
            {"best_speed_cm_s", r.best_speed_cm_s},
            {"best_true_speed_cm_s", r.best_true_speed_cm_s},
            {"fell", r.fell},
            {"end_reason", r.end_reason},
            {"energy_j", r.energy_j},
            {"life_used_max", r.life_used_max},
            {"life_used_max_low", r.life_used_max_low},
            {"life_used_max_high", r.life_used_max_high},
            {"life_used_sum", r.life_used_sum},
            {"winding_peak_c", r.winding_peak_c}};
  json servos = json::array();
  for (const auto& s : r.servos) servos.push_back(servo_summary_to_json(s));
  j["servos"] = servos;
  if (r.trial) j["bank"] = bank_to_json(bank);
  return j.dump();
}

JournalEntry parse_journal_line(std::string_view line, const wear::ServoTable& table) {
  try {
    return record_from_json(json::parse(line), table);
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
    try {
      contents.entries.push_back(parse_journal_line(text.substr(pos, end - pos), table));
    } catch (const std::invalid_argument& e) {
      if (end + 1 == text.size()) {  // the last line: torn
        contents.torn_tail = true;
        break;
      }
      throw std::invalid_argument(
          source_name + ":" + std::to_string(line_number) + ": corrupt journal line (" + e.what() +
          "); only a torn last line is recomputed, so the journal is left as it is");
    }
    pos = end + 1;
    contents.good_bytes = pos;
  }
  return contents;
}

JournalContents read_journal(const std::filesystem::path& path, const wear::ServoTable& table) {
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
