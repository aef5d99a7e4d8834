#include "aibo/validation/validation.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <thread>

#include "wear/servo_bank.h"

namespace wearlab::aibo {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void require_no_nan(std::span<const double> values, const char* what) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (std::isnan(values[i])) {
      throw std::invalid_argument(std::string(what) + ": value " + std::to_string(i) +
                                  " is NaN (expected a number)");
    }
  }
}

// runs task(i) for i in [0, n) on up to `jobs` threads; each result lands in its own slot,
// so the outcome does not depend on the thread count. The first failing index's exception
// is rethrown.
template <typename Task>
void run_parallel(int n, int jobs, const Task& task) {
  const int threads = std::clamp(jobs, 1, std::max(n, 1));
  if (threads == 1) {
    for (int i = 0; i < n; ++i) task(i);
    return;
  }
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n));
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i = next++; i < n; i = next++) {
      try {
        task(i);
      } catch (...) {
        errors[static_cast<std::size_t>(i)] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

GaitGenes genes_of(const LapLogRow& row) {
  GeneVector values;
  for (int g = 0; g < kGeneCount; ++g) values[g] = row.genes[static_cast<std::size_t>(g)];
  return GaitGenes(values);
}

// one nominal trial of a row on a new robot; the trace only when asked for
TrialResult walk_row(const SimulatedRobotModel& robot, const LapLogRow& row,
                     LapDistanceReading reading, std::vector<TraceFrame>* trace) {
  wear::ServoBank bank(robot.servo_table());
  return run_trial(robot, genes_of(row), replay_protocol(row, reading), TrialConditions{}, bank,
                   WearFeedback::kOn, trace);
}

}  // namespace

std::vector<double> midranks(std::span<const double> values) {
  require_no_nan(values, "midranks");
  const std::size_t n = values.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<double> ranks(n);
  // a run of equal values at sorted positions [begin, end) shares the rank (begin + end + 1) / 2
  for (std::size_t begin = 0; begin < n;) {
    std::size_t end = begin + 1;
    while (end < n && values[order[end]] == values[order[begin]]) ++end;
    const double rank = 0.5 * static_cast<double>(begin + end + 1);
    for (std::size_t k = begin; k < end; ++k) ranks[order[k]] = rank;
    begin = end;
  }
  return ranks;
}

double spearman_correlation(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) {
    throw std::invalid_argument("spearman_correlation: " + std::to_string(x.size()) + " and " +
                                std::to_string(y.size()) + " values (expected equal sizes)");
  }
  const std::vector<double> rx = midranks(x);
  const std::vector<double> ry = midranks(y);
  const std::size_t n = rx.size();
  if (n < 2) return kNaN;
  const double mean = 0.5 * static_cast<double>(n + 1);  // the mean of any n midranks
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (rx[i] - mean) * (ry[i] - mean);
    sxx += (rx[i] - mean) * (rx[i] - mean);
    syy += (ry[i] - mean) * (ry[i] - mean);
  }
  if (sxx == 0.0 || syy == 0.0) return kNaN;
  return sxy / std::sqrt(sxx * syy);
}

SpeedErrorStats speed_error_stats(std::span<const double> real_cm_s,
                                  std::span<const double> simulated_cm_s) {
  if (real_cm_s.size() != simulated_cm_s.size()) {
    throw std::invalid_argument("speed_error_stats: " + std::to_string(real_cm_s.size()) +
                                " real and " + std::to_string(simulated_cm_s.size()) +
                                " simulated speeds (expected equal sizes)");
  }
  for (std::size_t i = 0; i < real_cm_s.size(); ++i) {
    if (!std::isfinite(real_cm_s[i]) || !std::isfinite(simulated_cm_s[i])) {
      throw std::invalid_argument("speed_error_stats: trial " + std::to_string(i) +
                                  " has a non-finite speed (expected finite cm/s)");
    }
  }
  SpeedErrorStats s;
  s.count = static_cast<int>(real_cm_s.size());
  if (s.count == 0) {
    s.mae_cm_s = s.bias_cm_s = s.rmse_cm_s = s.spearman = kNaN;
    return s;
  }
  double abs_sum = 0.0, sum = 0.0, square_sum = 0.0;
  for (std::size_t i = 0; i < real_cm_s.size(); ++i) {
    const double e = simulated_cm_s[i] - real_cm_s[i];
    abs_sum += std::abs(e);
    sum += e;
    square_sum += e * e;
  }
  s.mae_cm_s = abs_sum / s.count;
  s.bias_cm_s = sum / s.count;
  s.rmse_cm_s = std::sqrt(square_sum / s.count);
  s.spearman = spearman_correlation(real_cm_s, simulated_cm_s);
  return s;
}

