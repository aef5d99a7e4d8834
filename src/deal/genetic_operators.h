#pragma once
/// The thesis's genetic operators (chapter 3, §3.2.1 of ../shared/thesis/deal-thesis.txt):
/// roulette-wheel selection of two distinct parents, two-point crossover giving one child,
/// mutation by constants drawn from an array, and clamping to a region (the tolerant
/// threshold, §3.2.2). Free functions, so each can be checked against hand-computed examples.

#include <utility>

#include <Eigen/Core>

#include "deal/random.h"

namespace wearlab::deal {

/// Roulette weights from fitness values (speeds): the values themselves when none is negative
/// (the thesis's speeds in cm/s); otherwise each value minus the smallest (windowing), so
/// negated test-function values can be selected too. (m x 1) → (m x 1).
Eigen::VectorXd roulette_weights(const Eigen::VectorXd& fitness);

/// Probability of each individual being drawn by one spin: weight / total weight; uniform when
/// every weight is zero. (m x 1).
Eigen::VectorXd roulette_probabilities(const Eigen::VectorXd& weights);

/// One spin of the wheel over every individual except `excluded` (-1: none). When the
/// remaining weights are all zero the draw is uniform over the remaining individuals.
int roulette_draw(const Eigen::VectorXd& weights, Rng& rng, int excluded = -1);

/// Two distinct parents: the first by one spin; the second by spinning again until it differs
/// from the first (thesis Figure 3.26: "for two consecutive similar numbers, the first number
/// is kept while the second number is collected by repeating the generator"), drawn directly
/// from the wheel without the first, which has the same distribution and always ends.
/// Needs at least two individuals.
std::pair<int, int> select_parents(const Eigen::VectorXd& weights, Rng& rng);

/// The result of a two-point crossover.
struct Crossover {
  Eigen::VectorXd child;  ///< (n x 1)
  int first_cut = 0;      ///< genes [0, first_cut) come from parent one
  int second_cut = 0;     ///< genes [first_cut, second_cut) from parent two, the rest from one
};

/// Two-point crossover (thesis Figure 3.27): the child is cut into three non-empty segments,
/// the first and last from parent one and the middle from parent two; the cut pair is drawn
/// uniformly from 1 <= first_cut < second_cut <= n - 1. Needs n >= 3.
Crossover two_point_crossover(const Eigen::VectorXd& parent_one, const Eigen::VectorXd& parent_two,
                              Rng& rng);

/// The thesis's array of mutation constants (Figure 3.28, "Array of Twelve Constant Values"),
/// one row per gene: gene g's constants are scale × step_g × {-k, ..., -1, 1, ..., k} with
/// k = count / 2. (n x count); count must be even and >= 2.
Eigen::MatrixXd mutation_constants(const Eigen::VectorXd& step, int count, double scale);

/// How a child is mutated.
struct MutationParameters {
  double individual_probability = 0.82;  ///< chance the child is mutated at all
  double gene_probability = 0.25;        ///< chance of each gene, when exact_gene_count is 0
  int exact_gene_count = 0;              ///< > 0: exactly this many distinct genes instead
};

/// A mutated child.
struct Mutation {
  Eigen::VectorXd genes;  ///< (n x 1), before any clamping
  bool mutated = false;   ///< whether the child was chosen for mutation
  int mutated_genes = 0;  ///< how many genes received a constant
};

/// Mutation (thesis §3.2.1): with `individual_probability` the child is mutated; then the
/// first generator picks the genes (each with `gene_probability`, or exactly
/// `exact_gene_count` distinct ones) and the second picks, for each, one of its constants,
/// which is added to the gene.
Mutation mutate(const Eigen::VectorXd& genes, const Eigen::MatrixXd& constants,
                const MutationParameters& parameters, Rng& rng);

/// Genes clamped into [lower, upper], and how many were moved (the tolerant threshold,
/// thesis Figure 3.30: "IF parameter LESS THAN safe region THEN parameter EQUAL TO safe region
/// value").
std::pair<Eigen::VectorXd, int> clamp_to_region(const Eigen::VectorXd& genes,
                                                const Eigen::VectorXd& lower,
                                                const Eigen::VectorXd& upper);

}  // namespace wearlab::deal
