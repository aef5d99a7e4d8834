#include "aibo/urbi/urbi_protocol.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <system_error>

namespace wearlab::aibo {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr std::size_t kMaxTimestampDigits = 12;

bool is_ident_start(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
}
bool is_ident_char(char c) {
  return is_ident_start(c) || (c >= '0' && c <= '9');
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_number_char(char c) {
  return is_digit(c) || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
}
bool is_identifier(std::string_view s) {
  if (s.empty() || !is_ident_start(s.front())) return false;
  for (char c : s) {
    if (!is_ident_char(c)) return false;
  }
  return true;
}

// stores "<what> <quoted line>: <message> at column <n>" into *error, returns nullopt
template <class T>
std::optional<T> fail(std::string* error, std::string_view what, std::string_view line,
                      std::size_t index, std::string_view message) {
  if (error != nullptr) {
    *error = std::string(what) + " " + quote_urbi_line(line) + ": " + std::string(message) +
             " at column " + std::to_string(index + 1);
  }
  return std::nullopt;
}

// a maximal run of number characters starting at `i`, converted strictly
std::optional<double> scan_number(std::string_view s, std::size_t& i) {
  std::size_t end = i;
  while (end < s.size() && is_number_char(s[end])) ++end;
  if (end == i) return std::nullopt;
  double value = 0.0;
  const char* first = s.data() + i;
  const char* last = s.data() + end;
  auto [ptr, ec] =
      std::from_chars(first, last, value, std::chars_format::fixed | std::chars_format::scientific);
  if (ec != std::errc() || ptr != last || !std::isfinite(value)) return std::nullopt;
  i = end;
  return value;
}

// the index of the first control byte in `s`, or npos
std::size_t find_control_byte(std::string_view s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if ((c < 0x20 && c != '\t') || c == 0x7f) return i;
  }
  return std::string_view::npos;
}

// parses a value payload (number or list) at `offset` inside `line`, for error columns
bool check_value_payload(std::string_view line, std::size_t offset, std::string* error) {
  const std::string_view payload = line.substr(offset);
  std::string inner;
  if (!payload.empty() && payload.front() == '[') {
    if (parse_urbi_number_list(payload, &inner)) return true;
  } else if (parse_urbi_number(payload, &inner)) {
    return true;
  }
  fail<bool>(error, "URBI reply", line, offset,
             "the value is neither a number nor a list of numbers (" + inner + ")");
  return false;
}

// one statement's scanner over a command line
class CommandScanner {
 public:
  explicit CommandScanner(std::string_view line, std::string* error) : line_(line), error_(error) {}

  void skip_spaces() {
    while (i_ < line_.size() && (line_[i_] == ' ' || line_[i_] == '\t')) ++i_;
  }
  bool at_end() const { return i_ >= line_.size(); }
  char peek() const { return at_end() ? '\0' : line_[i_]; }
  bool consume(char c) {
    skip_spaces();
    if (peek() != c) return false;
    ++i_;
    return true;
  }
  std::optional<std::string> identifier() {
    skip_spaces();
    if (!is_ident_start(peek())) return std::nullopt;
    const std::size_t start = i_;
    while (i_ < line_.size() && is_ident_char(line_[i_])) ++i_;
    return std::string(line_.substr(start, i_ - start));
  }
  std::optional<double> number() {
    skip_spaces();
    return scan_number(line_, i_);
  }
  template <class T>
  std::optional<T> error(std::string_view message) {
    return fail<T>(error_, "URBI command", line_, i_, message);
  }

  // `device.attribute`, the device already read
  std::optional<UrbiRef> ref_after(std::string device) {
    if (!consume('.')) return error<UrbiRef>("expected '.' after the device name");
    auto attribute = identifier();
    if (!attribute) return error<UrbiRef>("expected an attribute name after '.'");
    return UrbiRef{std::move(device), *attribute};
  }
  std::optional<UrbiRef> ref() {
    auto device = identifier();
    if (!device) return error<UrbiRef>("expected a device name");
    return ref_after(*device);
  }

