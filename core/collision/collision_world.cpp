#include "core/collision/collision_world.h"

#include "core/collision/allowed_pairs.h"
#include "core/common/error.h"
#include "core/geometry/mesh_loader.h"

#include <fcl/fcl.h>

#include <atomic>
#include <map>
#include <sstream>

namespace sinergia::collision {
namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometry<double>>;

template <typename BV>
Geometry buildMesh(const geometry::TriangleMesh& mesh)
{
    auto model = std::make_shared<fcl::BVHModel<BV>>();
    std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
    std::vector<fcl::Triangle> triangles;
    triangles.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
    model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
    model->addSubModel(vertices, triangles);
    model->endModel();
    model->computeLocalAABB();
    return model;
}

/// Builds FCL geometry, sharing meshes loaded once per file and scale.
class GeometryFactory {
public:
    BodyPart make(const geometry::PlacedShape& placed)
    {
        BodyPart part;
        part.offset = placed.origin;
        const geometry::Shape& s = placed.shape;
        switch (s.kind) {
        case geometry::ShapeKind::Box: part.geometry = std::make_shared<fcl::Boxd>(s.size); break;
        case geometry::ShapeKind::Cylinder: part.geometry = std::make_shared<fcl::Cylinderd>(s.radius, s.length); break;
        case geometry::ShapeKind::Sphere: part.geometry = std::make_shared<fcl::Sphered>(s.radius); break;
        case geometry::ShapeKind::Capsule: part.geometry = std::make_shared<fcl::Capsuled>(s.radius, s.length); break;
        case geometry::ShapeKind::Mesh: {
            std::ostringstream key;
            key << s.meshPath << '|' << s.meshScale.transpose();
            auto found = m_meshes.find(key.str());
            if (found == m_meshes.end()) {
                auto mesh = geometry::loadTriangleMesh(s.meshPath, s.meshScale);
                // OBB for yes/no collision queries, OBBRSS where distances are needed
                found = m_meshes.emplace(key.str(), std::pair{buildMesh<fcl::OBBd>(*mesh), buildMesh<fcl::OBBRSSd>(*mesh)}).first;
            }
            part.geometry = found->second.first;
            part.distanceGeometry = found->second.second;
            return part;
        }
        }
        part.geometry->computeLocalAABB();
        part.distanceGeometry = part.geometry;
        return part;
    }

private:
    std::map<std::string, std::pair<Geometry, Geometry>> m_meshes;
};

}  // namespace

const char* exclusionReasonName(ExclusionReason reason)
{
    switch (reason) {
    case ExclusionReason::None: return "checked";
    case ExclusionReason::RigidlyConnected: return "rigidly connected";
    case ExclusionReason::Adjacent: return "adjacent";
    case ExclusionReason::AllowedByScene: return "allowed by the scene";
    }
    return "unknown";
}

CollisionWorld::CollisionWorld(std::shared_ptr<const scene::Scene> scene) : m_scene(std::move(scene))
{
    static std::atomic<std::uint64_t> nextId{1};
    m_id = nextId.fetch_add(1);
    GeometryFactory factory;
    const auto& robots = m_scene->robots();
    m_linkBody.resize(robots.size());
    for (size_t r = 0; r < robots.size(); ++r) {
        const auto& model = *robots[r].model;
        m_linkBody[r].assign(model.links().size(), -1);
        std::vector<bool> moving(model.links().size(), false);
        for (size_t l = 0; l < model.links().size(); ++l) {
            const auto& link = model.links()[l];
            if (l > 0) {
                const auto& joint = model.joints()[link.parentJoint];
                moving[l] = moving[joint.parentLink] || joint.type != model::JointType::Fixed;
            }
            if (link.collisions.empty()) continue;
            CollisionBody body;
            body.name = robots[r].name + "/" + link.name;
            body.robot = static_cast<int>(r);
            body.link = static_cast<int>(l);
            body.moving = moving[l];
            try {
                for (const auto& shape : link.collisions) body.parts.push_back(factory.make(shape));
            } catch (const InputError& e) {
                throw InputError(robots[r].urdfPath, 0, "link " + link.name, e.what());
            }
            m_linkBody[r][l] = static_cast<int>(m_bodies.size());
            m_bodies.push_back(std::move(body));
        }
    }
    for (const auto* list : {&m_scene->obstacles(), &m_scene->objects()}) {
        for (const auto& sceneBody : *list) {
            CollisionBody body;
            body.name = sceneBody.name;
            body.parts.push_back(factory.make(sceneBody.shape));
            m_bodies.push_back(std::move(body));
        }
    }
    m_exclusion = computeExclusions(*m_scene, m_bodies);
}

CollisionWorld::~CollisionWorld() = default;

int CollisionWorld::checkedPairCount() const
{
    int count = 0;
    for (size_t a = 0; a < m_bodies.size(); ++a)
        for (size_t b = a + 1; b < m_bodies.size(); ++b) count += checked(int(a), int(b)) ? 1 : 0;
    return count;
}

int CollisionWorld::bodyOfLink(int robot, int link) const
{
    return m_linkBody.at(robot).at(link);
}

}  // namespace sinergia::collision
