#include "aibo/validation/lap_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

#include "io/csv.h"

namespace wearlab::aibo {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// relative tolerance between speed_cm_s and the speed the lap times give (rounding of both)
constexpr double kSpeedTolerance = 0.005;

const std::array<std::string, 6> kMinimalLeadColumns = {"robot", "trial_id",       "generation",
                                                        "laps",  "lap_distance_m", "speed_cm_s"};

std::string gene_column(int i) {
  std::string name = i + 1 < 10 ? "g0" : "g";
  name += std::to_string(i + 1);
  return name;
}

// appends ",field" (written so as not to build a temporary from a literal)
void append_field(std::string& line, const std::string& field) {
  line += ',';
  line += field;
}

std::string lap_column(int k) {
  return "lap" + std::to_string(k) + "_s";
}
std::string lap_distance_column(int k) {
  return "lap" + std::to_string(k) + "_m";
}

std::string format_number(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

std::string quote_for_message(const std::string& text) {
  return "'" + text + "'";
}

// reports a problem in one field: (field name, message) -> throws
using FieldError = std::function<void(const std::string&, const std::string&)>;

// ---------------------------------------------------------------------------------------------
// reading CSV text

using CsvLine = io::CsvRecord;

// the file's lines, split into fields (RFC 4180 quoting, no line breaks inside a field); a
// blank line is an error anywhere but as the file's last line
std::vector<CsvLine> read_csv_lines(const std::filesystem::path& path) {
  std::vector<CsvLine> lines = io::read_csv_file(path, io::LineBreaksInFields::kRefused);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].blank() && i + 1 < lines.size()) {
      throw std::invalid_argument(path.string() + ":" + std::to_string(lines[i].line) +
                                  ": empty line (expected a row of values)");
    }
  }
  if (!lines.empty() && lines.back().blank()) lines.pop_back();
  if (lines.empty()) {
    throw std::invalid_argument(path.string() + ":1: empty file (expected a header line)");
  }
  return lines;
}

// a header: column name -> 0-based index, with duplicates rejected
std::map<std::string, std::size_t> index_header(const std::filesystem::path& path,
                                                const CsvLine& header) {
  std::map<std::string, std::size_t> index;
  for (std::size_t c = 0; c < header.fields.size(); ++c) {
    const std::string& name = header.fields[c];
    const std::string where = path.string() + ":1: column " + std::to_string(c + 1);
    if (name.empty()) throw std::invalid_argument(where + ": empty column name");
    if (!index.emplace(name, c).second) {
      throw std::invalid_argument(where + " (" + name + "): duplicate column, also column " +
                                  std::to_string(index[name] + 1));
    }
  }
  return index;
}

// one row of a file, with the context needed to name a field in a message
class RowReader {
 public:
  RowReader(const std::filesystem::path& path, const CsvLine& header, const CsvLine& line)
      : path_(path), header_(header), line_(line) {
    const std::size_t expected = header.fields.size();
    if (line.fields.size() < expected) {
      fail_column(line.fields.size(), "missing; the row has " + std::to_string(line.fields.size()) +
                                          " fields, the header " + std::to_string(expected));
    }
    if (line.fields.size() > expected) {
      throw std::invalid_argument(prefix() + "column " + std::to_string(expected + 1) +
                                  ": unexpected field " + quote_for_message(line.fields[expected]) +
                                  "; the header has " + std::to_string(expected) + " columns");
    }
  }

  std::string prefix() const { return path_.string() + ":" + std::to_string(line_.line) + ": "; }

  [[noreturn]] void fail_column(std::size_t c, const std::string& message) const {
    throw std::invalid_argument(prefix() + "column " + std::to_string(c + 1) + " (" +
                                header_.fields[c] + "): " + message);
  }

  const std::string& text(std::size_t c) const { return line_.fields[c]; }

  double number(std::size_t c, const std::string& expected) const {
    const std::string& t = text(c);
    double value = 0.0;
    const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (t.empty() || error != std::errc() || end != t.data() + t.size()) {
      fail_column(c, quote_for_message(t) + " is not a number (expected " + expected + ")");
    }
    if (!std::isfinite(value)) {
      fail_column(c, quote_for_message(t) + " is not finite (expected " + expected + ")");
    }
    return value;
  }

  std::optional<double> optional_number(std::size_t c, const std::string& expected) const {
    if (text(c).empty()) return std::nullopt;
    return number(c, expected);
  }

  int integer(std::size_t c, const std::string& expected) const {
    const std::string& t = text(c);
    int value = 0;
    const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (t.empty() || error != std::errc() || end != t.data() + t.size()) {
      fail_column(c, quote_for_message(t) + " is not an integer (expected " + expected + ")");
    }
    return value;
  }

  int line_number() const { return line_.line; }

 private:
  const std::filesystem::path& path_;
  const CsvLine& header_;
  const CsvLine& line_;
};

// ---------------------------------------------------------------------------------------------
// writing

std::string csv_field(const std::string& text, const std::string& where) {
  if (text.find_first_of("\r\n") != std::string::npos) {
    throw std::invalid_argument(where + ": " + quote_for_message(text) +
                                " contains a line break (expected a single-line text)");
  }
  const bool needs_quotes = text.find_first_of(",\"") != std::string::npos ||
                            (!text.empty() && (text.front() == ' ' || text.back() == ' '));
  if (!needs_quotes) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out.push_back('"');
    out.push_back(c);
  }
  out.push_back('"');
  return out;
}

[[noreturn]] void fail_io(const std::filesystem::path& path, const std::string& what) {
  throw std::runtime_error(path.string() + ": " + what + ": " + std::strerror(errno));
}

void write_all(int fd, const std::string& text, const std::filesystem::path& path) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail_io(path, "write failed");
    }
    done += static_cast<std::size_t>(n);
  }
}

