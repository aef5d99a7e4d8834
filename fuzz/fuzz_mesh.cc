// libFuzzer target: mesh loading (an OBJ file through assimp, then the convex hull). Bad input may
// only throw std::invalid_argument.
#include <stdexcept>

#include "fuzz_support.h"
#include "physics/mesh_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const wearlab::physics::Mesh mesh = wearlab::physics::load_mesh(
        wearlab::fuzz::scratch_file(data, size, "mesh.obj"), Eigen::Vector3d(1, 1, 1));
    wearlab::physics::convex_hull_vertices(mesh.vertices_m);
  } catch (const std::invalid_argument&) {}
  return 0;
}
