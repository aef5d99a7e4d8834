#include "wear/load_profile.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

namespace wearlab::wear {
namespace {

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    fields.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

std::optional<double> parse_number(std::string_view text) {
  double value = 0.0;
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || text.empty()) return std::nullopt;
  return value;
}

std::optional<int> parse_joint(std::string_view text) {
  if (const auto index = servo_index(text)) return index;
  int value = 0;
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec == std::errc() && ptr == end && !text.empty() && value >= 0 && value < kServoCount) {
    return value;
  }
  return std::nullopt;
}

constexpr std::string_view kColumns[] = {"time_s", "joint", "torque_nm", "speed_rad_s"};
constexpr int kTimeColumn = 0;
constexpr int kJointColumn = 1;
constexpr int kTorqueColumn = 2;
constexpr int kSpeedColumn = 3;

// the parse in progress: the header's columns, the inputs in force, and which servos have a
// row at the current time
struct ProfileReader {
  std::string src;
  LoadProfile profile;
  std::array<int, 4> column{-1, -1, -1, -1};
  std::size_t column_count = 0;
  bool have_header = false;
  PerServo<double> torque{};
  PerServo<double> speed{};
  PerServo<bool> named_now{};

  std::string where(int line) const { return src + ":" + std::to_string(line) + ": "; }
  void read_header(const std::vector<std::string_view>& fields, int line_number);
  double number(const std::vector<std::string_view>& fields, int c, int line_number) const;
  void read_row(const std::vector<std::string_view>& fields, int line_number);
  LoadProfile finish();
};

// header: find the four columns
void ProfileReader::read_header(const std::vector<std::string_view>& fields, int line_number) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    for (std::size_t c = 0; c < 4; ++c) {
      if (fields[i] == kColumns[c]) column[c] = static_cast<int>(i);
    }
  }
  for (std::size_t c = 0; c < 4; ++c) {
    if (column[c] < 0) {
      throw std::invalid_argument(where(line_number) + "header lacks column '" +
                                  std::string(kColumns[c]) +
                                  "' (expected time_s, joint, torque_nm, speed_rad_s)");
    }
  }
  column_count = fields.size();
  have_header = true;
}

// the finite number in column `c` of a row
double ProfileReader::number(const std::vector<std::string_view>& fields, int c,
                             int line_number) const {
  const std::string_view text = fields[static_cast<std::size_t>(column[c])];
  const auto value = parse_number(text);
  if (!value || !std::isfinite(*value)) {
    throw std::invalid_argument(where(line_number) + "column '" + std::string(kColumns[c]) +
                                "': '" + std::string(text) + "' is not a finite number");
  }
  return *value;
}

// one row: a servo's inputs from its time on; a new time closes the previous step
void ProfileReader::read_row(const std::vector<std::string_view>& fields, int line_number) {
  if (fields.size() != column_count) {
    throw std::invalid_argument(where(line_number) + "expected " + std::to_string(column_count) +
                                " columns as in the header, got " + std::to_string(fields.size()));
  }
  const double time_s = number(fields, kTimeColumn, line_number);
  const std::string_view joint_text = fields[static_cast<std::size_t>(column[kJointColumn])];
  const auto joint = parse_joint(joint_text);
  if (!joint) {
    throw std::invalid_argument(where(line_number) + "joint '" + std::string(joint_text) +
                                "': expected a servo name legLF1 .. legRH3 or an index 0..11");
  }
  const double torque_nm = number(fields, kTorqueColumn, line_number);
  const double speed_rad_s = number(fields, kSpeedColumn, line_number);

  if (profile.times_s.empty() || time_s > profile.times_s.back()) {
    if (!profile.times_s.empty()) {
      profile.torque_nm.push_back(torque);
      profile.speed_rad_s.push_back(speed);
    }
    profile.times_s.push_back(time_s);
    named_now.fill(false);
  } else if (time_s < profile.times_s.back()) {
    std::ostringstream message;
    message << where(line_number) << "time_s = " << time_s << " is before the previous row's "
            << profile.times_s.back() << ": expected rows in time order";
    throw std::invalid_argument(message.str());
  }
  const auto k = static_cast<std::size_t>(*joint);
  if (named_now[k]) {
    throw std::invalid_argument(where(line_number) + "joint " + std::string(kServoNames[k]) +
                                " appears twice at time_s = " +
                                std::string(fields[static_cast<std::size_t>(column[kTimeColumn])]));
  }
  named_now[k] = true;
  profile.servo_used[k] = true;
  torque[k] = torque_nm;
  speed[k] = speed_rad_s;
}

// the profile, once it has a header and two distinct times
LoadProfile ProfileReader::finish() {
  if (!have_header) {
    throw std::invalid_argument(src +
                                ": empty profile: expected a header time_s, joint, "
                                "torque_nm, speed_rad_s and rows");
  }
  if (profile.times_s.size() < 2) {
    throw std::invalid_argument(src +
                                ": expected rows at two or more distinct times (the last "
                                "time ends the profile)");
  }
  return std::move(profile);
}

}  // namespace

LoadProfile parse_load_profile(std::string_view csv_text, std::string_view source) {
  ProfileReader reader;
  reader.src = std::string(source);
  int line_number = 0;
  std::size_t pos = 0;
  while (pos <= csv_text.size()) {
    const auto newline = csv_text.find('\n', pos);
    const std::string_view raw = csv_text.substr(
        pos, newline == std::string_view::npos ? std::string_view::npos : newline - pos);
    pos = newline == std::string_view::npos ? csv_text.size() + 1 : newline + 1;
    ++line_number;
    const std::string_view line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    if (reader.have_header) {
      reader.read_row(split(line), line_number);
    } else {
      reader.read_header(split(line), line_number);
    }
  }
  return reader.finish();
}

LoadProfile read_load_profile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::invalid_argument(path.string() +
                                ": cannot open load profile (expected a CSV with "
                                "columns time_s, joint, torque_nm, speed_rad_s)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_load_profile(text.str(), path.string());
}

}  // namespace wearlab::wear
