#include "aibo/sim/service_life.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "wear/servo_bank.h"

namespace wearlab::aibo {
namespace {

constexpr double kSecondsPerHour = 3600.0;

// hours until `used` reaches 1 at the rate `delta` per `walked_s` seconds
double hours_left(double used, double delta, double walked_s) {
  if (!(delta > 0.0)) return std::numeric_limits<double>::infinity();
  return std::max(0.0, 1.0 - used) * walked_s / delta / kSecondsPerHour;
}

}  // namespace

ServoLifeSpan servo_life_span(const wear::ServoParams& params, const wear::Damage& before,
                              const wear::Damage& after) {
  ServoLifeSpan span;
  for (int b = 0; b < wear::kBandCount; ++b) {
    const auto band = static_cast<wear::Band>(b);
    const wear::Damage d0 = wear::banded_damage(params, before, band);
    const wear::Damage d1 = wear::banded_damage(params, after, band);
    for (int m = 0; m < wear::kMechanismCount; ++m) {
      const auto mech = static_cast<wear::Mechanism>(m);
      span.before[b][m] = d0.of(mech);
      span.after[b][m] = d1.of(mech);
    }
  }
  return span;
}

ServiceLife extrapolate_service_life(const std::vector<ServoLifeSpan>& spans, double walked_s) {
  if (!std::isfinite(walked_s) || walked_s < 0.0) {
    throw std::invalid_argument("service life: walked time " + std::to_string(walked_s) +
                                " s, expected a finite time >= 0");
  }
  ServiceLife life;
  life.hours.resize(spans.size());
  for (std::size_t s = 0; s < spans.size(); ++s) {
    for (int b = 0; b < wear::kBandCount; ++b) {
      for (int m = 0; m < wear::kMechanismCount; ++m) {
        const double used = spans[s].after[b][m];
        const double h = hours_left(used, used - spans[s].before[b][m], walked_s);
        life.hours[s][b][m] = h;
        if (h < life.first[b].hours) life.first[b] = {h, static_cast<int>(s), m};
      }
    }
  }
  return life;
}

ServiceLifeRun walk_service_life(const SimulatedRobotModel& robot, const GaitGenes& genes,
                                 int trials, const TrialProtocol& protocol,
                                 const TrialConditions& conditions) {
  if (trials < 1) {
    throw std::invalid_argument("service life: trials " + std::to_string(trials) +
                                ", expected at least 1");
  }
  // walk back to back from a new robot, so the last trial starts warm
  wear::ServoBank bank(robot.servo_table());
  wear::ServoBankState before = bank.snapshot();
  ServiceLifeRun run;
  run.trials = trials;
  for (int k = 0; k < trials; ++k) {
    before = bank.snapshot();
    run.last = run_trial(robot, genes, protocol, conditions, bank, WearFeedback::kOn, nullptr);
  }
  const wear::ServoBankState after = bank.snapshot();
  std::vector<ServoLifeSpan> spans;
  spans.reserve(wear::kServoCount);
  for (int s = 0; s < wear::kServoCount; ++s) {
    spans.push_back(servo_life_span(robot.servo_table().params(s), before.servos[s].damage,
                                    after.servos[s].damage));
  }
  run.life = extrapolate_service_life(spans, run.last.sim_time_s);
  return run;
}

}  // namespace wearlab::aibo
