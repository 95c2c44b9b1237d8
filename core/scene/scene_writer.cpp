#include "core/scene/scene_writer.h"

#include "core/common/atomic_file.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <sstream>

namespace sinergia::scene {
namespace fs = std::filesystem;
namespace {

std::string relativeTo(const std::string& file, const fs::path& folder)
{
    const fs::path absolute = fs::absolute(file).lexically_normal();
    const fs::path relative = absolute.lexically_relative(folder);
    // relative inside the folder (it moves with it), absolute elsewhere
    const bool inside = !relative.empty() && *relative.begin() != "..";
    return inside ? relative.string() : absolute.string();
}

void vector(YAML::Emitter& out, const Eigen::VectorXd& v)
{
    out << YAML::Flow << YAML::BeginSeq;
    for (Eigen::Index i = 0; i < v.size(); ++i) out << v[i];
    out << YAML::EndSeq;
}

void pose(YAML::Emitter& out, const Eigen::Isometry3d& p)
{
    const Eigen::AngleAxisd aa(p.linear());
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "position";
    vector(out, p.translation());
    if (std::abs(aa.angle()) > 1e-12) {
        out << YAML::Key << "axis_angle";
        vector(out, Eigen::Vector4d(aa.axis().x(), aa.axis().y(), aa.axis().z(), aa.angle()));
    }
    out << YAML::EndMap;
}

void bodies(YAML::Emitter& out, const char* key, const std::vector<SceneBody>& list, const fs::path& folder)
{
    if (list.empty()) return;
    out << YAML::Key << key << YAML::Value << YAML::BeginSeq;
    for (const auto& b : list) {
        const auto& s = b.shape.shape;
        out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << b.name << YAML::Key << "shape"
            << YAML::Value << geometry::shapeKindName(s.kind);
        switch (s.kind) {
        case geometry::ShapeKind::Box: out << YAML::Key << "size"; vector(out, s.size); break;
        case geometry::ShapeKind::Sphere: out << YAML::Key << "radius" << YAML::Value << s.radius; break;
        case geometry::ShapeKind::Cylinder:
        case geometry::ShapeKind::Capsule:
            out << YAML::Key << "radius" << YAML::Value << s.radius << YAML::Key << "length" << YAML::Value << s.length;
            break;
        case geometry::ShapeKind::Mesh:
            out << YAML::Key << "file" << YAML::Value << relativeTo(s.meshPath, folder) << YAML::Key << "scale";
            vector(out, s.meshScale);
            break;
        }
        out << YAML::Key << "pose";
        pose(out, b.shape.origin);
        out << YAML::Key << "color";
        vector(out, b.shape.rgba.cast<double>());
        out << YAML::EndMap;
    }
    out << YAML::EndSeq;
}

}  // namespace

void writeSceneYaml(const std::string& path, const Scene::Description& d, const std::string& header)
{
    const fs::path folder = fs::absolute(path).parent_path().lexically_normal();
    YAML::Emitter out;
    out.SetDoublePrecision(15);
    out << YAML::BeginMap;
    out << YAML::Key << "scene" << YAML::Value << d.name;
    out << YAML::Key << "motion_resolution" << YAML::Value << d.motionResolution;
    out << YAML::Key << "robots" << YAML::Value << YAML::BeginSeq;
    for (const auto& r : d.robots) {
        out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << r.name << YAML::Key << "urdf" << YAML::Value
            << relativeTo(r.urdfPath, folder) << YAML::Key << "base" << YAML::Value;
        pose(out, r.base);
        if (r.edits.scale != 1.0) out << YAML::Key << "scale" << YAML::Value << r.edits.scale;
        if (!r.edits.baseJoints.empty()) {
            out << YAML::Key << "base_joints" << YAML::Value << YAML::BeginSeq;
            for (const auto& a : r.edits.baseJoints) {
                out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << a.name << YAML::Key << "type"
                    << YAML::Value << model::jointTypeName(a.type) << YAML::Key << "axis";
                vector(out, a.axis);
                out << YAML::Key << "limits";
                vector(out, Eigen::Vector2d(a.lower, a.upper));
                out << YAML::EndMap;
            }
            out << YAML::EndSeq;
        }
        if (!r.edits.locked.empty()) {
            out << YAML::Key << "locked" << YAML::Value << YAML::BeginMap;
            for (const auto& [joint, value] : r.edits.locked) out << YAML::Key << joint << YAML::Value << value;
            out << YAML::EndMap;
        }
        out << YAML::EndMap;
    }
    out << YAML::EndSeq;
    bodies(out, "obstacles", d.obstacles, folder);
    bodies(out, "objects", d.objects, folder);
    if (!d.allowedCollisions.empty()) {
        out << YAML::Key << "allowed_collisions" << YAML::Value << YAML::BeginSeq;
        for (const auto& [a, b] : d.allowedCollisions) out << YAML::Flow << YAML::BeginSeq << a << b << YAML::EndSeq;
        out << YAML::EndSeq;
    }
    if (!d.configurations.empty()) {
        out << YAML::Key << "configurations" << YAML::Value << YAML::BeginMap;
        for (const auto& [name, q] : d.configurations) {
            out << YAML::Key << name << YAML::Value << YAML::Flow << YAML::BeginMap;
            int offset = 0;
            for (const auto& r : d.robots) {
                out << YAML::Key << r.name;
                vector(out, q.segment(offset, r.model->dofCount()));
                offset += r.model->dofCount();
            }
            out << YAML::EndMap;
        }
        out << YAML::EndMap;
    }
    if (!d.velocityPartitionPath.empty())
        out << YAML::Key << "velocity_partition" << YAML::Value << relativeTo(d.velocityPartitionPath, folder);
    out << YAML::EndMap;
    std::ostringstream text;
    std::istringstream lines(header);
    for (std::string line; std::getline(lines, line);) text << "# " << line << "\n";
    text << out.c_str() << "\n";
    writeFileAtomically(path, text.str());
}

}  // namespace sinergia::scene
