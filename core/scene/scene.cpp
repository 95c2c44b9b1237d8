#include "core/scene/scene.h"

#include "core/common/error.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

namespace sinergia::scene {

Scene::Scene(Description description) : m_d(std::move(description))
{
    std::set<std::string> names;
    for (auto& robot : m_d.robots) {
        if (!names.insert(robot.name).second)
            throw InputError(m_d.sourcePath, 0, "robots", "two robots named '" + robot.name + "'");
        robot.dofOffset = m_dofCount;
        m_dofCount += robot.model->dofCount();
    }
    for (const auto* bodies : {&m_d.obstacles, &m_d.objects})
        for (const auto& body : *bodies)
            if (!names.insert(body.name).second)
                throw InputError(m_d.sourcePath, 0, body.name, "name used twice in the scene");

    m_lower.resize(m_dofCount);
    m_upper.resize(m_dofCount);
    m_velocity.resize(m_dofCount);
    for (const auto& robot : m_d.robots) {
        for (int i = 0; i < robot.model->dofCount(); ++i) {
            const auto& joint = robot.model->joints()[robot.model->dofJoint(i)];
            m_jointNames.push_back(robot.name + "/" + joint.name);
            m_lower[robot.dofOffset + i] = joint.limits.lower;
            m_upper[robot.dofOffset + i] = joint.limits.upper;
            m_velocity[robot.dofOffset + i] = joint.limits.velocity;
        }
    }
    for (const auto& [name, q] : m_d.configurations)
        if (q.size() != m_dofCount)
            throw InputError(m_d.sourcePath, 0, "configurations." + name,
                             "has " + std::to_string(q.size()) + " values, the scene has " +
                                 std::to_string(m_dofCount) + " joints");
    for (const auto& t : m_d.tasks) {
        for (const auto& object : t.objects) {
            bool known = false;
            for (const auto& b : m_d.objects) known = known || b.name == object;
            if (!known) throw InputError(m_d.sourcePath, 0, "tasks." + t.name, "no object named '" + object + "'");
        }
        if (t.freeMovement) continue;
        for (const auto* config : {&t.startConfiguration, &t.goalConfiguration})
            if (!namedConfiguration(*config))
                throw InputError(m_d.sourcePath, 0, "tasks." + t.name, "no configuration named '" + *config + "'");
    }
    if (!(m_d.motionResolution > 0.0))
        throw InputError(m_d.sourcePath, 0, "motion_resolution", "must be positive");
}

const TaskDefinition* Scene::task(const std::string& name) const
{
    for (const auto& t : m_d.tasks)
        if (t.name == name) return &t;
    return nullptr;
}

std::shared_ptr<const Scene> Scene::forTask(const TaskDefinition& task) const
{
    if (task.objects.empty()) return shared_from_this();
    Description d = m_d;
    auto moved = [&](const std::string& name) {
        return std::find(task.objects.begin(), task.objects.end(), name) != task.objects.end();
    };
    d.objects.erase(std::remove_if(d.objects.begin(), d.objects.end(), [&](const SceneBody& b) { return moved(b.name); }),
                    d.objects.end());
    d.allowedCollisions.erase(std::remove_if(d.allowedCollisions.begin(), d.allowedCollisions.end(),
                                             [&](const auto& pair) { return moved(pair.first) || moved(pair.second); }),
                              d.allowedCollisions.end());
    for (auto& t : d.tasks) t.objects.erase(std::remove_if(t.objects.begin(), t.objects.end(), moved), t.objects.end());
    d.name += "/" + task.name;
    return std::make_shared<const Scene>(std::move(d));
}

std::shared_ptr<const Scene> Scene::withMotionResolution(double resolution) const
{
    if (resolution == m_d.motionResolution) return shared_from_this();
    Description d = m_d;
    d.motionResolution = resolution;
    return std::make_shared<const Scene>(std::move(d));
}

int Scene::robotIndex(const std::string& name) const
{
    for (size_t i = 0; i < m_d.robots.size(); ++i)
        if (m_d.robots[i].name == name) return static_cast<int>(i);
    return -1;
}

Eigen::VectorXd Scene::restConfiguration() const
{
    if (auto home = namedConfiguration("home")) return *home;
    return m_d.configurations.empty() ? Eigen::VectorXd::Zero(dofCount()) : m_d.configurations.front().second;
}

std::optional<Eigen::VectorXd> Scene::namedConfiguration(const std::string& name) const
{
    for (const auto& [n, q] : m_d.configurations)
        if (n == name) return q;
    return std::nullopt;
}

Eigen::VectorXd Scene::parseConfiguration(const std::string& text, const std::string& field) const
{
    if (auto named = namedConfiguration(text)) return *named;
    std::vector<double> values;
    std::stringstream stream(text);
    std::string item;
    // plain decimal numbers only: no empty items (a trailing comma), no hex, spaces trimmed
    const bool trailingComma = !text.empty() && text.back() == ',';
    while (std::getline(stream, item, ',')) {
        const auto first = item.find_first_not_of(" \t");
        const auto last = item.find_last_not_of(" \t");
        item = first == std::string::npos ? std::string() : item.substr(first, last - first + 1);
        char* end = nullptr;
        errno = 0;
        const double value = std::strtod(item.c_str(), &end);
        const bool decimal = item.find_first_not_of("0123456789+-.eE") == std::string::npos;
        if (item.empty() || !decimal || end == item.c_str() || *end != '\0' || errno == ERANGE ||
            !std::isfinite(value)) {
            std::string known;
            for (const auto& [n, q] : m_d.configurations) known += (known.empty() ? "" : ", ") + n;
            throw InputError("", 0, field,
                             "'" + text + "' is neither a named configuration (" +
                                 (known.empty() ? std::string("none defined") : known) +
                                 ") nor a list of numbers");
        }
        values.push_back(value);
    }
    if (trailingComma) throw InputError("", 0, field, "'" + text + "' ends with a comma");
    if (static_cast<int>(values.size()) != m_dofCount)
        throw InputError("", 0, field,
                         "expected " + std::to_string(m_dofCount) + " joint values, got " +
                             std::to_string(values.size()));
    return Eigen::Map<Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

bool Scene::withinLimits(const Eigen::VectorXd& q) const
{
    for (int i = 0; i < m_dofCount; ++i)
        if (q[i] < m_lower[i] - 1e-9 || q[i] > m_upper[i] + 1e-9) return false;
    return true;
}

}  // namespace sinergia::scene
