#include "aibo/validation/lap_log.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace wearlab::aibo {
namespace {

namespace fs = std::filesystem;

const fs::path kThesisLaps = fs::path(WEARLAB_DATA_DIR) / "data" / "thesis" / "thesis_laps.csv";

// a fresh folder for one test's files
fs::path test_dir(const std::string& name) {
  const fs::path dir = fs::path(WEARLAB_TEST_TMP) / "lap_log" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> read_lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void write_lines(const fs::path& path, const std::vector<std::string>& lines) {
  std::ofstream out(path);
  for (const std::string& line : lines) out << line << "\n";
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
  return fields;
}

std::string join(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + fields[i];
  return out;
}

// the message of the invalid_argument that reading `path` throws ("" if none)
std::string read_error(const fs::path& path) {
  try {
    read_lap_log(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

LapLogRow make_row(const std::string& id, TrialStatus status, std::vector<double> laps_s) {
  LapLogRow row;
  row.robot = "ERS-7";
  row.trial_id = id;
  row.generation = 3;
  row.laps = static_cast<int>(laps_s.size());
  row.lap_distance_m = 1.8;
  row.lap_times_s = laps_s;
  row.status = status;
  double total_s = 0.0;
  for (double t : laps_s) total_s += t;
  if (status == TrialStatus::kOk) row.speed_cm_s = 100.0 * row.laps * 1.8 / total_s;
  for (int g = 0; g < kLapLogGeneCount; ++g)
    row.genes[static_cast<std::size_t>(g)] = 0.1 * g + 1.0 / 3.0;
  return row;
}

// a completed two-lap row of format version 2: laps of 1.640864 and 1.531728 m from the course
// geometry in 6.5 s and 6.0 s, so 25.380736 cm/s (by hand)
LapLogRow measured_row(const std::string& id) {
  LapLogRow row = make_row(id, TrialStatus::kOk, {6.5, 6.0});
  row.lap_distances_m = {1.640864, 1.531728};
  row.lap_distance_m = (1.640864 + 1.531728) / 2.0;
  row.distance_source = kDistanceFromGeometry;
  row.speed_cm_s = 25.380736;
  return row;
}

// the four thesis trials, values read off ../shared/data/thesis_laps.csv by hand
TEST(LapLog, ReadsThesisLapsAsMinimalFormat) {
  const LapLog log = read_lap_log(kThesisLaps);
  EXPECT_EQ(log.format, LapLogFormat::kMinimal);
  EXPECT_EQ(log.lap_columns, 0);
  ASSERT_EQ(log.rows.size(), 4u);
  const std::vector<std::string> ids = {"thesis-gen002", "thesis-gen047", "thesis-gen050",
                                        "thesis-gen095"};
  const std::vector<int> generations = {2, 47, 50, 95};
  const std::vector<double> speeds = {36.05, 32.65, 35.45, 33.35};
  for (std::size_t i = 0; i < 4; ++i) {
    const LapLogRow& row = log.rows[i];
    EXPECT_EQ(row.robot, "ERS-7");
    EXPECT_EQ(row.trial_id, ids[i]);
    EXPECT_EQ(row.generation, generations[i]);
    EXPECT_EQ(row.laps, 2);
    EXPECT_EQ(row.lap_distance_m, 1.8);
    ASSERT_TRUE(row.speed_cm_s.has_value());
    EXPECT_EQ(*row.speed_cm_s, speeds[i]);
    EXPECT_EQ(row.status, TrialStatus::kOk);
    EXPECT_TRUE(row.lap_times_s.empty());
    EXPECT_TRUE(row.telemetry.empty());
    EXPECT_EQ(row.line, static_cast<int>(i) + 2);
  }
  // gen002: 98.050,118.087,32.088,8.150,10.000,0.000,58.716,31.660,2.451,13.164,0.230,...,3.044
  const auto& g2 = log.rows[0].genes;
  EXPECT_EQ(g2[0], 98.05);
  EXPECT_EQ(g2[1], 118.087);
  EXPECT_EQ(g2[2], 32.088);
  EXPECT_EQ(g2[5], 0.0);
  EXPECT_EQ(g2[7], 31.66);
  EXPECT_EQ(g2[10], 0.23);
  EXPECT_EQ(g2[19], 3.044);
  // gen050 changes g02..g04: 121.387, 28.388, 9.900; gen095 has g14 = 115.590, g16 = 98.540
  EXPECT_EQ(log.rows[2].genes[1], 121.387);
  EXPECT_EQ(log.rows[2].genes[2], 28.388);
  EXPECT_EQ(log.rows[2].genes[3], 9.9);
  EXPECT_EQ(log.rows[3].genes[13], 115.59);
  EXPECT_EQ(log.rows[3].genes[15], 98.54);
  EXPECT_EQ(log.rows[3].genes[12], 24.365);
  EXPECT_EQ(log.find("thesis-gen047").generation, 47);
  EXPECT_THROW(log.find("thesis-gen001"), std::invalid_argument);
}

// a copy without the speed_cm_s column fails on line 1 naming that column
TEST(LapLog, MissingColumnIsNamed) {
  const fs::path dir = test_dir("missing_column");
  std::vector<std::string> lines = read_lines(kThesisLaps);
  for (std::string& line : lines) {
    std::vector<std::string> f = split(line);
    f.erase(f.begin() + 5);  // speed_cm_s
    line = join(f);
  }
  const fs::path path = dir / "thesis_laps.csv";
  write_lines(path, lines);
  const std::string error = read_error(path);
  EXPECT_TRUE(contains(error, path.string() + ":1: missing column 'speed_cm_s'")) << error;
}

// text where gen050's speed should be fails on line 4, column 6
TEST(LapLog, TextInANumberNamesLineAndColumn) {
  const fs::path dir = test_dir("text_in_number");
  std::vector<std::string> lines = read_lines(kThesisLaps);
  std::vector<std::string> f = split(lines[3]);
  ASSERT_EQ(f[5], "35.45");
  f[5] = "fast";
  lines[3] = join(f);
  const fs::path path = dir / "thesis_laps.csv";
  write_lines(path, lines);
  const std::string error = read_error(path);
  EXPECT_TRUE(contains(error, path.string() + ":4: column 6 (speed_cm_s): 'fast' is not a number"))
      << error;
}

// a gene with trailing text ("13.164x") is not a number either
TEST(LapLog, TrailingTextInAGeneIsRejected) {
  const fs::path dir = test_dir("trailing_text");
  std::vector<std::string> lines = read_lines(kThesisLaps);
  std::vector<std::string> f = split(lines[1]);
  f[15] += "x";  // g10
  lines[1] = join(f);
  const fs::path path = dir / "thesis_laps.csv";
  write_lines(path, lines);
  const std::string error = read_error(path);
  EXPECT_TRUE(contains(error, ":2: column 16 (g10): '13.164x' is not a number")) << error;
}

// a row missing its last field fails naming the first missing column (26, g20)
TEST(LapLog, ShortRowNamesTheMissingColumn) {
  const fs::path dir = test_dir("short_row");
  std::vector<std::string> lines = read_lines(kThesisLaps);
  std::vector<std::string> f = split(lines[2]);
  f.pop_back();
  lines[2] = join(f);
  const fs::path path = dir / "thesis_laps.csv";
  write_lines(path, lines);
  const std::string error = read_error(path);
  EXPECT_TRUE(contains(error, path.string() + ":3: column 26 (g20): missing")) << error;
}

// a row with one field too many fails naming column 27
TEST(LapLog, LongRowNamesTheExtraColumn) {
  const fs::path dir = test_dir("long_row");
  std::vector<std::string> lines = read_lines(kThesisLaps);
  lines[4] += ",1.0";
  const fs::path path = dir / "thesis_laps.csv";
  write_lines(path, lines);
  const std::string error = read_error(path);
  EXPECT_TRUE(contains(error, path.string() + ":5: column 27: unexpected field '1.0'")) << error;
}

// unknown columns, duplicate ids, blank lines, bad statuses are errors, not skipped
TEST(LapLog, OtherMalformationsAreErrors) {
  const fs::path dir = test_dir("other");
  const std::vector<std::string> base = read_lines(kThesisLaps);

  std::vector<std::string> lines = base;
  lines[0] += ",note";
  for (std::size_t i = 1; i < lines.size(); ++i) lines[i] += ",x";
  write_lines(dir / "unknown.csv", lines);
  EXPECT_TRUE(contains(read_error(dir / "unknown.csv"), ":1: column 27 (note): unknown column"));

  lines = base;
  lines[3] = lines[1];
  write_lines(dir / "duplicate.csv", lines);
  EXPECT_TRUE(contains(read_error(dir / "duplicate.csv"),
                       ":4: column 2 (trial_id): 'thesis-gen002' already used on line 2"));

  lines = base;
  lines.insert(lines.begin() + 2, "");
  write_lines(dir / "blank.csv", lines);
  EXPECT_TRUE(contains(read_error(dir / "blank.csv"), ":3: empty line"));

  lines = base;
  lines[0] += ",status";
  lines[1] += ",walked";
  for (std::size_t i = 2; i < lines.size(); ++i) lines[i] += ",ok";
  write_lines(dir / "status.csv", lines);
  EXPECT_TRUE(contains(read_error(dir / "status.csv"), ":2: column 27 (status): 'walked'"));

  EXPECT_TRUE(contains(read_error(dir / "absent.csv"), "cannot open"));
}

// rich rows: laps beyond the lap-time columns, a time after the last lap, a speed that
// disagrees with the lap times, and a telemetry file that is not there all fail by column
TEST(LapLog, RichFormatConsistencyIsChecked) {
  const fs::path dir = test_dir("rich_rules");
  LapLog log;
  log.lap_columns = 2;
  log.rows.push_back(make_row("a", TrialStatus::kOk, {5.0, 5.1}));
  write_lap_log(dir / "good.csv", log);
  const std::vector<std::string> good = read_lines(dir / "good.csv");
  ASSERT_EQ(good.size(), 2u);
  const std::vector<std::string> header = split(good[0]);
  auto column_of = [&](const std::string& name) {
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] == name) return c;
    }
    ADD_FAILURE() << name;
    return std::size_t{0};
  };
  auto corrupt = [&](const std::string& file, const std::string& column, const std::string& v) {
    std::vector<std::string> f = split(good[1]);
    f.resize(header.size());
    f[column_of(column)] = v;
    write_lines(dir / file, {good[0], join(f)});
    return read_error(dir / file);
  };
  const std::string laps_col = std::to_string(column_of("laps") + 1);
  EXPECT_TRUE(contains(corrupt("laps.csv", "laps", "3"),
                       ":2: column " + laps_col + " (laps): 3 but the log has 2 lap-time columns"));
  EXPECT_TRUE(contains(corrupt("extra_time.csv", "laps", "1"), "(lap2_s): '5.1' but laps is 1"));
  EXPECT_TRUE(contains(corrupt("speed.csv", "speed_cm_s", "50"),
                       "(speed_cm_s): 50 disagrees with the lap times"));
  EXPECT_TRUE(contains(corrupt("missing_time.csv", "lap1_s", ""), "(lap1_s): empty but laps is 2"));
  const std::string telemetry_error = corrupt("telemetry.csv", "telemetry", "t/a.csv");
  EXPECT_TRUE(contains(telemetry_error, ":2: column " + std::to_string(column_of("telemetry") + 1) +
                                            " (telemetry): file 't/a.csv' not found"))
      << telemetry_error;
  EXPECT_TRUE(contains(corrupt("aborted.csv", "status", "aborted"),
                       "(abort_reason): empty with status aborted"));
}

// the rich format written and read back gives the same rows, fields with commas and quotes
// included, and numbers to the last bit
TEST(LapLog, RichFormatRoundTrips) {
  const fs::path dir = test_dir("round_trip");
  fs::create_directories(dir / "telemetry");
  std::ofstream(dir / "telemetry" / "b.csv") << "placeholder\n";

  LapLog log;
  log.lap_columns = 2;
  LapLogRow ok = make_row("trial-a", TrialStatus::kOk, {4.993, 5.0123456789});
  ok.telemetry = "telemetry/b.csv";
  LapLogRow fell = make_row("trial-b", TrialStatus::kFell, {5.2});
  fell.abort_reason = "fell in lap 2";
  LapLogRow aborted = make_row("trial \"c\", retried", TrialStatus::kAborted, {});
  aborted.abort_reason = "connection lost: no reply in 2 s, \"motors off\" sent";
  aborted.speed_cm_s = std::nullopt;
  log.rows = {ok, fell, aborted};
  const fs::path path = dir / "laps.csv";
  write_lap_log(path, log);
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));