// write to <path>.tmp, flush to disk, rename over path, and flush the folder entry
void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail_io(tmp, "cannot create");
  try {
    write_all(fd, text, tmp);
    if (::fsync(fd) != 0) fail_io(tmp, "fsync failed");
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  if (::close(fd) != 0) fail_io(tmp, "close failed");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail_io(path, "cannot rename " + tmp.string());
  const std::filesystem::path folder =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

// ---------------------------------------------------------------------------------------------
// lap-log rules shared by the reader and the writers

// the row's own fields: names, counts, distance, speed, genes, status and abort reason
void check_row_fields(const LapLogRow& row, const FieldError& fail) {
  if (row.robot.empty()) fail("robot", "empty (expected the robot model, e.g. ERS-7)");
  if (row.trial_id.empty()) fail("trial_id", "empty (expected an id unique within the log)");
  if (row.generation < 0) {
    fail("generation", std::to_string(row.generation) + " (expected an integer >= 0)");
  }
  if (row.laps < 0) fail("laps", std::to_string(row.laps) + " (expected an integer >= 0)");
  if (row.status == TrialStatus::kOk && row.laps < 1) {
    fail("laps", std::to_string(row.laps) + " with status ok (expected at least one lap)");
  }
  if (!(std::isfinite(row.lap_distance_m) && row.lap_distance_m > 0.0)) {
    fail("lap_distance_m", format_number(row.lap_distance_m) + " (expected a length > 0 m)");
  }
  if (row.speed_cm_s) {
    if (!(std::isfinite(*row.speed_cm_s) && *row.speed_cm_s > 0.0)) {
      fail("speed_cm_s", format_number(*row.speed_cm_s) + " (expected a speed > 0 cm/s)");
    }
  } else if (row.status == TrialStatus::kOk) {
    fail("speed_cm_s", "empty with status ok (expected the measured speed in cm/s)");
  }
  for (int g = 0; g < kLapLogGeneCount; ++g) {
    if (!std::isfinite(row.genes[static_cast<std::size_t>(g)])) {
      fail(gene_column(g), "not finite (expected a gene value)");
    }
  }
  if (row.status == TrialStatus::kAborted && row.abort_reason.empty()) {
    fail("abort_reason", "empty with status aborted (expected why the trial was aborted)");
  }
  if (row.status == TrialStatus::kOk && !row.abort_reason.empty()) {
    fail("abort_reason", quote_for_message(row.abort_reason) + " with status ok (expected empty)");
  }
}

// lap times: one per completed lap, at most one per lap-time column; returns their sum [s]
double check_lap_times(const LapLogRow& row, int lap_columns, const FieldError& fail) {
  if (row.laps > lap_columns) {
    fail("laps", std::to_string(row.laps) + " but the log has " + std::to_string(lap_columns) +
                     " lap-time columns lap1_s..lap" + std::to_string(lap_columns) +
                     "_s (expected at most " + std::to_string(lap_columns) + ")");
  }
  if (static_cast<int>(row.lap_times_s.size()) != row.laps) {
    const int k = static_cast<int>(row.lap_times_s.size()) < row.laps
                      ? static_cast<int>(row.lap_times_s.size()) + 1
                      : row.laps + 1;
    fail(lap_column(k), std::to_string(row.lap_times_s.size()) + " lap times for laps = " +
                            std::to_string(row.laps) + " (expected one time per completed lap)");
  }
  double total_s = 0.0;
  for (std::size_t k = 0; k < row.lap_times_s.size(); ++k) {
    const double t = row.lap_times_s[k];
    if (!(std::isfinite(t) && t > 0.0)) {
      fail(lap_column(static_cast<int>(k) + 1), format_number(t) + " (expected a time > 0 s)");
    }
    total_s += t;
  }
  return total_s;
}

// per-lap distances (format version 2): one per completed lap, averaging lap_distance_m, with
// their source; returns the laps' total distance [m] (laps times lap_distance_m without them)
double check_lap_distances(const LapLogRow& row, const FieldError& fail) {
  double distance_m = row.laps * row.lap_distance_m;
  if (row.lap_distances_m.empty()) {
    if (row.laps > 0 && !row.distance_source.empty()) {
      fail("distance_source",
           quote_for_message(row.distance_source) + " without lap distances (expected empty)");
    }
    return distance_m;
  }
  if (static_cast<int>(row.lap_distances_m.size()) != row.laps) {
    fail(lap_distance_column(std::min(static_cast<int>(row.lap_distances_m.size()), row.laps) + 1),
         std::to_string(row.lap_distances_m.size()) + " lap distances for laps = " +
             std::to_string(row.laps) + " (expected one distance per completed lap)");
  }
  distance_m = 0.0;
  for (std::size_t k = 0; k < row.lap_distances_m.size(); ++k) {
    const double d = row.lap_distances_m[k];
    if (!(std::isfinite(d) && d > 0.0)) {
      fail(lap_distance_column(static_cast<int>(k) + 1),
           format_number(d) + " (expected a distance > 0 m)");
    }
    distance_m += d;
  }
  const double mean_m = distance_m / static_cast<double>(row.lap_distances_m.size());
  if (std::abs(row.lap_distance_m - mean_m) > kSpeedTolerance * mean_m) {
    fail("lap_distance_m", format_number(row.lap_distance_m) +
                               " is not the mean of lap1_m..lapK_m = " + format_number(mean_m) +
                               " m (expected within 0.5%)");
  }
  if (row.distance_source != kDistanceFromGeometry &&
      row.distance_source != kDistanceFromFloorMarks) {
    fail("distance_source", quote_for_message(row.distance_source) + " (expected " +
                                kDistanceFromGeometry + " or " + kDistanceFromFloorMarks + ")");
  }
  return distance_m;
}

// speed_cm_s = 100 * total lap distance / total lap time, for a completed trial
void check_speed_agrees(const LapLogRow& row, double distance_m, double total_s,
                        const FieldError& fail) {
  if (!(row.status == TrialStatus::kOk && row.speed_cm_s && row.laps > 0)) return;
  const double expected = 100.0 * distance_m / total_s;
  if (std::abs(*row.speed_cm_s - expected) > kSpeedTolerance * expected) {
    fail("speed_cm_s", format_number(*row.speed_cm_s) +
                           " disagrees with the lap times, which "
                           "give 100 * total lap distance / total time = " +
                           format_number(expected) + " cm/s (expected within 0.5%)");
  }
}

// the protocol settings (format versions 3 and 4): each one a value a trial can be walked with
void check_protocol(const LapLogRow& row, const FieldError& fail) {
  if (!row.protocol) return;
  const LoggedProtocol& p = *row.protocol;
  const auto require = [&](bool ok, const char* column, double value, const char* expected) {
    if (!ok) fail(column, format_number(value) + " (expected " + expected + ")");
  };
  require(std::isfinite(p.box_gap_m) && p.box_gap_m > 0.0, "box_gap_m", p.box_gap_m, "a gap > 0 m");
  require(std::isfinite(p.start_gap_m) && p.start_gap_m >= 0.0, "start_gap_m", p.start_gap_m,
          "a gap >= 0 m");
  require(std::isfinite(p.turn_rad_per_cycle) && p.turn_rad_per_cycle != 0.0, "turn_rad_per_cycle",
          p.turn_rad_per_cycle, "a finite, non-zero rad per cycle");
  require(std::isfinite(p.turn_efficiency) && p.turn_efficiency > 0.0, "turn_efficiency",
          p.turn_efficiency, "a ratio > 0");
  require(std::isfinite(p.steering_trim_rad_per_cycle), "steering_trim_rad_per_cycle",
          p.steering_trim_rad_per_cycle, "a finite rad per cycle");
}

void check_row(const LapLogRow& row, int lap_columns, const FieldError& fail) {
  check_row_fields(row, fail);
  check_protocol(row, fail);
  if (lap_columns > 0) {
    const double total_s = check_lap_times(row, lap_columns, fail);
    const double distance_m = check_lap_distances(row, fail);
    check_speed_agrees(row, distance_m, total_s, fail);
  } else if (!row.lap_times_s.empty() || !row.lap_distances_m.empty()) {
    fail("laps", "lap times or distances given but the log has no lap columns");
  }
  if (!row.telemetry.empty() && std::filesystem::path(row.telemetry).is_absolute()) {
    fail("telemetry", quote_for_message(row.telemetry) +
                          " is absolute (expected a path relative to the log's folder)");
  }
}

void check_telemetry_exists(const std::filesystem::path& log_path, const std::string& telemetry,
                            const FieldError& fail) {
  if (telemetry.empty()) return;
  const std::filesystem::path file = log_path.parent_path() / telemetry;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    fail("telemetry",
         "file " + quote_for_message(telemetry) + " not found (looked for " + file.string() + ")");
  }
}

