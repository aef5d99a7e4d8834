#include "physics/mesh_loader.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <LinearMath/btConvexHullComputer.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <Eigen/Geometry>
#include <assimp/Importer.hpp>

namespace wearlab::physics {

Mesh load_mesh(const std::filesystem::path& file, const Eigen::Vector3d& scale) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw std::invalid_argument(file.string() +
                                ": mesh file not found; expected a readable "
                                "mesh file (OBJ, STL, DAE, ...)");
  }

  // read with node transforms baked in, triangles only, z-up kept as in the file
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                           aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (scene == nullptr) {
    throw std::invalid_argument(file.string() + ": assimp could not read the mesh (" +
                                importer.GetErrorString() + "); expected a valid mesh file");
  }

  // gather every triangle of every mesh into one soup
  Mesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    if ((part->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
    const auto base = static_cast<std::uint32_t>(mesh.vertices_m.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      mesh.vertices_m.emplace_back(scale.x() * p.x, scale.y() * p.y, scale.z() * p.z);
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.triangles.push_back(
          {base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  if (mesh.triangles.empty()) {
    throw std::invalid_argument(file.string() +
                                ": the mesh holds no triangles; expected a surface mesh");
  }
  return mesh;
}

std::vector<Eigen::Vector3d> convex_hull_vertices(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) return {};

  // reject point sets that span no volume: largest distance from the best plane through
  // three extreme points
  const Eigen::Vector3d& a = points.front();
  std::size_t far_b = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if ((points[i] - a).squaredNorm() > (points[far_b] - a).squaredNorm()) far_b = i;
  }
  const Eigen::Vector3d ab = points[far_b] - a;
  std::size_t far_c = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (ab.cross(points[i] - a).squaredNorm() > ab.cross(points[far_c] - a).squaredNorm()) {
      far_c = i;
    }
  }
  const Eigen::Vector3d normal = ab.cross(points[far_c] - a);
  if (normal.norm() < 1e-18) return {};
  const Eigen::Vector3d unit_normal = normal.normalized();
  double max_height_m = 0.0;
  for (const Eigen::Vector3d& p : points) {
    max_height_m = std::max(max_height_m, std::abs(unit_normal.dot(p - a)));
  }
  if (max_height_m < 1e-9) return {};

  // hull of the cloud; Eigen::Vector3d is three packed doubles
  btConvexHullComputer hull;
  hull.compute(points.front().data(), static_cast<int>(sizeof(Eigen::Vector3d)),
               static_cast<int>(points.size()), 0.0, 0.0);
  std::vector<Eigen::Vector3d> vertices;
  vertices.reserve(static_cast<std::size_t>(hull.vertices.size()));
  for (int i = 0; i < hull.vertices.size(); ++i) {
    vertices.emplace_back(hull.vertices[i].x(), hull.vertices[i].y(), hull.vertices[i].z());
  }
  return vertices;
}

std::vector<Eigen::Vector3d> simplify_hull(const std::vector<Eigen::Vector3d>& points, int budget) {
  constexpr int kShapeHullDirections = 42;
  if (budget < 0 || (budget > 0 && budget < kShapeHullDirections)) {
    throw std::invalid_argument("hull vertex budget " + std::to_string(budget) +
                                "; expected 0 (keep every vertex) or at least " +
                                std::to_string(kShapeHullDirections));
  }
  if (budget == 0 || static_cast<int>(points.size()) <= budget) return points;

  // btShapeHull samples the shape's support vertex (margin included), so give it none
  btConvexHullShape exact;
  for (const Eigen::Vector3d& p : points) exact.addPoint(btVector3(p.x(), p.y(), p.z()), false);
  exact.recalcLocalAabb();
  exact.setMargin(0.0);
  btShapeHull simplified(&exact);
  if (!simplified.buildHull(0.0)) return points;
  std::vector<Eigen::Vector3d> vertices;
  vertices.reserve(static_cast<std::size_t>(simplified.numVertices()));
  for (int i = 0; i < simplified.numVertices(); ++i) {
    const btVector3& v = simplified.getVertexPointer()[i];
    vertices.emplace_back(v.x(), v.y(), v.z());
  }
  return vertices;
}

}  // namespace wearlab::physics
