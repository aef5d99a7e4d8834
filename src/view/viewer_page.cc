#include "view/viewer_page.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "view/base64.h"
#include "view/viewer_assets.h"
#include "wear/servo_params.h"

namespace wearlab::view {
namespace {

constexpr double kLevels = 65535.0;

nlohmann::json column_json(const std::vector<double>& values) {
  const QuantizedColumn q = quantize(values);
  std::string bytes;
  bytes.reserve(2 * q.levels.size());
  for (std::uint16_t u : q.levels) {
    bytes += static_cast<char>(u & 0xff);
    bytes += static_cast<char>(u >> 8);
  }
  return {{"min", q.min}, {"step", q.step}, {"data", base64_encode(bytes)}};
}

// a page part that must not end the <script> element it is inlined into
void check_inlinable(std::string_view name, std::string_view text) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower.find("</script") != std::string::npos || lower.find("<!--") != std::string::npos) {
    throw std::logic_error(std::string(name) + " holds </script or <!-- and cannot be inlined");
  }
}

}  // namespace

QuantizedColumn quantize(const std::vector<double>& values) {
  QuantizedColumn q;
  if (values.empty()) return q;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  q.min = *lo;
  q.step = (*hi - *lo) / kLevels;
  q.levels.reserve(values.size());
  for (double v : values) {
    const double level = q.step > 0.0 ? std::round((v - q.min) / q.step) : 0.0;
    q.levels.push_back(static_cast<std::uint16_t>(std::clamp(level, 0.0, kLevels)));
  }
  return q;
}

nlohmann::json trace_json(const TraceTable& trace) {
  nlohmann::json columns = nlohmann::json::object();
  auto add = [&](const std::string& name) { columns[name] = column_json(trace.column(name)); };
  for (const char* name :
       {"time_s", "base_x_m", "base_y_m", "base_z_m", "base_qx", "base_qy", "base_qz", "base_qw"}) {
    add(name);
  }
  nlohmann::json servos = nlohmann::json::array();
  int life_columns = 0;
  for (std::string_view servo : wear::kServoNames) {
    const std::string s(servo);
    servos.push_back(s);
    for (const char* suffix : {"_q_rad", "_torque_nm", "_winding_c"}) add(s + suffix);
    if (trace.has(s + "_life_used")) ++life_columns;
  }
  const bool has_life = life_columns > 0;
  if (has_life) {
    for (std::string_view servo : wear::kServoNames) add(std::string(servo) + "_life_used");
  }
  const bool has_contacts = trace.has("paw_LF_contact") || trace.has("paw_RF_contact") ||
                            trace.has("paw_LH_contact") || trace.has("paw_RH_contact");
  if (has_contacts) {
    for (const char* name :
         {"paw_LF_contact", "paw_RF_contact", "paw_LH_contact", "paw_RH_contact"})
      add(name);
  }
  return {{"frames", trace.frames()},
          {"servos", servos},
          {"has_life_used", has_life},
          {"has_contacts", has_contacts},
          {"columns", columns}};
}

std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string script_safe_json(const nlohmann::json& value) {
  const std::string dumped = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(dumped.size());
  for (char c : dumped) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

std::string fill_template(std::string_view text,
                          const std::vector<std::pair<std::string, std::string_view>>& values) {
  std::vector<bool> used(values.size(), false);
  std::string out;
  out.reserve(text.size());
  std::size_t at = 0;
  while (true) {
    const std::size_t open = text.find("{{", at);
    if (open == std::string_view::npos) break;
    const std::size_t close = text.find("}}", open + 2);
    if (close == std::string_view::npos) break;
    const std::string_view name = text.substr(open + 2, close - open - 2);
    std::size_t i = 0;
    while (i < values.size() && values[i].first != name) ++i;
    if (i == values.size())
      throw std::logic_error("template placeholder {{" + std::string(name) + "}} has no value");
    used[i] = true;
    out += text.substr(at, open - at);
    out += values[i].second;
    at = close + 2;
  }
  out += text.substr(at);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!used[i]) throw std::logic_error("template has no placeholder {{" + values[i].first + "}}");
  }
  return out;
}

std::string viewer_page_html(const TraceTable& trace, const ViewerPageInputs& inputs) {
  if (!viewer_bundled()) {
    throw std::logic_error(
        "three.js was not bundled into this build (configure with -DWEARLAB_VIEWER=ON; needs npm)");
  }
  check_inlinable("three.module.min.js", three_module_js());
  check_inlinable("web/viewer.js", viewer_js());
  const nlohmann::json data = {{"title", inputs.title},     {"three_version", three_version()},
                               {"robot", inputs.robot},     {"course", inputs.course},
                               {"summary", inputs.summary}, {"trace", trace_json(trace)}};
  const std::string data_text = script_safe_json(data);
  const std::string title = html_escape(inputs.title);
  return fill_template(viewer_html_template(), {{"TITLE", title},
                                                {"CSS", viewer_css()},
                                                {"DATA", data_text},
                                                {"THREE", three_module_js()},
                                                {"VIEWER", viewer_js()}});
}

void write_viewer_page(const std::filesystem::path& path, const TraceTable& trace,
                       const ViewerPageInputs& inputs) {
  const std::string html = viewer_page_html(trace, inputs);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::invalid_argument(path.string() + ": cannot write the viewer page");
  out << html;
  if (!out) throw std::invalid_argument(path.string() + ": write failed");
}

}  // namespace wearlab::view