// the protocol settings in the order of kLapLogProtocolColumns (vision as 1 or 0)
std::array<double, kLapLogProtocolColumns.size()> protocol_values(const LoggedProtocol& p) {
  return {p.box_gap_m,
          p.start_gap_m,
          p.turn_rad_per_cycle,
          p.turn_efficiency,
          p.steering_trim_rad_per_cycle,
          p.vision ? 1.0 : 0.0};
}

std::string format_row(const LapLogRow& row, int lap_columns, const std::string& where) {
  auto text = [&](const std::string& field, const std::string& column) {
    return csv_field(field, where + ": " + column);
  };
  std::string line = std::to_string(kLapLogFormatVersion) + "," + text(row.robot, "robot") + "," +
                     text(row.trial_id, "trial_id") + "," + std::to_string(row.generation) + "," +
                     std::to_string(row.laps) + "," + format_number(row.lap_distance_m) + "," +
                     (row.speed_cm_s ? format_number(*row.speed_cm_s) : std::string());
  for (double g : row.genes) append_field(line, format_number(g));
  append_field(line, to_string(row.status));
  append_field(line, text(row.abort_reason, "abort_reason"));
  for (int k = 0; k < lap_columns; ++k) {
    line += ",";
    if (k < static_cast<int>(row.lap_times_s.size())) {
      line += format_number(row.lap_times_s[static_cast<std::size_t>(k)]);
    }
  }
  for (int k = 0; k < lap_columns; ++k) {
    line += ",";
    if (k < static_cast<int>(row.lap_distances_m.size())) {
      line += format_number(row.lap_distances_m[static_cast<std::size_t>(k)]);
    }
  }
  append_field(line, text(row.distance_source, "distance_source"));
  if (row.protocol) {
    for (double v : protocol_values(*row.protocol)) append_field(line, format_number(v));
  } else {
    for (std::size_t k = 0; k < kLapLogProtocolColumns.size(); ++k) line += ",";
  }
  append_field(line, row.battery_start ? format_number(*row.battery_start) : std::string());
  append_field(line, row.battery_end ? format_number(*row.battery_end) : std::string());
  append_field(line, text(row.telemetry, "telemetry"));
  return line + "\n";
}

// ---------------------------------------------------------------------------------------------
// telemetry columns

std::vector<std::string> telemetry_columns(const Telemetry& t) {
  std::vector<std::string> columns = {"time_s"};
  for (std::string_view j : wear::kServoNames) columns.push_back(std::string(j) + "_rad");
  for (std::string_view j : wear::kServoNames) columns.push_back(std::string(j) + "_duty");
  for (const char* a : {"accel_x_m_s2", "accel_y_m_s2", "accel_z_m_s2"}) columns.push_back(a);
  if (t.has_targets) {
    for (std::string_view j : wear::kServoNames) columns.push_back(std::string(j) + "_target_rad");
  }
  if (t.has_paws) {
    for (std::string_view p : kPawNames) columns.emplace_back(p);
  }
  if (t.has_ir_near) columns.push_back("ir_near_m");
  if (t.has_ir_far) columns.push_back("ir_far_m");
  if (t.has_ir_chest) columns.push_back("ir_chest_m");
  return columns;
}

