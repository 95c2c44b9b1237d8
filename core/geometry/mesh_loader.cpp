#include "core/geometry/mesh_loader.h"

#include "core/common/error.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace sinergia::geometry {
namespace {

void appendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                const Eigen::Vector3d& scale, TriangleMesh& out)
{
    aiMatrix4x4 transform = parent * node.mTransformation;
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
        const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
        const int base = static_cast<int>(out.vertices.size());
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            aiVector3D p = transform * mesh.mVertices[v];
            out.vertices.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
        }
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3) continue;  // points and lines carry no volume
            out.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]),
                                       base + static_cast<int>(face.mIndices[1]),
                                       base + static_cast<int>(face.mIndices[2]));
        }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c)
        appendNode(scene, *node.mChildren[c], transform, scale, out);
}

}  // namespace

std::shared_ptr<const TriangleMesh> loadTriangleMesh(const std::string& path,
                                                     const Eigen::Vector3d& scale)
{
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
    appendNode(*scene, *scene->mRootNode, aiMatrix4x4(), scale, *mesh);
    if (mesh->triangles.empty()) throw InputError(path, 0, "", "mesh holds no triangles");
    return mesh;
}

}  // namespace sinergia::geometry
