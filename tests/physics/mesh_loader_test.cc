#include "physics/mesh_loader.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "physics_test_support.h"

namespace wearlab::physics {
namespace {

using testing::data_path;

// an OBJ cube loads with its 8 corners and 12 triangles, scaled per axis
TEST(MeshLoader, LoadsObjCubeWithPerAxisScale) {
  const Mesh mesh = load_mesh(data_path("meshes/cube.obj"), Eigen::Vector3d(1.0, 2.0, 0.5));
  EXPECT_EQ(mesh.vertices_m.size(), 8u);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : mesh.vertices_m) extent = extent.cwiseMax(v.cwiseAbs());
  // assimp keeps single-precision vertices: ~6e-8 relative rounding
  EXPECT_NEAR(extent.x(), 0.1, 1e-8);
  EXPECT_NEAR(extent.y(), 0.2, 1e-8);
  EXPECT_NEAR(extent.z(), 0.05, 1e-8);
}

// the convex hull of the STL cube drops the triangle inside it and keeps the 8 corners
TEST(MeshLoader, HullKeepsCornersAndDropsInteriorPoints) {
  const Mesh mesh = load_mesh(data_path("meshes/cube.stl"), Eigen::Vector3d::Ones());
  EXPECT_EQ(mesh.triangles.size(), 13u);
  const std::vector<Eigen::Vector3d> hull = convex_hull_vertices(mesh.vertices_m);
  ASSERT_EQ(hull.size(), 8u);
  for (const Eigen::Vector3d& v : hull) EXPECT_NEAR(v.cwiseAbs().minCoeff(), 0.1, 1e-8);
}

// points in one plane span no volume, so they have no hull
TEST(MeshLoader, CoplanarPointsHaveNoHull) {
  const std::vector<Eigen::Vector3d> square{
      {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0}};
  EXPECT_TRUE(convex_hull_vertices(square).empty());
}

// a missing file and a file that is not a mesh are errors naming the file
TEST(MeshLoader, MissingOrBadFileNamesTheFile) {
  try {
    load_mesh(data_path("meshes/absent.stl"), Eigen::Vector3d::Ones());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("absent.stl"), std::string::npos) << error.what();
  }
  try {
    load_mesh(data_path("meshes/garbage.stl"), Eigen::Vector3d::Ones());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("garbage.stl"), std::string::npos) << error.what();
  }
}

// fuzz_mesh's finding: an OBJ whose second group indexes a vertex it lacks is refused naming the
// file and assimp's reason (assimp leaks the first group's mesh here:
// scripts/lsan_suppressions.txt)
TEST(MeshLoader, ObjWithBadIndexInLaterGroupIsRefusedNamingFileAndReason) {
  try {
    load_mesh(data_path("meshes/bad_index_in_second_group.obj"), Eigen::Vector3d::Ones());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("bad_index_in_second_group.obj"), std::string::npos) << what;
    EXPECT_NE(what.find("vertex index out of range"), std::string::npos) << what;
  }
}

// a 2000-point sphere is simplified to at most 42 of its own points, spread over the sphere;
// a hull within the budget is kept as it is
TEST(MeshLoader, SimplifiedHullKeepsAtMost42OfItsPoints) {
  std::vector<Eigen::Vector3d> sphere;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < 2000; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / 2000.0;
    const double r = std::sqrt(1.0 - z * z);
    sphere.emplace_back(0.1 * r * std::cos(golden * i), 0.1 * r * std::sin(golden * i), 0.1 * z);
  }
  const std::vector<Eigen::Vector3d> simplified = simplify_hull(sphere, 64);
  ASSERT_GE(simplified.size(), 12u);
  ASSERT_LE(simplified.size(), 42u);
  Eigen::Vector3d lowest = Eigen::Vector3d::Zero();
  Eigen::Vector3d highest = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : simplified) {
    double nearest_m = 1.0;
    for (const Eigen::Vector3d& p : sphere) nearest_m = std::min(nearest_m, (p - v).norm());
    EXPECT_LT(nearest_m, 1e-12);
    lowest = lowest.cwiseMin(v);
    highest = highest.cwiseMax(v);
  }
  // every axis is within 18 degrees of one of the 42 directions: extent >= 0.1 cos(18 deg)
  EXPECT_GT(highest.minCoeff(), 0.1 * std::cos(18.0 * std::numbers::pi / 180.0));
  EXPECT_LT(lowest.maxCoeff(), -0.1 * std::cos(18.0 * std::numbers::pi / 180.0));
  EXPECT_EQ(simplify_hull(sphere, 0).size(), sphere.size());
  EXPECT_EQ(simplify_hull(sphere, 2000).size(), sphere.size());
  EXPECT_THROW(simplify_hull(sphere, 41), std::invalid_argument);
}

}  // namespace
}  // namespace wearlab::physics