void check_frame(const TelemetryFrame& f, const Telemetry& t, double previous_time_s,
                 const FieldError& fail) {
  if (!(std::isfinite(f.time_s) && f.time_s >= 0.0)) {
    fail("time_s", format_number(f.time_s) + " (expected a time >= 0 s)");
  }
  if (!(f.time_s > previous_time_s)) {
    fail("time_s", format_number(f.time_s) + " is not after the previous frame's " +
                       format_number(previous_time_s) + " s (expected increasing times)");
  }
  for (int j = 0; j < wear::kServoCount; ++j) {
    const std::string name(wear::kServoNames[j]);
    if (!std::isfinite(f.joint_rad[j])) fail(name + "_rad", "not finite (expected an angle)");
    if (!(f.duty[j] >= -1.0 && f.duty[j] <= 1.0)) {
      fail(name + "_duty", format_number(f.duty[j]) + " (expected a duty in [-1, 1])");
    }
    if (t.has_targets && !std::isfinite(f.target_rad[j])) {
      fail(name + "_target_rad", "not finite (expected an angle)");
    }
  }
  const char* axes[] = {"accel_x_m_s2", "accel_y_m_s2", "accel_z_m_s2"};
  for (std::size_t a = 0; a < 3; ++a) {
    if (!std::isfinite(f.accel_m_s2[a])) fail(axes[a], "not finite (expected m/s^2)");
  }
  auto check_ir = [&](bool present, double v, const char* name) {
    if (present && !std::isnan(v) && !(std::isfinite(v) && v >= 0.0)) {
      fail(name, format_number(v) + " (expected a distance >= 0 m, or empty)");
    }
  };
  check_ir(t.has_ir_near, f.ir_near_m, "ir_near_m");
  check_ir(t.has_ir_far, f.ir_far_m, "ir_far_m");
  check_ir(t.has_ir_chest, f.ir_chest_m, "ir_chest_m");
}

// ---------------------------------------------------------------------------------------------
// reading a lap log

// where a lap log's columns are
struct LapLogColumns {
  std::map<std::string, std::size_t> index;  // column name -> 0-based index
  std::map<int, std::size_t> lap_time;       // lap number -> time column
  std::map<int, std::size_t> lap_distance;   // lap number -> distance column
  std::optional<std::size_t> status, abort_reason, telemetry, format_version, distance_source,
      battery_start, battery_end;
  std::array<std::size_t, kLapLogProtocolColumns.size()> protocol{};  // format versions 3, 4
  int version = 1;  // the rich format's version the header declares: 3 with protocol columns,
                    // 4 with vision among them

  // protocol columns in the header: the first five in version 3, all six in version 4
  std::size_t protocol_columns() const {
    return version == 4   ? kLapLogProtocolColumns.size()
           : version == 3 ? kLapLogProtocolColumns.size() - 1
                          : 0;
  }

  int lap_columns() const { return static_cast<int>(lap_time.size()); }
};

// lapK_s / lapK_m: the lap number K, or 0 for another name
int lap_number_of(const std::string& name, const char* suffix) {
  if (name.size() <= 5 || name.rfind("lap", 0) != 0 ||
      name.compare(name.size() - 2, 2, suffix) != 0) {
    return 0;
  }
  const std::string digits = name.substr(3, name.size() - 5);
  int k = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), k);
  const bool whole = error == std::errc() && end == digits.data() + digits.size();
  return whole && k >= 1 && digits.front() != '0' ? k : 0;
}

// the thesis's columns, which every lap log has
std::vector<std::string> required_lap_log_columns() {
  std::vector<std::string> required(kMinimalLeadColumns.begin(), kMinimalLeadColumns.end());
  for (int g = 0; g < kLapLogGeneCount; ++g) required.push_back(gene_column(g));
  return required;
}

// sorts the header's lap columns by lap number; every column must be known
void classify_columns(const std::filesystem::path& path, const CsvLine& header,
                      const std::vector<std::string>& required, LapLogColumns& columns) {
  for (std::size_t c = 0; c < header.fields.size(); ++c) {
    const std::string& name = header.fields[c];
    if (std::find(required.begin(), required.end(), name) != required.end()) continue;
    if (name == "status" || name == "abort_reason" || name == "telemetry" ||
        name == "format_version" || name == "distance_source" || name == "battery_start" ||
        name == "battery_end") {
      continue;
    }
    if (std::find(kLapLogProtocolColumns.begin(), kLapLogProtocolColumns.end(), name) !=
        kLapLogProtocolColumns.end()) {
      continue;
    }
    if (const int k = lap_number_of(name, "_s"); k > 0) {
      columns.lap_time[k] = c;
      continue;
    }
    if (const int k = lap_number_of(name, "_m"); k > 0) {
      columns.lap_distance[k] = c;
      continue;
    }
    throw std::invalid_argument(path.string() + ":1: column " + std::to_string(c + 1) + " (" +
                                name +
                                "): unknown column (expected format_version, robot, "
                                "trial_id, generation, laps, lap_distance_m, speed_cm_s, g01..g20, "
                                "status, abort_reason, lap1_s..lapK_s, lap1_m..lapK_m, "
                                "distance_source, box_gap_m, start_gap_m, turn_rad_per_cycle, "
                                "turn_efficiency, steering_trim_rad_per_cycle, vision, "
                                "battery_start, battery_end, telemetry)");
  }
}

// the required columns present, and the lap-time columns lap1_s..lapK_s without gaps
void check_required_columns(const std::filesystem::path& path,
                            const std::vector<std::string>& required,
                            const LapLogColumns& columns) {
  for (const std::string& name : required) {
    if (!columns.index.count(name)) {
      throw std::invalid_argument(path.string() + ":1: missing column '" + name +
                                  "' (every lap log has robot, trial_id, generation, laps, "
                                  "lap_distance_m, speed_cm_s and g01..g20)");
    }
  }
  for (int k = 1; k <= columns.lap_columns(); ++k) {
    if (!columns.lap_time.count(k)) {
      throw std::invalid_argument(path.string() + ":1: missing column '" + lap_column(k) +
                                  "' (lap-time columns must be lap1_s..lapK_s without gaps; "
                                  "the header has " +
                                  lap_column(columns.lap_time.rbegin()->first) + ")");
    }
  }
}