  const LapLog back = read_lap_log(path);
  EXPECT_EQ(back.format, LapLogFormat::kRich);
  EXPECT_EQ(back.lap_columns, 2);
  ASSERT_EQ(back.rows.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const LapLogRow& a = log.rows[i];
    const LapLogRow& b = back.rows[i];
    EXPECT_EQ(a.robot, b.robot);
    EXPECT_EQ(a.trial_id, b.trial_id);
    EXPECT_EQ(a.generation, b.generation);
    EXPECT_EQ(a.laps, b.laps);
    EXPECT_EQ(a.lap_distance_m, b.lap_distance_m);
    EXPECT_EQ(a.speed_cm_s, b.speed_cm_s);
    EXPECT_EQ(a.genes, b.genes);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.abort_reason, b.abort_reason);
    EXPECT_EQ(a.lap_times_s, b.lap_times_s);
    EXPECT_EQ(a.telemetry, b.telemetry);
  }
  EXPECT_EQ(back.telemetry_path(back.rows[0]), fs::absolute(dir / "telemetry" / "b.csv"));
  EXPECT_EQ(split(read_lines(path)[0]), split(rich_lap_log_header(2)));
}

// The battery's charge at connect and at the stop round-trips, empty stays empty, and a charge
// outside 0..1 is an error naming the file, line and column.
TEST(LapLog, BatteryLevelsRoundTripAndAreChecked) {
  const fs::path dir = test_dir("battery");
  LapLog log;
  log.lap_columns = 2;
  LapLogRow row = measured_row("charged");
  row.battery_start = 0.84;
  row.battery_end = 0.81;
  LapLogRow unread = row;
  unread.trial_id = "unread";
  unread.battery_start.reset();
  unread.battery_end.reset();
  log.rows = {row, unread};
  const fs::path path = dir / "laps.csv";
  write_lap_log(path, log);
  const LapLog back = read_lap_log(path);
  ASSERT_EQ(back.rows.size(), 2u);
  EXPECT_EQ(back.rows[0].battery_start, 0.84);
  EXPECT_EQ(back.rows[0].battery_end, 0.81);
  EXPECT_FALSE(back.rows[1].battery_start.has_value());
  EXPECT_FALSE(back.rows[1].battery_end.has_value());

  std::vector<std::string> lines = read_lines(path);
  const std::size_t at = lines[1].find(",0.84,");
  ASSERT_NE(at, std::string::npos);
  lines[1].replace(at, 6, ",1.5,");
  const fs::path bad = dir / "bad.csv";
  {
    std::ofstream out(bad);
    for (const std::string& l : lines) out << l << "\n";
  }
  try {
    read_lap_log(bad);
    FAIL() << "a charge of 1.5 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("battery_start"), std::string::npos) << e.what();
  }
}

