// libFuzzer target: URDF loading with its meshes (urdfdom, then the robot's OBJ meshes through
// assimp: `meshes/` beside the scratch URDF links to the source tree's robots/aibo_ers7/meshes).
// Bad input may only throw std::invalid_argument.
#include <stdexcept>

#include "fuzz_support.h"
#include "physics/robot_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  wearlab::physics::LoadOptions options;
  options.package_paths = {wearlab::fuzz::data_dir() / "robots"};
  const std::filesystem::path urdf = wearlab::fuzz::scratch_file(data, size, "robot.urdf");
  const std::filesystem::path meshes = urdf.parent_path() / "meshes";
  if (!std::filesystem::exists(meshes)) {
    std::filesystem::create_directory_symlink(wearlab::fuzz::data_dir() / "robots/aibo_ers7/meshes",
                                              meshes);
  }
  try {
    wearlab::physics::load_robot_model(urdf, options);
  } catch (const std::invalid_argument&) {}
  return 0;
}
