#pragma once
/// A run's journal: one JSON line per proposal, appended before the next proposal is made, so
/// that a run killed at any moment resumes without repeating or losing a trial. Reading it
/// never drops data silently: a torn last line (a kill mid-write) is cut off and recomputed;
/// a bad line anywhere else is an error naming the file and line.
///
/// Every line is a JSON object with named keys and the format's version, `"v": 2`
/// (docs/study.md, "The journal's format"). Lines of version 1 (no "v": servo summaries and
/// servo states as arrays by position) are still read; a line of any other version is refused,
/// wherever it is in the file.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "study/study_runner.h"
#include "wear/servo_bank.h"

namespace wearlab::study {

/// The version of the journal format this wearlab writes (the "v" of every line).
inline constexpr int kJournalVersion = 2;

/// One journal line: the proposal, and for a walked proposal the servo state after its trial.
struct JournalEntry {
  ProposalRecord record;
  std::optional<wear::ServoBankState> bank;  ///< set exactly when `record.trial` is
};

/// The parsed text of a journal.
struct JournalContents {
  std::vector<JournalEntry> entries;  ///< every good line, in order
  std::size_t good_bytes = 0;         ///< length of the prefix holding exactly those lines [bytes]
  bool torn_tail = false;             ///< the text ends in a torn line (not counted in good_bytes)
};

/// The journal line of a proposal (without the '\n'); `bank` is written only for a walked one.
std::string journal_line(const ProposalRecord& record, const wear::ServoBankState& bank);

/// Parses a journal line of version 1 or 2. Throws std::invalid_argument saying what is wrong
/// (another version, a missing key, a wrong type, a wrong count of genes or servos, a value out
/// of range), naming the key.
JournalEntry parse_journal_line(std::string_view line, const wear::ServoTable& table);

/// Parses a journal's text. The last line is torn when it has no '\n' or does not parse: it is
/// left out (`torn_tail`). Any other bad line, and a line of another version of the format
/// wherever it is, throws std::invalid_argument naming `source_name:LINE` and the reason.
JournalContents parse_journal(std::string_view text, const std::string& source_name,
                              const wear::ServoTable& table);

/// Reads the journal at `path` (none: no entries), cutting a torn last line off the file so the
/// run recomputes it. Throws std::invalid_argument as parse_journal, leaving the file untouched.
JournalContents read_and_trim_journal(const std::filesystem::path& path,
                                      const wear::ServoTable& table);

/// Checks the journal at `path` as read_and_trim_journal does, without changing the file. Returns
/// whether its last line is torn (and would be cut off and recomputed).
bool check_journal(const std::filesystem::path& path, const wear::ServoTable& table);

}  // namespace wearlab::study