// Format versions 2 and 3 log each lap's distance and its source; the speed rule then sums the
// lap distances: laps of 1.640864 and 1.531728 m in 6.5 s and 6.0 s are 25.380736 cm/s (by
// hand). The writer writes version 3.
TEST(LapLog, PerLapDistancesRoundTripWithFormatVersion) {
  const fs::path dir = test_dir("per_lap");
  LapLog log;
  log.lap_columns = 2;
  LapLogRow row = measured_row("measured");
  log.rows = {row};
  const fs::path path = dir / "laps.csv";
  write_lap_log(path, log);
  const std::vector<std::string> header = split(read_lines(path)[0]);
  EXPECT_EQ(header.front(), "format_version");
  EXPECT_EQ(split(read_lines(path)[1]).front(), "4");
  const LapLog back = read_lap_log(path);
  EXPECT_EQ(back.format_version, 4);
  ASSERT_EQ(back.rows.size(), 1u);
  EXPECT_EQ(back.rows[0].lap_distances_m, row.lap_distances_m);
  EXPECT_EQ(back.rows[0].distance_source, "geometry");

  // a speed from 1.8 m laps, not from the logged distances, breaks the rule
  LapLog wrong = log;
  wrong.rows[0].speed_cm_s = 100.0 * 3.6 / 12.5;
  EXPECT_THROW(write_lap_log(dir / "wrong.csv", wrong), std::invalid_argument);
  // a lap distance that is not the mean of the laps' breaks it too
  LapLog bad_mean = log;
  bad_mean.rows[0].lap_distance_m = 1.8;
  EXPECT_THROW(write_lap_log(dir / "bad_mean.csv", bad_mean), std::invalid_argument);
  // so does an unknown source
  LapLog bad_source = log;
  bad_source.rows[0].distance_source = "guess";
  EXPECT_THROW(write_lap_log(dir / "bad_source.csv", bad_source), std::invalid_argument);
}

