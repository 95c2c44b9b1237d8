#pragma once

#include "app/controllers/grasp_set.h"
#include "app/controllers/plan_run.h"
#include "core/scene/scene_meshes.h"
#include "core/synergy/likeness.h"
#include "core/synergy/synergy_basis.h"
#include "core/synergy/task_map.h"

#include <Eigen/Core>
#include <QObject>
#include <QStringList>

#include <array>
#include <memory>
#include <optional>
#include <vector>

class QUndoStack;

namespace sinergia::scene {
class Scene;
}
namespace sinergia::collision {
class CollisionWorld;
class CollisionContext;
}
namespace sinergia::synergy {
struct VelocityPartition;
}

namespace sinergia::app {

enum class ConfigSlot { Current = 0, Start = 1, Goal = 2 };
const char* configSlotName(ConfigSlot slot);

/// What a session holds at most: bases (their likeness is computed on opening, n^2) and runs.
inline constexpr size_t kMaxSessionBases = 256;
inline constexpr size_t kMaxSessionRuns = 10'000;

/// A session's `scene` as a path: a relative one is relative to the session's folder.
std::string sessionScenePath(const std::string& sessionPath, const std::string& scene);

/// What a session file holds for its scene, read and checked (Workbench::fromJson applies it).
struct SessionContent {
    std::array<Eigen::VectorXd, 3> configs;  ///< by ConfigSlot
    std::vector<synergy::SynergyBasis> bases;
    std::vector<nlohmann::json> demonstrations;  ///< how each basis was made
    GraspSet grasps;
    std::vector<PlanRun> runs;
    int nextRunId = 1;
    PlanSettings settings;
};

/// @throws InputError naming `source` and its `format` field unless `json` is a Sinergia session.
void checkSessionFormat(const nlohmann::json& json, const std::string& source);

/// Reads a session against `scene` (the one its `scene` names) without changing anything.
/// @throws InputError naming `source` and the field: configurations within the scene's limits,
/// bases of its joints with distinct names, runs with distinct ids whose paths are over its
/// joints (in order) and within their limits, bounded plan settings, no unknown field; the
/// settings the next run uses name a planner of `registry` with parameters it declares, a task
/// of the scene and a basis of the session.
SessionContent readSession(const nlohmann::json& json, const std::string& source, const scene::Scene& scene,
                           const planning::PlannerRegistry& registry);

/// The open session: the scene, the three edited configurations (with undo), the synergy
/// bases and their likeness, the runs and their paths. It lives on the GUI thread; jobs get
/// immutable snapshots (the scene is shared as const) and hand results back by value.
class Workbench : public QObject {
    Q_OBJECT
public:
    explicit Workbench(QObject* parent = nullptr);
    ~Workbench() override;

    /// Replaces the scene (and clears everything that belonged to the previous one). The
    /// collision world and the tessellated shapes may come prepared (SessionController builds
    /// them off the GUI thread); when null they are built here. Then every view-relevant
    /// signal follows: sceneChanged, configurationChanged for each slot, collisionChanged,
    /// basesChanged, runsReset.
    void setScene(std::shared_ptr<const scene::Scene> scene, std::shared_ptr<const collision::CollisionWorld> world = {},
                  std::shared_ptr<const scene::MeshLibrary> meshes = {});
    /// The scene's tessellated shapes, when prepared (else null).
    std::shared_ptr<const scene::MeshLibrary> meshes() const { return m_meshes; }
    std::shared_ptr<const scene::Scene> scene() const { return m_scene; }
    const collision::CollisionWorld* world() const { return m_world.get(); }
    /// The Free-movement velocity partition the scene names, else the grasp demonstrations'
    /// (grasps()), or nullptr.
    std::shared_ptr<const synergy::VelocityPartition> partition() const { return m_partition ? m_partition : m_grasps.partition; }

