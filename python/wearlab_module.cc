// The Python module `wearlab` (docs/python.md): trials, the servo model, service life, studies
// and learners from Python, on the same C++ code and JSON objects as the `wearlab` command.
// The GIL is released while C++ runs; std::invalid_argument becomes ValueError.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <streambuf>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "aibo/sim/service_life.h"
#include "aibo/sim/simulated_robot.h"
#include "aibo/sim/trial.h"
#include "aibo/walk/gait_genes.h"
#include "cli/cli_support.h"
#include "cli/command_core.h"
#include "deal/learner.h"
#include "deal/learner_factory.h"
#include "deal/random.h"
#include "study/study.h"
#include "study/study_runner.h"
#include "study/study_spec.h"
#include "wear/servo_bank.h"
#include "wear/servo_params.h"
#include "wear/units.h"

namespace py = pybind11;

namespace wearlab::python {
namespace {

// a JSON object of the command line as the same Python object json.loads would give
py::object to_python(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

std::string gene_label(int g) {
  const auto& info = aibo::gene_table()[static_cast<std::size_t>(g)];
  return std::string(info.id) + " (" + std::string(info.name) + ")";
}

double gene_number(const py::handle& value, int g) {
  try {
    return value.cast<double>();
  } catch (const py::cast_error&) {
    throw std::invalid_argument("genes: " + gene_label(g) + " is " +
                                py::repr(value).cast<std::string>() + ", expected a number");
  }
}

// genes from None (then `preset`, default thesis-gen002), a dict keyed g01..g20, a path to a
// genes TOML file, or a sequence of twenty numbers
aibo::GaitGenes genes_from(const py::object& genes, const std::optional<std::string>& preset) {
  if (genes.is_none()) {
    cli::GeneSource source;
    source.preset = preset.value_or("");
    return cli::load_genes(source);
  }
  if (preset) throw std::invalid_argument("give one of genes= and preset=, not both");
  aibo::GeneVector values;
  if (py::isinstance<py::dict>(genes)) {
    const py::dict d = genes.cast<py::dict>();
    for (const auto& [key, value] : d) {
      const std::string k = py::str(key).cast<std::string>();
      bool known = false;
      for (const auto& info : aibo::gene_table()) known = known || info.id == k;
      if (!known) {
        throw std::invalid_argument("genes: unknown key '" + k + "' (expected g01 .. g20)");
      }
    }
    for (int g = 0; g < aibo::kGeneCount; ++g) {
      const std::string id(aibo::gene_table()[static_cast<std::size_t>(g)].id);
      if (!d.contains(id)) throw std::invalid_argument("genes: " + gene_label(g) + " is missing");
      values[g] = gene_number(d[py::str(id)], g);
    }
    return aibo::GaitGenes(values);
  }
  if (py::isinstance<py::str>(genes) ||
      py::isinstance(genes, py::module_::import("os").attr("PathLike"))) {
    cli::GeneSource source;
    source.genes_file = py::str(genes).cast<std::string>();
    return cli::load_genes(source);
  }
  const py::list items = py::list(genes);
  if (static_cast<int>(items.size()) != aibo::kGeneCount) {
    throw std::invalid_argument("genes: expected " + std::to_string(aibo::kGeneCount) +
                                " values g01 .. g20, got " + std::to_string(items.size()));
  }
  for (int g = 0; g < aibo::kGeneCount; ++g) values[g] = gene_number(items[g], g);
  return aibo::GaitGenes(values);
}

std::string path_or_empty(const py::object& path) {
  return path.is_none() ? std::string() : py::str(path).cast<std::string>();
}

// a (frames x columns) array of one field of every trace frame
template <std::size_t N, typename T>
py::array_t<T> frames_array(const std::vector<aibo::TraceFrame>& trace,
                            std::array<T, N> aibo::TraceFrame::*field) {
  py::array_t<T> out({trace.size(), N});
  auto view = out.template mutable_unchecked<2>();
  for (std::size_t f = 0; f < trace.size(); ++f) {
    for (std::size_t c = 0; c < N; ++c) view(f, c) = (trace[f].*field)[c];
  }
  return out;
}

// a (frames x rows x columns) array of one table field of every trace frame
template <std::size_t R, std::size_t C>
py::array_t<double> frames_table(const std::vector<aibo::TraceFrame>& trace,
                                 std::array<std::array<double, C>, R> aibo::TraceFrame::*field) {
  py::array_t<double> out({trace.size(), R, C});
  auto view = out.mutable_unchecked<3>();
  for (std::size_t f = 0; f < trace.size(); ++f) {
    for (std::size_t r = 0; r < R; ++r) {
      for (std::size_t c = 0; c < C; ++c) view(f, r, c) = (trace[f].*field)[r][c];
    }
  }
  return out;
}

// a (frames) array of one number of every trace frame
py::array_t<double> frames_column(const std::vector<aibo::TraceFrame>& trace,
                                  double aibo::TraceFrame::*field) {
  py::array_t<double> out(static_cast<py::ssize_t>(trace.size()));
  auto view = out.mutable_unchecked<1>();
  for (std::size_t f = 0; f < trace.size(); ++f)
    view(static_cast<py::ssize_t>(f)) = trace[f].*field;
  return out;
}

py::dict trace_arrays(const std::vector<aibo::TraceFrame>& trace) {
  const py::array_t<double> time_s = frames_column(trace, &aibo::TraceFrame::time_s);
  py::list servos;
  for (const auto name : wear::kServoNames) servos.append(std::string(name));
  py::dict d;
  d["time_s"] = time_s;
  d["base_pose"] = frames_array(trace, &aibo::TraceFrame::base_pose);
  d["joint_rad"] = frames_array(trace, &aibo::TraceFrame::joint_rad);
  d["target_rad"] = frames_array(trace, &aibo::TraceFrame::target_rad);
  d["joint_speed_rad_s"] = frames_array(trace, &aibo::TraceFrame::joint_speed_rad_s);
  d["torque_nm"] = frames_array(trace, &aibo::TraceFrame::torque_nm);
  d["winding_c"] = frames_array(trace, &aibo::TraceFrame::winding_c);
  d["life_used"] = frames_array(trace, &aibo::TraceFrame::life_used);
  d["torque_limited_share"] = frames_array(trace, &aibo::TraceFrame::torque_limited_share);
  d["paw_contact"] = frames_array(trace, &aibo::TraceFrame::paw_contact);
  d["paw_stance"] = frames_array(trace, &aibo::TraceFrame::paw_stance);
  d["paw_position_m"] = frames_table(trace, &aibo::TraceFrame::paw_position_m);
  d["paw_normal_force_n"] = frames_array(trace, &aibo::TraceFrame::paw_normal_force_n);
  d["paw_slip_m"] = frames_array(trace, &aibo::TraceFrame::paw_slip_m);
  d["com_m"] = frames_array(trace, &aibo::TraceFrame::com_m);
  d["ground_impulse_n_s"] = frames_array(trace, &aibo::TraceFrame::ground_impulse_n_s);
  d["ground_pressure_centre_m"] = frames_table(trace, &aibo::TraceFrame::ground_pressure_centre_m);
  d["ground_friction_n_s"] = frames_table(trace, &aibo::TraceFrame::ground_friction_n_s);
  d["com_velocity_m_s"] = frames_array(trace, &aibo::TraceFrame::com_velocity_m_s);
  d["angular_momentum_kg_m2_s"] = frames_array(trace, &aibo::TraceFrame::angular_momentum_kg_m2_s);
  d["commanded_height_m"] = frames_column(trace, &aibo::TraceFrame::commanded_height_m);
  d["commanded_pitch_rad"] = frames_column(trace, &aibo::TraceFrame::commanded_pitch_rad);
  py::list phase;
  for (const aibo::TraceFrame& f : trace)
    phase.append(std::string(aibo::trial_phase_name(f.phase)));
  d["phase"] = phase;
  d["servos"] = servos;
  return d;
}

py::object trial(const std::optional<std::string>& preset, const py::object& genes,
                 std::optional<std::uint64_t> seed, const py::object& params, bool trace,
                 const py::object& urdf, const py::object& servos, bool wear_feedback,
                 std::optional<int> laps, std::optional<double> box_gap_m,
                 std::optional<double> start_gap_m, std::optional<double> lap_time_limit_s,
                 std::optional<double> turn_rad_per_cycle, std::optional<double> turn_efficiency,
                 std::optional<double> steering_trim, std::optional<double> time_step_s,
                 bool vision) {
  const aibo::GaitGenes g = genes_from(genes, preset);
  cli::TrialInputs inputs;
  // the protocol settings `wearlab trial` takes as --laps, --box-gap-m, --start-gap-m,
  // --lap-time-limit-s, --turn-rad-per-cycle, --turn-efficiency, --steering-trim,
  // --time-step-s and --no-vision; None keeps the default
  if (laps) inputs.protocol.laps = *laps;
  if (box_gap_m) inputs.protocol.course.box_gap_m = *box_gap_m;
  if (start_gap_m) inputs.protocol.course.start_gap_m = *start_gap_m;
  if (lap_time_limit_s) inputs.protocol.lap_time_limit_s = *lap_time_limit_s;
  if (turn_rad_per_cycle) inputs.protocol.turn_rad_per_cycle = *turn_rad_per_cycle;
  if (turn_efficiency) inputs.protocol.turn_efficiency = *turn_efficiency;
  if (steering_trim) inputs.protocol.steering_trim_rad_per_cycle = *steering_trim;
  if (time_step_s) inputs.physics_time_step_s = *time_step_s;
  inputs.protocol.vision = vision;
  inputs.params_file = path_or_empty(params);
  inputs.urdf = path_or_empty(urdf);
  inputs.servos = path_or_empty(servos);
  inputs.seed = seed;
  inputs.wear_feedback = wear_feedback ? aibo::WearFeedback::kOn : aibo::WearFeedback::kOff;
  std::vector<aibo::TraceFrame> frames;
  std::optional<cli::TrialRun> run;
  {
    py::gil_scoped_release release;
    run = cli::walk_trial(g, inputs, trace ? &frames : nullptr);
  }
  for (int i = 0; i < aibo::kGeneCount; ++i) {
    if (run->clamp.clamped[i]) {
      std::ostringstream msg;
      msg << "gene " << gene_label(i) << " = " << g.value(i)
          << " clamped to its safe range: " << run->clamp.genes.value(i);
      PyErr_WarnEx(PyExc_UserWarning, msg.str().c_str(), 1);
    }
  }
  py::dict result = to_python(cli::trial_json(run->result)).cast<py::dict>();
  if (trace) result["trace"] = trace_arrays(frames);
  return result;
}

py::object servo(double torque_nm, double speed_rad_s, double duration_s, const std::string& joint,
                 const py::object& servos, std::optional<double> ambient_c, double sample_s,
                 bool trajectory) {
  const std::string servos_path = servos.is_none()
                                      ? (cli::default_robot_dir() / "servos.toml").string()
                                      : py::str(servos).cast<std::string>();
  wear::ServoBank bank(wear::load_servo_table(servos_path));
  if (ambient_c) cli::set_ambient_c(bank, *ambient_c);
  const int index = cli::resolve_joint(joint, bank.table());
  std::vector<double> time_s, winding_c, housing_c, current_a, life_used;
  {
    py::gil_scoped_release release;
    cli::run_constant_load(bank, index, torque_nm, speed_rad_s, duration_s, sample_s,
                           [&](const wear::ServoBank& b) {
                             if (!trajectory) return;
                             const wear::ServoState& s = b.servo(index);
                             time_s.push_back(b.time_s());
                             winding_c.push_back(wear::kelvin_to_celsius(s.winding_k));
                             housing_c.push_back(wear::kelvin_to_celsius(s.housing_k));
                             current_a.push_back(b.reading(index).current_a);
                             life_used.push_back(s.damage.life_used());
                           });
  }
  py::dict result = to_python(cli::servo_json(bank, {index}, servos_path, 0.0)).cast<py::dict>();
  if (trajectory) {
    py::dict t;
    t["time_s"] = py::array_t<double>(static_cast<py::ssize_t>(time_s.size()), time_s.data());
    t["winding_c"] =
        py::array_t<double>(static_cast<py::ssize_t>(winding_c.size()), winding_c.data());
    t["housing_c"] =
        py::array_t<double>(static_cast<py::ssize_t>(housing_c.size()), housing_c.data());
    t["current_a"] =
        py::array_t<double>(static_cast<py::ssize_t>(current_a.size()), current_a.data());
    t["life_used"] =
        py::array_t<double>(static_cast<py::ssize_t>(life_used.size()), life_used.data());
    result["trajectory"] = t;
  }
  return result;
}

py::object life(const std::optional<std::string>& preset, const py::object& genes,
                const py::object& params, const py::object& servos, int trials) {
  const aibo::GaitGenes g = genes_from(genes, preset);
  if (trials < 1 || trials > 100) {
    throw std::invalid_argument("trials " + std::to_string(trials) + ": expected 1 .. 100");
  }
  aibo::SimulatorParams p;
  if (!params.is_none()) p = aibo::load_simulator_params(py::str(params).cast<std::string>());
  const std::filesystem::path servos_path =
      servos.is_none() ? cli::default_robot_dir() / "servos.toml"
                       : std::filesystem::path(py::str(servos).cast<std::string>());
  std::optional<aibo::ServiceLifeRun> run;
  {
    py::gil_scoped_release release;
    const aibo::SimulatedRobotModel robot(cli::default_robot_dir() / "aibo_ers7.urdf", servos_path,
                                          p);
    run = aibo::walk_service_life(robot, g, trials);
  }
  return to_python(cli::life_json(*run));
}

// a spec from a path, or TOML text when the string holds a newline
study::StudySpec spec_from(const py::object& spec) {
  const std::string text = py::str(spec).cast<std::string>();
  if (py::isinstance<py::str>(spec) && text.find('\n') != std::string::npos) {
    return study::parse_study_spec(text, "<python>", cli::data_dir());
  }
  return study::load_study_spec(text, cli::data_dir());
}

// a stream whose lines go to a Python callable (with the GIL); the first exception the callable
// raises stops the study and is raised again when it returns
class LineCallbackBuffer : public std::streambuf {
 public:
  LineCallbackBuffer(py::object callback, std::atomic<bool>& stop)
      : callback_(std::move(callback)), stop_(stop) {}

  void raise_if_failed() {
    if (failure_) std::rethrow_exception(failure_);
  }

 protected:
  int overflow(int c) override {
    if (c == traits_type::eof()) return 0;
    std::lock_guard lock(mutex_);
    if (c == '\n' || c == '\r') {
      emit_line();
    } else {
      line_.push_back(static_cast<char>(c));
    }
    return c;
  }

 private:
  void emit_line() {
    if (line_.empty()) return;
    const std::string line = std::move(line_);
    line_.clear();
    if (failure_) return;
    py::gil_scoped_acquire gil;
    try {
      callback_(line);
    } catch (...) {
      failure_ = std::current_exception();
      stop_.store(true);
    }
  }

  py::object callback_;
  std::atomic<bool>& stop_;
  std::mutex mutex_;
  std::string line_;
  std::exception_ptr failure_;
};

py::object run_study_from_python(study::StudySpec spec, const std::filesystem::path& out,
                                 std::optional<int> jobs, bool resume, const py::object& progress,
                                 study::ExternalLearners external) {
  study::StudyOptions options;
  options.out_dir = out;
  // as `wearlab study`: every core unless told
  options.jobs = jobs.value_or(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  options.resume = resume;
  options.git_commit = WEARLAB_GIT_COMMIT;
  options.external_learners = std::move(external);
  std::atomic<bool> stop{false};
  options.stop = &stop;
  std::optional<study::StudyOutcome> outcome;
  if (progress.is_none()) {
    std::ostringstream quiet;
    py::gil_scoped_release release;
    outcome = study::run_study(spec, options, quiet);
  } else {
    LineCallbackBuffer buffer(progress, stop);
    std::ostream log(&buffer);
    {
      py::gil_scoped_release release;
      outcome = study::run_study(spec, options, log);
      log.flush();
    }
    buffer.raise_if_failed();
  }
  py::dict result;
  result["complete"] = outcome->complete;
  result["table"] = outcome->table;
  result["out"] = out.string();
  result["trials_csv"] = (out / "trials.csv").string();
  return result;
}

py::object study_command(const py::object& spec, const py::object& out, std::optional<int> jobs,
                         bool resume, const py::object& progress) {
  return run_study_from_python(spec_from(spec), py::str(out).cast<std::string>(), jobs, resume,
                               progress, {});
}

// --- a user's Python ask/tell optimiser as a study learner ---

// a Python object released with the GIL held, whichever thread drops the last reference
std::shared_ptr<py::object> shared_object(py::object object) {
  return std::shared_ptr<py::object>(new py::object(std::move(object)), [](py::object* o) {
    py::gil_scoped_acquire gil;
    delete o;
  });
}

py::array_t<double> as_array(const Eigen::VectorXd& v) {
  return py::array_t<double>(v.size(), v.data());
}

/// A learner whose proposals come from a Python object's ask() and whose trial values go to its
/// tell(genes, speed_cm_s). Like every learner it first asks for its initial population; the
/// object's optional start(population, speeds_cm_s) then receives them, and its optional
/// observe_cost(genes, speed_cm_s, life_used) the wear of every trial.
class PythonLearner : public deal::Learner {
 public:
  PythonLearner(std::string name, std::shared_ptr<py::object> object,
                const deal::SearchSpace& space, const std::vector<Eigen::VectorXd>& population,
                std::uint64_t seed)
      : deal::Learner(space, population, {}, seed),
        name_(std::move(name)),
        object_(std::move(object)) {}

  std::optional<deal::LearnerKind> kind() const override { return std::nullopt; }
  std::string name() const override { return name_; }
  std::unique_ptr<deal::Learner> clone() const override {
    return std::make_unique<PythonLearner>(*this);
  }

 protected:
  void start(const std::vector<Eigen::VectorXd>& population,
             const std::vector<double>& values) override {
    py::gil_scoped_acquire gil;
    if (!py::hasattr(*object_, "start")) return;
    py::list genes;
    for (const Eigen::VectorXd& v : population) genes.append(as_array(v));
    object_->attr("start")(genes, py::cast(values));
  }

  deal::Candidate propose() override {
    py::gil_scoped_acquire gil;
    const py::list items = py::list(object_->attr("ask")());
    const deal::SearchSpace& box = space();
    if (static_cast<int>(items.size()) != box.dimension()) {
      throw std::invalid_argument(name_ + ".ask(): expected " + std::to_string(box.dimension()) +
                                  " genes, got " + std::to_string(items.size()));
    }
    deal::Candidate c;
    c.origin = "python";
    c.genes.resize(box.dimension());
    for (int g = 0; g < box.dimension(); ++g) {
      const double v = gene_number(items[static_cast<std::size_t>(g)], g);
      if (!std::isfinite(v)) {
        throw std::invalid_argument(name_ + ".ask(): " + gene_label(g) + " is not finite");
      }
      c.genes[g] = std::clamp(v, box.lower[g], box.upper[g]);
      c.clamped = c.clamped || c.genes[g] != v;
    }
    return c;
  }

  void learn(const deal::Candidate& candidate, double value) override {
    py::gil_scoped_acquire gil;
    object_->attr("tell")(as_array(candidate.genes), value);
  }

  void observe_cost(const deal::Candidate& candidate, double value, double cost) override {
    py::gil_scoped_acquire gil;
    if (py::hasattr(*object_, "observe_cost")) {
      object_->attr("observe_cost")(as_array(candidate.genes), value, cost);
    }
  }

  void write_state(std::ostream& out) const override { out << "python " << name_ << "\n"; }

 private:
  std::string name_;
  std::shared_ptr<py::object> object_;
};

py::object run_with(const py::object& learner, const py::object& spec, const py::object& out,
                    const std::string& name, std::optional<int> jobs, bool resume,
                    const py::object& progress) {
  study::StudySpec s = spec_from(spec);
  if (name.empty() || name.find_first_of(",\"\n/") != std::string::npos) {
    throw std::invalid_argument("name '" + name +
                                "': expected a label without commas, quotes or slashes");
  }
  for (const study::LearnerEntry& e : s.learners) {
    if (e.label == name || e.name == name) {
      throw std::invalid_argument("name '" + name +
                                  "': the spec already has a learner of that name");
    }
  }
  // a class (or any other callable) is a factory; an instance with ask and tell is the optimiser
  const bool is_object = !py::isinstance<py::type>(learner) && py::hasattr(learner, "ask") &&
                         py::hasattr(learner, "tell");
  if (!is_object && !PyCallable_Check(learner.ptr())) {
    throw std::invalid_argument(
        "learner: expected an object with ask() and tell(genes, value), or a callable "
        "learner(lower, upper, seed) returning one");
  }
  study::LearnerEntry entry;
  entry.name = name;
  entry.label = name;
  s.learners.push_back(entry);
  // the spec as written to spec.toml and meta.json records the added learner
  s.source_text += "\n# wearlab.run_with added learner '" + name +
                   "': " + py::repr(learner).cast<std::string>() + "\n";
  const std::shared_ptr<py::object> prototype = shared_object(learner);
  study::ExternalLearners external;
  external[name] = [prototype, is_object, name](
                       const deal::SearchSpace& space,
                       const std::vector<Eigen::VectorXd>& population,
                       std::uint64_t seed) -> std::unique_ptr<deal::Learner> {
    py::gil_scoped_acquire gil;
    py::object instance = is_object
                              ? py::module_::import("copy").attr("deepcopy")(*prototype)
                              : (*prototype)(as_array(space.lower), as_array(space.upper), seed);
    if (is_object && py::hasattr(instance, "seed")) instance.attr("seed")(seed);
    return std::make_unique<PythonLearner>(name, shared_object(std::move(instance)), space,
                                           population, seed);
  };
  return run_study_from_python(std::move(s), py::str(out).cast<std::string>(), jobs, resume,
                               progress, std::move(external));
}

// --- any of wearlab's learners, driven from the user's loop ---

/// A wearlab learner over the genes of a study spec (the seed's initial population, DEAL's
/// prior, the learner seed the study would use), asked and told from Python.
class PyLearner {
 public:
  PyLearner(const std::string& name, const std::map<std::string, double>& settings, int seed,
            const py::object& spec) {
    const study::StudySpec s =
        spec.is_none() ? study::parse_study_spec("[[learner]]\nname = \"" + name + "\"\n",
                                                 "<wearlab.Learner>", cli::data_dir())
                       : spec_from(spec);
    if (seed < 1) throw std::invalid_argument("seed " + std::to_string(seed) + ": expected >= 1");
    const study::StudyContext context(s);
    deal::SettingsList list(settings.begin(), settings.end());
    if (deal::has_population(name) && settings.count("population_size") == 0) {
      list.emplace_back("population_size", s.population);
    }
    const std::uint64_t learner_seed = deal::derive_seed(context.run_seed(seed), "learner");
    const auto population = context.initial_population(seed);
    learner_ = deal::uses_history(name)
                   ? deal::make_learner(name, list, context.space(), population, learner_seed,
                                        context.prior_history())
                   : deal::make_learner(name, list, context.space(), population, learner_seed);
  }

  // the next candidate the learner accepts (its own rejections cost no trial and are counted)
  py::array_t<double> ask() {
    while (true) {
      pending_ = learner_->ask();
      if (learner_->screen(pending_).accepted) return as_array(pending_.genes);
    }
  }

  void tell(const Eigen::VectorXd& genes, double value, std::optional<double> cost) {
    if (genes.size() != pending_.genes.size() || !(genes.array() == pending_.genes.array()).all()) {
      throw std::invalid_argument("tell: genes are not those of the last ask()");
    }
    if (cost) {
      learner_->tell(pending_, value, *cost);
    } else {
      learner_->tell(pending_, value);
    }
  }

  std::string origin() const { return pending_.origin; }
  const deal::Learner& learner() const { return *learner_; }

 private:
  std::unique_ptr<deal::Learner> learner_;
  deal::Candidate pending_;
};

std::vector<std::string> gene_ids() {
  std::vector<std::string> ids;
  for (const auto& info : aibo::gene_table()) ids.emplace_back(info.id);
  return ids;
}

py::dict preset_genes(const std::string& name) {
  const aibo::GaitGenes genes = aibo::gait_preset(name);
  py::dict d;
  for (int g = 0; g < aibo::kGeneCount; ++g) {
    d[py::str(std::string(aibo::gene_table()[static_cast<std::size_t>(g)].id))] = genes.value(g);
  }
  return d;
}

// the module's commands: what `wearlab trial`, `servo`, `life` and `study` do
void def_commands(py::module_& m) {
  m.def("trial", &trial, py::kw_only(), py::arg("preset") = py::none(),
        py::arg("genes") = py::none(), py::arg("seed") = py::none(), py::arg("params") = py::none(),
        py::arg("trace") = false, py::arg("urdf") = py::none(), py::arg("servos") = py::none(),
        py::arg("wear_feedback") = true, py::arg("laps") = py::none(),
        py::arg("box_gap_m") = py::none(), py::arg("start_gap_m") = py::none(),
        py::arg("lap_time_limit_s") = py::none(), py::arg("turn_rad_per_cycle") = py::none(),
        py::arg("turn_efficiency") = py::none(), py::arg("steering_trim") = py::none(),
        py::arg("time_step_s") = py::none(), py::arg("vision") = true,
        "Walks one gait through the two-lap trial; returns the fields of `wearlab trial --json` "
        "as a dict, with trace=True also 'trace': per-frame NumPy arrays. laps, box_gap_m, "
        "start_gap_m, lap_time_limit_s, turn_rad_per_cycle, turn_efficiency, steering_trim and "
        "time_step_s are `wearlab trial`'s options of those names; vision=False is its "
        "--no-vision.");
  m.def("servo", &servo, py::kw_only(), py::arg("torque_nm"), py::arg("speed_rad_s"),
        py::arg("duration_s"), py::arg("joint") = "legLF1", py::arg("servos") = py::none(),
        py::arg("ambient_c") = py::none(), py::arg("sample_s") = 0.1, py::arg("trajectory") = false,
        "The servo model alone on a constant load; returns `wearlab servo --json` as a dict "
        "(trajectory=True adds NumPy arrays sampled every sample_s).");
  m.def("life", &life, py::kw_only(), py::arg("preset") = py::none(), py::arg("genes") = py::none(),
        py::arg("params") = py::none(), py::arg("servos") = py::none(), py::arg("trials") = 3,
        "Hours of continuous walking to the first servo's end of life; returns `wearlab life "
        "--json` as a dict.");
  m.def("study", &study_command, py::arg("spec"), py::arg("out"), py::kw_only(),
        py::arg("jobs") = py::none(), py::arg("resume") = false, py::arg("progress") = py::none(),
        "Runs a study (spec: a TOML path, or TOML text) into folder `out`, as `wearlab study`; "
        "progress(line) receives each progress line.");
  m.def("run_with", &run_with, py::arg("learner"), py::arg("spec"), py::arg("out"), py::kw_only(),
        py::arg("name") = "python", py::arg("jobs") = py::none(), py::arg("resume") = false,
        py::arg("progress") = py::none(),
        "Runs the study `spec` with a Python ask/tell optimiser added as learner `name`: an object "
        "with ask() and tell(genes, speed_cm_s) (deep-copied for each run), or a callable "
        "learner(lower, upper, seed) returning one.");
}

// the gaits: the named presets and the gene ids
void def_gaits(py::module_& m) {
  m.def("preset_names", &aibo::gait_preset_names, "The named gaits.");
  m.def("gene_ids", &gene_ids, "g01 .. g20.");
  m.def("preset_genes", &preset_genes, py::arg("name"),
        "A named gait's genes as a dict keyed g01 .. g20.");
}

// wearlab's learners, asked and told from Python
void def_learners(py::module_& m) {
  m.def("learner_names", &wearlab::deal::learner_names, "Every learner name of wearlab.Learner.");

  py::class_<PyLearner>(m, "Learner",
                        "One of wearlab's learners over the genes of a study spec, asked and told "
                        "from Python.")
      .def(py::init<const std::string&, const std::map<std::string, double>&, int,
                    const py::object&>(),
           py::arg("name"), py::kw_only(), py::arg("settings") = std::map<std::string, double>{},
           py::arg("seed") = 1, py::arg("spec") = py::none())
      .def("ask", &PyLearner::ask, "The next candidate's genes (g01 .. g20).")
      .def("tell", &PyLearner::tell, py::arg("genes"), py::arg("value"),
           py::arg("cost") = py::none(),
           "Reports the last candidate's speed [cm/s] (maximised) and optionally the life it used.")
      .def_property_readonly("name", [](const PyLearner& l) { return l.learner().name(); })
      .def_property_readonly("origin", &PyLearner::origin)
      .def_property_readonly("asked", [](const PyLearner& l) { return l.learner().asked(); })
      .def_property_readonly("told", [](const PyLearner& l) { return l.learner().told(); })
      .def_property_readonly("rejected", [](const PyLearner& l) { return l.learner().rejected(); })
      .def_property_readonly("best",
                             [](const PyLearner& l) {
                               const wearlab::deal::Best& b = l.learner().best();
                               py::dict d;
                               d["genes"] = as_array(b.genes);
                               d["value"] = b.evaluated ? py::cast(b.value) : py::none();
                               return d;
                             })
      .def("state", [](const PyLearner& l) { return l.learner().state(); });
}

}  // namespace
}  // namespace wearlab::python

PYBIND11_MODULE(wearlab, m) {
  using namespace wearlab::python;
  m.doc() =
      "wearlab: the simulated AIBO ERS-7's trials, servo wear, studies and learners "
      "(docs/python.md)";
  m.attr("__version__") = WEARLAB_VERSION;
  m.attr("git_commit") = WEARLAB_GIT_COMMIT;
  def_commands(m);
  def_gaits(m);
  def_learners(m);
}
