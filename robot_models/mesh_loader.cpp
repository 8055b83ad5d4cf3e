#include "robot_models/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>

#include "core/error.h"

namespace robot_models {

using core::InputError;
namespace {

constexpr double kMaxMeshCoordinate = 1000;

// walks the node tree so meshes placed by node transforms land where the file puts them
void AppendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                TriangleMesh& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  aiMatrix3x3 normal_transform(transform);
  normal_transform.Inverse().Transpose();
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    if (!mesh.HasNormals()) continue;  // only point or line meshes lack them after GenNormals
    const unsigned base = static_cast<unsigned>(out.positions.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      aiVector3D n = normal_transform * mesh.mNormals[v];
      n.Normalize();
      out.positions.emplace_back(p.x, p.y, p.z);
      out.normals.emplace_back(n.x, n.y, n.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines are not drawn
      for (unsigned k = 0; k < 3; ++k) out.indices.push_back(base + face.mIndices[k]);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    AppendNode(scene, *node.mChildren[c], transform, out);
}

}  // namespace

std::shared_ptr<const TriangleMesh> LoadTriangleMesh(const std::string& mesh_path,
                                                     const std::string& context) {
  if (!std::filesystem::is_regular_file(mesh_path))
    throw InputError(context + ": mesh file '" + mesh_path + "' not found (expected a mesh file)");
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(mesh_path, aiProcess_Triangulate | aiProcess_GenNormals |
                                       aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode)
    throw InputError(context + ": assimp cannot read mesh file '" + mesh_path +
                     "' (expected a triangle mesh): " + importer.GetErrorString());
  auto mesh = std::make_shared<TriangleMesh>();
  AppendNode(*scene, *scene->mRootNode, aiMatrix4x4(), *mesh);
  // assimp reads "nan" as a coordinate; a mesh is drawn at robot scale, metres at most
  for (std::size_t v = 0; v < mesh->positions.size(); ++v) {
    const auto& p = mesh->positions[v];
    if (!(std::abs(p.x()) <= kMaxMeshCoordinate && std::abs(p.y()) <= kMaxMeshCoordinate &&
          std::abs(p.z()) <= kMaxMeshCoordinate))
      throw InputError(context + ": mesh file '" + mesh_path + "': vertex " + std::to_string(v) +
                       " is not a finite point within " + std::to_string(int(kMaxMeshCoordinate)) +
                       " of the origin (expected finite coordinates)");
  }
  if (mesh->indices.empty())
    throw InputError(context + ": mesh file '" + mesh_path +
                     "' holds no triangles (expected a triangle mesh)");
  return mesh;
}

}  // namespace robot_models