// the minimal columns' header and a row of them: `lead` for robot..speed_cm_s, every gene 1
std::pair<std::string, std::string> minimal_columns_and_fields(const std::string& lead) {
  std::string header = "robot,trial_id,generation,laps,lap_distance_m,speed_cm_s";
  std::string values = lead;
  for (int g = 1; g <= 20; ++g) {
    header += g < 10 ? ",g0" + std::to_string(g) : ",g" + std::to_string(g);
    values += ",1";
  }
  return {header, values};
}

// the header of an older rich log and its row `id` without the leading format_version value:
// a completed trial of laps 1.640864 and 1.531728 m from geometry in 6.5 s and 6 s, with
// `protocol_columns` and `protocol_values` (each empty or starting with a comma) after
// distance_source
std::pair<std::string, std::string> two_lap_rich_row(const std::string& id,
                                                     const std::string& protocol_columns,
                                                     const std::string& protocol_values) {
  auto [header, values] = minimal_columns_and_fields("ERS-7," + id + ",0,2,1.586296,25.380736");
  header = "format_version," + header +
           ",status,abort_reason,lap1_s,lap2_s,lap1_m,lap2_m,distance_source" + protocol_columns +
           ",telemetry";
  values += ",ok,,6.5,6,1.640864,1.531728,geometry" + protocol_values + ",";
  return {header, values};
}

