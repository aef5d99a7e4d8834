#include "deal/genetic_learner.h"

#include <optional>
#include <ostream>
#include <stdexcept>

namespace wearlab::deal {

void GaSettings::validate(int dimension, const std::string& learner) const {
  require_setting(population_size >= 2, learner, "population_size", population_size,
                  "an integer >= 2");
  require_setting(mutation_probability >= 0.0 && mutation_probability <= 1.0, learner,
                  "mutation_probability", mutation_probability, "a probability in [0, 1]");
  require_setting(gene_mutation_probability >= 0.0 && gene_mutation_probability <= 1.0, learner,
                  "gene_mutation_probability", gene_mutation_probability,
                  "a probability in [0, 1]");
  require_setting(mutated_gene_count >= 0 && mutated_gene_count <= dimension, learner,
                  "mutated_gene_count", mutated_gene_count,
                  "0 (each gene by its probability) or a count up to the " +
                      std::to_string(dimension) + " genes");
  require_setting(mutation_constant_count >= 2 && mutation_constant_count % 2 == 0, learner,
                  "mutation_constant_count", mutation_constant_count, "an even integer >= 2");
  require_setting(mutation_constant_scale > 0.0, learner, "mutation_constant_scale",
                  mutation_constant_scale, "a scale > 0");
  require_setting(replacement >= 0 && replacement <= 2, learner, "replacement", replacement,
                  "0 (faster than the slowest), 1 (faster than the fastest) or 2 (always)");
  require_setting(dimension >= 3, learner, "(gene count)", dimension,
                  "at least 3 genes for two-point crossover into three segments");
}

void GaSettings::read(SettingsReader& reader) {
  reader.read("population_size", population_size);
  reader.read("mutation_probability", mutation_probability);
  reader.read("gene_mutation_probability", gene_mutation_probability);
  reader.read("mutated_gene_count", mutated_gene_count);
  reader.read("mutation_constant_count", mutation_constant_count);
  reader.read("mutation_constant_scale", mutation_constant_scale);
  reader.read("replacement", replacement);
  reader.read("inherit_replaced_fitness", inherit_replaced_fitness);
}

void DealSettings::validate(int dimension, const std::string& learner) const {
  ga.validate(dimension, learner);
  require_setting(diversity_reference >= 1 && diversity_reference <= dimension, learner,
                  "diversity_reference", diversity_reference,
                  "an integer from 1 to the gene count " + std::to_string(dimension));
  require_setting(tolerant_sigmas > 0.0, learner, "tolerant_sigmas", tolerant_sigmas,
                  "a number of deviations > 0");
  require_setting(tolerant_min_fraction > 0.0 && tolerant_min_fraction <= 1.0, learner,
                  "tolerant_min_fraction", tolerant_min_fraction, "a fraction in (0, 1]");
}

void DealSettings::read(SettingsReader& reader) {
  ga.read(reader);
  reader.read("diversity_reference", diversity_reference);
  reader.read("screening", screening);
  reader.read("tolerant_sigmas", tolerant_sigmas);
  reader.read("tolerant_min_fraction", tolerant_min_fraction);
}

const std::vector<std::string>& deal_only_setting_keys() {
  static const std::vector<std::string> keys = {"diversity_reference", "screening",
                                                "tolerant_sigmas", "tolerant_min_fraction"};
  return keys;
}

GaSettings parse_ga_settings(const SettingsList& list) {
  SettingsReader reader("ga", list);
  GaSettings s;
  s.read(reader);
  reader.finish();
  return s;
}

DealSettings parse_deal_settings(const SettingsList& list) {
  SettingsReader reader("deal", list);
  DealSettings s;
  s.read(reader);
  reader.finish();
  return s;
}

namespace {

// the given population, or population_size individuals drawn uniformly in the box
std::vector<Eigen::VectorXd> population_or_sample(const SearchSpace& space,
                                                  const std::vector<Eigen::VectorXd>& given,
                                                  int size, std::uint64_t seed,
                                                  const std::string& learner) {
  space.validate();
  if (!given.empty()) {
    if (static_cast<int>(given.size()) != size) {
      throw std::invalid_argument(
          learner + ": initial population of " + std::to_string(given.size()) +
          " individuals, expected population_size = " + std::to_string(size) + " (or none)");
    }
    return given;
  }
  Rng rng(derive_seed(seed, "initial population"));
  std::vector<Eigen::VectorXd> sample;
  for (int i = 0; i < size; ++i) {
    Eigen::VectorXd x(space.dimension());
    for (int g = 0; g < space.dimension(); ++g) {
      x[g] = uniform(rng, space.lower[g], space.upper[g]);
    }
    sample.push_back(x);
  }
  return sample;
}

int checked_dimension(const SearchSpace& space) {
  space.validate();
  return space.dimension();
}

}  // namespace

GeneticLearner::GeneticLearner(const GaSettings& settings, const SearchSpace& space,
                               const std::vector<Eigen::VectorXd>& initial_population,
                               const std::vector<double>& initial_values, std::uint64_t seed)
    : Learner(
          space,
          (settings.validate(checked_dimension(space), "ga"),
           population_or_sample(space, initial_population, settings.population_size, seed, "ga")),
          initial_values, seed),
      settings_(settings),
      region_lower_(space.lower),
      region_upper_(space.upper),
      constants_(mutation_constants(space.step, settings.mutation_constant_count,
                                    settings.mutation_constant_scale)) {}

GeneticLearner::GeneticLearner(const DealSettings& settings, const DealHistory& history,
                               const SearchSpace& space,
                               const std::vector<Eigen::VectorXd>& initial_population,
                               const std::vector<double>& initial_values, std::uint64_t seed)
    : Learner(space,
              (settings.validate(checked_dimension(space)),
               population_or_sample(space, initial_population, settings.ga.population_size, seed,
                                    "deal")),
              initial_values, seed),
      settings_(settings.ga),
      deal_(true),
      diversity_reference_(settings.diversity_reference),
      history_(history),
      constants_(mutation_constants(space.step, settings.ga.mutation_constant_count,
                                    settings.ga.mutation_constant_scale)) {
  const int n = space.dimension();
  stats_ = deal::history_statistics(
      history, n,
      population_or_sample(space, initial_population, settings.ga.population_size, seed, "deal"));
  screening_ = settings.screening;
  // the tolerant threshold: the safe region around the history, inside the box
  const Eigen::VectorXd half_width = (settings.tolerant_sigmas * stats_.deviation)
                                         .cwiseMax(settings.tolerant_min_fraction * space.width());
  region_lower_ = (stats_.mean - half_width).cwiseMax(space.lower);
  region_upper_ = (stats_.mean + half_width).cwiseMin(space.upper);
  const auto explicit_bound = [&](const std::optional<Eigen::VectorXd>& bound, const char* key) {
    if (bound && bound->size() != n) {
      throw std::invalid_argument(std::string("deal: ") + key + " has " +
                                  std::to_string(bound->size()) + " genes, expected " +
                                  std::to_string(n));
    }
    return bound.has_value();
  };
  if (explicit_bound(history.safe_lower, "safe_lower")) {
    region_lower_ = space.lower.cwiseMax(*history.safe_lower);
  }
  if (explicit_bound(history.safe_upper, "safe_upper")) {
    region_upper_ = space.upper.cwiseMin(*history.safe_upper);
  }
  for (int g = 0; g < n; ++g) {
    if (!(region_lower_[g] <= region_upper_[g])) {
      throw std::invalid_argument("deal: safe region gene " + std::to_string(g + 1) + " is [" +
                                  std::to_string(region_lower_[g]) + ", " +
                                  std::to_string(region_upper_[g]) +
                                  "] within the search space, expected lower <= upper");
    }
  }
}

std::unique_ptr<Learner> GeneticLearner::clone() const {
  return std::make_unique<GeneticLearner>(*this);
}

void GeneticLearner::start(const std::vector<Eigen::VectorXd>& population,
                           const std::vector<double>& values) {
  population_ = population;
  fitness_ =
      Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

Candidate GeneticLearner::propose() {
  // selection, crossover, mutation (thesis §3.2.1)
  const auto [first, second] = select_parents(roulette_weights(fitness_), rng());
  const Crossover cross = two_point_crossover(population_[static_cast<std::size_t>(first)],
                                              population_[static_cast<std::size_t>(second)], rng());
  const MutationParameters mp{settings_.mutation_probability, settings_.gene_mutation_probability,
                              settings_.mutated_gene_count};
  const Mutation mutation = mutate(cross.child, constants_, mp, rng());
  // the tolerant threshold (DEAL) or the box (GA)
  const auto [genes, moved] = clamp_to_region(mutation.genes, region_lower_, region_upper_);
  ++offspring_;
  Candidate c;
  c.genes = genes;
  c.clamped = moved > 0;
  c.origin = "offspring";
  return c;
}

ScreenResult GeneticLearner::judge(const Candidate& candidate) {
  if (!deal_ || !screening_) {
    return ScreenResult::accept();
  }
  // the divergent threshold (thesis §3.2.2)
  const int count = divergence_count(stats_, candidate.genes);
  if (count >= diversity_reference_) {
    return ScreenResult::accept();
  }
  return ScreenResult::reject("divergent threshold: " + std::to_string(count) + " of " +
                              std::to_string(candidate.genes.size()) +
                              " genes above the deviation reference, " +
                              std::to_string(diversity_reference_) + " required");
}

void GeneticLearner::learn(const Candidate& candidate, double value) {
  // replacement of the slowest member (thesis §3.2, §3.2.1)
  Eigen::Index slowest = 0;
  Eigen::Index fastest = 0;
  fitness_.minCoeff(&slowest);
  fitness_.maxCoeff(&fastest);
  const auto rule = static_cast<Replacement>(settings_.replacement);
  const bool replace = rule == Replacement::kAlways ||
                       (rule == Replacement::kFasterThanSlowest && value > fitness_[slowest]) ||
                       (rule == Replacement::kFasterThanFastest && value > fitness_[fastest]);
  if (!replace) {
    return;
  }
  population_[static_cast<std::size_t>(slowest)] = candidate.genes;
  if (!settings_.inherit_replaced_fitness) {
    fitness_[slowest] = value;
  }
}

void GeneticLearner::write_state(std::ostream& out) const {
  out << "offspring " << offspring_ << "\nfitness ";
  write_vector(out, fitness_);
  out << "\n";
  for (std::size_t i = 0; i < population_.size(); ++i) {
    out << "member " << i << " ";
    write_vector(out, population_[i]);
    out << "\n";
  }
}

}  // namespace wearlab::deal
