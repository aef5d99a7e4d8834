// Random gaits: walks gene vectors drawn uniformly from the genes' safe ranges, each in the
// thesis's two-lap trial with a fresh servo bank and nominal conditions, and checks that every
// trial ends as data: no exception, and every number finite unless the trial is flagged (fell,
// timeout, blew-up). About 1 s of CPU per trial.
//
//   cmake --build build --target random_gaits
//   build/bench/random_gaits --count 10000 --seed 1 --out random_gaits.csv
//
// Prints the count of each end reason, of non-finite results, of trials whose physics raised a
// warning (World::step_warnings), each split into flagged and unflagged, and of exceptions; the
// exit code is 0 only when the unflagged ones and the exceptions are 0. --out writes one CSV row
// per gait.

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>

#include "aibo/sim/simulated_robot.h"
#include "aibo/sim/trial.h"
#include "aibo/walk/gait_genes.h"
#include "deal/random.h"
#include "wear/servo_bank.h"

namespace {

using namespace wearlab;

struct Options {
  long count = 100;
  std::uint64_t seed = 1;
  std::string out;
};

Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) throw std::invalid_argument("option " + a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--count")
      o.count = std::stol(v);
    else if (a == "--seed")
      o.seed = std::stoull(v);
    else if (a == "--out")
      o.out = v;
    else
      throw std::invalid_argument("unknown option " + a + " (expected --count, --seed, --out)");
  }
  if (o.count < 1) throw std::invalid_argument("--count must be at least 1");
  return o;
}

// every number a study keeps from a trial
bool all_finite(const aibo::TrialResult& r) {
  for (const double v : {r.speed_cm_s, r.true_speed_cm_s, r.distance_m, r.sim_time_s, r.energy_j,
                         r.mechanical_work_j, r.life_used_max, r.life_used_sum, r.winding_peak_c}) {
    if (!std::isfinite(v)) return false;
  }
  for (const auto& s : r.servos) {
    if (!std::isfinite(s.winding_peak_c) || !std::isfinite(s.energy_j) ||
        !std::isfinite(s.life_used))
      return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse_options(argc, argv);
    const std::filesystem::path robot_dir =
        std::filesystem::path(WEARLAB_DATA_DIR) / "robots" / "aibo_ers7";
    const aibo::SimulatedRobotModel robot(robot_dir / "aibo_ers7.urdf", robot_dir / "servos.toml");
    const aibo::GeneSearchSpace space = aibo::gene_search_space();
    deal::Rng rng(deal::derive_seed(o.seed, "random-gaits"));
    std::ofstream csv;
    if (!o.out.empty()) {
      csv.open(o.out);
      if (!csv) throw std::invalid_argument(o.out + ": cannot be written");
      csv << "gait";
      for (int g = 1; g <= aibo::kGeneCount; ++g) csv << ",g" << (g < 10 ? "0" : "") << g;
      csv << ",end_reason,speed_cm_s,energy_j,life_used_max,winding_peak_c,finite,world_warnings,"
             "exception\n";
      csv.precision(17);
    }
    std::map<std::string, long> ends;
    long unflagged_nonfinite = 0;
    long flagged_nonfinite = 0;
    long exceptions = 0;
    long flagged_warned = 0;
    long unflagged_warned = 0;
    double best_speed_cm_s = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    for (long i = 0; i < o.count; ++i) {
      Eigen::VectorXd genes(aibo::kGeneCount);
      for (int g = 0; g < aibo::kGeneCount; ++g)
        genes[g] = deal::uniform(rng, space.lower[g], space.upper[g]);
      std::string end = "exception";
      std::string what;
      aibo::TrialResult r;
      bool finite = false;
      try {
        wear::ServoBank bank(robot.servo_table());
        r = aibo::run_trial(robot, aibo::GaitGenes::from_vector(genes), aibo::TrialProtocol{},
                            aibo::TrialConditions{}, bank);
        end = aibo::trial_end_reason_name(r.end_reason);
        finite = all_finite(r);
        const bool flagged = r.fell() || r.timed_out() || r.blew_up();
        if (!finite) ++(flagged ? flagged_nonfinite : unflagged_nonfinite);
        if (r.world_warnings.any()) ++(flagged ? flagged_warned : unflagged_warned);
        if (finite) best_speed_cm_s = std::max(best_speed_cm_s, r.speed_cm_s);
      } catch (const std::exception& e) {
        ++exceptions;
        what = e.what();
      }
      ++ends[end];
      if (csv.is_open()) {
        csv << i;
        for (int g = 0; g < aibo::kGeneCount; ++g) csv << "," << genes[g];
        csv << "," << end << "," << r.speed_cm_s << "," << r.energy_j << "," << r.life_used_max
            << "," << r.winding_peak_c << "," << (finite ? 1 : 0) << "," << r.world_warnings.total()
            << ",\"" << what << "\"\n";
      }
    }
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "random_gaits: " << o.count << " gaits (seed " << o.seed << ") in " << wall_s
              << " s wall\n";
    for (const auto& [end, n] : ends) std::cout << "  " << end << ": " << n << "\n";
    std::cout << "  non-finite results, flagged: " << flagged_nonfinite << "\n"
              << "  non-finite results, unflagged: " << unflagged_nonfinite << "\n"
              << "  physics warnings (World::step_warnings), flagged: " << flagged_warned << "\n"
              << "  physics warnings, unflagged: " << unflagged_warned << "\n"
              << "  exceptions: " << exceptions << "\n"
              << "  best finite speed: " << best_speed_cm_s << " cm/s\n";
    return unflagged_nonfinite == 0 && unflagged_warned == 0 && exceptions == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "random_gaits: " << e.what() << "\n";
    return 2;
  }
}
