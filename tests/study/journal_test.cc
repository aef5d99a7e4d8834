#include "study/journal.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "aibo/sim/plausibility.h"
#include "wear/servo_params.h"

namespace wearlab::study {
namespace {

namespace fs = std::filesystem;

const wear::ServoTable& table() {
  static const wear::ServoTable t =
      wear::load_servo_table(fs::path(WEARLAB_DATA_DIR) / "robots/aibo_ers7/servos.toml");
  return t;
}

// a rejected proposal (candidate `i`) and a walked one with twelve servo summaries
ProposalRecord rejected(std::int64_t i) {
  ProposalRecord r;
  r.candidate = i;
  r.origin = "offspring";
  r.rejected_reason = "divergent";
  r.genes = Eigen::VectorXd::LinSpaced(20, 0.5, 20.5);
  r.life_used_max = 1e-6;
  r.life_used_max_low = 5e-7;
  r.life_used_max_high = 2e-6;
  r.life_used_sum = 1.2e-5;
  return r;
}

ProposalRecord walked(std::int64_t i, int trial) {
  ProposalRecord r = rejected(i);
  r.rejected_reason.clear();
  r.trial = trial;
  r.speed_cm_s = 27.25;
  r.true_speed_cm_s = 27.5;
  r.end_reason = aibo::TrialEndReason::kCompleted;
  r.energy_j = 3.5;
  for (int s = 0; s < wear::kServoCount; ++s) {
    aibo::ServoTrialSummary summary;
    summary.winding_peak_c = 30.0 + s;
    summary.life_used = 1e-7 * (s + 1);
    r.servos.push_back(summary);
  }
  return r;
}

std::string journal_text(int lines) {
  const wear::ServoBankState bank;
  std::string text;
  for (int i = 0; i < lines; ++i) {
    text += journal_line(i % 2 == 0 ? walked(i, i / 2 + 1) : rejected(i), bank) + "\n";
  }
  return text;
}

fs::path tmp_file(const std::string& name, const std::string& content) {
  const fs::path dir = fs::path(WEARLAB_TEST_TMP) / "journal";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary) << content;
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// the error parsing the line `bad` throws, or "accepted"
std::string message(const nlohmann::json& bad) {
  try {
    parse_journal_line(bad.dump(), table());
  } catch (const std::invalid_argument& e) {
    return std::string(e.what());
  }
  return std::string("accepted");
}

// a line reads back to the record that wrote it, field by field
TEST(Journal, LineReadsBackToTheRecordThatWroteIt) {
  wear::ServoBankState bank;
  bank.time_s = 123.5;
  bank.servos[3].damage.brush = 4e-4;
  const ProposalRecord r = walked(4, 3);
  const JournalEntry e = parse_journal_line(journal_line(r, bank), table());
  EXPECT_EQ(e.record.candidate, 4);
  EXPECT_EQ(e.record.trial, 3);
  EXPECT_EQ(e.record.genes, r.genes);
  EXPECT_EQ(e.record.speed_cm_s, 27.25);
  EXPECT_EQ(e.record.life_used_max_high, 2e-6);
  ASSERT_EQ(e.record.servos.size(), 12u);
  EXPECT_EQ(e.record.servos[11].winding_peak_c, 41.0);
  EXPECT_EQ(e.record.servos[0].joint, "legLF1");
  ASSERT_TRUE(e.bank.has_value());
  EXPECT_EQ(e.bank->time_s, 123.5);
  EXPECT_EQ(e.bank->servos[3].damage.brush, 4e-4);
  EXPECT_FALSE(parse_journal_line(journal_line(rejected(5), bank), table()).bank.has_value());
}

// a NaN speed (JSON writes null) reads back as NaN instead of making the journal unreadable
TEST(Journal, NanSpeedReadsBackAsNan) {
  ProposalRecord r = walked(0, 1);
  r.speed_cm_s = std::nan("");
  const JournalEntry e = parse_journal_line(journal_line(r, wear::ServoBankState{}), table());
  EXPECT_TRUE(std::isnan(e.record.speed_cm_s));
}

// a last line cut short (no newline) is left out, and read_and_trim_journal cuts it off the file
TEST(Journal, TornLastLineIsCutOffTheFile) {
  const std::string good = journal_text(3);
  const std::string next = journal_text(4).substr(good.size());
  const fs::path p = tmp_file("torn.jsonl", good + next.substr(0, next.size() / 2));
  const JournalContents c = read_and_trim_journal(p, table());
  EXPECT_EQ(c.entries.size(), 3u);
  EXPECT_TRUE(c.torn_tail);
  EXPECT_EQ(c.good_bytes, good.size());
  EXPECT_EQ(slurp(p), good);
}

// a last line with its newline that does not parse (a write cut short then completed by a
// later append of only "\n") is torn too; a whole journal is not
TEST(Journal, UnparseableLastLineIsTornAndAWholeJournalIsNot) {
  const std::string good = journal_text(2);
  EXPECT_TRUE(parse_journal(good + "{\"candidate\": 2, \"tri\n", "j.jsonl", table()).torn_tail);
  const JournalContents whole = parse_journal(good, "j.jsonl", table());
  EXPECT_FALSE(whole.torn_tail);
  EXPECT_EQ(whole.entries.size(), 2u);
  EXPECT_EQ(whole.good_bytes, good.size());
}

// a corrupt line before the last is an error naming file:line, and the file is left unchanged
TEST(Journal, CorruptLineBeforeTheLastNamesFileAndLineAndChangesNothing) {
  const std::string lines = journal_text(4);
  const std::size_t second = lines.find('\n') + 1;
  std::string corrupt = lines;
  corrupt[second + 5] = '#';  // line 2
  const fs::path p = tmp_file("corrupt.jsonl", corrupt);
  try {
    read_and_trim_journal(p, table());
    FAIL() << "a corrupt line was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("corrupt.jsonl:2:"), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp(p), corrupt);
  EXPECT_THROW(check_journal(p, table()), std::invalid_argument);
}

// lines that parse as JSON but do not describe a proposal are rejected with a reason, never
// read out of bounds: wrong gene count, too many servos, a float trial index, a missing bank
TEST(Journal, MalformedRecordsAreRejectedWithAReason) {
  const wear::ServoBankState bank;
  nlohmann::json j = nlohmann::json::parse(journal_line(walked(0, 1), bank));
  const auto rejects = [](const nlohmann::json& bad, const std::string& reason) {
    try {
      parse_journal_line(bad.dump(), table());
      ADD_FAILURE() << "accepted: " << reason;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  };
  nlohmann::json g = j;
  g["genes"].erase(0);
  rejects(g, "genes");
  nlohmann::json s = j;
  s["servos"].push_back(s["servos"][0]);
  rejects(s, "servos");
  nlohmann::json t = j;
  t["trial"] = 1e300;
  rejects(t, "integer");
  nlohmann::json b = j;
  b.erase("bank");
  rejects(b, "bank");
  nlohmann::json c = j;
  c["bank"]["servos"][0] = nlohmann::json::array({1.0});
  rejects(c, "bank servo");
  rejects(nlohmann::json::array({1, 2}), "object");
}

// a line carries the format's version and names every field, nested records included
TEST(Journal, LineCarriesTheVersionAndNamedKeys) {
  wear::ServoBankState bank;
  bank.servos[3].damage.brush = 4e-4;
  bank.servos[5].counters.runaway_intervals = 7;
  const nlohmann::json j = nlohmann::json::parse(journal_line(walked(4, 3), bank));
  EXPECT_EQ(j.at("v"), 2);
  EXPECT_EQ(j.at("candidate"), 4);
  EXPECT_EQ(j.at("phase"), "learning");
  EXPECT_EQ(j.at("servos").at(11).at("winding_peak_c"), 41.0);
  EXPECT_EQ(j.at("bank").at("servos").at(3).at("brush"), 4e-4);
  EXPECT_EQ(j.at("bank").at("servos").at(5).at("runaway_intervals"), 7);
  EXPECT_TRUE(j.at("bank").at("servos").at(0).at("first_derating_s").is_null());
}

// every field of a servo state and of a servo summary reads back to the value written
TEST(Journal, ServoStateAndSummaryReadBackFieldByField) {
  wear::ServoBankState bank;
  bank.ambient_k = 300.5;
  wear::ServoState& s = bank.servos[7];
  s.winding_k = 310.25;
  s.housing_k = 305.5;
  s.damage = {1e-7, 2e-7, 3e-7, 4e-7, 5e-7, 6e-7, 7e-7};
  s.electrical_energy_j = 8.5;
  s.heat_lost_j = 0.25;
  s.work_j = -1.5;
  s.last_torque_nm = 0.125;
  s.rainflow = wear::RainflowCounter({-1.0, 2.0, -0.5});
  s.fatigue_closed = {1e-9, 2e-9, 3e-9};
  s.peak_winding_k = 311.0;
  s.first_derating_s = 12.5;
  s.counters = {1, 2, 3, 4, 5};
  ProposalRecord r = walked(0, 1);
  r.phase = StudyPhase::kHistory;
  r.servos[2].life_brush = 3.5e-8;
  const JournalEntry e = parse_journal_line(journal_line(r, bank), table());
  ASSERT_TRUE(e.bank.has_value());
  const wear::ServoState& back = e.bank->servos[7];
  EXPECT_EQ(e.bank->ambient_k, 300.5);
  EXPECT_EQ(back.winding_k, 310.25);
  EXPECT_EQ(back.housing_k, 305.5);
  EXPECT_EQ(back.damage.gear_wear, 1e-7);
  EXPECT_EQ(back.damage.gear_fatigue, 2e-7);
  EXPECT_EQ(back.damage.gear_fatigue_low, 3e-7);
  EXPECT_EQ(back.damage.gear_fatigue_high, 4e-7);
  EXPECT_EQ(back.damage.bearing, 5e-7);
  EXPECT_EQ(back.damage.brush, 6e-7);
  EXPECT_EQ(back.damage.insulation, 7e-7);
  EXPECT_EQ(back.electrical_energy_j, 8.5);
  EXPECT_EQ(back.heat_lost_j, 0.25);
  EXPECT_EQ(back.work_j, -1.5);
  EXPECT_EQ(back.last_torque_nm, 0.125);
  EXPECT_EQ(back.rainflow.stack(), (std::vector<double>{-1.0, 2.0, -0.5}));
  EXPECT_EQ(back.fatigue_closed, (std::array<double, 3>{1e-9, 2e-9, 3e-9}));
  EXPECT_EQ(back.peak_winding_k, 311.0);
  EXPECT_EQ(back.first_derating_s, 12.5);
  EXPECT_FALSE(back.first_over_temperature_s.has_value());
  EXPECT_EQ(back.counters.derating_events, 1);
  EXPECT_EQ(back.counters.over_temperature_events, 2);
  EXPECT_EQ(back.counters.runaway_intervals, 3);
  EXPECT_EQ(back.counters.solver_failures, 4);
  EXPECT_EQ(back.counters.bad_inputs, 5);
  EXPECT_EQ(e.record.phase, StudyPhase::kHistory);
  EXPECT_EQ(e.record.servos[2].life_brush, 3.5e-8);
  EXPECT_EQ(e.record.servos[2].joint, "legLF3");
  EXPECT_EQ(e.record.servos[2].joint_type, "J3");
}

// the committed journal of format version 1 (arrays by position; two walked proposals and a
// rejected one) still reads, with the values its lines hold
TEST(Journal, VersionOneJournalStillReads) {
  const std::string text = slurp(fs::path(WEARLAB_STUDY_TEST_DIR) / "journal_v1.jsonl");
  const JournalContents c = parse_journal(text, "journal_v1.jsonl", table());
  ASSERT_EQ(c.entries.size(), 3u);
  EXPECT_FALSE(c.torn_tail);
  const JournalEntry& first = c.entries[0];
  EXPECT_EQ(first.record.candidate, 0);
  EXPECT_EQ(first.record.trial, 1);
  EXPECT_EQ(first.record.phase, StudyPhase::kLearning);
  EXPECT_EQ(first.record.life_used_max_low, 2.0878862120253625e-07);
  ASSERT_EQ(first.record.servos.size(), 12u);
  EXPECT_EQ(first.record.servos[3].winding_peak_c, 27.42415916630648);
  EXPECT_EQ(first.record.servos[3].life_gear_fatigue, 6.7026100211354785e-06);
  EXPECT_EQ(first.record.servos[3].joint, "legRF1");
  ASSERT_TRUE(first.bank.has_value());
  EXPECT_EQ(first.bank->time_s, 3.784000000000003);
  EXPECT_EQ(first.bank->servos[0].winding_k, 301.38150954501714);
  EXPECT_EQ(first.bank->servos[0].counters.runaway_intervals, 3);
  EXPECT_EQ(first.bank->servos[0].fatigue_closed[2], 1.081769641125388e-05);
  ASSERT_EQ(first.bank->servos[0].rainflow.stack().size(), 7u);
  EXPECT_EQ(first.bank->servos[0].rainflow.stack()[0], -2.897498840204819);
  EXPECT_EQ(c.entries[1].bank->servos[0].counters.runaway_intervals, 8);
  const JournalEntry& rejected = c.entries[2];
  EXPECT_EQ(rejected.record.candidate, 3);
  EXPECT_FALSE(rejected.record.trial.has_value());
  EXPECT_FALSE(rejected.bank.has_value());
  EXPECT_EQ(rejected.record.life_used_max, 0.00010007462410820177);
}

// a line of version 1 and its rewrite in version 2 read to the same record: writing the
// version-1 entry, reading it back and writing it again gives the same line
TEST(Journal, VersionOneLineReadsAsItsVersionTwoRewrite) {
  const std::string text = slurp(fs::path(WEARLAB_STUDY_TEST_DIR) / "journal_v1.jsonl");
  for (const JournalEntry& e : parse_journal(text, "journal_v1.jsonl", table()).entries) {
    const wear::ServoBankState bank = e.bank.value_or(wear::ServoBankState{});
    const std::string line = journal_line(e.record, bank);
    const JournalEntry again = parse_journal_line(line, table());
    EXPECT_EQ(journal_line(again.record, again.bank.value_or(wear::ServoBankState{})), line);
    EXPECT_EQ(again.record.genes, e.record.genes);
    EXPECT_EQ(again.record.rejected_reason, e.record.rejected_reason);
  }
}

// the first journals of version 1 had no fatigue band, rainflow residue or life band: their
// lines read with those at zero and the band's ends at the nominal life
TEST(Journal, EarliestVersionOneLineStartsTheBandsAtZero) {
  const std::string text = slurp(fs::path(WEARLAB_STUDY_TEST_DIR) / "journal_v1.jsonl");
  nlohmann::json j = nlohmann::json::parse(text.substr(0, text.find('\n')));
  for (nlohmann::json& s : j["bank"]["servos"]) {
    while (s.size() > 19) s.erase(s.size() - 1);
  }
  j.erase("life_used_max_low");
  j.erase("life_used_max_high");
  const JournalEntry e = parse_journal_line(j.dump(), table());
  EXPECT_EQ(e.record.life_used_max_low, e.record.life_used_max);
  EXPECT_EQ(e.record.life_used_max_high, e.record.life_used_max);
  EXPECT_EQ(e.bank->servos[0].winding_k, 301.38150954501714);
  EXPECT_EQ(e.bank->servos[0].counters.bad_inputs, 0);
  EXPECT_EQ(e.bank->servos[0].damage.gear_fatigue_low, 0.0);
  EXPECT_EQ(e.bank->servos[0].fatigue_closed, (std::array<double, 3>{}));
  EXPECT_TRUE(e.bank->servos[0].rainflow.stack().empty());
}

// a line of another format version is refused naming file:line and both versions, also as the
// last line (it parses, so it is not a torn write to recompute), and the file is left unchanged
TEST(Journal, OtherVersionIsRefusedEvenOnTheLastLine) {
  const std::string good = journal_text(2);
  nlohmann::json future = nlohmann::json::parse(journal_line(walked(2, 2), {}));
  future["v"] = 3;
  const fs::path p = tmp_file("future.jsonl", good + future.dump() + "\n");
  try {
    read_and_trim_journal(p, table());
    FAIL() << "a line of version 3 was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("future.jsonl:3:"), std::string::npos) << what;
    EXPECT_NE(what.find("version 3"), std::string::npos) << what;
    EXPECT_NE(what.find("versions 1 and 2"), std::string::npos) << what;
  }
  EXPECT_EQ(slurp(p), good + future.dump() + "\n");
  EXPECT_THROW(parse_journal(future.dump() + "\n" + good, "j.jsonl", table()),
               std::invalid_argument);
}

// a missing field is named by its key, in a proposal and in a servo state
TEST(Journal, MissingKeyIsNamed) {
  const nlohmann::json j = nlohmann::json::parse(journal_line(walked(0, 1), {}));
  nlohmann::json a = j;
  a.erase("energy_j");
  EXPECT_NE(message(a).find("'energy_j'"), std::string::npos) << message(a);
  nlohmann::json b = j;
  b["bank"]["servos"][4].erase("rainflow");
  EXPECT_NE(message(b).find("'rainflow'"), std::string::npos) << message(b);
  nlohmann::json c = j;
  c["phase"] = "warmup";
  EXPECT_NE(message(c).find("warmup"), std::string::npos) << message(c);
}

// a walked trial's plausibility measures read back one by one; a line from before they were
// recorded reads as none; on a rejected proposal, or with a measure missing, a line is refused
TEST(Journal, PlausibilityReadsBackMeasureByMeasure) {
  ProposalRecord r = walked(0, 1);
  r.plausibility.emplace();
  // the n-th measure is n, or n + 0.25 where it is not a count
  const auto nth = []<class T>(int n, const T&) {
    return std::is_integral_v<T> ? T(n) : T(n + 0.25);
  };
  int index = 0;
  aibo::visit_plausibility(*r.plausibility,
                           [&](const char*, auto& value) { value = nth(++index, value); });
  const std::string line = journal_line(r, {});
  const JournalEntry e = parse_journal_line(line, table());
  ASSERT_TRUE(e.record.plausibility.has_value());
  int checked = 0;
  aibo::visit_plausibility(*e.record.plausibility, [&](const char* key, const auto& value) {
    EXPECT_EQ(value, nth(++checked, value)) << key;
  });
  EXPECT_EQ(checked, 14);
  EXPECT_EQ(e.record.plausibility->double_touchdowns, 3);
  EXPECT_EQ(e.record.plausibility->cost_of_transport, 14.25);

  nlohmann::json older = nlohmann::json::parse(line);
  older.erase("plausibility");
  EXPECT_FALSE(parse_journal_line(older.dump(), table()).record.plausibility.has_value());

  nlohmann::json on_rejected = nlohmann::json::parse(journal_line(rejected(1), {}));
  on_rejected["plausibility"] = nlohmann::json::parse(line)["plausibility"];
  EXPECT_NE(message(on_rejected).find("plausibility: present for a rejected proposal"),
            std::string::npos)
      << message(on_rejected);
  nlohmann::json missing = nlohmann::json::parse(line);
  missing["plausibility"].erase("walk_sag_mm");
  EXPECT_NE(message(missing).find("plausibility: missing key 'walk_sag_mm'"), std::string::npos)
      << message(missing);
  nlohmann::json negative = nlohmann::json::parse(line);
  negative["plausibility"]["double_touchdowns"] = -1;
  EXPECT_NE(message(negative).find("double_touchdowns"), std::string::npos) << message(negative);
}

}  // namespace
}  // namespace wearlab::study