  // a statement body after the optional tag; `head` is its first identifier, if any
  std::optional<UrbiStatement> body(std::optional<std::string> head) {
    UrbiStatement st;
    if (!head) {
      if (!consume('[')) return error<UrbiStatement>("expected a command, a device or '['");
      st.kind = UrbiStatementKind::kRead;
      st.read_list = true;
      do {
        auto r = ref();
        if (!r) return std::nullopt;
        st.reads.push_back(*r);
      } while (consume(','));
      if (!consume(']')) return error<UrbiStatement>("expected ',' or ']' in the list");
      return st;
    }
    skip_spaces();
    if (*head == "motors" && peek() != '.') {
      auto state = identifier();
      if (!state || (*state != "on" && *state != "off")) {
        return error<UrbiStatement>("expected 'on' or 'off' after 'motors'");
      }
      st.kind = UrbiStatementKind::kMotors;
      st.motors_on = *state == "on";
      return st;
    }
    if (*head == "stopall") {
      st.kind = UrbiStatementKind::kStopAll;
      return st;
    }
    if (*head == "stop" && peek() != '.') {
      auto tag = identifier();
      if (!tag) return error<UrbiStatement>("expected the tag to stop after 'stop'");
      st.kind = UrbiStatementKind::kStopTag;
      st.stop_tag = *tag;
      return st;
    }
    if (*head == "at" && peek() == '(') return watchdog(st);
    if (peek() == '=') {
      // `name = time()`: the heartbeat
      consume('=');
      if (!keyword("time") || !consume('(') || !consume(')')) {
        return error<UrbiStatement>("expected 'time()' after '" + *head + " =' (the heartbeat)");
      }
      st.kind = UrbiStatementKind::kHeartbeat;
      st.heartbeat = *head;
      return st;
    }
    auto first = ref_after(*head);
    if (!first) return std::nullopt;
    if (!consume('=')) {
      st.kind = UrbiStatementKind::kRead;
      st.reads.push_back(*first);
      return st;
    }
    st.kind = UrbiStatementKind::kAssign;
    UrbiRef target = *first;
    while (true) {
      auto value = number();
      if (!value) return error<UrbiStatement>("expected a finite number after '='");
      st.assigns.emplace_back(target, *value);
      if (!consume('&')) break;
      auto next = ref();
      if (!next) return std::nullopt;
      if (!consume('=')) return error<UrbiStatement>("expected '=' after the device");
      target = *next;
    }
    return st;
  }

  // `at (time() - <name> > <ms>) motors off`, the `at` already read
  std::optional<UrbiStatement> watchdog(UrbiStatement& st) {
    const auto bad = [&] {
      return error<UrbiStatement>(
          "expected 'at (time() - <heartbeat> > <ms>) motors off' (the watchdog)");
    };
    if (!consume('(') || !keyword("time") || !consume('(') || !consume(')') || !consume('-')) {
      return bad();
    }
    auto name = identifier();
    if (!name || !consume('>')) return bad();
    auto ms = number();
    if (!ms || !(*ms > 0.0) || !consume(')') || !keyword("motors") || !keyword("off")) return bad();
    st.kind = UrbiStatementKind::kWatchdog;
    st.heartbeat = *name;
    st.watchdog_ms = *ms;
    return st;
  }
  bool keyword(std::string_view word) {
    const std::size_t at = i_;
    auto id = identifier();
    if (id && *id == word) return true;
    i_ = at;
    return false;
  }
  // an empty statement `;` (what a resynchronising `;` leaves)
  bool empty_statement() { return consume(';'); }

  // one statement ended by ';'
  std::optional<UrbiStatement> statement() {
    std::string tag;
    auto head = identifier();
    if (head && consume(':')) {
      tag = *head;
      head = identifier();
    }
    auto st = body(head);
    if (!st) return std::nullopt;
    st->tag = tag;
    if (!consume(';')) return error<UrbiStatement>("expected ';' to end the statement");
    return st;
  }

