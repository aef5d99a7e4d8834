#include "deal/hill_climber.h"

#include <algorithm>
#include <ostream>

namespace wearlab::deal {

void HillClimbingSettings::validate(int dimension) const {
  require_setting(sweep_length >= 1, "hill-climbing", "sweep_length", sweep_length,
                  "an integer >= 1");
  require_setting(min_steps > 0.0, "hill-climbing", "min_steps", min_steps,
                  "a number of steps > 0 (0 would walk the current individual again)");
  require_setting(max_steps > min_steps, "hill-climbing", "max_steps", max_steps,
                  "a number of steps > min_steps = " + std::to_string(min_steps));
  require_setting(genes_per_step >= 0 && genes_per_step <= dimension, "hill-climbing",
                  "genes_per_step", genes_per_step,
                  "0 (every gene) or a count up to the " + std::to_string(dimension) + " genes");
}

HillClimbingSettings parse_hill_climbing_settings(const SettingsList& list) {
  SettingsReader reader("hill-climbing", list);
  HillClimbingSettings s;
  reader.read("sweep_length", s.sweep_length);
  reader.read("min_steps", s.min_steps);
  reader.read("max_steps", s.max_steps);
  reader.read("genes_per_step", s.genes_per_step);
  reader.finish();
  return s;
}

HillClimber::HillClimber(const HillClimbingSettings& settings, const SearchSpace& space,
                         const std::vector<Eigen::VectorXd>& initial_population,
                         const std::vector<double>& initial_values, std::uint64_t seed)
    : Learner(space, population_or_centre(space, initial_population), initial_values, seed),
      settings_(settings),
      min_array_(settings.min_steps * space.step),
      max_array_(settings.max_steps * space.step) {
  settings_.validate(space.dimension());
}

std::unique_ptr<Learner> HillClimber::clone() const {
  return std::make_unique<HillClimber>(*this);
}

void HillClimber::start(const std::vector<Eigen::VectorXd>& population,
                        const std::vector<double>& values) {
  current_ = best_of(population, values);
  current_value_ = values.empty() ? 0.0 : *std::max_element(values.begin(), values.end());
}

void HillClimber::advance_counter() {
  // count up to the maximum, then down to the minimum, alternately
  if (counter_ + direction_ > settings_.sweep_length || counter_ + direction_ < 0) {
    direction_ = -direction_;
  }
  counter_ += direction_;
}

Candidate HillClimber::propose() {
  const double u = static_cast<double>(counter_) / settings_.sweep_length;
  const Eigen::VectorXd constant = min_array_ + u * (max_array_ - min_array_);
  const int n = space().dimension();
  Eigen::VectorXd genes = current_;
  const auto perturb = [&](int g) {
    const double sign = uniform01(rng()) < 0.5 ? -1.0 : 1.0;
    genes[g] += sign * constant[g];
  };
  if (settings_.genes_per_step == 0) {
    for (int g = 0; g < n; ++g) {
      perturb(g);
    }
  } else {
    for (int k = 0; k < settings_.genes_per_step; ++k) {
      perturb((gene_cursor_ + k) % n);
    }
    gene_cursor_ = (gene_cursor_ + settings_.genes_per_step) % n;
  }
  advance_counter();
  Candidate c;
  c.genes = space().clamp(genes);
  c.clamped = c.genes != genes;
  c.origin = "perturbation";
  return c;
}

void HillClimber::learn(const Candidate& candidate, double value) {
  if (value > current_value_) {
    current_ = candidate.genes;
    current_value_ = value;
  }
}

void HillClimber::write_state(std::ostream& out) const {
  out << "counter " << counter_ << " direction " << direction_ << " cursor " << gene_cursor_
      << "\ncurrent ";
  write_vector(out, current_);
  out << "\ncurrent value ";
  write_vector(out, Eigen::VectorXd::Constant(1, current_value_));
  out << "\n";
}

}  // namespace wearlab::deal
