#include "core/geometry/mesh_loader.h"

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/geometry/inventor_loader.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <utility>
#include <vector>

namespace sinergia::geometry {
namespace {

/// Every triangle of the node tree, in world units (an explicit stack: node trees are the
/// file's, of any depth).
void appendNodes(const aiScene& scene, const Eigen::Vector3d& scale, const std::string& path, TriangleMesh& out)
{
    std::vector<std::pair<const aiNode*, aiMatrix4x4>> stack{{scene.mRootNode, aiMatrix4x4()}};
    while (!stack.empty()) {
        const auto [node, parent] = stack.back();
        stack.pop_back();
        const aiMatrix4x4 transform = parent * node->mTransformation;
        for (unsigned m = 0; m < node->mNumMeshes; ++m) {
            if (node->mMeshes[m] >= scene.mNumMeshes) throw InputError(path, 0, "", "a node names a mesh that does not exist");
            const aiMesh& mesh = *scene.mMeshes[node->mMeshes[m]];
            const int base = static_cast<int>(out.vertices.size());
            if (out.vertices.size() + mesh.mNumVertices > size_t(limits::kMaxMeshVertices))
                throw InputError(path, 0, "", "more than " + std::to_string(limits::kMaxMeshVertices) + " vertices (the limit)");
            for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
                aiVector3D p = transform * mesh.mVertices[v];
                const Eigen::Vector3d vertex(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
                if (!finiteWithin(vertex.x(), limits::kMaxCoordinate) || !finiteWithin(vertex.y(), limits::kMaxCoordinate) ||
                    !finiteWithin(vertex.z(), limits::kMaxCoordinate))
                    throw InputError(path, 0, "", "vertex " + std::to_string(v) + " is not finite or farther than 1e6 m");
                out.vertices.push_back(vertex);
            }
            for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
                const aiFace& face = mesh.mFaces[f];
                if (face.mNumIndices != 3) continue;  // points and lines carry no volume
                for (unsigned k = 0; k < 3; ++k)
                    if (face.mIndices[k] >= mesh.mNumVertices) throw InputError(path, 0, "", "a face names a missing vertex");
                out.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]),
                                           base + static_cast<int>(face.mIndices[1]),
                                           base + static_cast<int>(face.mIndices[2]));
            }
        }
        for (unsigned c = 0; c < node->mNumChildren; ++c) stack.emplace_back(node->mChildren[c], transform);
    }
}

}  // namespace

std::shared_ptr<const TriangleMesh> loadTriangleMesh(const std::string& path,
                                                     const Eigen::Vector3d& scale)
{
    if (isInventorFile(path)) return loadInventorMesh(path, scale);
    checkInputFile(path, limits::kMaxMeshBytes);
    if (!scale.allFinite() || (scale.array().abs() < 1e-9).any())
        throw InputError(path, 0, "scale", "mesh scale factors must be finite and non-zero");
    Assimp::Importer importer;
    // URDF meshes are z-up like ROS; keep assimp from rotating Z_UP COLLADA files to y-up
    // (the same choice RViz and geometric_shapes make).
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    // COLLADA files carry a unit (UR meshes are in metres with <unit meter="1">); assimp
    // applies it to the root node transform.
    const aiScene* scene = importer.ReadFile(
        path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
    if (!scene || !scene->mRootNode)
        throw InputError(path, 0, "", std::string("cannot load mesh: ") + importer.GetErrorString());
    auto mesh = std::make_shared<TriangleMesh>();
    appendNodes(*scene, scale, path, *mesh);
    if (mesh->triangles.empty()) throw InputError(path, 0, "", "mesh holds no triangles");
    return mesh;
}

}  // namespace sinergia::geometry
