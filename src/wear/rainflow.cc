#include "wear/rainflow.h"

namespace wearlab::wear {

std::vector<RainflowCycle> count_rainflow(const std::vector<double>& samples) {
  std::vector<RainflowCycle> cycles;
  const auto keep = [&](const RainflowCycle& c) { cycles.push_back(c); };
  RainflowCounter counter;
  for (double x : samples) counter.push(x, keep);
  counter.for_each_residue_cycle(keep);
  return cycles;
}

}  // namespace wearlab::wear
