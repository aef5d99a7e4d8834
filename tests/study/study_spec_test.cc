#include "study/study_spec.h"

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace wearlab::study {
namespace {

// the message of the std::invalid_argument `f` throws ("" if none)
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

StudySpec parse(const std::string& text) {
  return parse_study_spec(text, "spec.toml", "/base");
}

// a full spec reads back field by field, with paths resolved against the base folder
TEST(StudySpec, ReadsEveryTable) {
  const StudySpec spec = parse(R"(
[study]
name = "s"
seed = 7
seeds = 4
budget = 50
rest_s = 12.5
wear_feedback = false
population = 6
reference = "ga-big"
[target]
speeds_cm_s = [25.0, 33]
[noise]
lap_time_sd_s = 0.1
start_yaw_sd_deg = 2.0
[protocol]
laps = 1
box_gap_m = 1.5
[robot]
urdf = "r/x.urdf"
[history]
mode = "first-phase"
first_phase_trials = 20
[[learner]]
name = "ga"
label = "ga-big"
budget = 60
settings = { population_size = 20, mutation_probability = 0.5 }
[[learner]]
name = "deal"
history = "prior"
)");
  EXPECT_EQ(spec.name, "s");
  EXPECT_EQ(spec.seed, 7u);
  EXPECT_EQ(spec.seeds, 4);
  EXPECT_EQ(spec.budget, 50);
  EXPECT_DOUBLE_EQ(spec.rest_s, 12.5);
  EXPECT_FALSE(spec.wear_feedback);
  EXPECT_EQ(spec.population, 6);
  EXPECT_EQ(spec.targets_cm_s, (std::vector<double>{25.0, 33.0}));
  EXPECT_EQ(spec.reference, "ga-big");
  EXPECT_DOUBLE_EQ(spec.noise.lap_time_sd_s, 0.1);
  EXPECT_NEAR(spec.noise.start_yaw_sd_rad, 2.0 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_EQ(spec.protocol.laps, 1);
  EXPECT_DOUBLE_EQ(spec.protocol.course.box_gap_m, 1.5);
  EXPECT_EQ(spec.urdf, std::filesystem::path("/base/r/x.urdf"));
  EXPECT_EQ(spec.servos, std::filesystem::path("/base/robots/aibo_ers7/servos.toml"));
  EXPECT_EQ(spec.history, HistoryMode::kFirstPhase);
  EXPECT_EQ(spec.first_phase_trials, 20);
  ASSERT_EQ(spec.learners.size(), 2u);
  EXPECT_EQ(history_of(spec, spec.learners[0]), HistoryMode::kFirstPhase);
  EXPECT_EQ(history_of(spec, spec.learners[1]), HistoryMode::kPrior);
  EXPECT_FALSE(pays_first_phase(spec, spec.learners[1]));
  EXPECT_EQ(reference_index(spec), 0u);
  EXPECT_EQ(spec.learners[0].label, "ga-big");
  EXPECT_EQ(budget_of(spec, spec.learners[0]), 60);
  const auto& settings = spec.learners[0].settings;
  ASSERT_EQ(settings.size(), 2u);
  const auto population = std::find_if(settings.begin(), settings.end(), [](const auto& kv) {
    return kv.first == "population_size";
  });
  ASSERT_NE(population, settings.end());
  EXPECT_DOUBLE_EQ(population->second, 20.0);
}

// with no [target] table the targets are the fixed list 28, 30, 32, 34 cm/s
TEST(StudySpec, DefaultTargetsAreFixedSpeeds) {
  const StudySpec spec = parse("[[learner]]\nname = \"ga\"\n");
  EXPECT_EQ(spec.targets_cm_s, (std::vector<double>{28.0, 30.0, 32.0, 34.0}));
}

// a relative target fails naming the file, line and key and saying targets must be absolute
TEST(StudySpec, FractionOfBestIsAnErrorNamingLineAndKey) {
  const std::string e =
      error_of([] { parse("[target]\nfraction_of_best = 0.95\n[[learner]]\nname = \"ga\"\n"); });
  EXPECT_NE(e.find("spec.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("target.fraction_of_best"), std::string::npos) << e;
  EXPECT_NE(e.find("absolute speeds"), std::string::npos) << e;
}

// targets must be an ascending list of positive speeds
TEST(StudySpec, RejectsBadTargetLists) {
  EXPECT_NE(error_of([] {
              parse("[target]\nspeeds_cm_s = [30, 28]\n[[learner]]\nname = \"ga\"\n");
            }).find("target.speeds_cm_s[1]"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              parse("[target]\nspeeds_cm_s = []\n[[learner]]\nname = \"ga\"\n");
            }).find("non-empty"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              parse("[target]\nspeeds_cm_s = [0.0]\n[[learner]]\nname = \"ga\"\n");
            }).find("out of range"),
            std::string::npos);
}

// the reference is the learner labelled deal, else the first; a label that is not a learner fails
TEST(StudySpec, ReferenceDefaultsToDealElseTheFirstLearner) {
  EXPECT_EQ(parse("[[learner]]\nname = \"ga\"\n[[learner]]\nname = \"deal\"\n").reference, "deal");
  EXPECT_EQ(
      parse("[[learner]]\nname = \"ga\"\n[[learner]]\nname = \"deal\"\nlabel = \"d2\"\n").reference,
      "ga");
  const std::string e =
      error_of([] { parse("[study]\nreference = \"cmaes\"\n[[learner]]\nname = \"ga\"\n"); });
  EXPECT_NE(e.find("spec.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("study.reference"), std::string::npos) << e;
}

// a learner's history overrides the study's mode; a bad one, or one on a learner other than
// DEAL, names the learner's key
TEST(StudySpec, HistoryIsPerLearner) {
  const StudySpec spec = parse(
      "[[learner]]\nname = \"deal\"\n[[learner]]\nname = \"deal\"\nlabel = \"deal-first-phase\"\n"
      "history = \"first-phase\"\n");
  EXPECT_FALSE(pays_first_phase(spec, spec.learners[0]));
  EXPECT_TRUE(pays_first_phase(spec, spec.learners[1]));
  const std::string e =
      error_of([] { parse("[[learner]]\nname = \"deal\"\nhistory = \"later\"\n"); });
  EXPECT_NE(e.find("learner[0].history"), std::string::npos) << e;
  const std::string ga =
      error_of([] { parse("[[learner]]\nname = \"ga\"\nhistory = \"prior\"\n"); });
  EXPECT_NE(ga.find("spec.toml:3"), std::string::npos) << ga;
  EXPECT_NE(ga.find("only on deal or deal-wear"), std::string::npos) << ga;
}

// an unknown key fails naming the file, its line and the key, and lists the keys expected
TEST(StudySpec, UnknownKeyNamesLineAndKey) {
  const std::string e =
      error_of([] { parse("[study]\nseeds = 2\nbudjet = 3\n[[learner]]\nname = \"ga\"\n"); });
  EXPECT_NE(e.find("spec.toml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("study.budjet"), std::string::npos) << e;
  EXPECT_NE(e.find("budget"), std::string::npos) << e;
}

// a negative budget fails naming the key, the value and the range
TEST(StudySpec, NegativeBudgetNamesTheRange) {
  const std::string e =
      error_of([] { parse("[study]\nbudget = -5\n[[learner]]\nname = \"ga\"\n"); });
  EXPECT_NE(e.find("spec.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("study.budget"), std::string::npos) << e;
  EXPECT_NE(e.find("-5"), std::string::npos) << e;
}

// wrong types, bad modes, duplicate labels, missing learners and TOML syntax errors are rejected
TEST(StudySpec, RejectsMalformedSpecs) {
  EXPECT_NE(error_of([] {
              parse("[study]\nseeds = \"two\"\n[[learner]]\nname = \"ga\"\n");
            }).find("study.seeds"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              parse("[history]\nmode = \"later\"\n[[learner]]\nname = \"ga\"\n");
            }).find("history.mode"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              parse("[[learner]]\nname = \"ga\"\n[[learner]]\nname = \"ga\"\n");
            }).find("appears twice"),
            std::string::npos);
  EXPECT_NE(error_of([] { parse("[study]\nseeds = 2\n"); }).find("learner"), std::string::npos);
  EXPECT_NE(error_of([] { parse("[study\nseeds = 2\n"); }).find("spec.toml:1"), std::string::npos);
  EXPECT_NE(error_of([] {
              parse("[target]\nspeed_cm_s = 30\n[[learner]]\nname = \"ga\"\n");
            }).find("speeds_cm_s"),
            std::string::npos);
}

// every error names file:line and key: study.name, start_gait, an unknown learner, the
// protocol check
TEST(StudySpec, ErrorsNameLineAndKey) {
  const auto expect = [](const std::string& text, const std::string& line_and_key) {
    const std::string e = error_of([&] { parse(text); });
    EXPECT_NE(e.find(line_and_key), std::string::npos)
        << "expected '" << line_and_key << "' in: " << e;
  };
  expect("[study]\nseeds = 2\nname = \"a,b\"\n[[learner]]\nname = \"ga\"\n",
         "spec.toml:3: key 'study.name'");
  expect("[study]\nstart_gait = \"moonwalk\"\n[[learner]]\nname = \"ga\"\n",
         "spec.toml:2: key 'study.start_gait'");
  expect("[[learner]]\nname = \"ga\"\n[[learner]]\nname = \"annealing\"\n",
         "spec.toml:4: key 'learner[1].name'");
  expect("[protocol]\nbox_gap_m = 0.7\nlap_time_limit_s = 0.2\n[[learner]]\nname = \"ga\"\n",
         "spec.toml:1: key 'protocol'");
}

// [search] narrows genes inside their safe range, read back in gene order
TEST(StudySpec, SearchLimitsReadBackInGeneOrder) {
  const StudySpec spec =
      parse("[search]\ng10 = [13.164, 13.314]\ng09 = [2.2, 2.6]\n[[learner]]\nname = \"ga\"\n");
  ASSERT_EQ(spec.search_limits.size(), 2U);
  EXPECT_EQ(spec.search_limits[0].gene, 8);  // g09
  EXPECT_EQ(spec.search_limits[0].lower, 2.2);
  EXPECT_EQ(spec.search_limits[0].upper, 2.6);
  EXPECT_EQ(spec.search_limits[1].gene, 9);  // g10
  EXPECT_EQ(spec.search_limits[1].lower, 13.164);
  EXPECT_EQ(spec.search_limits[1].upper, 13.314);
  EXPECT_TRUE(parse("[[learner]]\nname = \"ga\"\n").search_limits.empty());
}

// a search range outside the gene's safe range (g09: 1 to 3 Hz), reversed, not a pair, or for
// no gene is an error naming the line, the key and what was expected
TEST(StudySpec, BadSearchLimitsNameLineKeyAndExpectation) {
  const auto expect = [](const std::string& search, const std::string& wanted) {
    const std::string e =
        error_of([&] { parse("[search]\n" + search + "\n[[learner]]\nname = \"ga\"\n"); });
    EXPECT_NE(e.find(wanted), std::string::npos) << "expected '" << wanted << "' in: " << e;
  };
  expect("g09 = [0.5, 2.6]",
         "spec.toml:2: key 'search.g09[0]': value 0.5 out of range "
         "(expected 1 to 3)");
  expect("g09 = [2.2, 3.5]", "key 'search.g09[1]': value 3.5 out of range");
  expect("g10 = [13, 12]", "spec.toml:2: key 'search.g10': upper 12 is not above lower 13");
  expect("g09 = 2.4", "key 'search.g09': expected [lower, upper] in Hz");
  expect("g09 = [2.2, 2.4, 2.6]", "expected [lower, upper]");
  expect("g21 = [1, 2]", "key 'search.g21': unknown key");
}

// true and false are not numbers, in settings or anywhere a number is expected
TEST(StudySpec, BooleansAreNotNumbers) {
  const std::string e =
      error_of([] { parse("[[learner]]\nname = \"ga\"\nsettings = { mutation_rate = true }\n"); });
  EXPECT_NE(e.find("spec.toml:3: key 'learner[0].settings.mutation_rate'"), std::string::npos) << e;
  EXPECT_NE(e.find("not true or false"), std::string::npos) << e;
  EXPECT_NE(error_of([] {
              parse("[study]\nrest_s = false\n[[learner]]\nname = \"ga\"\n");
            }).find("spec.toml:2: key 'study.rest_s'"),
            std::string::npos);
}

// labels and the study name become file names, so '/', '..', spaces and leading dots are refused
TEST(StudySpec, LabelsAndNameMustBeSafeFileNames) {
  for (const std::string& bad : std::vector<std::string>{"a/b", "..", ".hidden", "with space", "-x",
                                                         "", std::string(65, 'a')}) {
    const std::string e =
        error_of([&] { parse("[[learner]]\nname = \"ga\"\nlabel = \"" + bad + "\"\n"); });
    EXPECT_NE(e.find("spec.toml:3: key 'learner[0].label'"), std::string::npos) << bad << ": " << e;
    EXPECT_NE(e.find("not safe as a file name"), std::string::npos) << bad << ": " << e;
  }
  EXPECT_NE(error_of([] {
              parse("[study]\nname = \"../up\"\n[[learner]]\nname = \"ga\"\n");
            }).find("spec.toml:2: key 'study.name'"),
            std::string::npos);
  EXPECT_EQ(parse("[[learner]]\nname = \"ga\"\nlabel = \"GA_v2.1-big\"\n").learners[0].label,
            "GA_v2.1-big");
}

// the shipped specs: quick is 3 learners x 3 seeds x 30 trials, thesis runs DEAL three ways among
// six learners x 10 seeds x 108 trials, baselines DEAL and three modern learners on the same
// setup; all have the fixed targets and DEAL as reference
TEST(StudySpec, ShippedSpecsHaveFixedTargetsAndTheirLearners) {
  const std::filesystem::path root = WEARLAB_DATA_DIR;
  const StudySpec quick = load_study_spec(root / "studies/quick.toml", root);
  EXPECT_EQ(quick.learners.size(), 3u);
  EXPECT_EQ(quick.seeds, 3);
  EXPECT_EQ(quick.budget, 30);
  EXPECT_EQ(quick.targets_cm_s, (std::vector<double>{28.0, 30.0, 32.0, 34.0}));
  EXPECT_EQ(quick.reference, "deal");
  const StudySpec thesis = load_study_spec(root / "studies/thesis.toml", root);
  std::vector<std::string> labels;
  for (const LearnerEntry& e : thesis.learners) labels.push_back(e.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"deal", "deal-first-phase", "deal-no-screen", "ga",
                                              "hill-climbing", "deal-wear"}));
  EXPECT_EQ(thesis.seeds, 10);
  EXPECT_EQ(thesis.budget, 108);
  EXPECT_EQ(thesis.targets_cm_s, (std::vector<double>{28.0, 30.0, 32.0, 34.0}));
  EXPECT_EQ(thesis.reference, "deal");
  EXPECT_FALSE(pays_first_phase(thesis, thesis.learners[0]));
  EXPECT_TRUE(pays_first_phase(thesis, thesis.learners[1]));
  EXPECT_EQ(thesis.learners[2].settings,
            (std::vector<std::pair<std::string, double>>{{"screening", 0.0}}));
  // the default study inside the logged range: quick's learners, seed and budget, five seeds,
  // g09 and g10 narrowed
  const StudySpec logged = load_study_spec(root / "studies/logged-range.toml", root);
  EXPECT_EQ(logged.learners.size(), quick.learners.size());
  EXPECT_EQ(logged.seed, quick.seed);
  EXPECT_EQ(logged.budget, quick.budget);
  EXPECT_EQ(logged.seeds, 5);
  ASSERT_EQ(logged.search_limits.size(), 2u);
  EXPECT_EQ(logged.search_limits[0].gene, 8);
  EXPECT_EQ(logged.search_limits[0].lower, 2.2);
  EXPECT_EQ(logged.search_limits[0].upper, 2.6);
  EXPECT_EQ(logged.search_limits[1].gene, 9);
  EXPECT_EQ(logged.search_limits[1].lower, 13.1);
  EXPECT_EQ(logged.search_limits[1].upper, 13.4);
  EXPECT_TRUE(quick.search_limits.empty());
  const StudySpec baselines = load_study_spec(root / "studies/baselines.toml", root);
  EXPECT_EQ(baselines.learners.size(), 4u);
  EXPECT_EQ(baselines.seeds, thesis.seeds);
  EXPECT_EQ(baselines.budget, thesis.budget);
  EXPECT_EQ(baselines.seed, thesis.seed);
  EXPECT_EQ(baselines.reference, "deal");
}

}  // namespace
}  // namespace wearlab::study