// A rich log written before format version 2 (no format_version, no lap distances) still reads,
// as version 1 with 1.8 m laps.
TEST(LapLog, VersionOneRichLogStillReads) {
  const fs::path dir = test_dir("version_one");
  const auto [header, values] = minimal_columns_and_fields("ERS-7,old,0,2,1.8,30");
  write_lines(dir / "old.csv",
              {header + ",status,abort_reason,lap1_s,lap2_s,telemetry", values + ",ok,,6,6,"});
  const LapLog log = read_lap_log(dir / "old.csv");
  EXPECT_EQ(log.format_version, 1);
  ASSERT_EQ(log.rows.size(), 1u);
  EXPECT_TRUE(log.rows[0].lap_distances_m.empty());
  EXPECT_EQ(log.rows[0].lap_distance_m, 1.8);
  // a version this wearlab does not know is named
  write_lines(dir / "future.csv", {"format_version," + header +
                                       ",status,abort_reason,lap1_s,"
                                       "lap2_s,lap1_m,lap2_m,distance_source,telemetry",
                                   "5," + values + ",ok,,6,6,1.8,1.8,geometry,"});
  EXPECT_TRUE(
      contains(read_error(dir / "future.csv"), "(format_version): '5' (expected 2, 3 or 4"));
}

// A version-2 log (per-lap distances, no protocol columns) still reads, with no protocol
// settings; a row claiming version 3 in it is named, since its header has no protocol columns.
TEST(LapLog, VersionTwoLogStillReads) {
  const fs::path dir = test_dir("version_two");
  const auto [header, values] = two_lap_rich_row("v2", "", "");
  write_lines(dir / "v2.csv", {header, "2," + values});
  const LapLog log = read_lap_log(dir / "v2.csv");
  EXPECT_EQ(log.format_version, 2);
  ASSERT_EQ(log.rows.size(), 1u);
  EXPECT_FALSE(log.rows[0].protocol.has_value());
  EXPECT_EQ(log.rows[0].lap_distances_m, (std::vector<double>{1.640864, 1.531728}));
  write_lines(dir / "mixed.csv", {header, "3," + values});
  EXPECT_TRUE(contains(read_error(dir / "mixed.csv"),
                       "(format_version): '3' (expected 2: the header has no protocol columns)"));
  // and a version-2 log takes no new rows: the appender writes version 4 only
  EXPECT_THROW(LapLogAppender(dir / "v2.csv", 2), std::invalid_argument);
}

