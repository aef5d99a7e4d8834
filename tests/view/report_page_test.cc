#include "view/report_page.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace wearlab::view {
namespace {

void write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string genes_of(int base) {
  std::string out;
  for (int g = 0; g < 20; ++g) {
    out += ',';
    out += std::to_string(base + g);
  }
  return out;
}

// a study folder of two runs (one listed for two targets), their trials, and three figure files
std::filesystem::path make_study() {
  const std::filesystem::path dir = std::filesystem::path(WEARLAB_TEST_TMP) / "view" / "study";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write(dir / "summary.csv",
        "study,learner,target_cm_s,best_true_speed_cm_s_median\ns,deal,28,20.484615384\n");
  write(dir / "runs.csv",
        "study,learner,seed,run_seed,best_speed_cm_s,best_true_speed_cm_s,target_cm_s,life_used_"
        "final\n"
        "s,deal,1,14698850820458586032,21.5,20.4,28,4e-05\n"
        "s,deal,1,14698850820458586032,21.5,20.4,30,4e-05\n"
        "s,ga,2,7,19,18.5,28,3e-05\n");
  std::string header = "study,learner,seed,trial,evaluated,speed_cm_s";
  for (int g = 1; g <= 20; ++g) header += (g < 10 ? ",g0" : ",g") + std::to_string(g);
  write(dir / "trials.csv", header + "\n" + "s,deal,1,1,true,21.5" + genes_of(100) + "\n" +
                                "s,deal,1,2,false,21.5" + genes_of(200) + "\n" +
                                "s,deal,1,3,true,21.5" + genes_of(300) + "\n" +
                                "s,deal,1,4,true,20" + genes_of(400) + "\n" + "s,ga,2,1,true,19" +
                                genes_of(500) + "\n");
  write(dir / "spec.toml", "[study]\nname = \"s\" # <b>\n");
  write(dir / "meta.json", "{\"git_commit\": \"abc\"}\n");
  write(dir / "convergence.svg",
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"4\" height=\"4\"/>");
  write(dir / "convergence.png", "png bytes");
  write(dir / "wear_heatmap.png", "png bytes");
  write(dir / "convergence.pdf", "pdf");
  return dir;
}

// Figures are read once per name, the SVG preferred over the PNG, PDFs left out.
TEST(ReportPage, ReadsEachFigureOnceSvgFirst) {
  const StudyFolder s = read_study_folder(make_study());
  ASSERT_EQ(s.figures.size(), 2u);
  EXPECT_EQ(s.figures[0].file, "convergence.svg");
  EXPECT_EQ(s.figures[0].mime, "image/svg+xml");
  EXPECT_EQ(s.figures[1].file, "wear_heatmap.png");
  EXPECT_EQ(s.summary.rows.size(), 1u);
}

// A run's best trial is its last evaluated trial at the run's best measured speed (trial 3 of
// deal seed 1: trial 2 was not evaluated, trial 4 was slower); a run listed per target counts
// once; the run seed is read as a 64-bit unsigned integer.
TEST(ReportPage, BestTrialIsTheLastEvaluatedTrialAtTheBestSpeed) {
  const std::vector<BestTrial> runs = best_trials(read_study_folder(make_study()));
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].learner, "deal");
  EXPECT_EQ(runs[0].trial, 3);
  EXPECT_EQ(runs[0].run_seed, 14698850820458586032ull);
  EXPECT_EQ(runs[0].genes[0], 300.0);
  EXPECT_EQ(runs[0].genes[19], 319.0);
  EXPECT_EQ(runs[1].learner, "ga");
  EXPECT_EQ(runs[1].trial, 1);
}

// A run whose best speed no evaluated trial walked is an error naming runs.csv and its line.
TEST(ReportPage, RunWithoutItsBestTrialIsAnError) {
  const std::filesystem::path dir = make_study();
  write(dir / "runs.csv",
        "study,learner,seed,run_seed,best_speed_cm_s,best_true_speed_cm_s,target_cm_s,life_used_"
        "final\n"
        "s,ga,2,7,99,18.5,28,3e-05\n");
  try {
    best_trials(read_study_folder(dir));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("runs.csv:2: run ga seed 2"), std::string::npos)
        << e.what();
  }
}

// The page is titled by the summary's study name, inlines every figure as a data URL, escapes
// the spec, and links the runs that have a trial page; a folder without summary.csv is an error
// naming it.
TEST(ReportPage, PageInlinesFiguresAndLinksTrialPages) {
  const StudyFolder s = read_study_folder(make_study());
  const std::vector<BestTrial> runs = best_trials(s);
  const std::string html = report_page_html(s, runs, {"trials/deal-seed1.html", ""});
  std::size_t images = 0;
  for (std::size_t at = html.find("<img"); at != std::string::npos; at = html.find("<img", at + 1))
    ++images;
  EXPECT_EQ(images, 2u);
  EXPECT_NE(html.find("src=\"data:image/svg+xml;base64,"), std::string::npos);
  EXPECT_NE(html.find("src=\"data:image/png;base64,cG5nIGJ5dGVz\""),
            std::string::npos);  // "png bytes"
  EXPECT_NE(html.find("href=\"trials/deal-seed1.html\""), std::string::npos);
  EXPECT_NE(html.find("# &lt;b&gt;"), std::string::npos);
  EXPECT_NE(html.find("20.48"), std::string::npos);
  EXPECT_NE(html.find("<h1>wearlab study s</h1>"), std::string::npos);  // the summary's study name
  EXPECT_THROW(report_page_html(s, runs, {}), std::invalid_argument);
  std::filesystem::remove(s.dir / "summary.csv");
  EXPECT_THROW(read_study_folder(s.dir), std::invalid_argument);
}

// A folder without figures gets a page that says how to draw them.
TEST(ReportPage, FolderWithoutFiguresSaysHowToDrawThem) {
  const std::filesystem::path dir = make_study();
  for (const char* f : {"convergence.svg", "convergence.png", "wear_heatmap.png"})
    std::filesystem::remove(dir / f);
  const StudyFolder s = read_study_folder(dir);
  EXPECT_TRUE(s.figures.empty());
  const std::string html = report_page_html(s, best_trials(s), {"", ""});
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_NE(html.find("wearlab plot " + dir.string()), std::string::npos);
}

}  // namespace
}  // namespace wearlab::view
