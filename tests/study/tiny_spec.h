#pragma once
/// The tiny study the study tests share: two learners x two seeds x five trials on a one-lap
/// course of 0.3 m (box gap 0.9 m), a few seconds of simulation in all.

namespace wearlab::study::testing {

inline constexpr const char* kTinySpec = R"(
[study]
name = "tiny"
seed = 5
seeds = 2
budget = 5
population = 3
rest_s = 5.0
[protocol]
laps = 1
box_gap_m = 0.9
[[learner]]
name = "deal"
[[learner]]
name = "hill-climbing"
)";

}  // namespace wearlab::study::testing