// A protocol's six logged settings put into another protocol give it those settings and
// leave its own others (laps, stand time) as they were.
TEST(LapLog, LoggedProtocolCarriesItsSixSettingsAndNoOther) {
  TrialProtocol walked;
  walked.course.box_gap_m = 2.0;
  walked.course.start_gap_m = 0.3;
  walked.turn_rad_per_cycle = 0.35;
  walked.turn_efficiency = 0.8;
  walked.steering_trim_rad_per_cycle = -0.01;
  walked.vision = false;
  walked.laps = 3;
  EXPECT_EQ(logged_protocol(walked), (LoggedProtocol{2.0, 0.3, 0.35, 0.8, -0.01, false}));
  TrialProtocol replay;
  replay.stand_s = 2.0;
  apply_logged_protocol(logged_protocol(walked), replay);
  EXPECT_EQ(replay.course.box_gap_m, 2.0);
  EXPECT_EQ(replay.course.start_gap_m, 0.3);
  EXPECT_EQ(replay.turn_rad_per_cycle, 0.35);
  EXPECT_EQ(replay.turn_efficiency, 0.8);
  EXPECT_EQ(replay.steering_trim_rad_per_cycle, -0.01);
  EXPECT_FALSE(replay.vision);
  EXPECT_EQ(replay.laps, TrialProtocol{}.laps);
  EXPECT_EQ(replay.stand_s, 2.0);
}

// Format version 4 logs the protocol settings a trial was walked with: they round-trip, a row
// without them stays without; a setting no trial can be walked with, a row with only some of
// them, a vision other than 1 or 0, and a header with only some of the columns are errors
// naming the file, line or column.
TEST(LapLog, ProtocolSettingsRoundTripAndAreChecked) {
  const fs::path dir = test_dir("protocol");
  LapLog log;
  log.lap_columns = 2;
  LapLogRow walked = measured_row("walked");
  walked.protocol = LoggedProtocol{2.0, 0.3, 0.35, 0.8, -0.01, true};
  LapLogRow unrecorded = measured_row("unrecorded");
  LapLogRow blind = measured_row("blind");
  blind.protocol = LoggedProtocol{2.2, 0.2, 0.2, 0.7, 0.02, false};
  log.rows = {walked, unrecorded, blind};
  const fs::path path = dir / "laps.csv";
  write_lap_log(path, log);
  const LapLog back = read_lap_log(path);
  EXPECT_EQ(back.format_version, 4);
  ASSERT_EQ(back.rows.size(), 3u);
  EXPECT_EQ(back.rows[0].protocol, walked.protocol);
  EXPECT_FALSE(back.rows[1].protocol.has_value());
  EXPECT_EQ(back.rows[2].protocol, blind.protocol);
  const std::vector<std::string> header = split(read_lines(path)[0]);
  const auto at = std::find(header.begin(), header.end(), "box_gap_m");
  ASSERT_NE(at, header.end());
  EXPECT_EQ(std::vector<std::string>(at, at + 6),
            (std::vector<std::string>{"box_gap_m", "start_gap_m", "turn_rad_per_cycle",
                                      "turn_efficiency", "steering_trim_rad_per_cycle", "vision"}));
  EXPECT_EQ(*(at - 1), "distance_source");
  const std::size_t vision = static_cast<std::size_t>(at - header.begin()) + 5;
  EXPECT_EQ(split(read_lines(path)[1])[vision], "1");
  EXPECT_EQ(split(read_lines(path)[3])[vision], "0");

  LapLog stalled = log;
  stalled.rows[0].protocol->turn_efficiency = 0.0;
  try {
    write_lap_log(dir / "stalled.csv", stalled);
    FAIL() << "a turn efficiency of 0 was written";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(contains(e.what(), "turn_efficiency: 0 (expected a ratio > 0)")) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "stalled.csv"));

  // line 2 with its start gap emptied: the other four are filled
  std::vector<std::string> lines = read_lines(path);
  std::vector<std::string> fields = split(lines[1]);
  fields.resize(header.size());  // split drops the empty telemetry field at the end
  const std::size_t start_gap = static_cast<std::size_t>(at - header.begin()) + 1;
  fields[start_gap].clear();
  write_lines(dir / "partial.csv", {lines[0], join(fields)});
  const std::string err = read_error(dir / "partial.csv");
  EXPECT_TRUE(contains(err, "partial.csv:2: column " + std::to_string(start_gap + 1) +
                                " (start_gap_m): empty while other protocol settings are filled"))
      << err;

  // vision is a yes or a no
  fields[start_gap] = "0.3";
  fields[vision] = "2";
  write_lines(dir / "maybe.csv", {lines[0], join(fields)});
  const std::string maybe = read_error(dir / "maybe.csv");
  EXPECT_TRUE(contains(maybe, "maybe.csv:2: column " + std::to_string(vision + 1) +
                                  " (vision): 2 (expected 1: the box's bearing was read, or 0)"))
      << maybe;

  // a header with the protocol columns but the turn efficiency
  std::vector<std::string> short_header = header;
  short_header.erase(short_header.begin() + (at - header.begin()) + 3);
  write_lines(dir / "cut.csv", {join(short_header)});
  EXPECT_TRUE(contains(read_error(dir / "cut.csv"), "missing column 'turn_efficiency'"));
}