// lap distances come with a format version, one per lap-time column, and their source
void check_distance_columns(const std::filesystem::path& path, const LapLogColumns& columns) {
  if (columns.lap_distance.empty() && !columns.distance_source) return;
  const int lap_columns = columns.lap_columns();
  if (!columns.format_version) {
    throw std::invalid_argument(path.string() +
                                ":1: lap distances without a format_version "
                                "column (expected format_version 2, 3 or " +
                                std::to_string(kLapLogFormatVersion) + ")");
  }
  for (int k = 1; k <= lap_columns; ++k) {
    if (!columns.lap_distance.count(k)) {
      throw std::invalid_argument(path.string() + ":1: missing column '" + lap_distance_column(k) +
                                  "' (expected one lap-distance column "
                                  "per lap-time column, lap1_m..lap" +
                                  std::to_string(lap_columns) + "_m)");
    }
  }
  if (static_cast<int>(columns.lap_distance.size()) != lap_columns) {
    throw std::invalid_argument(path.string() +
                                ":1: " + std::to_string(columns.lap_distance.size()) +
                                " lap-distance columns for " + std::to_string(lap_columns) +
                                " lap-time columns (expected as many)");
  }
  if (!columns.distance_source) {
    throw std::invalid_argument(path.string() +
                                ":1: missing column 'distance_source' (expected "
                                "with lap1_m..lapK_m)");
  }
}

// the protocol columns come all together, with a format version: the five of version 3, or
// those and vision (version 4); the header's version follows from them
void check_protocol_columns(const std::filesystem::path& path, LapLogColumns& columns) {
  std::size_t found = 0;
  const char* missing = nullptr;
  for (std::size_t k = 0; k < kLapLogProtocolColumns.size(); ++k) {
    const auto it = columns.index.find(kLapLogProtocolColumns[k]);
    if (it == columns.index.end()) {
      if (missing == nullptr) missing = kLapLogProtocolColumns[k];
      continue;
    }
    columns.protocol[k] = it->second;
    ++found;
  }
  const bool has_vision = columns.index.count(kLapLogProtocolColumns.back()) != 0;
  const std::size_t expected =
      has_vision ? kLapLogProtocolColumns.size() : kLapLogProtocolColumns.size() - 1;
  const bool has_protocol = found != 0;
  if (has_protocol && found != expected) {
    throw std::invalid_argument(path.string() + ":1: missing column '" + missing +
                                "' (the protocol columns box_gap_m..steering_trim_rad_per_"
                                "cycle are all present or all absent, and vision only with "
                                "them)");
  }
  if (has_protocol && !columns.format_version) {
    throw std::invalid_argument(path.string() +
                                ":1: protocol columns without a format_version column "
                                "(expected format_version " +
                                std::to_string(kLapLogFormatVersion) + ")");
  }
  columns.version = !columns.format_version ? 1 : !has_protocol ? 2 : has_vision ? 4 : 3;
}

// a lap log's header: every column known, the required ones present, the lap columns complete
LapLogColumns read_lap_log_header(const std::filesystem::path& path, const CsvLine& header) {
  LapLogColumns columns;
  columns.index = index_header(path, header);
  const std::vector<std::string> required = required_lap_log_columns();
  classify_columns(path, header, required, columns);
  check_required_columns(path, required, columns);
  const auto optional_column = [&](const std::string& name) -> std::optional<std::size_t> {
    const auto it = columns.index.find(name);
    if (it == columns.index.end()) return std::nullopt;
    return it->second;
  };
  columns.status = optional_column("status");
  columns.abort_reason = optional_column("abort_reason");
  columns.telemetry = optional_column("telemetry");
  columns.format_version = optional_column("format_version");
  columns.distance_source = optional_column("distance_source");
  columns.battery_start = optional_column("battery_start");
  columns.battery_end = optional_column("battery_end");
  check_distance_columns(path, columns);
  check_protocol_columns(path, columns);
  return columns;
}

// the charge left, a fraction of full, from an optional column
std::optional<double> read_battery(const RowReader& r, const std::optional<std::size_t>& column) {
  if (!column) return std::nullopt;
  const std::optional<double> level = r.optional_number(*column, "a charge from 0 to 1");
  if (level && (*level < 0.0 || *level > 1.0)) {
    r.fail_column(*column, format_number(*level) + " (expected a charge from 0 to 1)");
  }
  return level;
}

// the protocol settings of a version-3 or -4 row: all of the header's filled, or all empty
// (not recorded); vision 1 or 0, and true in a version-3 row, which has no such column
std::optional<LoggedProtocol> read_protocol(const RowReader& r, const LapLogColumns& columns) {
  const std::size_t n = columns.protocol_columns();
  std::array<std::optional<double>, kLapLogProtocolColumns.size()> v;
  std::size_t filled = 0;
  for (std::size_t k = 0; k < n; ++k) {
    v[k] = r.optional_number(columns.protocol[k], "a protocol setting");
    if (v[k]) ++filled;
  }
  if (filled == 0) return std::nullopt;
  for (std::size_t k = 0; k < n; ++k) {
    if (!v[k]) {
      r.fail_column(columns.protocol[k],
                    std::string("empty while other protocol settings are filled (expected all ") +
                        (n == kLapLogProtocolColumns.size()
                             ? "six of box_gap_m..vision"
                             : "five of box_gap_m..steering_trim_rad_per_cycle") +
                        ", or none)");
    }
  }
  LoggedProtocol p{*v[0], *v[1], *v[2], *v[3], *v[4]};
  if (n == kLapLogProtocolColumns.size()) {
    const double vision = *v[5];
    if (vision != 0.0 && vision != 1.0) {
      r.fail_column(columns.protocol[5],
                    format_number(vision) + " (expected 1: the box's bearing was read, or 0)");
    }
    p.vision = vision == 1.0;
  }
  return p;
}

// lap times: filled for completed laps, empty after them
void read_lap_times(const RowReader& r, const LapLogColumns& columns, LapLogRow& row) {
  for (int k = 1; k <= columns.lap_columns(); ++k) {
    const std::size_t c = columns.lap_time.at(k);
    if (k <= row.laps) {
      if (r.text(c).empty()) {
        r.fail_column(c, "empty but laps is " + std::to_string(row.laps) +
                             " (expected the time of every completed lap, in s)");
      }
      row.lap_times_s.push_back(r.number(c, "a lap time in s"));
    } else if (!r.text(c).empty()) {
      r.fail_column(c, quote_for_message(r.text(c)) + " but laps is " + std::to_string(row.laps) +
                           " (expected empty after the last lap)");
    }
  }
}

