#pragma once
/// Running helper programs through the shell (the plotting scripts, git for provenance): one
/// way to quote an argument and one way to capture a command's output.

#include <string>

namespace wearlab::study {

/// `text` as one single-quoted POSIX shell word: every character literal, a single quote
/// written as '\''. Example: `it's` becomes `'it'\''s'`.
std::string shell_quote(const std::string& text);

/// Runs `command` with /bin/sh, its standard error discarded, and returns its exit code (-1
/// when it could not be started or did not exit normally); `output` receives its standard
/// output.
int run_capture(const std::string& command, std::string& output);

}  // namespace wearlab::study