// A version-3 log (the protocol columns without vision) still reads, its rows walked with
// vision, as the driver walked them by default; a row claiming version 4 in it is named, and
// vision without the other protocol columns is an error.
TEST(LapLog, VersionThreeLogStillReadsAsWalkedWithVision) {
  const fs::path dir = test_dir("version_three");
  const auto [header, values] = two_lap_rich_row(
      "v3", ",box_gap_m,start_gap_m,turn_rad_per_cycle,turn_efficiency,steering_trim_rad_per_cycle",
      ",2.2,0.2,0.2,0.7,0.02");
  write_lines(dir / "v3.csv", {header, "3," + values});
  const LapLog log = read_lap_log(dir / "v3.csv");
  EXPECT_EQ(log.format_version, 3);
  ASSERT_EQ(log.rows.size(), 1u);
  EXPECT_EQ(log.rows[0].protocol, (LoggedProtocol{2.2, 0.2, 0.2, 0.7, 0.02, true}));
  write_lines(dir / "mixed.csv", {header, "4," + values});
  EXPECT_TRUE(contains(read_error(dir / "mixed.csv"),
                       "(format_version): '4' (expected 3: the header has the protocol columns "
                       "without vision)"));
  auto [bare_header, bare_values] = minimal_columns_and_fields("ERS-7,bare,0,2,1.8,30");
  write_lines(dir / "bare.csv",
              {"format_version," + bare_header + ",status,abort_reason,lap1_s,lap2_s,vision",
               "4," + bare_values + ",ok,,6,6,1"});
  EXPECT_TRUE(contains(read_error(dir / "bare.csv"), "missing column 'box_gap_m'"));
  EXPECT_THROW(LapLogAppender(dir / "v3.csv", 2), std::invalid_argument);
}

// a write that fails validation leaves the previous file as it was
TEST(LapLog, FailedWriteKeepsThePreviousFile) {
  const fs::path dir = test_dir("failed_write");
  const fs::path path = dir / "laps.csv";
  LapLog log;
  log.rows.push_back(make_row("a", TrialStatus::kOk, {5.0, 5.0}));
  write_lap_log(path, log);
  LapLog bad = log;
  bad.rows.push_back(make_row("b", TrialStatus::kAborted, {}));  // no abort reason
  EXPECT_THROW(write_lap_log(path, bad), std::invalid_argument);
  EXPECT_EQ(read_lap_log(path).rows.size(), 1u);
}

// rows appended one by one survive reopening; a duplicate id or a different layout is refused
TEST(LapLog, AppenderAddsRowsAcrossSessions) {
  const fs::path dir = test_dir("appender");
  const fs::path path = dir / "laps.csv";
  {
    LapLogAppender out(path, 2);
    out.append(make_row("a", TrialStatus::kOk, {5.0, 5.5}));
    EXPECT_EQ(read_lap_log(path).rows.size(), 1u);  // on disk before the next trial
    out.append(make_row("b", TrialStatus::kFell, {6.0}));
    EXPECT_THROW(out.append(make_row("a", TrialStatus::kOk, {5.0, 5.5})), std::invalid_argument);
    EXPECT_THROW(out.append(make_row("c", TrialStatus::kOk, {5.0, 5.5, 5.0})),
                 std::invalid_argument);
  }
  {
    LapLogAppender out(path, 2);
    out.append(make_row("c", TrialStatus::kOk, {4.0, 4.5}));
  }
  const LapLog log = read_lap_log(path);
  ASSERT_EQ(log.rows.size(), 3u);
  EXPECT_EQ(log.rows[2].trial_id, "c");
  EXPECT_EQ(log.rows[2].line, 4);
  EXPECT_EQ(log.rows[1].status, TrialStatus::kFell);
  EXPECT_THROW(LapLogAppender(path, 3), std::invalid_argument);
  EXPECT_THROW(LapLogAppender(kThesisLaps, 2), std::invalid_argument);
}