// lap distances: given (with their source) for every completed lap, or for none
void read_lap_distances(const RowReader& r, const LapLogColumns& columns, LapLogRow& row) {
  for (const auto& [k, c] : columns.lap_distance) {
    if (row.distance_source.empty()) {
      if (!r.text(c).empty()) {
        r.fail_column(c, quote_for_message(r.text(c)) +
                             " with an empty distance_source (expected geometry or "
                             "floor-marks for a logged distance)");
      }
    } else if (k <= row.laps) {
      if (r.text(c).empty()) {
        r.fail_column(c, "empty but laps is " + std::to_string(row.laps) +
                             " (expected the distance of every completed lap, in m)");
      }
      row.lap_distances_m.push_back(r.number(c, "a lap distance in m"));
    } else if (!r.text(c).empty()) {
      r.fail_column(c, quote_for_message(r.text(c)) + " but laps is " + std::to_string(row.laps) +
                           " (expected empty after the last lap)");
    }
  }
}

// one row's fields, each parsed as its column expects (the row's rules are checked after)
LapLogRow read_lap_log_row(const RowReader& r, const LapLogColumns& columns) {
  const auto col = [&](const std::string& name) { return columns.index.at(name); };
  LapLogRow row;
  row.line = r.line_number();
  row.robot = r.text(col("robot"));
  row.trial_id = r.text(col("trial_id"));
  row.generation = r.integer(col("generation"), "a generation number >= 0");
  row.laps = r.integer(col("laps"), "the number of laps completed");
  row.lap_distance_m = r.number(col("lap_distance_m"), "a lap length in m");
  row.speed_cm_s = r.optional_number(col("speed_cm_s"), "a speed in cm/s");
  for (int g = 0; g < kLapLogGeneCount; ++g) {
    row.genes[static_cast<std::size_t>(g)] = r.number(col(gene_column(g)), "a gene value");
  }
  if (columns.status) {
    try {
      row.status = parse_trial_status(r.text(*columns.status));
    } catch (const std::invalid_argument& e) {
      r.fail_column(*columns.status, e.what());
    }
  }
  if (columns.format_version) {
    const std::string version = r.text(*columns.format_version);
    if (version != "2" && version != "3" && version != "4") {
      r.fail_column(*columns.format_version, quote_for_message(version) +
                                                 " (expected 2, 3 or 4, the versions this "
                                                 "wearlab reads)");
    }
    if (version != std::to_string(columns.version)) {
      const char* why = columns.version == 4 ? ": the header has the protocol columns with vision)"
                        : columns.version == 3 ? ": the header has the protocol columns without "
                                                 "vision)"
                                               : ": the header has no protocol columns)";
      r.fail_column(*columns.format_version, quote_for_message(version) + " (expected " +
                                                 std::to_string(columns.version) + why);
    }
  }
  if (columns.version >= 3) row.protocol = read_protocol(r, columns);
  if (columns.distance_source) row.distance_source = r.text(*columns.distance_source);
  row.battery_start = read_battery(r, columns.battery_start);
  row.battery_end = read_battery(r, columns.battery_end);
  if (columns.abort_reason) row.abort_reason = r.text(*columns.abort_reason);
  if (columns.telemetry) row.telemetry = r.text(*columns.telemetry);
  read_lap_times(r, columns, row);
  read_lap_distances(r, columns, row);
  return row;
}

// ---------------------------------------------------------------------------------------------
// reading telemetry

// which optional column groups a telemetry header has; a group is all or nothing
Telemetry telemetry_groups(const std::filesystem::path& path,
                           const std::map<std::string, std::size_t>& index) {
  auto group_present = [&](const std::vector<std::string>& group) {
    std::size_t found = 0;
    for (const std::string& c : group) found += index.count(c);
    if (found != 0 && found != group.size()) {
      for (const std::string& c : group) {
        if (!index.count(c)) {
          throw std::invalid_argument(path.string() + ":1: missing column '" + c + "' (its group " +
                                      group.front() + ".." + group.back() +
                                      " is all present or all absent)");
        }
      }
    }
    return found == group.size();
  };
  Telemetry t;
  std::vector<std::string> targets;
  for (std::string_view j : wear::kServoNames) targets.push_back(std::string(j) + "_target_rad");
  t.has_targets = group_present(targets);
  t.has_paws = group_present(std::vector<std::string>(kPawNames.begin(), kPawNames.end()));
  t.has_ir_near = index.count("ir_near_m") > 0;
  t.has_ir_far = index.count("ir_far_m") > 0;
  t.has_ir_chest = index.count("ir_chest_m") > 0;
  return t;
}

// every column of the header known, and every column `t`'s groups need present
void check_telemetry_header(const std::filesystem::path& path, const CsvLine& header,
                            const std::map<std::string, std::size_t>& index, const Telemetry& t) {
  const std::vector<std::string> expected = telemetry_columns(t);
  for (std::size_t c = 0; c < header.fields.size(); ++c) {
    if (std::find(expected.begin(), expected.end(), header.fields[c]) == expected.end()) {
      throw std::invalid_argument(path.string() + ":1: column " + std::to_string(c + 1) + " (" +
                                  header.fields[c] +
                                  "): unknown column (expected the telemetry "
                                  "columns of docs/lap-log-format.md)");
    }
  }
  for (const std::string& c : expected) {
    if (!index.count(c)) {
      throw std::invalid_argument(path.string() + ":1: missing column '" + c +
                                  "' (telemetry needs time_s, legLF1_rad..legRH3_rad, "
                                  "legLF1_duty..legRH3_duty and accel_x/y/z_m_s2)");
    }
  }
}

