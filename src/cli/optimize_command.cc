// `wearlab optimize`: one learner on a standard test function (DESIGN.md, "The command-line
// contract"), for checking learners against published behaviour.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "deal/function_optimization.h"
#include "deal/learner_factory.h"

namespace wearlab::cli {

namespace {

struct OptimizeArgs {
  deal::FunctionRunOptions run;
  std::vector<std::string> settings;  // KEY=VALUE
  std::string trace;
  bool json = false;
};

std::string number(double v) {
  if (std::isnan(v)) {
    return "";
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

deal::SettingsList parse_settings(const std::vector<std::string>& items) {
  deal::SettingsList list;
  for (const auto& item : items) {
    const auto eq = item.find('=');
    double value = 0.0;
    std::size_t used = 0;
    bool ok = eq != std::string::npos && eq > 0;
    if (ok) {
      try {
        value = std::stod(item.substr(eq + 1), &used);
      } catch (const std::exception&) {
        ok = false;
      }
      ok = ok && used == item.size() - eq - 1;
    }
    if (!ok) {
      throw std::invalid_argument("--set " + item + ": expected KEY=NUMBER");
    }
    list.emplace_back(item.substr(0, eq), value);
  }
  return list;
}

void write_trace(const std::string& path, const deal::FunctionRunResult& result, int dimension) {
  std::ofstream out(path);
  if (!out) {
    throw std::invalid_argument("--trace " + path + ": cannot be written");
  }
  out << "candidate,evaluation,phase,origin,clamped,rejected_reason,measured_value,value,"
         "best_value";
  for (int g = 0; g < dimension; ++g) {
    char name[16];
    std::snprintf(name, sizeof name, ",x%02d", g + 1);
    out << name;
  }
  out << "\n";
  for (const auto& row : result.trace) {
    out << row.candidate << "," << (row.evaluation > 0 ? std::to_string(row.evaluation) : "") << ","
        << row.phase << "," << row.origin << "," << (row.clamped ? 1 : 0) << ",\""
        << row.rejected_reason << "\"," << number(row.measured) << "," << number(row.value) << ","
        << number(row.best_value);
    for (Eigen::Index g = 0; g < row.genes.size(); ++g) {
      out << "," << number(row.genes[g]);
    }
    out << "\n";
  }
}

void run_optimize(OptimizeArgs& args, CommandStatus& status) {
  args.run.settings = parse_settings(args.settings);
  const deal::FunctionRunResult result = deal::run_on_test_function(args.run);
  if (!args.trace.empty()) {
    write_trace(args.trace, result, args.run.dimension);
  }
  if (args.json) {
    nlohmann::json j;
    j["learner"] = args.run.learner;
    j["function"] = args.run.function;
    j["dimension"] = args.run.dimension;
    j["budget"] = args.run.budget;
    j["seed"] = args.run.seed;
    j["target"] = args.run.target;
    j["evaluations"] = result.evaluations;
    j["rejected"] = result.rejected;
    j["evaluations_to_target"] = result.evaluations_to_target
                                     ? nlohmann::json(*result.evaluations_to_target)
                                     : nlohmann::json(nullptr);
    j["best_value"] = result.best_value;
    j["best_evaluated_value"] = result.best_evaluated_value;
    j["best_genes"] = std::vector<double>(result.best_genes.data(),
                                          result.best_genes.data() + result.best_genes.size());
    j["stop_reason"] = result.stop_reason;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "learner " << args.run.learner << " on " << args.run.function
              << " (n = " << args.run.dimension << ", seed " << args.run.seed << ")\n"
              << "best_value " << number(result.best_value) << "\n"
              << "best_evaluated_value " << number(result.best_evaluated_value) << "\n"
              << "evaluations " << result.evaluations << " (rejected " << result.rejected
              << ", stopped by " << result.stop_reason << ")\n"
              << "evaluations_to_target "
              << (result.evaluations_to_target ? std::to_string(*result.evaluations_to_target)
                                               : std::string("not reached"))
              << " (target " << number(args.run.target) << ")\n";
  }
  status.exit_code = 0;
}

}  // namespace

void add_optimize_command(CLI::App& root, CommandStatus& status) {
  auto args = std::make_shared<OptimizeArgs>();
  CLI::App* cmd = root.add_subcommand(
      "optimize", "run one learner on a standard test function (minimised, box [-5, 5]^n)");
  std::string names;
  for (const auto& n : deal::learner_names()) {
    names += (names.empty() ? "" : ", ") + n;
  }
  cmd->add_option("--learner", args->run.learner, "learner: " + names)->required();
  cmd->add_option("--function", args->run.function,
                  "sphere, ellipsoid, rosenbrock, rastrigin, or noisy- before any of them")
      ->required();
  cmd->add_option("--dim", args->run.dimension, "dimension n")->required();
  cmd->add_option("--budget", args->run.budget, "evaluations")->required();
  cmd->add_option("--seed", args->run.seed, "seed")->required();
  cmd->add_option("--target", args->run.target, "f value that counts as reached (default 1e-8)");
  cmd->add_option("--trace", args->trace, "write every proposal as CSV to this file");
  cmd->add_flag("--json", args->json, "print the result as JSON on stdout");
  cmd->add_option("--set", args->settings, "a learner setting KEY=VALUE (repeatable)");
  cmd->add_option("--noise", args->run.noise_level,
                  "beta of the noisy variants' factor exp(beta N(0,1)) (default 0.1)");
  cmd->add_option("--step-fraction", args->run.step_fraction,
                  "gene step as a fraction of the box width (default 0.02)");
  cmd->add_option("--first-phase", args->run.first_phase,
                  "deal: GA evaluations of the first phase (default: half the budget)");
  cmd->callback([args, &status]() { run_optimize(*args, status); });
}

}  // namespace wearlab::cli