// telemetry written and read back is identical, including the empty IR cells of frames in
// which a sensor was not sampled
TEST(Telemetry, RoundTripsWithOptionalColumns) {
  const fs::path dir = test_dir("telemetry_round_trip");
  Telemetry t;
  t.has_targets = true;
  t.has_paws = true;
  t.has_ir_near = true;
  t.has_ir_far = true;
  for (int i = 0; i < 5; ++i) {
    TelemetryFrame f;
    f.time_s = 0.008 * i;
    for (int j = 0; j < wear::kServoCount; ++j) {
      f.joint_rad[static_cast<std::size_t>(j)] = 0.01 * i - 0.1 * j;
      f.duty[static_cast<std::size_t>(j)] = std::sin(0.3 * (i + j));
      f.target_rad[static_cast<std::size_t>(j)] = 0.011 * i - 0.1 * j;
    }
    f.accel_m_s2 = {0.1 * i, -0.2, -9.81};
    f.paw_contact = {i % 2 == 0, true, false, i % 3 == 0};
    f.ir_near_m = i % 2 == 0 ? 0.25 + 0.001 * i : std::numeric_limits<double>::quiet_NaN();
    f.ir_far_m = i % 2 == 1 ? 0.9 : std::numeric_limits<double>::quiet_NaN();
    t.frames.push_back(f);
  }
  const fs::path path = dir / "trial.csv";
  write_telemetry(path, t);
  const Telemetry back = read_telemetry(path);
  EXPECT_TRUE(back.has_targets);
  EXPECT_TRUE(back.has_paws);
  EXPECT_TRUE(back.has_ir_near);
  EXPECT_TRUE(back.has_ir_far);
  EXPECT_FALSE(back.has_ir_chest);
  ASSERT_EQ(back.frames.size(), t.frames.size());
  for (std::size_t i = 0; i < t.frames.size(); ++i) {
    const TelemetryFrame& a = t.frames[i];
    const TelemetryFrame& b = back.frames[i];
    EXPECT_EQ(a.time_s, b.time_s);
    EXPECT_EQ(a.joint_rad, b.joint_rad);
    EXPECT_EQ(a.duty, b.duty);
    EXPECT_EQ(a.target_rad, b.target_rad);
    EXPECT_EQ(a.accel_m_s2, b.accel_m_s2);
    EXPECT_EQ(a.paw_contact, b.paw_contact);
    EXPECT_EQ(std::isnan(a.ir_near_m), std::isnan(b.ir_near_m));
    if (!std::isnan(a.ir_near_m)) {
      EXPECT_EQ(a.ir_near_m, b.ir_near_m);
    }
    EXPECT_EQ(std::isnan(a.ir_far_m), std::isnan(b.ir_far_m));
    EXPECT_TRUE(std::isnan(b.ir_chest_m));
  }
  EXPECT_EQ(wear::kServoNames[4], "legRF2");
}

// a duty outside [-1, 1] and a time that goes backwards fail naming line and column
TEST(Telemetry, BadFramesNameLineAndColumn) {
  const fs::path dir = test_dir("telemetry_bad");
  Telemetry t;
  for (int i = 0; i < 3; ++i) {
    TelemetryFrame f;
    f.time_s = 0.008 * i;
    t.frames.push_back(f);
  }
  const fs::path path = dir / "trial.csv";
  write_telemetry(path, t);
  std::vector<std::string> lines = read_lines(path);
  ASSERT_EQ(lines.size(), 4u);
  std::vector<std::string> f = split(lines[2]);
  f[13] = "1.5";  // legLF1_duty
  write_lines(dir / "duty.csv", {lines[0], lines[1], join(f), lines[3]});
  try {
    read_telemetry(dir / "duty.csv");
    FAIL() << "duty 1.5 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(contains(e.what(), ":3: column 14 (legLF1_duty): 1.5")) << e.what();
  }
  write_lines(dir / "time.csv", {lines[0], lines[2], lines[1]});
  try {
    read_telemetry(dir / "time.csv");
    FAIL() << "decreasing time accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(contains(e.what(), ":3: column 1 (time_s)")) << e.what();
  }
  std::vector<std::string> header = split(lines[0]);
  header.pop_back();  // accel_z_m_s2
  std::vector<std::string> row = split(lines[1]);
  row.pop_back();
  write_lines(dir / "no_accel.csv", {join(header), join(row)});
  EXPECT_THROW(read_telemetry(dir / "no_accel.csv"), std::invalid_argument);
}

}  // namespace
}  // namespace wearlab::aibo
