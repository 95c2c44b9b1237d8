#include "app/controllers/workbench.h"

#include "core/collision/collision_context.h"
#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/common/json_file.h"
#include "core/planning/path_io.h"
#include "core/planning/planner_registry.h"
#include "core/scene/scene.h"
#include "core/synergy/subspace.h"
#include "core/synergy/velocity_partition.h"

#include <QDateTime>
#include <QUndoStack>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

namespace sinergia::app {
namespace {

/// An edit of one configuration; consecutive edits of the same slot within a short time (a
/// slider drag) merge into one step.
class ConfigurationEdit : public QUndoCommand {
public:
    ConfigurationEdit(Workbench& workbench, ConfigSlot slot, Eigen::VectorXd before, Eigen::VectorXd after)
        : m_workbench(workbench), m_slot(slot), m_before(std::move(before)), m_after(std::move(after)),
          m_time(QDateTime::currentMSecsSinceEpoch())
    {
        setText(QString("edit %1 configuration").arg(configSlotName(slot)));
    }
    void undo() override { m_workbench.setConfiguration(m_slot, m_before, false); }
    void redo() override { m_workbench.setConfiguration(m_slot, m_after, false); }
    int id() const override { return 1; }
    bool mergeWith(const QUndoCommand* other) override
    {
        const auto* edit = static_cast<const ConfigurationEdit*>(other);
        if (edit->m_slot != m_slot || edit->m_time - m_time > 700) return false;
        m_after = edit->m_after;
        m_time = edit->m_time;
        return true;
    }

private:
    Workbench& m_workbench;
    ConfigSlot m_slot;
    Eigen::VectorXd m_before, m_after;
    qint64 m_time;
};

std::vector<double> toStd(const Eigen::VectorXd& v)
{
    return std::vector<double>(v.data(), v.data() + v.size());
}

}  // namespace

const char* configSlotName(ConfigSlot slot)
{
    switch (slot) {
    case ConfigSlot::Current: return "current";
    case ConfigSlot::Start: return "start";
    case ConfigSlot::Goal: return "goal";
    }
    return "current";
}

Workbench::Workbench(QObject* parent) : QObject(parent), m_undo(new QUndoStack(this)) {}

Workbench::~Workbench() = default;

void Workbench::setScene(std::shared_ptr<const scene::Scene> scene, std::shared_ptr<const collision::CollisionWorld> world,
                         std::shared_ptr<const scene::MeshLibrary> meshes)
{
    m_context.reset();
    m_world.reset();
    m_partition.reset();
    m_scene = std::move(scene);
    m_meshes = std::move(meshes);
    m_bases.clear();
    m_demonstrations.clear();
    m_likeness.reset();
    m_taskMap.reset();
    m_grasps = {};
    m_runs.clear();
    m_undo->clear();
    if (m_scene) {
        m_world = world && &world->scene() == m_scene.get() ? std::move(world) : std::make_shared<const collision::CollisionWorld>(m_scene);
        m_context = std::make_unique<collision::CollisionContext>(*m_world);
        if (!m_scene->velocityPartitionPath().empty()) {
            // without its partition the scene still opens; runs then report no Q_P
            try {
                m_partition = std::make_shared<const synergy::VelocityPartition>(synergy::readVelocityPartition(m_scene->velocityPartitionPath()));
            } catch (const std::exception& e) {
                emit warning(tr("the scene's velocity partition was not read, so runs get no Q_P: %1").arg(QString::fromUtf8(e.what())));
            }
        }
        const Eigen::VectorXd home = m_scene->restConfiguration();
        for (auto& q : m_configs) q = home;
        // the first start and its goal: a task's NAME_start/NAME_goal, a Kautham query's NAME_init/NAME_goal
        for (const auto& [name, q] : m_scene->namedConfigurations()) {
            std::string base;
            for (const char* suffix : {"_start", "_init"}) {
                const std::string s(suffix);
                if (base.empty() && name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0)
                    base = name.substr(0, name.size() - s.size());
            }
            if (base.empty()) continue;
            m_configs[size_t(ConfigSlot::Start)] = q;
            m_configs[size_t(ConfigSlot::Goal)] = m_scene->namedConfiguration(base + "_goal").value_or(home);
            break;
        }
    }
    updateCollision();
    emit sceneChanged();
    for (ConfigSlot slot : {ConfigSlot::Current, ConfigSlot::Start, ConfigSlot::Goal}) emit configurationChanged(slot);
    emit collisionChanged(m_colliding);
    emit basesChanged();
    emit graspsChanged();
    emit runsReset();
    setModified(false);
}

void Workbench::setConfiguration(ConfigSlot slot, const Eigen::VectorXd& q, bool undoable)
{
    if (!m_scene || q.size() != m_scene->dofCount()) return;
    if (q == m_configs[size_t(slot)]) return;
    if (undoable) {
        m_undo->push(new ConfigurationEdit(*this, slot, m_configs[size_t(slot)], q));  // redo() applies it
        return;
    }
    m_configs[size_t(slot)] = q;
    if (slot == ConfigSlot::Current) updateCollision();
    setModified(true);
    emit configurationChanged(slot);
}

void Workbench::updateCollision()
{
    QStringList pairs;
    if (m_context) {
        const collision::CollisionReport report = m_context->check(m_configs[size_t(ConfigSlot::Current)]);
        for (const auto& [a, b] : report.pairs) pairs << QString::fromStdString(a) + " <-> " + QString::fromStdString(b);
    }
    if (pairs != m_colliding) {
        m_colliding = pairs;
        emit collisionChanged(m_colliding);
    }
}

QStringList Workbench::collidingBodies() const
{
    QStringList bodies;
    for (const QString& pair : m_colliding)
        for (const QString& body : pair.split(" <-> ")) if (!bodies.contains(body)) bodies << body;
    return bodies;
}

void Workbench::addBasis(synergy::SynergyBasis basis, nlohmann::json demonstrations)
{
    if (!m_scene) return;
    synergy::basisColumns(basis, m_scene->jointNames());  // throws for a joint the scene does not have
    auto it = std::find_if(m_bases.begin(), m_bases.end(), [&](const auto& b) { return b.name == basis.name; });
    if (it != m_bases.end()) {
        m_demonstrations[size_t(it - m_bases.begin())] = std::move(demonstrations);
        *it = std::move(basis);
    } else {
        m_bases.push_back(std::move(basis));
        m_demonstrations.push_back(std::move(demonstrations));
    }
    recomputeLikeness();
    setModified(true);
    emit basesChanged();
}

const synergy::SynergyBasis* Workbench::basis(const std::string& name) const
{
    for (const auto& b : m_bases)
        if (b.name == name) return &b;
    return nullptr;
}

nlohmann::json Workbench::demonstrations(const std::string& name) const
{
    for (size_t i = 0; i < m_bases.size(); ++i)
        if (m_bases[i].name == name) return m_demonstrations[i];
    return nlohmann::json::object();
}

void Workbench::recomputeLikeness()
{
    m_likeness.reset();
    m_taskMap.reset();
    // L compares bases of the same joints: the group of the scene's joints, or, with fewer than
    // two of those, the joint set most bases share (a hand's phases and families)
    std::map<std::vector<std::string>, std::vector<synergy::SynergyBasis>> groups;
    for (const auto& b : m_bases) groups[b.jointNames].push_back(b);
    const std::vector<synergy::SynergyBasis>* group = nullptr;
    if (m_scene && groups[m_scene->jointNames()].size() >= 2) group = &groups[m_scene->jointNames()];
    else
        for (const auto& [joints, members] : groups)
            if (!group || members.size() > group->size()) group = &members;
    if (!group || group->size() < 2) return;
    std::vector<std::string> names;
    for (const auto& b : *group) names.push_back(b.name);
    m_likeness = synergy::likenessMatrix(*group, names);
    if (group->size() < 3) return;
    try {
        const bool free = std::find(names.begin(), names.end(), "free") != names.end();
        m_taskMap = synergy::computeTaskMap(*m_likeness, 3, free ? "free" : "");
    } catch (const std::exception& e) {
        emit warning(tr("task map: %1").arg(QString::fromUtf8(e.what())));
    }
}

void Workbench::moveInSubspace(const std::string& name, const Eigen::VectorXd& z)
{
    const synergy::SynergyBasis* b = basis(name);
    if (!b || !m_scene) return;
    // the basis's joints move, the others keep their values
    Eigen::VectorXd q = configuration(ConfigSlot::Current);
    const Eigen::VectorXd lifted = synergy::SubspaceBox(*b).lift(z);
    const std::vector<int> columns = synergy::basisColumns(*b, m_scene->jointNames());
    for (size_t i = 0; i < columns.size(); ++i) q(columns[i]) = lifted(Eigen::Index(i));
    setConfiguration(ConfigSlot::Current, q);
}

double Workbench::distanceToSubspace(const std::string& name, const Eigen::VectorXd& q) const
{
    const synergy::SynergyBasis* b = basis(name);
    if (!b || !m_scene || q.size() != m_scene->dofCount()) return -1.0;
    const std::vector<int> columns = synergy::basisColumns(*b, m_scene->jointNames());
    Eigen::VectorXd part(Eigen::Index(columns.size()));
    for (size_t i = 0; i < columns.size(); ++i) part(Eigen::Index(i)) = q(columns[i]);
    return synergy::SubspaceBox(*b).project(part).distance;
}

void Workbench::setGrasps(GraspSet grasps)
{
    m_grasps = std::move(grasps);
    setModified(true);
    emit graspsChanged();
}

int Workbench::addRun(PlanRun run)
{
    run.id = m_nextRunId++;
    m_runs.push_back(std::move(run));
    setModified(true);
    emit runAdded(m_runs.back().id);
    return m_runs.back().id;
}

const PlanRun* Workbench::run(int id) const
{
    for (const auto& r : m_runs)
        if (r.id == id) return &r;
    return nullptr;
}

void Workbench::setModified(bool modified)
{
    if (m_modified == modified) return;
    m_modified = modified;
    emit modifiedChanged(modified);
}

nlohmann::json Workbench::toJson() const
{
    nlohmann::json j;
    j["format"] = "sinergia-session";
    j["version"] = 1;
    // absolute, so that the session opens from any folder (as a path file's scene)
    j["scene"] = m_scene ? planning::absoluteScenePath(m_scene->sourcePath()) : std::string();
    for (ConfigSlot slot : {ConfigSlot::Current, ConfigSlot::Start, ConfigSlot::Goal})
        j["configurations"][configSlotName(slot)] = toStd(m_configs[size_t(slot)]);
    j["bases"] = nlohmann::json::array();
    for (size_t i = 0; i < m_bases.size(); ++i)
        j["bases"].push_back({{"basis", synergy::basisToJson(m_bases[i])}, {"demonstrations", m_demonstrations[i]}});
    if (m_likeness) {
        j["likeness"]["tasks"] = m_likeness->tasks;
        for (Eigen::Index r = 0; r < m_likeness->values.rows(); ++r)
            j["likeness"]["values"].push_back(toStd(m_likeness->values.row(r).transpose()));
    }
    if (!m_grasps.empty() || m_grasps.partition) j["grasps"] = graspSetToJson(m_grasps);
    j["runs"] = nlohmann::json::array();
    for (const auto& r : m_runs) j["runs"].push_back(planRunToJson(r));
    j["next_run_id"] = m_nextRunId;
    // the last run's settings may name what this session no longer has (another scene's task, a
    // basis or grasp goal since replaced): saved without them, so that the session opens again
    PlanSettings settings = m_planSettings;
    if (!settings.task.empty() && (!m_scene || !m_scene->task(settings.task))) settings.task.clear();
    if (!settings.basis.empty() && settings.basis != kMostAlike && !basis(settings.basis)) settings.basis.clear();
    settings.goals.erase(std::remove_if(settings.goals.begin(), settings.goals.end(), [&](const std::string& g) { return !m_grasps.goal(g); }),
                         settings.goals.end());
    j["plan_settings"] = planSettingsToJson(settings);
    return j;
}

std::string sessionScenePath(const std::string& sessionPath, const std::string& scene)
{
    if (scene.empty() || std::filesystem::path(scene).is_absolute()) return scene;
    return (std::filesystem::path(sessionPath).parent_path() / scene).lexically_normal().string();
}

void checkSessionFormat(const nlohmann::json& j, const std::string& source)
{
    const auto format = j.is_object() ? j.find("format") : j.end();
    if (!j.is_object() || format == j.end() || !format->is_string() || *format != "sinergia-session")
        throw InputError(source, 0, "format", "not a Sinergia session (expected format: sinergia-session)");
}

SessionContent readSession(const nlohmann::json& j, const std::string& source, const scene::Scene& sessionScene,
                           const planning::PlannerRegistry& registry)
{
    // every field typed, bounded and named (file and field)
    checkSessionFormat(j, source);
    const JsonFields fields(source);
    rejectUnknownFields(fields, j, "",
                        {"format", "version", "scene", "configurations", "bases", "likeness", "grasps", "runs", "next_run_id", "plan_settings"});
    if (j.contains("version")) fields.integer(j["version"], "version", 1, 1);
    const std::string scene = fields.text(fields.require(j, "scene", ""), "scene");
    if (planning::absoluteScenePath(sessionScene.sourcePath()) != planning::absoluteScenePath(sessionScenePath(source, scene)))
        fields.fail("scene", "the session's scene is not the loaded one");
    const int n = sessionScene.dofCount();
    const Eigen::VectorXd& lower = sessionScene.lowerLimits();
    const Eigen::VectorXd& upper = sessionScene.upperLimits();
    const std::vector<std::string> jointNames = sessionScene.jointNames();
    auto checkLimits = [&](const Eigen::VectorXd& q, const std::string& field) {
        for (int k = 0; k < n; ++k)
            if (!(q[k] >= lower[k] - 1e-6 && q[k] <= upper[k] + 1e-6))
                fields.fail(field, "joint '" + jointNames[size_t(k)] + "' = " + formatNumber(q[k]) + " is outside its limits [" +
                                       formatNumber(lower[k]) + ", " + formatNumber(upper[k]) + "]");
    };
    SessionContent out;
    const nlohmann::json& configurations = fields.require(j, "configurations", "");
    std::array<Eigen::VectorXd, 3>& configs = out.configs;
    for (ConfigSlot slot : {ConfigSlot::Current, ConfigSlot::Start, ConfigSlot::Goal}) {
        const std::string field = std::string("configurations.") + configSlotName(slot);
        configs[size_t(slot)] = fields.vector(fields.require(configurations, configSlotName(slot), "configurations"), field, size_t(n));
        checkLimits(configs[size_t(slot)], field);
    }
    std::vector<synergy::SynergyBasis>& bases = out.bases;
    std::vector<nlohmann::json>& demonstrations = out.demonstrations;
    if (j.contains("bases")) {
        const nlohmann::json& list = fields.array(j["bases"], "bases", kMaxSessionBases);
        std::set<std::string> names;
        for (size_t i = 0; i < list.size(); ++i) {
            const std::string field = "bases[" + std::to_string(i) + "]";
            if (!list[i].is_object() || !list[i].contains("basis")) fields.fail(field, "each entry needs a basis");
            try {
                bases.push_back(synergy::basisFromJson(list[i]["basis"], source));
                synergy::basisColumns(bases.back(), jointNames);
            } catch (const InputError& e) {
                fields.fail(field + ".basis" + (e.field().empty() ? std::string() : "." + e.field()), e.message());
            }
            if (!names.insert(bases.back().name).second) fields.fail(field + ".basis.name", "'" + bases.back().name + "' is given twice");
            const nlohmann::json d = list[i].value("demonstrations", nlohmann::json::object());
            if (!d.is_object()) fields.fail(field + ".demonstrations", "expected an object");
            demonstrations.push_back(d);
        }
    }
    out.grasps = j.contains("grasps") ? graspSetFromJson(j["grasps"], source, n) : GraspSet();
    if (out.grasps.partition && !synergy::partitionMatches(*out.grasps.partition, jointNames))
        fields.fail("grasps.partition.joint_names", "the partition is not over the scene's joints");
    std::vector<PlanRun>& runs = out.runs;
    std::set<int> ids;
    if (j.contains("runs")) {
        const nlohmann::json& list = fields.array(j["runs"], "runs", kMaxSessionRuns);
        for (size_t i = 0; i < list.size(); ++i) {
            const std::string field = "runs[" + std::to_string(i) + "]";
            runs.push_back(planRunFromJson(list[i], source, field));
            if (!ids.insert(runs.back().id).second) fields.fail(field + ".id", std::to_string(runs.back().id) + " is given twice");
            const planning::JointPath& path = runs.back().path;
            if (path.empty()) continue;
            if (path.jointNames != jointNames)
                fields.fail(field + ".path.joint_names", "the path is not over the scene's joints, in its order");
            for (size_t w = 0; w < path.waypoints.size(); ++w) checkLimits(path.waypoints[w], field + ".path.waypoints[" + std::to_string(w) + "]");
        }
    }
    const int largestId = ids.empty() ? 0 : *ids.rbegin();
    out.nextRunId = j.contains("next_run_id") ? int(fields.integer(j["next_run_id"], "next_run_id", largestId + 1, kMaxRunId + 1))
                                              : largestId + 1;
    out.settings = j.contains("plan_settings") ? planSettingsFromJson(j["plan_settings"], source) : PlanSettings();
    // what the next Run plans with: never silently another planner, task or basis
    try {
        registry.resolveParams(out.settings.planner, out.settings.params);
    } catch (const InputError& e) {
        const std::string at = e.field() == "planner" ? "planner" : "params." + e.field().substr(e.field().find(' ') + 1);
        fields.fail("plan_settings." + at, e.message());
    }
    const std::string& task = out.settings.task;
    const auto& tasks = sessionScene.tasks();
    if (!task.empty() && std::none_of(tasks.begin(), tasks.end(), [&](const auto& t) { return t.name == task; }))
        fields.fail("plan_settings.task", "the scene has no task '" + task + "'");
    const std::string& basis = out.settings.basis;
    if (!basis.empty() && basis != kMostAlike && std::none_of(bases.begin(), bases.end(), [&](const auto& b) { return b.name == basis; }))
        fields.fail("plan_settings.basis", "the session has no basis '" + basis + "'");
    for (size_t g = 0; g < out.settings.goals.size(); ++g)
        if (!out.grasps.goal(out.settings.goals[g]))
            fields.fail("plan_settings.goals[" + std::to_string(g) + "]", "the session has no grasp goal '" + out.settings.goals[g] + "'");
    // "likeness" is recomputed from the bases: the file's copy is for other readers
    return out;
}

void Workbench::apply(SessionContent content)
{
    m_configs = std::move(content.configs);
    m_bases = std::move(content.bases);
    m_demonstrations = std::move(content.demonstrations);
    recomputeLikeness();
    m_grasps = std::move(content.grasps);
    m_runs = std::move(content.runs);
    m_nextRunId = content.nextRunId;
    m_planSettings = content.settings;
    m_undo->clear();
    updateCollision();
    for (ConfigSlot slot : {ConfigSlot::Current, ConfigSlot::Start, ConfigSlot::Goal}) emit configurationChanged(slot);
    emit basesChanged();
    emit graspsChanged();
    emit runsReset();
    setModified(false);
}

}  // namespace sinergia::app