 private:
  std::string_view line_;
  std::string* error_;
  std::size_t i_ = 0;
};

}  // namespace

std::string quote_urbi_line(std::string_view line) {
  constexpr std::size_t kMaxShown = 80;
  std::string out = "\"";
  for (std::size_t i = 0; i < line.size() && i < kMaxShown; ++i) {
    const auto c = static_cast<unsigned char>(line[i]);
    if (c < 0x20 || c >= 0x7f || c == '"' || c == '\\') {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (line.size() > kMaxShown) out += "...";
  out += "\"";
  return out;
}

std::string format_urbi_motors(bool on) {
  return on ? "motors on;" : "motors off;";
}

std::string format_urbi_heartbeat(std::string_view name) {
  return std::string(name) + " = time();";
}

std::string format_urbi_watchdog(std::string_view tag, std::string_view heartbeat,
                                 double timeout_s) {
  return std::string(tag) + ": at (time() - " + std::string(heartbeat) + " > " +
         format_urbi_number(1000.0 * timeout_s) + ") motors off;";
}

std::string format_urbi_joint_targets(const wear::PerServo<double>& targets_rad) {
  std::string out;
  for (int j = 0; j < wear::kServoCount; ++j) {
    if (j > 0) out += " & ";
    out += wear::kServoNames[j];
    out += ".val = ";
    out += format_urbi_number(targets_rad[j] * kDegPerRad);
  }
  out += ";";
  return out;
}

std::string format_urbi_read(std::string_view tag, const std::vector<UrbiRef>& refs) {
  if (!is_identifier(tag)) {
    throw std::invalid_argument("URBI read: tag '" + std::string(tag) +
                                "' is not an identifier ([A-Za-z_][A-Za-z0-9_]*)");
  }
  if (refs.empty()) throw std::invalid_argument("URBI read: no device to read");
  std::string out = std::string(tag) + ": [";
  for (std::size_t k = 0; k < refs.size(); ++k) {
    if (!is_identifier(refs[k].device) || !is_identifier(refs[k].attribute)) {
      throw std::invalid_argument("URBI read: '" + refs[k].device + "." + refs[k].attribute +
                                  "' is not a device.attribute reference");
    }
    if (k > 0) out += ", ";
    out += refs[k].device + "." + refs[k].attribute;
  }
  out += "];";
  return out;
}

std::string format_urbi_number(double value) {
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, 6);
  if (ec != std::errc()) return "nan";
  return std::string(buf, ptr);
}

std::string format_urbi_list(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k > 0) out += ",";
    out += format_urbi_number(values[k]);
  }
  out += "]";
  return out;
}

std::string format_urbi_reply(std::int64_t timestamp_ms, std::string_view tag, UrbiReplyKind kind,
                              std::string_view payload) {
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "[%08lld:", static_cast<long long>(timestamp_ms));
  std::string out = stamp;
  out += tag;
  out += "] ";
  if (kind == UrbiReplyKind::kSystem) out += "*** ";
  if (kind == UrbiReplyKind::kError) out += "!!! ";
  out += payload;
  out += "\n";
  return out;
}

