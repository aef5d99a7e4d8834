#include "study/shard.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>

namespace wearlab::study {
namespace {

int parse_positive(std::string_view digits, std::string_view whole) {
  int value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size() || value < 1) {
    throw std::invalid_argument("--shard '" + std::string(whole) +
                                "': expected I/N with whole numbers 1 <= I <= N (e.g. 2/8)");
  }
  return value;
}

void check(const StudySpec& spec, Shard shard) {
  if (shard.index < 1 || shard.count < 1 || shard.index > shard.count) {
    throw std::invalid_argument("shard " + shard_text(shard) + ": expected 1 <= I <= N");
  }
  const std::size_t runs = spec.learners.size() * static_cast<std::size_t>(spec.seeds);
  if (static_cast<std::size_t>(shard.count) > runs) {
    throw std::invalid_argument("shard " + shard_text(shard) + ": study " + spec.name +
                                " has only " + std::to_string(runs) + " runs, fewer than " +
                                std::to_string(shard.count) + " shards");
  }
}

}  // namespace

Shard parse_shard(std::string_view text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) {
    throw std::invalid_argument("--shard '" + std::string(text) + "': expected I/N (e.g. 2/8)");
  }
  Shard shard;
  shard.index = parse_positive(text.substr(0, slash), text);
  shard.count = parse_positive(text.substr(slash + 1), text);
  if (shard.index > shard.count) {
    throw std::invalid_argument("--shard '" + std::string(text) + "': I must not exceed N");
  }
  return shard;
}

std::string shard_text(Shard shard) {
  return std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

std::vector<RunId> runs_longest_first(const StudySpec& spec) {
  std::vector<RunId> runs;
  for (std::size_t l = 0; l < spec.learners.size(); ++l) {
    for (int s = 1; s <= spec.seeds; ++s) runs.push_back({l, s});
  }
  std::stable_sort(runs.begin(), runs.end(), [&](const RunId& a, const RunId& b) {
    return budget_of(spec, spec.learners[a.learner]) > budget_of(spec, spec.learners[b.learner]);
  });
  return runs;
}

std::vector<RunId> shard_runs(const StudySpec& spec, Shard shard) {
  check(spec, shard);
  std::vector<long> load(static_cast<std::size_t>(shard.count), 0);
  std::vector<RunId> mine;
  for (const RunId& run : runs_longest_first(spec)) {
    const auto least = std::min_element(load.begin(), load.end());  // the first of equal loads
    *least += budget_of(spec, spec.learners[run.learner]);
    if (least - load.begin() == shard.index - 1) mine.push_back(run);
  }
  return mine;
}

nlohmann::json shard_meta(const StudySpec& spec, Shard shard) {
  nlohmann::json runs = nlohmann::json::array();
  for (const RunId& r : shard_runs(spec, shard)) {
    runs.push_back({{"learner", spec.learners[r.learner].label}, {"seed", r.seed}});
  }
  return {{"index", shard.index}, {"count", shard.count}, {"runs", runs}};
}

void select_shard(const StudySpec& spec, Shard shard, StudyOptions& options) {
  options.runs = shard_runs(spec, shard);
  options.meta_extra["shard"] = shard_meta(spec, shard);
}

}  // namespace wearlab::study