    const Eigen::VectorXd& configuration(ConfigSlot slot) const { return m_configs[size_t(slot)]; }
    /// Sets a configuration; undoable edits go through the undo stack (merging a slider drag).
    void setConfiguration(ConfigSlot slot, const Eigen::VectorXd& q, bool undoable = true);
    QUndoStack* undoStack() const { return m_undo; }
    /// Colliding pairs of the current configuration, as "a <-> b".
    const QStringList& collidingPairs() const { return m_colliding; }
    QStringList collidingBodies() const;

    const std::vector<synergy::SynergyBasis>& bases() const { return m_bases; }
    /// Adds or replaces (same name) a basis, with how it was made (demonstrations: source, task,
    /// seed, files); recomputes the likeness matrix.
    /// A basis may cover part of the scene's joints (a hand's phases and families): its sliders
    /// move those joints only.
    /// @throws InputError for a basis with a joint the scene does not have.
    void addBasis(synergy::SynergyBasis basis, nlohmann::json demonstrations = nlohmann::json::object());
    /// How the named basis was made (an empty object when unknown).
    nlohmann::json demonstrations(const std::string& basis) const;
    const synergy::SynergyBasis* basis(const std::string& name) const;
    /// The likeness of the bases over the scene's joints or, with fewer than two of those, of
    /// the largest group of bases over the same joints.
    const std::optional<synergy::LikenessMatrix>& likeness() const { return m_likeness; }
    /// The task map of the likeness (3-D, origin at "free" when the session has it), once there
    /// are three bases or more; empty otherwise or when it cannot be made (the warning says why).
    const std::optional<synergy::TaskMap>& taskMap() const { return m_taskMap; }
    /// Distance [rad] of `q` from B_q of the named basis, or -1 when there is no such basis.
    double distanceToSubspace(const std::string& basis, const Eigen::VectorXd& q) const;
    /// Sets the current configuration to the point of B_q of the named basis at coordinates z
    /// (mu + sum z_j sigma_j u_j, z of the PMDs kept; joints the basis does not cover keep their
    /// values); does nothing for an unknown basis.
    void moveInSubspace(const std::string& basis, const Eigen::VectorXd& z);

    /// The grasp analysis of a hand-arm session: goals, guidance bases, phases and families.
    const GraspSet& grasps() const { return m_grasps; }
    void setGrasps(GraspSet grasps);

    const std::vector<PlanRun>& runs() const { return m_runs; }
    /// Adds a run, numbering it; returns its id.
    int addRun(PlanRun run);
    const PlanRun* run(int id) const;
    int nextRunId() const { return m_nextRunId; }

    PlanSettings& planSettings() { return m_planSettings; }
    bool modified() const { return m_modified; }
    void setModified(bool modified);

    /// The whole session as one JSON document (scene by reference), and back.
    nlohmann::json toJson() const;
    /// Replaces the configurations, bases, grasps, runs and settings with a session's (undo cleared).
    void apply(SessionContent content);

signals:
    void sceneChanged();
    void configurationChanged(sinergia::app::ConfigSlot slot);
    void collisionChanged(const QStringList& pairs);
    void basesChanged();
    void graspsChanged();
    void runAdded(int id);
    void runsReset();
    void modifiedChanged(bool modified);
    /// Something the user should know that did not stop the operation.
    void warning(const QString& message);

private:
    void updateCollision();
    void recomputeLikeness();

    std::shared_ptr<const scene::Scene> m_scene;
    std::shared_ptr<const collision::CollisionWorld> m_world;
    std::shared_ptr<const scene::MeshLibrary> m_meshes;
    std::unique_ptr<collision::CollisionContext> m_context;
    std::shared_ptr<const synergy::VelocityPartition> m_partition;
    std::array<Eigen::VectorXd, 3> m_configs;
    QStringList m_colliding;
    QUndoStack* m_undo = nullptr;
    std::vector<synergy::SynergyBasis> m_bases;
    std::vector<nlohmann::json> m_demonstrations;  ///< per basis
    std::optional<synergy::LikenessMatrix> m_likeness;
    std::optional<synergy::TaskMap> m_taskMap;
    GraspSet m_grasps;
    std::vector<PlanRun> m_runs;
    int m_nextRunId = 1;
    PlanSettings m_planSettings;
    bool m_modified = false;
};

}  // namespace sinergia::app
