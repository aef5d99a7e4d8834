#include "study/study_spec.h"

#include <algorithm>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>

#include "aibo/walk/gait_genes.h"
#include "deal/learner_factory.h"

namespace wearlab::study {
namespace {

// error text "FILE:LINE: key 'K': MESSAGE"
std::string where(const std::string& source, const toml::node& node, const std::string& key) {
  std::ostringstream out;
  out << source;
  if (node.source().begin.line > 0) out << ":" << node.source().begin.line;
  out << ": key '" << key << "'";
  return out.str();
}

[[noreturn]] void fail(const std::string& source, const toml::node& node, const std::string& key,
                       const std::string& message) {
  throw std::invalid_argument(where(source, node, key) + ": " + message);
}

// rejects any key of `table` not in `allowed`
void check_keys(const std::string& source, const toml::table& table, const std::string& prefix,
                const std::set<std::string>& allowed) {
  for (const auto& [key, node] : table) {
    const std::string name(key.str());
    if (allowed.count(name) == 0) {
      std::string expected;
      for (const auto& a : allowed) expected += (expected.empty() ? "" : ", ") + a;
      fail(source, node, prefix + name, "unknown key (expected one of: " + expected + ")");
    }
  }
}

double number_of(const std::string& source, const toml::node& node, const std::string& key) {
  if (const auto* f = node.as_floating_point()) return f->get();
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  fail(source, node, key,
       node.is_boolean() ? "expected a number, not true or false" : "expected a number");
}

double number_in(const std::string& source, const toml::node& node, const std::string& key,
                 double lo, double hi) {
  const double v = number_of(source, node, key);
  if (!(v >= lo && v <= hi)) {
    std::ostringstream msg;
    msg << "value " << v << " out of range (expected " << lo << " to " << hi << ")";
    fail(source, node, key, msg.str());
  }
  return v;
}

long long integer_in(const std::string& source, const toml::node& node, const std::string& key,
                     long long lo, long long hi) {
  const auto* i = node.as_integer();
  if (i == nullptr) fail(source, node, key, "expected an integer");
  const long long v = i->get();
  if (v < lo || v > hi) {
    fail(source, node, key,
         "value " + std::to_string(v) + " out of range (expected " + std::to_string(lo) + " to " +
             std::to_string(hi) + ")");
  }
  return v;
}

std::string string_of(const std::string& source, const toml::node& node, const std::string& key) {
  const auto* s = node.as_string();
  if (s == nullptr) fail(source, node, key, "expected a string");
  return s->get();
}

bool bool_of(const std::string& source, const toml::node& node, const std::string& key) {
  const auto* b = node.as_boolean();
  if (b == nullptr) fail(source, node, key, "expected true or false");
  return b->get();
}

const toml::table& table_of(const std::string& source, const toml::node& node,
                            const std::string& key) {
  const auto* t = node.as_table();
  if (t == nullptr) fail(source, node, key, "expected a table");
  return *t;
}

std::filesystem::path path_of(const std::string& source, const toml::node& node,
                              const std::string& key, const std::filesystem::path& base_dir) {
  std::filesystem::path p = string_of(source, node, key);
  if (p.empty()) return p;
  return p.is_absolute() ? p : base_dir / p;
}

// names become file names (runs/LABEL-seedN.jsonl, wearlab-out/NAME): letters, digits, '.', '_'
// and '-', not starting with '.' or '-', at most 64 characters
void check_file_name(const std::string& source, const toml::node& node, const std::string& key,
                     const std::string& value) {
  const bool safe =
      !value.empty() && value.size() <= 64 && value.front() != '.' && value.front() != '-' &&
      value.find_first_not_of(
          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") == std::string::npos;
  if (!safe) {
    fail(source, node, key,
         "'" + value +
             "' is not safe as a file name (expected 1 to 64 letters, digits, '.', '_' or '-', "
             "not starting with '.' or '-')");
  }
}

void parse_study_table(const std::string& src, const toml::table& t, StudySpec& spec) {
  check_keys(src, t, "study.",
             {"name", "seed", "seeds", "budget", "max_proposals_factor", "rest_s", "wear_feedback",
              "population", "start_spread", "start_gait", "reference"});
  for (const auto& [k, node] : t) {
    const std::string key = "study." + std::string(k.str());
    const std::string name(k.str());
    if (name == "name") {
      spec.name = string_of(src, node, key);
      check_file_name(src, node, key, spec.name);
    }
    if (name == "seed")
      spec.seed = static_cast<std::uint64_t>(integer_in(src, node, key, 0, (1LL << 62)));
    if (name == "seeds") spec.seeds = static_cast<int>(integer_in(src, node, key, 1, 10000));
    if (name == "budget") spec.budget = static_cast<int>(integer_in(src, node, key, 1, 100000));
    if (name == "max_proposals_factor")
      spec.max_proposals_factor = static_cast<int>(integer_in(src, node, key, 1, 1000));
    if (name == "rest_s") spec.rest_s = number_in(src, node, key, 0.0, 1e6);
    if (name == "wear_feedback") spec.wear_feedback = bool_of(src, node, key);
    if (name == "population")
      spec.population = static_cast<int>(integer_in(src, node, key, 2, 10000));
    if (name == "start_spread") spec.start_spread = number_in(src, node, key, 0.0, 1.0);
    if (name == "start_gait") {
      spec.start_gait = string_of(src, node, key);
      try {
        aibo::gait_preset(spec.start_gait);
      } catch (const std::invalid_argument& e) {
        fail(src, node, key, e.what());
      }
    }
    if (name == "reference") spec.reference = string_of(src, node, key);
  }
}

void parse_target_table(const std::string& src, const toml::table& t, StudySpec& spec) {
  for (const auto& [k, node] : t) {
    const std::string name(k.str());
    if (name == "fraction_of_best") {
      fail(src, node, "target.fraction_of_best",
           "not supported: targets must be absolute speeds fixed in the spec, as "
           "speeds_cm_s = [28.0, 30.0, 32.0, 34.0] (no target may depend on the results)");
    }
    if (name == "speed_cm_s") {
      fail(src, node, "target.speed_cm_s",
           "not supported: give the absolute targets as a list, speeds_cm_s = [30.0]");
    }
  }
  check_keys(src, t, "target.", {"speeds_cm_s"});
  const auto* n = t.get("speeds_cm_s");
  if (n == nullptr) return;
  const auto* array = n->as_array();
  if (array == nullptr || array->empty()) {
    fail(src, *n, "target.speeds_cm_s", "expected a non-empty array of speeds [cm/s]");
  }
  spec.targets_cm_s.clear();
  for (std::size_t i = 0; i < array->size(); ++i) {
    const std::string key = "target.speeds_cm_s[" + std::to_string(i) + "]";
    const double v = number_in(src, *array->get(i), key, 1e-6, 1000.0);
    if (!spec.targets_cm_s.empty() && !(v > spec.targets_cm_s.back())) {
      std::ostringstream msg;
      msg << "value " << v << " (expected strictly ascending speeds)";
      fail(src, *array->get(i), key, msg.str());
    }
    spec.targets_cm_s.push_back(v);
  }
}

void parse_noise_table(const std::string& src, const toml::table& t, StudySpec& spec) {
  check_keys(src, t, "noise.",
             {"lap_time_sd_s", "start_yaw_sd_deg", "start_offset_sd_m", "friction_sd_fraction"});
  auto& n = spec.noise;
  if (const auto* v = t.get("lap_time_sd_s"))
    n.lap_time_sd_s = number_in(src, *v, "noise.lap_time_sd_s", 0.0, 10.0);
  if (const auto* v = t.get("start_yaw_sd_deg"))
    n.start_yaw_sd_rad =
        number_in(src, *v, "noise.start_yaw_sd_deg", 0.0, 45.0) * std::numbers::pi / 180.0;
  if (const auto* v = t.get("start_offset_sd_m"))
    n.start_offset_sd_m = number_in(src, *v, "noise.start_offset_sd_m", 0.0, 0.5);
  if (const auto* v = t.get("friction_sd_fraction"))
    n.friction_sd_fraction = number_in(src, *v, "noise.friction_sd_fraction", 0.0, 0.5);
}

void parse_protocol_table(const std::string& src, const toml::table& t, StudySpec& spec) {
  check_keys(src, t, "protocol.", {"laps", "box_gap_m", "stand_s", "lap_time_limit_s"});
  auto& p = spec.protocol;
  if (const auto* v = t.get("laps"))
    p.laps = static_cast<int>(integer_in(src, *v, "protocol.laps", 1, 100));
  if (const auto* v = t.get("box_gap_m"))
    p.course.box_gap_m = number_in(src, *v, "protocol.box_gap_m", 0.6, 100.0);
  if (const auto* v = t.get("stand_s")) {
    p.stand_s = number_in(src, *v, "protocol.stand_s", p.stand_blend_s, 60.0);
  }
  if (const auto* v = t.get("lap_time_limit_s"))
    p.lap_time_limit_s = number_in(src, *v, "protocol.lap_time_limit_s", 0.1, 3600.0);
  try {
    aibo::validate_protocol(p);
  } catch (const std::invalid_argument& e) {
    fail(src, t, "protocol", e.what());
  }
}

void parse_robot_table(const std::string& src, const toml::table& t, StudySpec& spec,
                       const std::filesystem::path& base_dir) {
  check_keys(src, t, "robot.", {"urdf", "servos", "params"});
  if (const auto* v = t.get("urdf")) spec.urdf = path_of(src, *v, "robot.urdf", base_dir);
  if (const auto* v = t.get("servos")) spec.servos = path_of(src, *v, "robot.servos", base_dir);
  if (const auto* v = t.get("params")) spec.params = path_of(src, *v, "robot.params", base_dir);
}

// [search] gNN = [lower, upper]: each inside the gene's safe range, lower < upper
void parse_search_table(const std::string& src, const toml::table& t, StudySpec& spec) {
  const auto& genes = aibo::gene_table();
  std::set<std::string> ids;
  for (const auto& info : genes) ids.insert(std::string(info.id));
  check_keys(src, t, "search.", ids);
  for (int g = 0; g < aibo::kGeneCount; ++g) {
    const aibo::GeneInfo& info = genes[static_cast<std::size_t>(g)];
    const std::string key = "search." + std::string(info.id);
    const auto* node = t.get(info.id);
    if (node == nullptr) continue;
    const auto* range = node->as_array();
    if (range == nullptr || range->size() != 2) {
      fail(src, *node, key, "expected [lower, upper] in " + std::string(info.unit));
    }
    GeneLimit limit;
    limit.gene = g;
    limit.lower = number_in(src, *range->get(0), key + "[0]", info.safe_lower, info.safe_upper);
    limit.upper = number_in(src, *range->get(1), key + "[1]", info.safe_lower, info.safe_upper);
    if (!(limit.upper > limit.lower)) {
      std::ostringstream msg;
      msg << "upper " << limit.upper << " is not above lower " << limit.lower
          << " (expected lower < upper)";
      fail(src, *node, key, msg.str());
    }
    spec.search_limits.push_back(limit);
  }
}

HistoryMode history_mode_of(const std::string& src, const toml::node& node,
                            const std::string& key) {
  const std::string mode = string_of(src, node, key);
  if (mode == "prior") return HistoryMode::kPrior;
  if (mode == "first-phase") return HistoryMode::kFirstPhase;
  fail(src, node, key, "'" + mode + "' is not a mode (expected prior or first-phase)");
}

void parse_history_table(const std::string& src, const toml::table& t, StudySpec& spec,
                         const std::filesystem::path& base_dir) {
  check_keys(src, t, "history.",
             {"mode", "deviation_reference", "individuals", "first_phase_trials"});
  if (const auto* v = t.get("mode")) spec.history = history_mode_of(src, *v, "history.mode");
  if (const auto* v = t.get("deviation_reference"))
    spec.deviation_reference = path_of(src, *v, "history.deviation_reference", base_dir);
  if (const auto* v = t.get("individuals"))
    spec.history_individuals = path_of(src, *v, "history.individuals", base_dir);
  if (const auto* v = t.get("first_phase_trials"))
    spec.first_phase_trials =
        static_cast<int>(integer_in(src, *v, "history.first_phase_trials", 1, 100000));
}

LearnerEntry parse_learner(const std::string& src, const toml::table& t, std::size_t index) {
  const std::string prefix = "learner[" + std::to_string(index) + "].";
  check_keys(src, t, prefix, {"name", "label", "budget", "history", "settings"});
  LearnerEntry entry;
  const auto* name = t.get("name");
  if (name == nullptr) fail(src, t, prefix + "name", "missing (expected a learner name)");
  entry.name = string_of(src, *name, prefix + "name");
  const auto& names = deal::learner_names();
  if (std::find(names.begin(), names.end(), entry.name) == names.end()) {
    std::string expected;
    for (const auto& n : names) expected += (expected.empty() ? "" : ", ") + n;
    fail(src, *name, prefix + "name",
         "unknown learner '" + entry.name + "' (expected one of: " + expected + ")");
  }
  entry.line = static_cast<int>(t.source().begin.line);
  entry.label = entry.name;
  const toml::node* label_node = t.get("label");
  if (label_node != nullptr) entry.label = string_of(src, *label_node, prefix + "label");
  check_file_name(src, label_node != nullptr ? *label_node : *name, prefix + "label", entry.label);
  if (const auto* v = t.get("budget"))
    entry.budget = static_cast<int>(integer_in(src, *v, prefix + "budget", 1, 100000));
  if (const auto* v = t.get("history")) {
    entry.history = history_mode_of(src, *v, prefix + "history");
    if (!deal::uses_history(entry.name)) {
      fail(src, *v, prefix + "history",
           "learner '" + entry.name +
               "' has no history (expected the key only on deal or deal-wear)");
    }
  }
  if (const auto* v = t.get("settings")) {
    for (const auto& [k, node] : table_of(src, *v, prefix + "settings")) {
      const std::string key(k.str());
      entry.settings.emplace_back(key, number_of(src, node, prefix + "settings." + key));
    }
  }
  return entry;
}

}  // namespace

StudySpec parse_study_spec(const std::string& toml_text, const std::string& source_name,
                           const std::filesystem::path& base_dir) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << source_name << ":" << e.source().begin.line << ": " << e.description();
    throw std::invalid_argument(msg.str());
  }
  StudySpec spec;
  spec.source_text = toml_text;
  spec.source_path = source_name;
  spec.urdf = base_dir / "robots/aibo_ers7/aibo_ers7.urdf";
  spec.servos = base_dir / "robots/aibo_ers7/servos.toml";
  spec.deviation_reference = base_dir / "data/thesis/thesis_deviation_reference.csv";
  spec.history_individuals = base_dir / "data/thesis/thesis_laps.csv";

