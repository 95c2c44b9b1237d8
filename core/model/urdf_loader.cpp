#include "core/model/urdf_loader.h"

#include "core/common/error.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>
#include <type_traits>

namespace sinergia::model {
namespace fs = std::filesystem;
namespace {

/// Collects urdfdom's console messages during one parse, so errors can name the cause.
class CapturingOutput : public console_bridge::OutputHandler {
public:
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override
    {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) m_errors += (m_errors.empty() ? "" : "; ") + text;
    }
    const std::string& errors() const { return m_errors; }

private:
    std::string m_errors;
};

Eigen::Isometry3d toIsometry(const urdf::Pose& pose)
{
    Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
    result.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
    result.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                         pose.rotation.z)
                          .normalized()
                          .toRotationMatrix();
    return result;
}

geometry::Shape toShape(const urdf::Geometry& g, const std::string& urdfPath,
                        const MeshSearchPaths& searchPaths, const std::string& linkName)
{
    geometry::Shape shape;
    switch (g.type) {
    case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(g);
        shape.kind = geometry::ShapeKind::Box;
        shape.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
        break;
    }
    case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(g);
        shape.kind = geometry::ShapeKind::Cylinder;
        shape.radius = cylinder.radius;
        shape.length = cylinder.length;
        break;
    }
    case urdf::Geometry::SPHERE:
        shape.kind = geometry::ShapeKind::Sphere;
        shape.radius = static_cast<const urdf::Sphere&>(g).radius;
        break;
    case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(g);
        shape.kind = geometry::ShapeKind::Mesh;
        shape.meshScale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
        shape.meshPath = resolveMeshPath(mesh.filename, fs::path(urdfPath).parent_path().string(),
                                         searchPaths);
        if (shape.meshPath.empty())
            throw InputError(urdfPath, 0, "link " + linkName,
                             "mesh '" + mesh.filename + "' not found (searched the URDF's folder"
                             " and " + std::to_string(searchPaths.directories.size()) +
                             " search path(s))");
        break;
    }
    }
    return shape;
}

/// Visual or collision elements of a link as placed shapes (visuals keep their colour).
template <typename Element>
std::vector<geometry::PlacedShape> toShapes(const std::vector<std::shared_ptr<Element>>& elements,
                                            const std::string& path, const MeshSearchPaths& sp,
                                            const std::string& link)
{
    std::vector<geometry::PlacedShape> shapes;
    for (const auto& element : elements) {
        if (!element || !element->geometry) continue;
        geometry::PlacedShape placed;
        placed.shape = toShape(*element->geometry, path, sp, link);
        // URDF has no capsule: a cylinder named "sinergia:capsule" is one (its length between the cap centres)
        if (element->name == "sinergia:capsule" && placed.shape.kind == geometry::ShapeKind::Cylinder)
            placed.shape.kind = geometry::ShapeKind::Capsule;
        placed.origin = toIsometry(element->origin);
        if constexpr (std::is_same_v<Element, urdf::Visual>) {
            if (element->material)
                placed.rgba = Eigen::Vector4f(element->material->color.r, element->material->color.g,
                                              element->material->color.b, element->material->color.a);
        }
        shapes.push_back(std::move(placed));
    }
    return shapes;
}

Joint toJoint(const urdf::Joint& source, const std::string& path)
{
    Joint joint;
    joint.name = source.name;
    joint.origin = toIsometry(source.parent_to_joint_origin_transform);
    Eigen::Vector3d axis(source.axis.x, source.axis.y, source.axis.z);
    switch (source.type) {
    case urdf::Joint::REVOLUTE: joint.type = JointType::Revolute; break;
    case urdf::Joint::CONTINUOUS: joint.type = JointType::Continuous; break;
    case urdf::Joint::PRISMATIC: joint.type = JointType::Prismatic; break;
    case urdf::Joint::FIXED: joint.type = JointType::Fixed; break;
    default:
        throw InputError(path, 0, "joint " + source.name,
                         "unsupported joint type (only revolute, continuous, prismatic and fixed)");
    }
    if (joint.type == JointType::Fixed) return joint;
    if (axis.norm() < 1e-12) throw InputError(path, 0, "joint " + source.name, "axis is zero");
    joint.axis = axis.normalized();
    if (joint.type == JointType::Continuous) {
        joint.limits.lower = -M_PI;
        joint.limits.upper = M_PI;
    } else {
        if (!source.limits)
            throw InputError(path, 0, "joint " + source.name, "movable joint has no <limit>");
        joint.limits.lower = source.limits->lower;
        joint.limits.upper = source.limits->upper;
        if (!(joint.limits.lower < joint.limits.upper))
            throw InputError(path, 0, "joint " + source.name,
                             "lower limit must be below upper limit");
    }
    if (source.limits) {
        joint.limits.velocity = source.limits->velocity;
        joint.limits.effort = source.limits->effort;
    }
    return joint;
}

}  // namespace

