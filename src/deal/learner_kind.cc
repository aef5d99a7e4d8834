#include "deal/learner_kind.h"

#include <stdexcept>

namespace wearlab::deal {

std::string_view learner_kind_name(LearnerKind kind) {
  switch (kind) {
    case LearnerKind::kDeal:
      return "deal";
    case LearnerKind::kGa:
      return "ga";
    case LearnerKind::kHillClimbing:
      return "hill-climbing";
    case LearnerKind::kCmaes:
      return "cmaes";
    case LearnerKind::kOnePlusOneEs:
      return "one-plus-one-es";
    case LearnerKind::kPolicyGradient:
      return "policy-gradient";
    case LearnerKind::kBayesianOptimization:
      return "bayesian-optimization";
    case LearnerKind::kRandomSearch:
      return "random-search";
    case LearnerKind::kDealWear:
      return "deal-wear";
  }
  return "unknown";
}

std::optional<LearnerKind> find_learner_kind(std::string_view name) {
  for (LearnerKind kind : kLearnerKinds) {
    if (learner_kind_name(kind) == name) return kind;
  }
  return std::nullopt;
}

LearnerKind parse_learner_kind(std::string_view name) {
  if (const std::optional<LearnerKind> kind = find_learner_kind(name)) return *kind;
  std::string valid;
  for (LearnerKind kind : kLearnerKinds) {
    valid += (valid.empty() ? "" : ", ") + std::string(learner_kind_name(kind));
  }
  throw std::invalid_argument("unknown learner '" + std::string(name) +
                              "', expected one of: " + valid);
}

bool uses_history(LearnerKind kind) {
  return kind == LearnerKind::kDeal || kind == LearnerKind::kDealWear;
}

bool has_population(LearnerKind kind) {
  return uses_history(kind) || kind == LearnerKind::kGa;
}

}  // namespace wearlab::deal
