#include "deal/history_csv.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace wearlab::deal {
namespace {

// the project's unmodified copies of the thesis data (tests/study/thesis_data_test.cc)
const std::filesystem::path kThesisData =
    std::filesystem::path(WEARLAB_DATA_DIR) / "data" / "thesis";

// the thesis's deviation-reference individual (Table 4.3) reads as twenty σ values
TEST(HistoryCsv, ThesisDeviationReferenceReads) {
  const Eigen::VectorXd sigma =
      read_deviation_reference_csv(kThesisData / "thesis_deviation_reference.csv");
  ASSERT_EQ(sigma.size(), 20);
  EXPECT_EQ(sigma[0], 0.0);     // g01 front shoulder height
  EXPECT_EQ(sigma[1], 1.685);   // g02 back shoulder height
  EXPECT_EQ(sigma[13], 5.180);  // g14 front leg locus point y2
  EXPECT_EQ(sigma[19], 0.0);    // g20 back forward factor
}

// the four logged static-reference individuals read with their genes and speeds
TEST(HistoryCsv, ThesisLapsReadAsHistoryIndividuals) {
  const DealHistory h = read_history_csv(kThesisData / "thesis_laps.csv");
  ASSERT_EQ(h.individuals.size(), 4u);
  ASSERT_EQ(h.speeds.size(), 4u);
  EXPECT_EQ(h.speeds[0], 36.05);
  EXPECT_EQ(h.individuals[0].size(), 20);
  EXPECT_EQ(h.individuals[0][8], 2.451);    // g09 of thesis-gen002
  EXPECT_EQ(h.individuals[3][13], 115.59);  // g14 of thesis-gen095
}

// a bad value is reported with the file and line
TEST(HistoryCsv, BadValueNamesFileAndLine) {
  const std::filesystem::path path = std::filesystem::path(WEARLAB_TEST_TMP) / "bad_sigma.csv";
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << "gene,name,sigma_pop\ng01,a,0.5\ng02,b,oops\n";
  try {
    read_deviation_reference_csv(path);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad_sigma.csv:3"), std::string::npos) << what;
    EXPECT_NE(what.find("oops"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace wearlab::deal