JointAngleComparison compare_joint_angles(const Telemetry& logged,
                                          const std::vector<TraceFrame>& simulated) {
  for (std::size_t i = 1; i < simulated.size(); ++i) {
    if (!(simulated[i].time_s > simulated[i - 1].time_s)) {
      throw std::invalid_argument("compare_joint_angles: trace frame " + std::to_string(i) +
                                  " at " + std::to_string(simulated[i].time_s) +
                                  " s does not follow the previous one (expected increasing time)");
    }
  }
  JointAngleComparison c;
  wear::PerServo<double> square_sum{};
  for (const TelemetryFrame& f : logged.frames) {
    if (simulated.empty() || f.time_s < simulated.front().time_s ||
        f.time_s > simulated.back().time_s) {
      ++c.frames_outside;
      continue;
    }
    // the first simulated frame at or after f, and the weight of the one before it
    const auto after = std::lower_bound(simulated.begin(), simulated.end(), f.time_s,
                                        [](const TraceFrame& s, double t) { return s.time_s < t; });
    const TraceFrame& b = *after;
    const TraceFrame& a = after == simulated.begin() ? b : *(after - 1);
    const double w = b.time_s > a.time_s ? (f.time_s - a.time_s) / (b.time_s - a.time_s) : 1.0;
    for (int j = 0; j < wear::kServoCount; ++j) {
      const double sim = (1.0 - w) * a.joint_rad[j] + w * b.joint_rad[j];
      const double e = sim - f.joint_rad[j];
      square_sum[j] += e * e;
    }
    ++c.frames;
  }
  for (int j = 0; j < wear::kServoCount; ++j) {
    c.rms_error_rad[j] = c.frames > 0 ? std::sqrt(square_sum[j] / c.frames) : kNaN;
  }
  return c;
}

std::string_view to_string(LapDistanceReading reading) {
  return reading == LapDistanceReading::kNominal ? "nominal" : "walked";
}

LapDistanceReading parse_lap_distance_reading(std::string_view text) {
  if (text == "nominal") return LapDistanceReading::kNominal;
  if (text == "walked") return LapDistanceReading::kWalked;
  throw std::invalid_argument("lap distance reading '" + std::string(text) +
                              "': expected nominal or walked");
}

TrialProtocol replay_protocol(const LapLogRow& row, LapDistanceReading reading) {
  if (row.laps < 1) {
    throw std::invalid_argument("lap log line " + std::to_string(row.line) + ": trial '" +
                                row.trial_id + "' has laps = " + std::to_string(row.laps) +
                                " (expected at least 1 to replay it)");
  }
  TrialProtocol protocol;
  protocol.laps = row.laps;
  // the settings the trial was walked with, when the log recorded them (format version 3)
  if (row.protocol) apply_logged_protocol(*row.protocol, protocol);
  // the logged first lap when the log has per-lap distances (later laps depend on how far the
  // robot coasted past each stop, which the replay walks itself); else the thesis's course, or
  // one whose laps average the row's distance
  if (!row.lap_distances_m.empty()) {
    protocol.course = course_for_mean_lap_distance(protocol.course, 1, row.lap_distances_m[0]);
  } else if (reading == LapDistanceReading::kWalked) {
    protocol.course = course_for_mean_lap_distance(protocol.course, row.laps, row.lap_distance_m);
  }
  try {
    validate_protocol(protocol);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("lap log line " + std::to_string(row.line) + ": trial '" +
                                row.trial_id + "' cannot be replayed: " + e.what());
  }
  return protocol;
}

