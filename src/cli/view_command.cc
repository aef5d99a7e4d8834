// wearlab view: a trial trace CSV as one self-contained HTML page with a 3-D replay.
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "cli/commands.h"
#include "physics/robot_model.h"
#include "view/trace_table.h"
#include "view/viewer_assets.h"
#include "view/viewer_page.h"
#include "view/viewer_scene.h"

namespace wearlab::cli {
namespace {

struct ViewOptions {
  std::string trace;
  std::string out;
  std::string urdf;
  double box_gap_m = aibo::Course{}.box_gap_m;
};

}  // namespace

void require_viewer() {
  if (!view::viewer_bundled()) {
    throw std::invalid_argument(
        "this wearlab was built without the trial viewer: install npm (scripts/install-deps.sh) "
        "and reconfigure with -DWEARLAB_VIEWER=AUTO or ON, then rebuild (docs/viewer.md)");
  }
}

void write_trial_page(const std::filesystem::path& trace_csv, const std::filesystem::path& out,
                      const std::string& urdf, const aibo::Course& course,
                      const nlohmann::json& summary, const std::string& title) {
  require_viewer();
  const view::TraceTable trace = view::read_trace_table(trace_csv);
  physics::LoadOptions load;
  load.load_visual_meshes = true;
  const std::filesystem::path urdf_path =
      urdf.empty() ? default_robot_dir() / "aibo_ers7.urdf" : std::filesystem::path(urdf);
  const physics::RobotModel robot = physics::load_robot_model(urdf_path, load);
  view::ViewerPageInputs inputs;
  inputs.title = title;
  inputs.robot = view::robot_scene_json(robot);
  inputs.course = view::course_scene_json(course);
  inputs.summary = summary;
  view::write_viewer_page(out, trace, inputs);
}

void add_view_command(CLI::App& root, CommandStatus& status) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = root.add_subcommand("view",
                                      "write a trial trace (wearlab trial --trace) as one "
                                      "self-contained HTML page with a 3-D replay");
  cmd->add_option("trace", o->trace, "trace CSV written by wearlab trial --trace")->required();
  cmd->add_option("--out", o->out, "the HTML page to write")->required();
  cmd->add_option("--urdf", o->urdf, "robot URDF (default: robots/aibo_ers7/aibo_ers7.urdf)");
  cmd->add_option("--box-gap-m", o->box_gap_m,
                  "the course's box gap the trial walked [m] (default: the thesis's 2.2 m)");
  cmd->callback([o, &status] {
    aibo::Course course;
    course.box_gap_m = o->box_gap_m;
    write_trial_page(o->trace, o->out, o->urdf, course, nullptr,
                     "wearlab trial " + std::filesystem::path(o->trace).filename().string());
    std::cout << "wrote " << o->out << "\n";
    status.exit_code = 0;
  });
}

}  // namespace wearlab::cli
