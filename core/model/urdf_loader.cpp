#include "core/model/urdf_loader.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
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

/// The joint graph of a URDF, checked before urdfdom builds it: urdfdom links hold their
/// children by shared pointer, so a model with a cycle (or a link that is its own child) that
/// urdfdom then refuses is never freed. TinyXML is recursive: call after xmlNestingDepth().
/// Returns the text urdfdom is given: the same, or with a name for each <material> of a
/// <visual> that has none (urdfdom refuses those; Kautham's models have them, e.g. its table).
std::string checkJointGraph(const std::string& text, const std::string& path)
{
    TiXmlDocument document;
    document.Parse(text.c_str());
    TiXmlElement* robot = document.Error() ? nullptr : document.FirstChildElement("robot");
    if (!robot) return text;  // urdfdom says what is wrong
    int unnamed = 0;
    for (TiXmlElement* link = robot->FirstChildElement("link"); link; link = link->NextSiblingElement("link"))
        for (TiXmlElement* visual = link->FirstChildElement("visual"); visual; visual = visual->NextSiblingElement("visual"))
            for (TiXmlElement* m = visual->FirstChildElement("material"); m; m = m->NextSiblingElement("material"))
                if (!m->Attribute("name")) m->SetAttribute("name", "sinergia_unnamed_material_" + std::to_string(++unnamed));
    std::map<std::string, std::pair<std::string, std::string>> parentOf;  // child link -> (joint, parent link)
    for (const TiXmlElement* joint = robot->FirstChildElement("joint"); joint; joint = joint->NextSiblingElement("joint")) {
        const char* name = joint->Attribute("name");
        const TiXmlElement* parent = joint->FirstChildElement("parent");
        const TiXmlElement* child = joint->FirstChildElement("child");
        const char* parentLink = parent ? parent->Attribute("link") : nullptr;
        const char* childLink = child ? child->Attribute("link") : nullptr;
        if (!name || !parentLink || !childLink) continue;  // urdfdom says what is missing
        if (std::string(parentLink) == childLink)
            throw InputError(path, joint->Row(), std::string("joint ") + name, "joins link '" + std::string(childLink) + "' to itself");
        auto [it, inserted] = parentOf.emplace(childLink, std::make_pair(name, parentLink));
        if (!inserted)
            throw InputError(path, joint->Row(), std::string("link ") + childLink,
                             "has two parents (joints '" + it->second.first + "' and '" + name + "'): a URDF is a tree");
    }
    // every link has at most one parent now: a cycle is a walk up the parents that comes back
    std::map<std::string, int> state;  // 1 on the current walk, 2 done
    for (const auto& entry : parentOf) {
        std::vector<std::string> walk;
        std::string link = entry.first;
        while (true) {
            int& seen = state[link];
            if (seen == 2) break;
            if (seen == 1)
                throw InputError(path, 0, "link " + link, "the joints form a cycle through it: a URDF is a tree");
            seen = 1;
            walk.push_back(link);
            const auto up = parentOf.find(link);
            if (up == parentOf.end()) break;
            link = up->second.second;
        }
        for (const auto& l : walk) state[l] = 2;
    }
    if (unnamed == 0) return text;
    TiXmlPrinter printer;
    document.Accept(&printer);
    return printer.CStr();
}

bool finitePose(const urdf::Pose& pose)
{
    const auto& p = pose.position;
    const auto& r = pose.rotation;
    return finiteWithin(p.x, limits::kMaxCoordinate) && finiteWithin(p.y, limits::kMaxCoordinate) &&
           finiteWithin(p.z, limits::kMaxCoordinate) && std::isfinite(r.w) && std::isfinite(r.x) && std::isfinite(r.y) &&
           std::isfinite(r.z) && (r.w * r.w + r.x * r.x + r.y * r.y + r.z * r.z) > 1e-12;
}

