#include "study/journal.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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
  r.end_reason = "completed";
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

// a last line cut short (no newline) is left out, and read_journal cuts it off the file
TEST(Journal, TornLastLineIsCutOffTheFile) {
  const std::string good = journal_text(3);
  const std::string next = journal_text(4).substr(good.size());
  const fs::path p = tmp_file("torn.jsonl", good + next.substr(0, next.size() / 2));
  const JournalContents c = read_journal(p, table());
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
    read_journal(p, table());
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

}  // namespace
}  // namespace wearlab::study