// one telemetry row's fields, each parsed as its column expects (the frame is checked after)
TelemetryFrame read_telemetry_frame(const RowReader& r,
                                    const std::map<std::string, std::size_t>& index,
                                    const Telemetry& t) {
  const auto col = [&](const std::string& name) { return index.at(name); };
  TelemetryFrame f;
  f.time_s = r.number(col("time_s"), "a time in s");
  for (int j = 0; j < wear::kServoCount; ++j) {
    const std::string name(wear::kServoNames[j]);
    f.joint_rad[j] = r.number(col(name + "_rad"), "a joint angle in rad");
    f.duty[j] = r.number(col(name + "_duty"), "a PWM duty in [-1, 1]");
    if (t.has_targets) {
      f.target_rad[j] = r.number(col(name + "_target_rad"), "a joint angle in rad");
    }
  }
  f.accel_m_s2 = {r.number(col("accel_x_m_s2"), "an acceleration in m/s^2"),
                  r.number(col("accel_y_m_s2"), "an acceleration in m/s^2"),
                  r.number(col("accel_z_m_s2"), "an acceleration in m/s^2")};
  if (t.has_paws) {
    for (int p = 0; p < kLegCount; ++p) {
      const std::size_t c = col(std::string(kPawNames[p]));
      if (r.text(c) != "0" && r.text(c) != "1") {
        r.fail_column(c, quote_for_message(r.text(c)) + " (expected 0 or 1)");
      }
      f.paw_contact[p] = r.text(c) == "1";
    }
  }
  auto ir = [&](bool present, const char* name) {
    if (!present) return kNaN;
    return r.optional_number(col(name), "a distance in m, or empty").value_or(kNaN);
  };
  f.ir_near_m = ir(t.has_ir_near, "ir_near_m");
  f.ir_far_m = ir(t.has_ir_far, "ir_far_m");
  f.ir_chest_m = ir(t.has_ir_chest, "ir_chest_m");
  return f;
}

}  // namespace

std::string to_string(TrialStatus status) {
  switch (status) {
    case TrialStatus::kOk:
      return "ok";
    case TrialStatus::kFell:
      return "fell";
    case TrialStatus::kAborted:
      return "aborted";
  }
  throw std::logic_error("to_string: unknown TrialStatus");
}

TrialStatus parse_trial_status(const std::string& text) {
  if (text == "ok") return TrialStatus::kOk;
  if (text == "fell") return TrialStatus::kFell;
  if (text == "aborted") return TrialStatus::kAborted;
  throw std::invalid_argument(quote_for_message(text) +
                              " is not a trial status (expected ok, fell or aborted)");
}

const LapLogRow& LapLog::find(const std::string& trial_id) const {
  for (const LapLogRow& row : rows) {
    if (row.trial_id == trial_id) return row;
  }
  throw std::invalid_argument(path.string() + ": no trial with trial_id " +
                              quote_for_message(trial_id) + " (expected one of the log's " +
                              std::to_string(rows.size()) + " trial ids)");
}

std::filesystem::path LapLog::telemetry_path(const LapLogRow& row) const {
  if (row.telemetry.empty()) return {};
  return std::filesystem::absolute(path.parent_path() / row.telemetry);
}

void validate_lap_log_row(const LapLogRow& row, int lap_columns, const std::string& where) {
  check_row(row, lap_columns, [&](const std::string& field, const std::string& message) {
    throw std::invalid_argument(where + ": " + field + ": " + message);
  });
}

LoggedProtocol logged_protocol(const TrialProtocol& protocol) {
  return {
      protocol.course.box_gap_m, protocol.course.start_gap_m,          protocol.turn_rad_per_cycle,
      protocol.turn_efficiency,  protocol.steering_trim_rad_per_cycle, protocol.vision};
}

void apply_logged_protocol(const LoggedProtocol& logged, TrialProtocol& protocol) {
  protocol.course.box_gap_m = logged.box_gap_m;
  protocol.course.start_gap_m = logged.start_gap_m;
  protocol.turn_rad_per_cycle = logged.turn_rad_per_cycle;
  protocol.turn_efficiency = logged.turn_efficiency;
  protocol.steering_trim_rad_per_cycle = logged.steering_trim_rad_per_cycle;
  protocol.vision = logged.vision;
}

std::string rich_lap_log_header(int lap_columns) {
  std::string header = "format_version";
  for (const std::string& c : kMinimalLeadColumns) append_field(header, c);
  for (int g = 0; g < kLapLogGeneCount; ++g) append_field(header, gene_column(g));
  header += ",status,abort_reason";
  for (int k = 1; k <= lap_columns; ++k) append_field(header, lap_column(k));
  for (int k = 1; k <= lap_columns; ++k) append_field(header, lap_distance_column(k));
  header += ",distance_source";
  for (const char* c : kLapLogProtocolColumns) append_field(header, c);
  header += ",battery_start,battery_end,telemetry";
  return header;
}

LapLog read_lap_log(const std::filesystem::path& path) {
  const std::vector<CsvLine> lines = read_csv_lines(path);
  const CsvLine& header = lines.front();
  const LapLogColumns columns = read_lap_log_header(path, header);

  LapLog log;
  log.path = path;
  log.lap_columns = columns.lap_columns();
  log.format_version = columns.version;
  log.format = (log.lap_columns > 0 || columns.status || columns.abort_reason ||
                columns.telemetry || columns.format_version)
                   ? LapLogFormat::kRich
                   : LapLogFormat::kMinimal;

  std::map<std::string, int> first_line_of_id;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const RowReader r(path, header, lines[i]);
    LapLogRow row = read_lap_log_row(r, columns);
    const FieldError fail = [&](const std::string& field, const std::string& message) {
      const auto it = columns.index.find(field);
      if (it == columns.index.end()) {
        throw std::invalid_argument(r.prefix() + field + ": " + message);
      }
      r.fail_column(it->second, message);
    };
    check_row(row, log.lap_columns, fail);
    const auto [it, inserted] = first_line_of_id.emplace(row.trial_id, row.line);
    if (!inserted) {
      fail("trial_id", quote_for_message(row.trial_id) + " already used on line " +
                           std::to_string(it->second) + " (expected unique trial ids)");
    }
    check_telemetry_exists(path, row.telemetry, fail);
    log.rows.push_back(std::move(row));
  }
  return log;
}

