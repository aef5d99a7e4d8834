#include "view/report_page.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "view/base64.h"
#include "view/viewer_page.h"

namespace wearlab::view {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::invalid_argument(path.string() +
                                ": cannot read it (is this a study's output folder?)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// numbers shown with four significant digits, text as it is
std::string cell_text(const std::string& field) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (field.empty() || ec != std::errc() || end != field.data() + field.size() ||
      !std::isfinite(v)) {
    return field;
  }
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

std::string table_html(const CsvTable& table) {
  std::string out = "<div class=\"scroll\"><table><thead><tr>";
  for (const std::string& h : table.header) out += "<th>" + html_escape(h) + "</th>";
  out += "</tr></thead><tbody>";
  for (const auto& row : table.rows) {
    out += "<tr>";
    for (const std::string& f : row)
      out += "<td title=\"" + html_escape(f) + "\">" + html_escape(cell_text(f)) + "</td>";
    out += "</tr>";
  }
  return out + "</tbody></table></div>";
}

double parse_number(const CsvTable& table, std::size_t row, std::size_t column) {
  const std::string& f = table.rows[row][column];
  double v = 0.0;
  const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  if (f.empty() || ec != std::errc() || end != f.data() + f.size()) {
    throw std::invalid_argument(table.source.string() + ":" + std::to_string(row + 2) +
                                ": column '" + table.header[column] + "': '" + f +
                                "' is not a number");
  }
  return v;
}

constexpr const char* kReportCss = R"(
body { margin: 0 auto; max-width: 1200px; padding: 0 16px 32px; font: 14px/1.45 system-ui, sans-serif; color: #222; }
h1 { font-size: 22px; } h2 { font-size: 17px; margin-top: 28px; border-bottom: 1px solid #ddd; }
.scroll { overflow-x: auto; } table { border-collapse: collapse; font-size: 12px; }
th, td { border: 1px solid #ddd; padding: 2px 6px; text-align: right; white-space: nowrap; }
th { background: #eceff1; position: sticky; top: 0; } td:first-child, th:first-child { text-align: left; }
figure { margin: 16px 0; } figure img { max-width: 100%; border: 1px solid #eee; }
pre { background: #f5f5f5; padding: 8px; overflow-x: auto; font-size: 12px; max-height: 480px; }
)";

}  // namespace

StudyFolder read_study_folder(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) {
    throw std::invalid_argument(dir.string() + ": not a folder (expected a study's output folder)");
  }
  StudyFolder s;
  s.dir = dir;
  s.summary = read_csv_table(dir / "summary.csv");
  s.runs = read_csv_table(dir / "runs.csv");
  s.trials = read_csv_table(dir / "trials.csv");
  s.spec_text = read_text(dir / "spec.toml");
  s.meta_text = read_text(dir / "meta.json");
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".svg" || ext == ".png")) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    const std::string stem = f.stem().string();
    const bool svg = f.extension() == ".svg";
    auto same = std::find_if(s.figures.begin(), s.figures.end(),
                             [&](const StudyFigure& g) { return g.name == stem; });
    if (same != s.figures.end()) {
      if (svg) *same = {stem, f.filename().string(), "image/svg+xml", read_text(f)};
      continue;
    }
    s.figures.push_back(
        {stem, f.filename().string(), svg ? "image/svg+xml" : "image/png", read_text(f)});
  }
  return s;
}

std::vector<BestTrial> best_trials(const StudyFolder& study) {
  const CsvTable& runs = study.runs;
  const CsvTable& trials = study.trials;
  const std::size_t r_learner = runs.index("learner"), r_seed = runs.index("seed"),
                    r_run_seed = runs.index("run_seed"), r_best = runs.index("best_speed_cm_s"),
                    r_true = runs.index("best_true_speed_cm_s"),
                    r_life = runs.index("life_used_final");
  const std::size_t t_learner = trials.index("learner"), t_seed = trials.index("seed"),
                    t_trial = trials.index("trial"), t_evaluated = trials.index("evaluated"),
                    t_speed = trials.index("speed_cm_s");
  std::array<std::size_t, 20> t_genes{};
  for (int g = 0; g < 20; ++g) {
    t_genes[g] = trials.index((g < 9 ? "g0" : "g") + std::to_string(g + 1));
  }
  std::vector<BestTrial> out;
  for (std::size_t r = 0; r < runs.rows.size(); ++r) {
    const auto& row = runs.rows[r];
    const bool seen = std::any_of(out.begin(), out.end(), [&](const BestTrial& b) {
      return b.learner == row[r_learner] && b.seed == row[r_seed];
    });
    if (seen) continue;
    BestTrial b;
    b.learner = row[r_learner];
    b.seed = row[r_seed];
    const std::string& rs = row[r_run_seed];
    const auto [end, ec] = std::from_chars(rs.data(), rs.data() + rs.size(), b.run_seed);
    if (rs.empty() || ec != std::errc() || end != rs.data() + rs.size()) {
      throw std::invalid_argument(runs.source.string() + ":" + std::to_string(r + 2) +
                                  ": column 'run_seed': '" + rs + "' is not an unsigned integer");
    }
    b.true_speed_cm_s = row[r_true];
    b.life_used_final = row[r_life];
    std::size_t found = trials.rows.size();
    for (std::size_t t = 0; t < trials.rows.size(); ++t) {
      const auto& tr = trials.rows[t];
      if (tr[t_learner] == b.learner && tr[t_seed] == b.seed && tr[t_evaluated] == "true" &&
          tr[t_speed] == row[r_best]) {
        found = t;
      }
    }
    if (found == trials.rows.size()) {
      throw std::invalid_argument(runs.source.string() + ":" + std::to_string(r + 2) + ": run " +
                                  b.learner + " seed " + b.seed + ": no evaluated trial in " +
                                  trials.source.string() + " walked its best speed " + row[r_best] +
                                  " cm/s");
    }
    b.trial = static_cast<int>(parse_number(trials, found, t_trial));
    for (int g = 0; g < 20; ++g) b.genes[g] = parse_number(trials, found, t_genes[g]);
    out.push_back(b);
  }
  return out;
}

std::string report_page_html(const StudyFolder& study, const std::vector<BestTrial>& runs,
                             const std::vector<std::string>& trial_pages) {
  if (runs.size() != trial_pages.size()) {
    throw std::invalid_argument("report: " + std::to_string(runs.size()) + " runs but " +
                                std::to_string(trial_pages.size()) + " trial pages");
  }
  // the study's name as its tables give it, else the folder's
  std::string study_name = study.dir.filename().string().empty()
                               ? study.dir.parent_path().filename().string()
                               : study.dir.filename().string();
  const auto& h = study.summary.header;
  const auto column = std::find(h.begin(), h.end(), "study");
  if (column != h.end() && !study.summary.rows.empty())
    study_name = study.summary.rows[0][column - h.begin()];
  const std::string name = html_escape(study_name);
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<meta name=\"generator\" content=\"wearlab report\"><title>wearlab study " +
      name + "</title><style>" + kReportCss + "</style></head><body>\n";
  out += "<h1>wearlab study " + name + "</h1>\n";
  out +=
      "<nav><a href=\"#summary\">summary</a> · <a href=\"#figures\">figures</a> · <a "
      "href=\"#runs\">runs</a>"
      " · <a href=\"#spec\">spec</a> · <a href=\"#meta\">meta.json</a></nav>\n";
  out += "<h2 id=\"summary\">Summary (summary.csv)</h2>\n" + table_html(study.summary) + "\n";
  out += "<h2 id=\"figures\">Figures</h2>\n";
  if (study.figures.empty()) {
    out += "<p>No figures in the folder: draw them with <code>wearlab plot " +
           html_escape(study.dir.string()) + "</code> and write the report again.</p>\n";
  }
  for (const StudyFigure& f : study.figures) {
    out += "<figure><img class=\"figure\" alt=\"" + html_escape(f.name) +
           "\" src=\"data:" + f.mime + ";base64," + base64_encode(f.bytes) + "\"><figcaption>" +
           html_escape(f.file) + "</figcaption></figure>\n";
  }
  out +=
      "<h2 id=\"runs\">Runs and their best trials</h2>\n<div class=\"scroll\"><table><thead><tr>"
      "<th>learner</th><th>seed</th><th>run_seed</th><th>best trial</th><th>best true speed "
      "[cm/s]</th>"
      "<th>life used at the end</th><th>viewer</th></tr></thead><tbody>";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const BestTrial& b = runs[i];
    out += "<tr><td>" + html_escape(b.learner) + "</td><td>" + html_escape(b.seed) + "</td><td>" +
           std::to_string(b.run_seed) + "</td><td>" + std::to_string(b.trial) + "</td><td>" +
           html_escape(cell_text(b.true_speed_cm_s)) + "</td><td>" +
           html_escape(cell_text(b.life_used_final)) + "</td><td>" +
           (trial_pages[i].empty()
                ? std::string("(not written; wearlab report --trials)")
                : "<a class=\"trial\" href=\"" + html_escape(trial_pages[i]) + "\">replay</a>") +
           "</td></tr>";
  }
  out += "</tbody></table></div>\n";
  out += "<h2 id=\"spec\">Spec (spec.toml)</h2>\n<pre>" + html_escape(study.spec_text) + "</pre>\n";
  out += "<h2 id=\"meta\">meta.json</h2>\n<pre>" + html_escape(study.meta_text) + "</pre>\n";
  out += "</body></html>\n";
  return out;
}

}  // namespace wearlab::view