std::optional<UrbiReply> parse_urbi_reply(std::string_view line, std::string* error) {
  constexpr std::string_view kWhat = "URBI reply";
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (const auto bad = find_control_byte(line); bad != std::string_view::npos) {
    return fail<UrbiReply>(error, kWhat, line, bad, "control byte in the line");
  }
  if (line.empty()) return fail<UrbiReply>(error, kWhat, line, 0, "empty line");
  if (line[0] != '[') return fail<UrbiReply>(error, kWhat, line, 0, "expected '['");

  // timestamp
  std::size_t i = 1;
  const std::size_t stamp_start = i;
  while (i < line.size() && is_digit(line[i])) ++i;
  if (i == stamp_start || i - stamp_start > kMaxTimestampDigits) {
    return fail<UrbiReply>(error, kWhat, line, stamp_start,
                           "expected a timestamp of 1 to 12 digits");
  }
  UrbiReply reply;
  std::from_chars(line.data() + stamp_start, line.data() + i, reply.timestamp_ms);
  if (i >= line.size() || line[i] != ':') {
    return fail<UrbiReply>(error, kWhat, line, i, "expected ':' after the timestamp");
  }
  ++i;

  // tag
  const std::size_t tag_start = i;
  if (i < line.size() && is_ident_start(line[i])) {
    while (i < line.size() && is_ident_char(line[i])) ++i;
  }
  if (i == tag_start) return fail<UrbiReply>(error, kWhat, line, i, "expected a tag");
  reply.tag = std::string(line.substr(tag_start, i - tag_start));
  if (i >= line.size() || line[i] != ']') {
    return fail<UrbiReply>(error, kWhat, line, i, "expected ']' after the tag");
  }
  ++i;
  if (i >= line.size() || line[i] != ' ') {
    return fail<UrbiReply>(error, kWhat, line, i, "expected ' ' after ']'");
  }
  ++i;
  if (i >= line.size()) return fail<UrbiReply>(error, kWhat, line, i, "expected a payload");

  // payload: message or value
  const std::string_view payload = line.substr(i);
  const bool system = payload.starts_with("***");
  const bool err = payload.starts_with("!!!");
  if (system || err) {
    std::string_view text = payload.substr(3);
    if (!text.empty() && text.front() != ' ') {
      return fail<UrbiReply>(error, kWhat, line, i + 3, "expected ' ' after the message mark");
    }
    if (!text.empty()) text.remove_prefix(1);
    reply.kind = system ? UrbiReplyKind::kSystem : UrbiReplyKind::kError;
    reply.text = std::string(text);
    return reply;
  }
  if (!check_value_payload(line, i, error)) return std::nullopt;
  reply.kind = UrbiReplyKind::kValue;
  reply.text = std::string(payload);
  return reply;
}

std::optional<double> parse_urbi_number(std::string_view text, std::string* error) {
  std::size_t i = 0;
  auto value = scan_number(text, i);
  if (!value || i != text.size()) {
    return fail<double>(error, "URBI value", text, 0, "expected one finite number");
  }
  return value;
}

std::optional<std::vector<double>> parse_urbi_number_list(std::string_view text,
                                                          std::string* error) {
  using Result = std::vector<double>;
  constexpr std::string_view kWhat = "URBI list";
  if (text.empty() || text[0] != '[') return fail<Result>(error, kWhat, text, 0, "expected '['");
  Result values;
  std::size_t i = 1;
  if (i < text.size() && text[i] == ']') {
    if (i + 1 != text.size()) return fail<Result>(error, kWhat, text, i + 1, "text after ']'");
    return values;
  }
  while (true) {
    while (i < text.size() && text[i] == ' ') ++i;
    auto value = scan_number(text, i);
    if (!value) return fail<Result>(error, kWhat, text, i, "expected a finite number");
    values.push_back(*value);
    if (i < text.size() && text[i] == ',') {
      ++i;
      continue;
    }
    if (i < text.size() && text[i] == ']') break;
    return fail<Result>(error, kWhat, text, i, "expected ',' or ']'");
  }
  if (i + 1 != text.size()) return fail<Result>(error, kWhat, text, i + 1, "text after ']'");
  return values;
}

std::optional<std::vector<UrbiStatement>> parse_urbi_commands(std::string_view line,
                                                              std::string* error) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (const auto bad = find_control_byte(line); bad != std::string_view::npos) {
    return fail<std::vector<UrbiStatement>>(error, "URBI command", line, bad,
                                            "control byte in the line");
  }
  CommandScanner scan(line, error);
  std::vector<UrbiStatement> statements;
  while (true) {
    scan.skip_spaces();
    if (scan.at_end()) break;
    if (scan.empty_statement()) continue;
    auto st = scan.statement();
    if (!st) return std::nullopt;
    statements.push_back(std::move(*st));
  }
  return statements;
}

}  // namespace wearlab::aibo
