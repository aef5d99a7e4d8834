#pragma once
/// Streaming rainflow cycle counting, the three-point algorithm of ASTM E1049-85 §5.4.4
/// (../shared/references/gear-fatigue-and-rainflow.md §1.2): samples are reduced to reversals
/// on the fly (plateaus skipped), every range Y that is not larger than the range X after it
/// is counted (half a cycle when Y contains the history's starting point, one cycle
/// otherwise), and the ranges still open form the residue, counted as half cycles.
///
/// The counter is a value: its whole state is the residue stack (the reversals still open,
/// followed by the running extreme of the newest excursion), so a saved counter continues a
/// history exactly, across calls and across trials.
///
/// Example:
/// @code
///   wear::RainflowCounter counter;
///   double cycles = 0.0;
///   for (double x : {-2.0, 1.0, -3.0, 5.0}) {
///     counter.push(x, [&](const wear::RainflowCycle& c) { cycles += c.count; });
///   }
///   counter.for_each_residue_cycle([&](const wear::RainflowCycle& c) { cycles += c.count; });
/// @endcode

#include <cmath>
#include <vector>

namespace wearlab::wear {

/// One counted cycle: the load moved from `from` to `to` (and back, for a full cycle).
struct RainflowCycle {
  double from = 0.0;   ///< first reversal of the range [load unit]
  double to = 0.0;     ///< second reversal of the range [load unit]
  double count = 0.0;  ///< 0.5 or 1.0 [cycles]

  /// |to − from| [load unit].
  double range() const { return std::abs(to - from); }
  /// (from + to) / 2 [load unit].
  double mean() const { return 0.5 * (from + to); }
};

/// Streaming ASTM E1049-85 three-point rainflow counter.
class RainflowCounter {
 public:
  /// A counter that has seen nothing.
  RainflowCounter() = default;
  /// A counter continuing from a saved stack (see `stack()`).
  explicit RainflowCounter(std::vector<double> stack) : stack_(std::move(stack)) {}

  /// Adds one sample; `sink(const RainflowCycle&)` receives every cycle the sample closes.
  template <typename Sink>
  void push(double x, Sink&& sink) {
    const std::size_t n = stack_.size();
    if (n == 0) {
      stack_.push_back(x);
      return;
    }
    const double top = stack_.back();
    if (x == top) return;  // a plateau is no reversal
    if (n >= 2 && (top - stack_[n - 2] > 0.0) == (x - top > 0.0)) {
      stack_.back() = x;  // the excursion goes on: a new running extreme
      return;
    }
    // `top` is a reversal: count what it closes, then x starts the next excursion
    extract(stack_, sink);
    stack_.push_back(x);
  }

  /// Cycles the residue would give if the history ended now (the running extreme taken as
  /// the last reversal, the ranges left open counted as half cycles), without changing the
  /// counter.
  template <typename Sink>
  void for_each_residue_cycle(Sink&& sink) const {
    std::vector<double> scratch;
    for_each_residue_cycle(sink, scratch);
  }
  /// The same, working in `scratch` (reused between calls to spare an allocation).
  template <typename Sink>
  void for_each_residue_cycle(Sink&& sink, std::vector<double>& scratch) const {
    scratch.assign(stack_.begin(), stack_.end());
    extract(scratch, sink);
    for (std::size_t i = 0; i + 1 < scratch.size(); ++i) {
      sink(RainflowCycle{scratch[i], scratch[i + 1], 0.5});
    }
  }

  /// The open reversals followed by the running extreme (the counter's whole state).
  const std::vector<double>& stack() const { return stack_; }

 private:
  // ASTM §5.4.4 steps 2-5 on the reversals of `s` (every point of `s` is a reversal)
  template <typename Sink>
  static void extract(std::vector<double>& s, Sink&& sink) {
    while (s.size() >= 3) {
      const std::size_t n = s.size();
      const double x = std::abs(s[n - 1] - s[n - 2]);
      const double y = std::abs(s[n - 2] - s[n - 3]);
      if (x < y) return;
      if (n == 3) {
        // Y holds the starting point: half a cycle, the start moves on
        sink(RainflowCycle{s[0], s[1], 0.5});
        s.erase(s.begin());
      } else {
        sink(RainflowCycle{s[n - 3], s[n - 2], 1.0});
        s.erase(s.begin() + static_cast<std::ptrdiff_t>(n - 3),
                s.begin() + static_cast<std::ptrdiff_t>(n - 1));
      }
    }
  }

  std::vector<double> stack_;
};

/// Every cycle of a whole history `samples`, the residue counted as half cycles, in the
/// order ASTM E1049-85 §5.4.4 counts them.
std::vector<RainflowCycle> count_rainflow(const std::vector<double>& samples);

}  // namespace wearlab::wear
