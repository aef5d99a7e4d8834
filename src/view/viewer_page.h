#pragma once
/// The trial viewer page: one self-contained HTML file (three.js, the script, the robot, the
/// course and the trace inlined; no network, no server) replaying a trial trace in 3-D with
/// synchronized plots of joint torque, winding temperature and life used (docs/viewer.md).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "view/trace_table.h"

namespace wearlab::view {

/// One trace column quantized to 16 bits: value = `min` + `step` · u for u in 0..65535,
/// rounding to the nearest level (error at most step / 2).
struct QuantizedColumn {
  double min = 0.0;                   ///< smallest value
  double step = 0.0;                  ///< (largest − smallest) / 65535; 0 for a constant column
  std::vector<std::uint16_t> levels;  ///< one per frame
};

/// Quantizes `values` (finite) as described at QuantizedColumn.
QuantizedColumn quantize(const std::vector<double>& values);

/// The trace as the page's script reads it: `frames`, `servos` (the twelve servo names),
/// `has_life_used`, `has_contacts`, and `columns`: for each column used, {`min`, `step`,
/// `data`: base64 of the little-endian 16-bit levels}. Used: time_s, base_x_m .. base_qw and,
/// per servo, SERVO_q_rad, SERVO_torque_nm, SERVO_winding_c (all required), SERVO_life_used
/// (for all servos or none) and paw_LF/RF/LH/RH_contact (all or none).
/// @throws std::invalid_argument naming the file and the column that is missing.
nlohmann::json trace_json(const TraceTable& trace);

/// What the page shows besides the trace.
struct ViewerPageInputs {
  std::string title;       ///< page title (plain text)
  nlohmann::json robot;    ///< robot_scene_json
  nlohmann::json course;   ///< course_scene_json
  nlohmann::json summary;  ///< the trial's `wearlab trial --json` object, or null
};

/// The page's HTML.
/// @throws std::logic_error when three.js was not bundled (viewer_bundled() false).
/// @throws std::invalid_argument from trace_json.
std::string viewer_page_html(const TraceTable& trace, const ViewerPageInputs& inputs);

/// Writes viewer_page_html to `path`. Throws std::invalid_argument when it cannot be written.
void write_viewer_page(const std::filesystem::path& path, const TraceTable& trace,
                       const ViewerPageInputs& inputs);

/// `text` with &, <, >, " and ' replaced by HTML character references.
std::string html_escape(std::string_view text);

/// `value` dumped as JSON that is safe inside an HTML <script> element (every '<' written as
/// \u003c, which JSON allows only inside strings).
std::string script_safe_json(const nlohmann::json& value);

/// `text` with each {{NAME}} replaced by `values`' entry for NAME, in one pass (inserted text is
/// not scanned again). Throws std::logic_error for a name without a value or a value never used.
std::string fill_template(std::string_view text,
                          const std::vector<std::pair<std::string, std::string_view>>& values);

}  // namespace wearlab::view
