#include "deal/learner.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace wearlab::deal {

Learner::Learner(const SearchSpace& space, const std::vector<Eigen::VectorXd>& initial_population,
                 const std::vector<double>& initial_values, std::uint64_t seed)
    : space_(space), rng_(seed) {
  space_.validate();
  for (std::size_t i = 0; i < initial_population.size(); ++i) {
    const std::string what = "initial individual " + std::to_string(i + 1);
    space_.check_genes(initial_population[i], what);
    if (!space_.contains(initial_population[i])) {
      throw std::invalid_argument(what +
                                  " lies outside the search space, expected every gene "
                                  "within [lower, upper]");
    }
  }
  if (!initial_values.empty() && initial_values.size() != initial_population.size()) {
    throw std::invalid_argument("initial values: " + std::to_string(initial_values.size()) +
                                " values for " + std::to_string(initial_population.size()) +
                                " initial individuals, expected none or one each");
  }
  for (std::size_t i = 0; i < initial_values.size(); ++i) {
    if (!std::isfinite(initial_values[i])) {
      throw std::invalid_argument("initial value " + std::to_string(i + 1) + " = " +
                                  std::to_string(initial_values[i]) + ", expected a finite value");
    }
  }
  initial_ = initial_population;
  initial_values_ = initial_values;
  best_.genes = initial_.empty() ? space_.centre() : initial_.front();
  for (std::size_t i = 0; i < initial_values_.size(); ++i) {
    if (!best_.evaluated || initial_values_[i] > best_.value) {
      best_ = {initial_[i], initial_values_[i], true};
    }
  }
}

Candidate Learner::ask() {
  if (phase_ == Phase::kAsked) {
    throw std::logic_error("ask: candidate " + std::to_string(pending_.id) +
                           " was asked but never screened");
  }
  if (phase_ == Phase::kAccepted) {
    throw std::logic_error("ask: candidate " + std::to_string(pending_.id) +
                           " was accepted but its value was never told");
  }
  Candidate c;
  if (initial_values_.size() < initial_.size()) {
    // the initial population is walked first, in order
    c.genes = initial_[initial_values_.size()];
    c.origin = "initial";
    pending_initial_ = true;
  } else {
    if (!started_) {
      start(initial_, initial_values_);
      started_ = true;
    }
    c = propose();
    pending_initial_ = false;
  }
  c.id = next_id_++;
  pending_ = c;
  phase_ = Phase::kAsked;
  return c;
}

void Learner::check_pending(const Candidate& candidate, const char* what) const {
  if (candidate.id != pending_.id || candidate.genes.size() != pending_.genes.size() ||
      candidate.genes != pending_.genes) {
    throw std::logic_error(std::string(what) + ": candidate " + std::to_string(candidate.id) +
                           " is not the pending candidate " + std::to_string(pending_.id));
  }
}

ScreenResult Learner::screen(const Candidate& candidate) {
  if (phase_ != Phase::kAsked) {
    throw std::logic_error("screen: no candidate awaits screening");
  }
  check_pending(candidate, "screen");
  ScreenResult result = pending_initial_ ? ScreenResult::accept() : judge(pending_);
  if (result.accepted) {
    phase_ = Phase::kAccepted;
  } else {
    ++rejected_;
    phase_ = Phase::kIdle;
  }
  return result;
}

ScreenResult Learner::judge(const Candidate&) {
  return ScreenResult::accept();
}

void Learner::observe_cost(const Candidate&, double, double) {}

void Learner::tell(const Candidate& candidate, double measured_value) {
  tell(candidate, measured_value, 0.0);
}

void Learner::tell(const Candidate& candidate, double measured_value, double cost) {
  if (phase_ != Phase::kAccepted) {
    throw std::logic_error("tell: no accepted candidate awaits its value");
  }
  check_pending(candidate, "tell");
  if (!std::isfinite(measured_value)) {
    throw std::invalid_argument("tell: candidate " + std::to_string(candidate.id) +
                                " measured value " + std::to_string(measured_value) +
                                ", expected a finite value");
  }
  if (!std::isfinite(cost) || cost < 0.0) {
    throw std::invalid_argument("tell: candidate " + std::to_string(candidate.id) + " cost " +
                                std::to_string(cost) + ", expected a finite robot life used >= 0");
  }
  phase_ = Phase::kIdle;
  ++told_;
  if (!best_.evaluated || measured_value > best_.value) {
    best_ = {pending_.genes, measured_value, true};
  }
  observe_cost(pending_, measured_value, cost);
  if (pending_initial_) {
    initial_values_.push_back(measured_value);
  } else {
    learn(pending_, measured_value);
  }
}

std::string Learner::state() const {
  std::ostringstream out;
  out << "learner " << name() << "\n";
  out << "asked " << next_id_ << " told " << told_ << " rejected " << rejected_ << " phase "
      << static_cast<int>(phase_) << " started " << started_ << "\n";
  out << "pending " << pending_.id << " initial " << pending_initial_ << " clamped "
      << pending_.clamped << " origin " << pending_.origin << " genes ";
  write_vector(out, pending_.genes);
  out << "\nbest " << best_.evaluated << " ";
  write_vector(out, Eigen::VectorXd::Constant(1, best_.value));
  out << " genes ";
  write_vector(out, best_.genes);
  out << "\ninitial values";
  for (const double v : initial_values_) {
    write_vector(out << " ", Eigen::VectorXd::Constant(1, v));
  }
  out << "\nrng " << rng_ << "\n";
  write_state(out);
  return out.str();
}

void Learner::write_vector(std::ostream& out, const Eigen::VectorXd& v) {
  char buffer[32];
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, "%.17g", v[i]);
    out << (i == 0 ? "" : " ") << buffer;
  }
}

Eigen::VectorXd Learner::best_of(const std::vector<Eigen::VectorXd>& population,
                                 const std::vector<double>& values) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < values.size(); ++i) {
    if (values[i] > values[best]) {
      best = i;
    }
  }
  return population.at(best);
}

}  // namespace wearlab::deal