void checkSize(double value, const std::string& path, const std::string& link, const char* what)
{
    if (!(value >= limits::kMinSize && value <= limits::kMaxCoordinate))
        throw InputError(path, 0, "link " + link, std::string(what) + " must be in [" + std::to_string(limits::kMinSize) +
                                                      ", 1e6] m, got " + std::to_string(value));
}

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
        for (int k = 0; k < 3; ++k) checkSize(shape.size[k], urdfPath, linkName, "a box side");
        break;
    }
    case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(g);
        shape.kind = geometry::ShapeKind::Cylinder;
        shape.radius = cylinder.radius;
        shape.length = cylinder.length;
        checkSize(shape.radius, urdfPath, linkName, "a cylinder radius");
        checkSize(shape.length, urdfPath, linkName, "a cylinder length");
        break;
    }
    case urdf::Geometry::SPHERE:
        shape.kind = geometry::ShapeKind::Sphere;
        shape.radius = static_cast<const urdf::Sphere&>(g).radius;
        checkSize(shape.radius, urdfPath, linkName, "a sphere radius");
        break;
    case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(g);
        shape.kind = geometry::ShapeKind::Mesh;
        shape.meshScale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
        for (int k = 0; k < 3; ++k)
            if (!finiteWithin(shape.meshScale[k], 1e6) || std::abs(shape.meshScale[k]) < 1e-9)
                throw InputError(urdfPath, 0, "link " + linkName, "mesh scale factors must be non-zero and within +-1e6");
        shape.meshPath = resolveMeshPath(mesh.filename, fs::path(urdfPath).parent_path().string(),
                                         searchPaths);
        if (shape.meshPath.empty()) {
            // there, but a device, a folder or a FIFO: say so rather than "not found"
            std::error_code ignored;
            const fs::path plain = fs::path(mesh.filename).is_absolute() ? fs::path(mesh.filename)
                                                                        : fs::path(urdfPath).parent_path() / mesh.filename;
            if (fs::exists(plain, ignored))
                throw InputError(urdfPath, 0, "link " + linkName,
                                 "mesh '" + mesh.filename + "' is not a regular file (a folder, a device or a FIFO)");
        }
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
        if (!finitePose(element->origin))
            throw InputError(path, 0, "link " + link, "an origin is not finite or farther than 1e6 m");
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
    if (!finitePose(source.parent_to_joint_origin_transform))
        throw InputError(path, 0, "joint " + source.name, "origin is not finite or farther than 1e6 m");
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
    if (!axis.allFinite() || axis.norm() < 1e-12) throw InputError(path, 0, "joint " + source.name, "axis is zero or not finite");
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
        if (!finiteWithin(joint.limits.lower, limits::kMaxCoordinate) || !finiteWithin(joint.limits.upper, limits::kMaxCoordinate))
            throw InputError(path, 0, "joint " + source.name, "limits must be finite and within +-1e6");
    }
    if (source.limits) {
        joint.limits.velocity = source.limits->velocity;
        joint.limits.effort = source.limits->effort;
        if (!finiteWithin(joint.limits.velocity, 1e6) || joint.limits.velocity < 0.0 ||
            !finiteWithin(joint.limits.effort, 1e9) || joint.limits.effort < 0.0)
            throw InputError(path, 0, "joint " + source.name, "velocity and effort limits must be finite and not negative");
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
    const std::string text = readXmlText(path, limits::kMaxUrdfBytes);
    const std::string checkedText = checkJointGraph(text, path);

    // console_bridge's handler is process-wide: one parse at a time.
    static std::mutex parseMutex;
    urdf::ModelInterfaceSharedPtr urdfModel;
    CapturingOutput capture;
    {
        std::lock_guard<std::mutex> lock(parseMutex);
        console_bridge::useOutputHandler(&capture);
        std::string thrown;
        try {
            urdfModel = urdf::parseURDF(checkedText);
        } catch (const std::exception& e) {
            thrown = e.what();
            urdfModel.reset();
        }
        console_bridge::restorePreviousOutputHandler();
        if (!thrown.empty()) throw InputError(path, 0, "", "not a valid URDF: " + thrown);
    }
    // urdfdom links hold their children by shared pointer: a joint cycle (or a link that is its
    // own child) would keep the whole model alive forever; break those links when done
    struct ReleaseLinks {
        urdf::ModelInterfaceSharedPtr& model;
        ~ReleaseLinks()
        {
            if (!model) return;
            for (auto& entry : model->links_)
                if (entry.second) entry.second->child_links.clear();
        }
    } release{urdfModel};
    if (!urdfModel)
        throw InputError(path, 0, "", "not a valid URDF" +
                                          (capture.errors().empty() ? std::string() : ": " + capture.errors()));
    // urdfdom reports some problems (a geometry it cannot read) and drops the element: an error
    // is an error
    if (!capture.errors().empty()) throw InputError(path, 0, "", "not a valid URDF: " + capture.errors());
    urdf::LinkConstSharedPtr root = urdfModel->getRoot();
    if (!root) throw InputError(path, 0, "", "URDF has no root link");

    if (urdfModel->links_.size() > size_t(limits::kMaxLinks) || urdfModel->joints_.size() > size_t(limits::kMaxLinks))
        throw InputError(path, 0, "", std::to_string(urdfModel->links_.size()) + " links and " +
                                          std::to_string(urdfModel->joints_.size()) + " joints, more than the limit of " +
                                          std::to_string(limits::kMaxLinks));
    // a tree: every link is the child of at most one joint (urdfdom keeps the last parent)
    std::map<std::string, std::string> parentJointOf;
    for (const auto& [name, joint] : urdfModel->joints_) {
        if (!joint) continue;
        auto [it, inserted] = parentJointOf.emplace(joint->child_link_name, name);
        if (!inserted)
            throw InputError(path, 0, "link " + joint->child_link_name,
                             "has two parents (joints '" + it->second + "' and '" + name + "'): a URDF is a tree");
        if (joint->child_link_name == joint->parent_link_name)
            throw InputError(path, 0, "joint " + name, "joins link '" + joint->child_link_name + "' to itself");
    }

    // depth-first from the root, parents before children, with an explicit stack (a long
    // chain must not exhaust the call stack); a link reached twice closes a cycle
    std::vector<Link> links;
    std::vector<Joint> joints;
    std::set<std::string> reached;
    auto addLink = [&](const urdf::LinkConstSharedPtr& urdfLink, int parentJoint) {
        if (!urdfLink) throw InputError(path, 0, "", "a joint names a link that does not exist");
        if (!reached.insert(urdfLink->name).second)
            throw InputError(path, 0, "link " + urdfLink->name, "is reached twice from the root: the joints form a cycle");
        Link link;
        link.name = urdfLink->name;
        link.parentJoint = parentJoint;
        link.visuals = toShapes(urdfLink->visual_array, path, searchPaths, link.name);
        link.collisions = toShapes(urdfLink->collision_array, path, searchPaths, link.name);
        // as in Kautham: a link drawn but given no collision element collides with what is drawn
        if (link.collisions.empty() && !link.visuals.empty()) {
            link.collisions = link.visuals;
            link.collidesWithVisual = true;
        }
        const int linkIndex = static_cast<int>(links.size());
        if (parentJoint >= 0) joints[size_t(parentJoint)].childLink = linkIndex;
        links.push_back(std::move(link));
        return linkIndex;
    };
    struct Frame {
        urdf::LinkConstSharedPtr link;
        int linkIndex;
        size_t nextChild;
    };
    std::vector<Frame> stack{{root, addLink(root, -1), 0}};
    while (!stack.empty()) {
        Frame& top = stack.back();
        if (top.nextChild >= top.link->child_joints.size()) {
            stack.pop_back();
            continue;
        }
        const auto childJoint = top.link->child_joints[top.nextChild++];
        Joint joint = toJoint(*childJoint, path);
        joint.parentLink = top.linkIndex;
        joints.push_back(std::move(joint));
        const urdf::LinkConstSharedPtr child = urdfModel->getLink(childJoint->child_link_name);
        const int childIndex = addLink(child, static_cast<int>(joints.size()) - 1);
        stack.push_back({child, childIndex, 0});
    }
    if (reached.size() != urdfModel->links_.size())
        throw InputError(path, 0, "", std::to_string(urdfModel->links_.size() - reached.size()) +
                                          " link(s) are not connected to the root '" + root->name + "'");
    return std::make_shared<const RobotModel>(urdfModel->getName(), std::move(links), std::move(joints));
}

}  // namespace sinergia::model