  check_keys(source_name, root, "",
             {"study", "target", "noise", "protocol", "robot", "history", "search", "learner"});
  if (const auto* n = root.get("study"))
    parse_study_table(source_name, table_of(source_name, *n, "study"), spec);
  if (const auto* n = root.get("target"))
    parse_target_table(source_name, table_of(source_name, *n, "target"), spec);
  if (const auto* n = root.get("noise"))
    parse_noise_table(source_name, table_of(source_name, *n, "noise"), spec);
  if (const auto* n = root.get("protocol"))
    parse_protocol_table(source_name, table_of(source_name, *n, "protocol"), spec);
  if (const auto* n = root.get("robot"))
    parse_robot_table(source_name, table_of(source_name, *n, "robot"), spec, base_dir);
  if (const auto* n = root.get("history"))
    parse_history_table(source_name, table_of(source_name, *n, "history"), spec, base_dir);
  if (const auto* n = root.get("search"))
    parse_search_table(source_name, table_of(source_name, *n, "search"), spec);

  const auto* learners = root.get("learner");
  if (learners == nullptr) {
    throw std::invalid_argument(
        source_name + ": key 'learner': missing (expected at least one [[learner]] table)");
  }
  const auto* array = learners->as_array();
  if (array == nullptr || array->empty())
    fail(source_name, *learners, "learner", "expected an array of [[learner]] tables");
  std::set<std::string> labels;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& node = *array->get(i);
    LearnerEntry entry = parse_learner(
        source_name, table_of(source_name, node, "learner[" + std::to_string(i) + "]"), i);
    if (!labels.insert(entry.label).second) {
      fail(source_name, node, "learner[" + std::to_string(i) + "].label",
           "'" + entry.label + "' appears twice (labels must be unique)");
    }
    spec.learners.push_back(std::move(entry));
  }
  if (spec.reference.empty()) {
    const auto deal = std::find_if(spec.learners.begin(), spec.learners.end(),
                                   [](const LearnerEntry& e) { return e.label == "deal"; });
    spec.reference = deal != spec.learners.end() ? deal->label : spec.learners.front().label;
  } else if (labels.count(spec.reference) == 0) {
    const toml::node& node = *root.get("study")->as_table()->get("reference");
    fail(source_name, node, "study.reference",
         "'" + spec.reference + "' is not the label of a [[learner]] (expected one of the labels)");
  }
  return spec;
}

StudySpec load_study_spec(const std::filesystem::path& path,
                          const std::filesystem::path& base_dir) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path.string() + ": cannot open study spec");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_study_spec(text.str(), path.string(), base_dir);
}

int budget_of(const StudySpec& spec, const LearnerEntry& learner) {
  return learner.budget.value_or(spec.budget);
}

HistoryMode history_of(const StudySpec& spec, const LearnerEntry& learner) {
  return learner.history.value_or(spec.history);
}

bool pays_first_phase(const StudySpec& spec, const LearnerEntry& learner) {
  return deal::uses_history(learner.name) && history_of(spec, learner) == HistoryMode::kFirstPhase;
}

std::size_t reference_index(const StudySpec& spec) {
  for (std::size_t i = 0; i < spec.learners.size(); ++i) {
    if (spec.learners[i].label == spec.reference) return i;
  }
  throw std::invalid_argument(spec.source_path.string() + ": key 'study.reference': '" +
                              spec.reference + "' is not the label of a learner");
}

}  // namespace wearlab::study
