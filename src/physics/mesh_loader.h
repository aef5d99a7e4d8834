#pragma once
/// Mesh files (OBJ, STL, DAE, ... anything assimp 5.2 reads) as plain triangle soups, and the
/// convex hull of a point set, for URDF visual and collision geometry.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace wearlab::physics {

/// A triangle mesh in the mesh file's frame after scaling. assimp reads in single precision,
/// so coordinates carry a relative rounding of about 6e-8.
struct Mesh {
  /// Vertex positions [m] (n_vertices x 3).
  std::vector<Eigen::Vector3d> vertices_m;
  /// Triangles as indices into `vertices_m` (n_triangles x 3), counter-clockwise seen from
  /// outside when the file is.
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// Loads every triangle of a mesh file through assimp, with node transforms applied
/// (`aiProcess_PreTransformVertices`, so DAE `<unit>` scaling holds) and DAE up-axis rotation
/// ignored (URDF meshes are z-up), then multiplied per axis by `scale`.
/// @param[in] file  mesh file path.
/// @param[in] scale  per-axis scale factor (URDF `<mesh scale>`), dimensionless (3).
/// @return the mesh; never empty.
/// @throws std::invalid_argument naming the file when it is missing, unreadable, or holds no
///   triangles.
Mesh load_mesh(const std::filesystem::path& file, const Eigen::Vector3d& scale);

/// Vertices of the convex hull of `points` (Bullet's btConvexHullComputer), in a fixed order for
/// a given input.
/// @param[in] points  point cloud [m] (n x 3).
/// @return hull vertices [m]; empty when the points span no volume (fewer than 4 points, or all
///   coplanar within 1e-9 m).
std::vector<Eigen::Vector3d> convex_hull_vertices(const std::vector<Eigen::Vector3d>& points);

/// Simplified convex hull of `points` for collision: the vertices of Bullet's btShapeHull of
/// their hull (the support vertices in 42 fixed directions), when the points are more than
/// `budget`; the points unchanged otherwise. The result's hull lies inside the input's.
/// @param[in] points  hull vertices [m] (n x 3).
/// @param[in] budget  largest vertex count kept unchanged (0: never simplify; else >= 42).
/// @return at most max(budget, 42) vertices [m].
/// @throws std::invalid_argument when budget is negative or between 1 and 41.
std::vector<Eigen::Vector3d> simplify_hull(const std::vector<Eigen::Vector3d>& points, int budget);

}  // namespace wearlab::physics