std::string resolveMeshPath(const std::string& uri, const std::string& urdfDirectory,
                            const MeshSearchPaths& searchPaths)
{
    auto exists = [](const fs::path& p) { return fs::is_regular_file(p); };
    const std::string packagePrefix = "package://";
    const std::string filePrefix = "file://";
    if (uri.rfind(packagePrefix, 0) == 0) {
        std::string rest = uri.substr(packagePrefix.size());
        std::string relative = rest.find('/') == std::string::npos ? rest : rest.substr(rest.find('/') + 1);
        for (const auto& dir : searchPaths.directories) {
            if (exists(fs::path(dir) / rest)) return (fs::path(dir) / rest).string();
            if (exists(fs::path(dir) / relative)) return (fs::path(dir) / relative).string();
        }
        return {};
    }
    fs::path path = uri.rfind(filePrefix, 0) == 0 ? fs::path(uri.substr(filePrefix.size())) : fs::path(uri);
    if (path.is_absolute()) return exists(path) ? path.string() : std::string();
    if (exists(fs::path(urdfDirectory) / path)) return (fs::path(urdfDirectory) / path).string();
    for (const auto& dir : searchPaths.directories)
        if (exists(fs::path(dir) / path)) return (fs::path(dir) / path).string();
    return {};
}

std::shared_ptr<const RobotModel> loadUrdf(const std::string& path, const MeshSearchPaths& searchPaths)
{
    std::ifstream file(path);
    if (!file) throw InputError(path, 0, "", "cannot open URDF file");
    std::stringstream text;
    text << file.rdbuf();

    // console_bridge's handler is process-wide: one parse at a time.
    static std::mutex parseMutex;
    urdf::ModelInterfaceSharedPtr urdfModel;
    CapturingOutput capture;
    {
        std::lock_guard<std::mutex> lock(parseMutex);
        console_bridge::useOutputHandler(&capture);
        urdfModel = urdf::parseURDF(text.str());
        console_bridge::restorePreviousOutputHandler();
    }
    if (!urdfModel)
        throw InputError(path, 0, "", "not a valid URDF" +
                                          (capture.errors().empty() ? std::string() : ": " + capture.errors()));
    urdf::LinkConstSharedPtr root = urdfModel->getRoot();
    if (!root) throw InputError(path, 0, "", "URDF has no root link");

    // depth-first from the root: parents before children
    std::vector<Link> links;
    std::vector<Joint> joints;
    std::function<void(const urdf::LinkConstSharedPtr&, int)> visit =
        [&](const urdf::LinkConstSharedPtr& urdfLink, int parentJoint) {
            Link link;
            link.name = urdfLink->name;
            link.parentJoint = parentJoint;
            link.visuals = toShapes(urdfLink->visual_array, path, searchPaths, link.name);
            link.collisions = toShapes(urdfLink->collision_array, path, searchPaths, link.name);
            const int linkIndex = static_cast<int>(links.size());
            if (parentJoint >= 0) joints[parentJoint].childLink = linkIndex;
            links.push_back(std::move(link));
            for (const auto& childJoint : urdfLink->child_joints) {
                Joint joint = toJoint(*childJoint, path);
                joint.parentLink = linkIndex;
                joints.push_back(std::move(joint));
                visit(urdfModel->getLink(childJoint->child_link_name),
                      static_cast<int>(joints.size()) - 1);
            }
        };
    visit(root, -1);
    return std::make_shared<const RobotModel>(urdfModel->getName(), std::move(links), std::move(joints));
}

}  // namespace sinergia::model
