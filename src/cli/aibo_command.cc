// wearlab aibo: the real-robot driver (`aibo trial`) and the loopback robot (`aibo serve-sim`).
#include <atomic>
#include <csignal>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aibo/protocol/course.h"
#include "aibo/sim/live_simulation.h"
#include "aibo/sim/simulated_robot.h"
#include "aibo/sim/trial.h"
#include "aibo/urbi/robot_driver.h"
#include "aibo/urbi/urbi_server.h"
#include "aibo/validation/lap_log.h"
#include "aibo/walk/gait_genes.h"
#include "cli/commands.h"
#include "deal/random.h"

namespace wearlab::cli {
namespace {

// the operator's Ctrl-C, set by the signal handler and polled by the driver and the server
std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal flag must be lock-free");

void on_aibo_interrupt(int) {
  interrupted.store(true);
}

// installs on_aibo_interrupt for SIGINT and SIGTERM while alive; restores the old handlers after
class InterruptGuard {
 public:
  InterruptGuard() {
    interrupted.store(false);
    struct sigaction action {};
    action.sa_handler = on_aibo_interrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~InterruptGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

// the simulator behind the loopback robot
class SimulationBackend final : public aibo::UrbiRobotBackend {
 public:
  explicit SimulationBackend(aibo::LiveSimulation& simulation) : simulation_(simulation) {}
  void set_joint_target(int joint, double target_rad) override {
    simulation_.set_joint_target(joint, target_rad);
  }
  void set_motors(bool on) override { simulation_.set_motors(on); }
  void advance(double dt_s) override { simulation_.advance(dt_s); }
  aibo::SensorReadings sensors() const override { return simulation_.sensors(); }

 private:
  aibo::LiveSimulation& simulation_;
};

struct TrialCommandOptions {
  std::string host;
  int port = aibo::kUrbiPort;
  std::string genes_file;
  std::string preset;
  std::string log_file;
  std::string trial_id;
  std::string out;
  std::string name;
  std::string telemetry_dir;
  bool no_telemetry = false;
  double timeout_s = 0.5;
  double pace_s = aibo::kJointFrameS;
  // the simulated trial's protocol, so that both robots walk it with the same defaults
  aibo::TrialProtocol protocol;
  std::string pwm_attribute;
  bool no_watchdog = false;
  bool no_battery = false;
  double min_battery = 0.2;
  std::vector<double> floor_marks_m;
  bool keep_motors_on = false;
  bool json = false;
};

// the gait to walk, its generation and a name for its trial ids
struct GaitSource {
  aibo::GaitGenes genes;
  int generation = 0;
  std::string name;
};

GaitSource gait_source(const TrialCommandOptions& o) {
  const int sources = !o.genes_file.empty() + !o.log_file.empty() + !o.preset.empty();
  if (sources != 1) {
    throw std::invalid_argument(
        "give exactly one of --genes FILE, --preset NAME or --log FILE --trial-id ID");
  }
  if (!o.genes_file.empty()) {
    return {aibo::load_gait_genes_toml(o.genes_file, false), 0,
            std::filesystem::path(o.genes_file).stem().string()};
  }
  if (!o.preset.empty()) return {aibo::gait_preset(o.preset), 0, o.preset};
  if (o.trial_id.empty()) throw std::invalid_argument("--log needs --trial-id (the row to walk)");
  const aibo::LapLog log = aibo::read_lap_log(o.log_file);
  const aibo::LapLogRow& row = log.find(o.trial_id);
  aibo::GeneVector values;
  for (int g = 0; g < aibo::kGeneCount; ++g) values[g] = row.genes[g];
  return {aibo::GaitGenes(values), row.generation, row.trial_id};
}

// the trial ids already in the log at `path` (none if it does not exist yet)
std::set<std::string> logged_ids(const std::filesystem::path& path) {
  std::set<std::string> ids;
  if (!std::filesystem::exists(path) || std::filesystem::file_size(path) == 0) return ids;
  for (const auto& row : aibo::read_lap_log(path).rows) ids.insert(row.trial_id);
  return ids;
}

nlohmann::json to_json(const aibo::RobotTrialResult& r, const std::string& trial_id,
                       const std::string& telemetry) {
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : r.events) events.push_back({{"time_s", e.time_s}, {"what", e.what}});
  nlohmann::json speed = nullptr;
  if (r.speed_cm_s) speed = *r.speed_cm_s;
  return {{"trial_id", trial_id},
          {"status", aibo::to_string(r.status)},
          {"abort_reason", r.abort_reason},
          {"speed_cm_s", speed},
          {"lap_times_s", r.lap_times_s},
          {"lap_distances_m", r.lap_distances_m},
          {"frames", r.frames},
          {"frame_rate_hz", r.frame_rate_hz},
          {"wall_frame_rate_hz", r.wall_frame_rate_hz},
          {"mean_reply_latency_s", r.mean_reply_latency_s},
          {"robot_time_s", r.robot_time_s},
          {"wall_time_s", r.wall_time_s},
          {"stop_sent", r.stop_sent},
          {"stop_acknowledged", r.stop_acknowledged},
          {"ignored_robot_errors", r.ignored_robot_errors},
          {"speed_limited_frames", r.speed_limited_frames},
          {"battery_start", r.battery_start ? nlohmann::json(*r.battery_start) : nlohmann::json()},
          {"battery_end", r.battery_end ? nlohmann::json(*r.battery_end) : nlohmann::json()},
          {"standing_chest_m", r.standing_chest_m},
          {"lap_flags", r.lap_flags},
          {"unreachable_frames", r.unreachable_frames},
          {"telemetry", telemetry},
          {"events", events}};
}

void print_text(const aibo::RobotTrialResult& r, const std::string& trial_id) {
  std::cout << std::fixed << std::setprecision(2);
  std::cout << "trial " << trial_id << ": " << aibo::to_string(r.status);
  if (!r.abort_reason.empty()) std::cout << " (" << r.abort_reason << ")";
  std::cout << "\n";
  if (r.speed_cm_s) std::cout << "speed: " << *r.speed_cm_s << " cm/s\n";
  std::cout << "lap times:";
  for (double t : r.lap_times_s) std::cout << " " << std::setprecision(3) << t << " s";
  std::cout << "\n"
            << std::setprecision(1) << "link: " << r.frames << " frames, " << r.frame_rate_hz
            << " Hz on the robot's clock (the frame is 125 Hz), " << r.wall_frame_rate_hz
            << " Hz wall clock, mean reply " << std::setprecision(2)
            << 1000.0 * r.mean_reply_latency_s << " ms\n";
  std::cout << "stop: " << (r.stop_sent ? "motors off sent" : "not sent")
            << (r.stop_acknowledged ? " and acknowledged" : "") << "\n";
  if (r.battery_start) {
    std::cout << "battery: " << std::setprecision(2) << *r.battery_start << " at connect";
    if (r.battery_end) std::cout << ", " << *r.battery_end << " at the stop";
    std::cout << "\n";
  }
  if (r.speed_limited_frames > 0) {
    std::cout << "joint-speed limit: held back " << r.speed_limited_frames << " frames\n";
  }
}

// warns of each gene clamped to its safe range
void report_clamped_genes(const aibo::GaitGenes& genes, const aibo::ClampResult& clamp) {
  for (int g = 0; g < aibo::kGeneCount; ++g) {
    if (clamp.clamped[g]) {
      std::cerr << "wearlab aibo trial: gene " << aibo::gene_table()[g].id << " = "
                << genes.value(g) << " clamped to its safe range: " << clamp.genes.value(g) << "\n";
    }
  }
}

// the new row's trial id: --name, or <gait>-r<k> with the first k not in the log
std::string new_trial_id(const TrialCommandOptions& o, const GaitSource& source,
                         const std::filesystem::path& out) {
  const std::set<std::string> ids = logged_ids(out);
  std::string trial_id = o.name;
  if (trial_id.empty()) {
    for (int k = 1; trial_id.empty() || ids.count(trial_id) != 0; ++k) {
      trial_id = source.name + "-r" + std::to_string(k);
    }
  } else if (ids.count(trial_id) != 0) {
    throw std::invalid_argument(out.string() + ": trial id '" + trial_id + "' is already logged");
  }
  return trial_id;
}

// the driver's settings from the command line
aibo::RobotTrialOptions robot_trial_options(const TrialCommandOptions& o) {
  aibo::RobotTrialOptions options;
  options.host = o.host;
  options.port = o.port;
  options.protocol = o.protocol;
  options.reply_timeout_s = o.timeout_s;
  options.pace_s = o.pace_s;
  options.read_pwm = !o.pwm_attribute.empty();
  if (options.read_pwm) options.pwm_attribute = o.pwm_attribute;
  options.watchdog_s = o.no_watchdog ? 0.0 : 1.0;
  if (o.no_battery) options.battery_device.clear();
  options.min_battery = o.min_battery;
  options.motors_off_at_end = !o.keep_motors_on;
  return options;
}

// warns of doubtful laps and of robot errors the driver ignored
void report_trial_warnings(const aibo::RobotTrialResult& result) {
  for (std::size_t k = 0; k < result.lap_flags.size(); ++k) {
    if (!result.lap_flags[k].empty()) {
      std::cerr << "wearlab aibo trial: warning: lap " << k + 1 << " " << result.lap_flags[k]
                << "\n";
    }
  }
  for (const std::string& line : result.ignored_robot_errors) {
    std::cerr << "wearlab aibo trial: ignored a robot error on a tag this driver did not send: "
              << line << "\n";
  }
}

// writes the trial's telemetry into `telemetry_dir`; returns its path relative to the log's
// folder (empty when none is written)
std::string write_trial_telemetry(const TrialCommandOptions& o,
                                  const aibo::RobotTrialResult& result,
                                  const std::filesystem::path& telemetry_dir,
                                  const std::string& trial_id, const std::filesystem::path& out) {
  if (o.no_telemetry || result.telemetry.frames.empty()) return {};
  std::filesystem::create_directories(telemetry_dir);
  const std::filesystem::path file = telemetry_dir / (trial_id + ".csv");
  aibo::write_telemetry(file, result.telemetry);
  return file.lexically_relative(out.parent_path()).generic_string();
}

// `wearlab aibo trial`: checks the row's id and files before the robot moves, walks the trial,
// then logs its telemetry and the row that links it
void run_trial_command(const TrialCommandOptions& o, CommandStatus& status) {
  const GaitSource source = gait_source(o);
  const aibo::ClampResult clamp = aibo::clamp_to_safe_range(source.genes);
  report_clamped_genes(source.genes, clamp);

  const std::filesystem::path out = std::filesystem::absolute(o.out);
  const std::string trial_id = new_trial_id(o, source, out);
  const int laps = o.protocol.laps;
  if (!o.floor_marks_m.empty() && static_cast<int>(o.floor_marks_m.size()) != laps) {
    throw std::invalid_argument("--floor-marks-m: " + std::to_string(o.floor_marks_m.size()) +
                                " distances for --laps " + std::to_string(laps) +
                                " (expected one per lap)");
  }
  aibo::LapLogAppender log(out, laps);
  const std::filesystem::path telemetry_dir = o.telemetry_dir.empty()
                                                  ? out.parent_path() / "telemetry"
                                                  : std::filesystem::absolute(o.telemetry_dir);
  const aibo::RobotTrialOptions options = robot_trial_options(o);

  std::cerr << "wearlab aibo trial: " << trial_id << " on " << o.host << ":" << o.port
            << " (Ctrl-C stops the robot)\n";
  aibo::RobotTrialResult result;
  {
    InterruptGuard guard;
    result = aibo::run_robot_trial(clamp.genes, options, interrupted);
  }
  report_trial_warnings(result);

  const std::string telemetry = write_trial_telemetry(o, result, telemetry_dir, trial_id, out);
  log.append(aibo::robot_trial_row(result, clamp.genes, trial_id, source.generation,
                                   options.protocol, telemetry, o.floor_marks_m));

  if (o.json) {
    std::cout << to_json(result, trial_id, telemetry).dump(2) << "\n";
  } else {
    print_text(result, trial_id);
  }
  if (result.status == aibo::TrialStatus::kAborted) {
    std::cerr << "wearlab aibo trial: aborted: " << result.abort_reason << "\n";
    status.exit_code = 1;
  }
}

void add_trial(CLI::App& aibo, CommandStatus& status) {
  auto o = std::make_shared<TrialCommandOptions>();
  CLI::App* cmd = aibo.add_subcommand(
      "trial", "walk one gait for the two-lap protocol on an ERS-7 over URBI and log it");
  cmd->add_option("--host", o->host, "the robot's numeric IP address")->required();
  cmd->add_option("--port", o->port, "URBI port (54000)");
  cmd->add_option("--genes", o->genes_file, "genes from a TOML file ([genes] g01 = ...)");
  cmd->add_option("--preset", o->preset, "a named gait (default, thesis-gen002, ...)");
  cmd->add_option("--log", o->log_file, "genes from a row of a lap log (with --trial-id)");
  cmd->add_option("--trial-id", o->trial_id, "the lap-log row to walk");
  cmd->add_option("--out", o->out, "lap log to append the trial to (created if missing)")
      ->required();
  cmd->add_option("--name", o->name,
                  "trial id of the new row (default: <gait>-r<k>, the first free k)");
  cmd->add_option("--telemetry-dir", o->telemetry_dir,
                  "folder for the per-trial telemetry CSV (default: telemetry/ beside the log)");
  cmd->add_flag("--no-telemetry", o->no_telemetry, "write no telemetry file");
  cmd->add_option("--timeout-s", o->timeout_s, "timeout of every send and reply [s] (0.5)");
  cmd->add_option("--pace-s", o->pace_s,
                  "least wall time between frames [s] (0.008; 0 for a lock-step loopback robot)");
  add_protocol_options(*cmd, o->protocol);
  cmd->add_option("--pwm-attribute", o->pwm_attribute,
                  "read each joint's PWM duty from this URBI attribute, e.g. PWM (not read unless "
                  "given: the ERS-7's device list has no such attribute)");
  cmd->add_option("--floor-marks-m", o->floor_marks_m,
                  "each lap's distance measured between marks on the floor [m], one per lap "
                  "(logged instead of the course geometry's)")
      ->delimiter(',');
  cmd->add_flag("--no-battery", o->no_battery,
                "do not read battery.val (the charge) at connect and at the stop");
  cmd->add_option("--min-battery", o->min_battery,
                  "refuse to power the motors below this charge [0, 1] (0.2)");
  cmd->add_flag("--no-watchdog", o->no_watchdog,
                "load no watchdog on the robot (it turns the motors off 1 s after the last frame, "
                "should this PC die)");
  cmd->add_flag("--keep-motors-on", o->keep_motors_on,
                "leave the motors powered after a completed trial");
  cmd->add_flag("--json", o->json, "machine-readable result on stdout");
  cmd->callback([o, &status] { run_trial_command(*o, status); });
}

struct ServeOptions {
  std::string bind = "127.0.0.1";
  int port = aibo::kUrbiPort;
  std::vector<std::string> faults;
  std::string clock = "lock-step";
  std::string params_file;
  std::string urdf;
  std::string servos;
  // the course the simulated trial walks
  aibo::Course course;
  std::optional<std::uint64_t> seed;
  double battery = 0.9;
};

// `drop-after:N`, `delay:SECONDS`, `delay-after:N`, `garbage-after:N`
void apply_fault(const std::string& text, aibo::UrbiFaults& faults) {
  const auto colon = text.find(':');
  const std::string key = text.substr(0, colon);
  const std::string value = colon == std::string::npos ? "" : text.substr(colon + 1);
  std::istringstream in(value);
  const auto bad = [&](const std::string& expected) {
    return std::invalid_argument("--fault '" + text + "': expected " + expected);
  };
  if (key == "delay") {
    double s = 0.0;
    if (!(in >> s) || !in.eof() || !(s >= 0.0)) throw bad("delay:SECONDS with SECONDS >= 0");
    faults.reply_delay_s = s;
    return;
  }
  long n = 0;
  if (!(in >> n) || !in.eof() || n < 0) throw bad(key + ":N with a whole N >= 0");
  if (key == "drop-after") {
    faults.drop_after_frames = n;
  } else if (key == "delay-after") {
    faults.delay_after_frames = n;
  } else if (key == "garbage-after") {
    faults.garbage_after_frames = n;
  } else {
    throw std::invalid_argument(
        "--fault '" + text +
        "': unknown fault (drop-after:N, delay:S, delay-after:N, garbage-after:N)");
  }
}

// the server's settings from the command line: clock, faults and battery
aibo::UrbiServerOptions server_options(const ServeOptions& o) {
  aibo::UrbiServerOptions options;
  options.bind_address = o.bind;
  options.port = o.port;
  if (o.clock == "lock-step") {
    options.clock = aibo::UrbiClockMode::kLockStep;
  } else if (o.clock == "wall-clock") {
    options.clock = aibo::UrbiClockMode::kWallClock;
  } else {
    throw std::invalid_argument("--clock '" + o.clock + "': expected lock-step or wall-clock");
  }
  for (const auto& f : o.faults) apply_fault(f, options.faults);
  if (!(o.battery >= 0.0 && o.battery <= 1.0)) {
    throw std::invalid_argument("--battery " + std::to_string(o.battery) +
                                ": expected a charge in [0, 1]");
  }
  options.battery_level = o.battery;
  return options;
}

// the robot model from --params, --urdf and --servos (the shipped robot by default)
aibo::SimulatedRobotModel serve_robot_model(const ServeOptions& o) {
  aibo::SimulatorParams params;
  if (!o.params_file.empty()) params = aibo::load_simulator_params(o.params_file);
  const std::filesystem::path urdf =
      o.urdf.empty() ? default_robot_dir() / "aibo_ers7.urdf" : std::filesystem::path(o.urdf);
  const std::filesystem::path servos =
      o.servos.empty() ? default_robot_dir() / "servos.toml" : std::filesystem::path(o.servos);
  return aibo::SimulatedRobotModel(urdf, servos, params);
}

// the start's conditions: nominal, or drawn from --seed (and reported)
aibo::TrialConditions serve_conditions(const ServeOptions& o) {
  aibo::TrialConditions conditions;
  if (!o.seed) return conditions;
  deal::Rng rng(*o.seed);
  conditions = aibo::draw_conditions(aibo::TrialNoise{}, 2, rng);
  std::cerr << "wearlab aibo serve-sim: seed " << *o.seed << ": start heading "
            << conditions.start_yaw_rad << " rad, lateral offset " << conditions.start_offset_m
            << " m, friction x" << conditions.friction_scale << "\n";
  return conditions;
}

// "none", or each raised kind with its count, first step and first joint (actuated order)
std::string describe_world_warnings(const physics::WorldWarnings& warnings) {
  std::ostringstream out;
  for (int k = 0; k < physics::kWorldWarningCount; ++k) {
    const auto kind = static_cast<physics::WorldWarning>(k);
    const physics::WarningStats& w = warnings[kind];
    if (w.count == 0) continue;
    if (out.tellp() > 0) out << ", ";
    out << physics::world_warning_name(kind) << " in " << w.count << " steps from step "
        << w.first_step;
    if (w.first_joint >= 0) out << " (joint " << w.first_joint << ")";
  }
  return out.tellp() > 0 ? out.str() : "none";
}

// `wearlab aibo serve-sim`: a live simulation behind a URBI server until Ctrl-C
void run_serve_sim(const ServeOptions& o, CommandStatus& status) {
  aibo::UrbiServerOptions options = server_options(o);
  if (!(o.course.box_gap_m > 0.0) || !(o.course.box_width_m > 0.0)) {
    throw std::invalid_argument("--box-gap-m and --box-width-m must be > 0");
  }
  const aibo::SimulatedRobotModel robot = serve_robot_model(o);
  aibo::LiveSimulation simulation(robot, o.course, serve_conditions(o));
  SimulationBackend backend(simulation);

  options.on_motor_event = [](const std::string& event) {
    std::cerr << "wearlab aibo serve-sim: " << event << std::endl;
  };
  aibo::UrbiServer server(backend, options);
  if (o.bind != "127.0.0.1" && o.bind != "::1") {
    std::cerr << "wearlab aibo serve-sim: warning: listening on " << o.bind
              << ", reachable from other machines\n";
  }
  std::cerr << "wearlab aibo serve-sim: listening on " << o.bind << ":" << server.port() << " ("
            << o.clock << "; Ctrl-C ends)\n";
  {
    InterruptGuard guard;
    server.serve(interrupted);
  }
  const aibo::UrbiServerStats s = server.stats();
  std::cerr << "wearlab aibo serve-sim: served " << s.connections << " connections, " << s.frames
            << " frames, " << std::fixed << std::setprecision(3) << s.robot_time_s
            << " s of robot time\n";
  std::cerr << "wearlab aibo serve-sim: physics warnings: "
            << describe_world_warnings(simulation.world_warnings()) << "\n";
  status.exit_code = 0;
}

void add_serve_sim(CLI::App& aibo, CommandStatus& status) {
  auto o = std::make_shared<ServeOptions>();
  CLI::App* cmd =
      aibo.add_subcommand("serve-sim", "a loopback ERS-7 speaking URBI, backed by the simulator");
  cmd->add_option("--bind", o->bind, "numeric address to listen on (127.0.0.1)");
  cmd->add_option("--port", o->port, "TCP port (54000; 0 picks a free one)");
  cmd->add_option(
      "--fault", o->faults,
      "transport fault: drop-after:N, delay:S, delay-after:N, garbage-after:N (repeatable)");
  cmd->add_option("--clock", o->clock,
                  "lock-step (one frame per joint command, the default) or wall-clock");
  cmd->add_option("--params", o->params_file, "calibrated simulator parameters (TOML)");
  cmd->add_option("--urdf", o->urdf, "robot URDF (default: robots/aibo_ers7/aibo_ers7.urdf)");
  cmd->add_option("--servos", o->servos, "servo table (default: robots/aibo_ers7/servos.toml)");
  add_course_options(*cmd, o->course);
  cmd->add_option("--box-width-m", o->course.box_width_m,
                  with_default("width of each box [m]", o->course.box_width_m));
  cmd->add_option("--battery", o->battery, "the charge battery.val reads [0, 1] (0.9)");
  cmd->add_option("--seed", o->seed,
                  "draw the start pose (heading, lateral offset) and the paw friction from this "
                  "seed (default: the nominal start)");
  cmd->callback([o, &status] { run_serve_sim(*o, status); });
}

}  // namespace

void add_aibo_command(CLI::App& root, CommandStatus& status) {
  CLI::App* aibo =
      root.add_subcommand("aibo", "drive a real ERS-7 over URBI, or serve a simulated one");
  aibo->require_subcommand(1);
  add_trial(*aibo, status);
  add_serve_sim(*aibo, status);
}

}  // namespace wearlab::cli
