#include "view/viewer_page.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "view_test_support.h"

#include "view/viewer_assets.h"
#include "wear/servo_params.h"

namespace wearlab::view {
namespace {

using testing::write_file;

// a two-frame trace with every column the page needs (and life used when asked)
std::string small_trace(bool life_used) {
  std::string header = "time_s,base_x_m,base_y_m,base_z_m,base_qx,base_qy,base_qz,base_qw";
  std::string row[2] = {"0.008,0,0,0.1,0,0,0,1", "0.016,0.01,0,0.1,0,0,0,1"};
  for (const char* suffix : {"_q_rad", "_torque_nm", "_winding_c", "_life_used"}) {
    if (!life_used && std::string(suffix) == "_life_used") continue;
    for (std::string_view s : wear::kServoNames) {
      header += ',';
      header += s;
      header += suffix;
      row[0] += ",0.5";
      row[1] += ",0.25";
    }
  }
  return header + "\n" + row[0] + "\n" + row[1] + "\n";
}

// Every quantized value is within half a step of the original; the ends are exact.
TEST(ViewerPage, QuantizeKeepsValuesWithinHalfAStep) {
  const std::vector<double> values = {-1.0, 0.1234567, 0.5, 2.0, 1.999};
  const QuantizedColumn q = quantize(values);
  EXPECT_EQ(q.min, -1.0);
  EXPECT_DOUBLE_EQ(q.step, 3.0 / 65535.0);
  ASSERT_EQ(q.levels.size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    EXPECT_LE(std::abs(q.min + q.step * q.levels[i] - values[i]), 0.5 * q.step + 1e-15) << i;
  }
  EXPECT_EQ(q.levels.front(), 0);
  EXPECT_EQ(q.levels[3], 65535);
}

// A constant column has step 0 and every level 0, so the page decodes the constant itself.
TEST(ViewerPage, QuantizeOfAConstantColumnIsItsValue) {
  const QuantizedColumn q = quantize({0.7, 0.7, 0.7});
  EXPECT_EQ(q.min, 0.7);
  EXPECT_EQ(q.step, 0.0);
  EXPECT_EQ(q.levels, (std::vector<std::uint16_t>{0, 0, 0}));
}

// The trace object holds the frames, the servos and each used column as base64 of 2 bytes per
// frame (two frames: 4 bytes, 8 base64 characters); the life-used flag follows the file.
TEST(ViewerPage, TraceJsonEncodesEveryUsedColumn) {
  const nlohmann::json with =
      trace_json(read_trace_table(write_file("life.csv", small_trace(true))));
  EXPECT_EQ(with["frames"], 2);
  EXPECT_EQ(with["servos"].size(), 12u);
  EXPECT_TRUE(with["has_life_used"]);
  EXPECT_FALSE(with["has_contacts"]);
  EXPECT_EQ(with["columns"].size(), 8u + 4u * 12u);
  EXPECT_EQ(with["columns"]["legRH3_life_used"]["data"].get<std::string>().size(), 8u);
  // levels 65535 then 0 for 0.5, 0.25: bytes ff ff 00 00
  EXPECT_EQ(with["columns"]["legLF1_q_rad"]["data"], "//8AAA==");
  const nlohmann::json without =
      trace_json(read_trace_table(write_file("nolife.csv", small_trace(false))));
  EXPECT_FALSE(without["has_life_used"]);
  EXPECT_EQ(without["columns"].size(), 8u + 3u * 12u);
}

// A trace without a required column is rejected naming that column.
TEST(ViewerPage, TraceJsonNamesAMissingColumn) {
  const std::filesystem::path p = write_file("notorque.csv", "time_s,base_x_m\n0.1,0\n");
  try {
    trace_json(read_trace_table(p));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(":1: no column 'base_y_m'"), std::string::npos)
        << e.what();
  }
}

// Placeholders are replaced once each, inserted text is not scanned again, and a placeholder
// without a value or a value without a placeholder is an error.
TEST(ViewerPage, FillTemplateReplacesEachPlaceholderInOnePass) {
  EXPECT_EQ(fill_template("a{{X}}b{{Y}}c", {{"X", "{{Y}}"}, {"Y", "2"}}), "a{{Y}}b2c");
  EXPECT_THROW(fill_template("{{Z}}", {}), std::logic_error);
  EXPECT_THROW(fill_template("none", {{"X", "1"}}), std::logic_error);
}

// JSON inlined in a script element cannot close it: '<' is written as \u003c and reads back.
TEST(ViewerPage, ScriptSafeJsonCannotCloseTheScriptElement) {
  const nlohmann::json v = {{"title", "</script><!-- x"}};
  const std::string text = script_safe_json(v);
  EXPECT_EQ(text.find('<'), std::string::npos) << text;
  EXPECT_EQ(nlohmann::json::parse(text), v);
  EXPECT_EQ(html_escape("a<b>&\"'"), "a&lt;b&gt;&amp;&quot;&#39;");
}

// With three.js bundled the page inlines it, the script and the data, and its title is escaped;
// without, asking for a page is a logic error (the command checks first).
TEST(ViewerPage, PageInlinesThreeTheScriptAndTheData) {
  const TraceTable trace = read_trace_table(write_file("page.csv", small_trace(true)));
  ViewerPageInputs in;
  in.title = "trial <1>";
  in.robot = nlohmann::json::object();
  in.course = nlohmann::json::object();
  if (!viewer_bundled()) {
    EXPECT_THROW(viewer_page_html(trace, in), std::logic_error);
    GTEST_SKIP() << "three.js not bundled (WEARLAB_VIEWER off)";
  }
  const std::string html = viewer_page_html(trace, in);
  EXPECT_NE(html.find("<title>trial &lt;1&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find(three_module_js().substr(0, 200)), std::string::npos);
  EXPECT_NE(html.find("decodeColumn"), std::string::npos);
  EXPECT_NE(html.find("\"frames\":2"), std::string::npos);
  EXPECT_EQ(html.find("{{DATA}}"), std::string::npos);
  EXPECT_FALSE(three_version().empty());
}

}  // namespace
}  // namespace wearlab::view