void write_lap_log(const std::filesystem::path& path, const LapLog& log) {
  int lap_columns = std::max(log.lap_columns, 0);
  for (const LapLogRow& row : log.rows) lap_columns = std::max(lap_columns, row.laps);
  std::string text = rich_lap_log_header(lap_columns) + "\n";
  std::set<std::string> ids;
  for (std::size_t i = 0; i < log.rows.size(); ++i) {
    const LapLogRow& row = log.rows[i];
    const std::string where = path.string() + ": row " + std::to_string(i + 1);
    validate_lap_log_row(row, lap_columns, where);
    if (!ids.insert(row.trial_id).second) {
      throw std::invalid_argument(where + ": trial_id: " + quote_for_message(row.trial_id) +
                                  " appears twice (expected unique trial ids)");
    }
    text += format_row(row, lap_columns, where);
  }
  write_file_atomically(path, text);
}

LapLogAppender::LapLogAppender(const std::filesystem::path& path, int lap_columns)
    : path_(path), lap_columns_(lap_columns) {
  if (lap_columns < 1) {
    throw std::invalid_argument(path.string() + ": lap_columns = " + std::to_string(lap_columns) +
                                " (expected >= 1 lap-time column)");
  }
  const std::string header = rich_lap_log_header(lap_columns);
  std::error_code ec;
  const bool exists = std::filesystem::exists(path, ec);
  const bool has_content = exists && std::filesystem::file_size(path, ec) > 0;
  bool needs_newline = false;
  if (has_content) {
    // an existing log must be valid and have exactly this layout
    const LapLog existing = read_lap_log(path);
    std::ifstream in(path, std::ios::binary);
    std::string first_line;
    std::getline(in, first_line);
    if (!first_line.empty() && first_line.back() == '\r') first_line.pop_back();
    if (first_line != header) {
      throw std::invalid_argument(path.string() + ":1: header " + quote_for_message(first_line) +
                                  " differs from the rich lap-log header with " +
                                  std::to_string(lap_columns) + " lap columns (expected " +
                                  quote_for_message(header) + ")");
    }
    for (const LapLogRow& row : existing.rows) trial_ids_.insert(row.trial_id);
    next_line_ = existing.rows.empty() ? 2 : existing.rows.back().line + 1;
    in.clear();
    in.seekg(-1, std::ios::end);
    needs_newline = in.get() != '\n';
  }
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) fail_io(path, "cannot open for appending");
  try {
    if (!has_content) {
      write_all(fd_, header + "\n", path);
      next_line_ = 2;
    } else if (needs_newline) {
      write_all(fd_, "\n", path);
    }
    if (::fsync(fd_) != 0) fail_io(path, "fsync failed");
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
}

LapLogAppender::~LapLogAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void LapLogAppender::append(const LapLogRow& row) {
  const std::string where = path_.string() + ":" + std::to_string(next_line_);
  validate_lap_log_row(row, lap_columns_, where);
  if (trial_ids_.count(row.trial_id)) {
    throw std::invalid_argument(where + ": trial_id: " + quote_for_message(row.trial_id) +
                                " is already in the log (expected unique trial ids)");
  }
  check_telemetry_exists(path_, row.telemetry,
                         [&](const std::string& field, const std::string& message) {
                           throw std::invalid_argument(where + ": " + field + ": " + message);
                         });
  write_all(fd_, format_row(row, lap_columns_, where), path_);
  if (::fsync(fd_) != 0) fail_io(path_, "fsync failed");
  trial_ids_.insert(row.trial_id);
  ++next_line_;
}

Telemetry read_telemetry(const std::filesystem::path& path) {
  const std::vector<CsvLine> lines = read_csv_lines(path);
  const CsvLine& header = lines.front();
  const std::map<std::string, std::size_t> index = index_header(path, header);
  Telemetry t = telemetry_groups(path, index);
  check_telemetry_header(path, header, index, t);

  double previous_time_s = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const RowReader r(path, header, lines[i]);
    const TelemetryFrame f = read_telemetry_frame(r, index, t);
    check_frame(f, t, previous_time_s, [&](const std::string& field, const std::string& message) {
      r.fail_column(index.at(field), message);
    });
    previous_time_s = f.time_s;
    t.frames.push_back(f);
  }
  return t;
}

void write_telemetry(const std::filesystem::path& path, const Telemetry& telemetry) {
  const std::vector<std::string> columns = telemetry_columns(telemetry);
  std::string text;
  for (std::size_t c = 0; c < columns.size(); ++c) text += (c ? "," : "") + columns[c];
  text += "\n";
  double previous_time_s = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < telemetry.frames.size(); ++i) {
    const TelemetryFrame& f = telemetry.frames[i];
    check_frame(f, telemetry, previous_time_s,
                [&](const std::string& field, const std::string& message) {
                  throw std::invalid_argument(path.string() + ": frame " + std::to_string(i + 1) +
                                              ": " + field + ": " + message);
                });
    previous_time_s = f.time_s;
    std::string line = format_number(f.time_s);
    for (double q : f.joint_rad) append_field(line, format_number(q));
    for (double d : f.duty) append_field(line, format_number(d));
    for (double a : f.accel_m_s2) append_field(line, format_number(a));
    if (telemetry.has_targets) {
      for (double q : f.target_rad) append_field(line, format_number(q));
    }
    if (telemetry.has_paws) {
      for (bool p : f.paw_contact) line += p ? ",1" : ",0";
    }
    auto ir = [&](bool present, double v) {
      if (present) append_field(line, std::isnan(v) ? std::string() : format_number(v));
    };
    ir(telemetry.has_ir_near, f.ir_near_m);
    ir(telemetry.has_ir_far, f.ir_far_m);
    ir(telemetry.has_ir_chest, f.ir_chest_m);
    text += line + "\n";
  }
  write_file_atomically(path, text);
}

}  // namespace wearlab::aibo