double replay_speed_cm_s(const LapLogRow& row, const TrialResult& result,
                         LapDistanceReading reading) {
  if (!row.lap_distances_m.empty() || reading == LapDistanceReading::kWalked) {
    return result.speed_cm_s;
  }
  double time_s = 0.0;
  for (double t : result.lap_times_s) time_s += t;
  if (result.lap_times_s.empty() || time_s <= 0.0) return 0.0;
  return 100.0 * static_cast<double>(result.lap_times_s.size()) * row.lap_distance_m / time_s;
}

bool is_replayable(const LapLogRow& row, std::string* why_not) {
  if (row.status == TrialStatus::kOk && row.speed_cm_s && row.laps >= 1) return true;
  if (why_not != nullptr) {
    *why_not = row.status == TrialStatus::kOk
                   ? "no speed over complete laps"
                   : "logged status " + to_string(row.status) + ": no speed over complete laps";
  }
  return false;
}

TrialReplay replay_row(const SimulatedRobotModel& robot, const LapLog& log, const LapLogRow& row,
                       LapDistanceReading reading) {
  TrialReplay r;
  r.trial_id = row.trial_id;
  r.line = row.line;
  r.generation = row.generation;
  r.status = row.status;
  r.laps = row.laps;
  r.lap_distance_m = row.lap_distance_m;
  r.real_speed_cm_s = row.speed_cm_s;
  if (!is_replayable(row, &r.note)) return r;

  // the telemetry is read before the trial, so a malformed file costs no simulation
  std::optional<Telemetry> telemetry;
  if (!row.telemetry.empty()) telemetry = read_telemetry(log.telemetry_path(row));
  std::vector<TraceFrame> trace;
  const TrialResult result = walk_row(robot, row, reading, telemetry ? &trace : nullptr);
  r.replayed = true;
  r.sim_speed_cm_s = replay_speed_cm_s(row, result, reading);
  r.error_cm_s = r.sim_speed_cm_s - *row.speed_cm_s;
  r.sim_laps_completed = result.laps_completed;
  r.sim_end_reason = trial_end_reason_name(result.end_reason);
  if (telemetry) r.joints = compare_joint_angles(*telemetry, trace);
  return r;
}

ValidationReport validate_lap_log(const SimulatedRobotModel& robot, const LapLog& log, int jobs,
                                  LapDistanceReading reading) {
  ValidationReport report;
  report.params = robot.params();
  report.lap_distance = reading;
  report.trials.resize(log.rows.size());
  run_parallel(static_cast<int>(log.rows.size()), jobs, [&](int i) {
    report.trials[static_cast<std::size_t>(i)] =
        replay_row(robot, log, log.rows[static_cast<std::size_t>(i)], reading);
  });
  std::vector<double> real, sim;
  for (const TrialReplay& t : report.trials) {
    if (!t.replayed) continue;
    real.push_back(*t.real_speed_cm_s);
    sim.push_back(t.sim_speed_cm_s);
  }
  report.stats = speed_error_stats(real, sim);
  return report;
}

std::vector<double> replay_speeds(const SimulatedRobotModel& robot, const LapLog& log,
                                  std::span<const int> rows, int jobs, LapDistanceReading reading) {
  for (int i : rows) {
    if (i < 0 || i >= static_cast<int>(log.rows.size())) {
      throw std::invalid_argument("replay_speeds: row index " + std::to_string(i) +
                                  " outside the log's " + std::to_string(log.rows.size()) +
                                  " rows");
    }
    std::string why;
    if (!is_replayable(log.rows[static_cast<std::size_t>(i)], &why)) {
      const LapLogRow& row = log.rows[static_cast<std::size_t>(i)];
      throw std::invalid_argument(log.path.string() + ":" + std::to_string(row.line) + ": trial '" +
                                  row.trial_id + "' cannot be replayed (" + why + ")");
    }
  }
  std::vector<double> speeds(rows.size());
  run_parallel(static_cast<int>(rows.size()), jobs, [&](int k) {
    const LapLogRow& row = log.rows[static_cast<std::size_t>(rows[static_cast<std::size_t>(k)])];
    speeds[static_cast<std::size_t>(k)] =
        replay_speed_cm_s(row, walk_row(robot, row, reading, nullptr), reading);
  });
  return speeds;
}

}  // namespace wearlab::aibo
