#pragma once

#include "app/controllers/grasp_set.h"
#include "app/controllers/job_runner.h"
#include "core/common/stop_token.h"
#include "core/experiments/grasp_goals.h"
#include "core/synergy/synergy_basis.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <QObject>
#include <QStringList>

#include <memory>
#include <vector>


namespace sinergia::scene {
class Scene;
}

namespace sinergia::app {

/// A basis and how it was made (the session keeps this with the basis): the virtual
/// demonstrator's task, seed, operators and executions, or the recording / basis file it came from.
struct BasisSource {
    synergy::SynergyBasis basis;
    nlohmann::json demonstrations = nlohmann::json::object();  ///< how it was made, kept in the session
    QString summary;  ///< one line for the log: what the mapping kept, in how many runs, and why it split
};

/// A hand-arm scene's grasp analysis (the hand-arm study's demonstration stage): the hand's
/// phase and family bases, the grasp set, the study's start; or why it failed.
struct GraspAnalysis {
    std::shared_ptr<const scene::Scene> scene;  ///< the scene it was made for
    std::vector<BasisSource> bases;  ///< kPreGraspBasis, then "grasp <family>" per family
    GraspSet grasps;
    Eigen::VectorXd start;           ///< home with the hand at its rest posture
    QString summary;                 ///< one line for the log
    QString error;                   ///< empty when it went well ("cancelled" when cancelled)
};

/// What the grasp analysis is asked to do.
struct GraspAnalysisOptions {
    std::string robot = "right";
    std::string object = "soda_can";  ///< the object the goals grasp
    std::uint32_t seed = 1;
    int operators = 3;
    int repetitions = 4;               ///< per operator and grasp type
    experiments::GraspHand goalHand = experiments::GraspHand::Contact;  ///< how the goals' hands are posed
};

/// Demonstrations and synergy bases off the GUI thread: for each task, the virtual
/// demonstrator records executions, they are mapped onto the robot (collision-aware IK
/// branches) and the basis is computed; or a basis file is read. One job at a time; Cancel
/// stops between tasks.
class AnalysisController : public QObject {
    Q_OBJECT
public:
    explicit AnalysisController(QObject* parent = nullptr);

    /// Demonstrates and computes the bases of `tasks` (seeded). False while a job runs.
    bool computeBases(std::shared_ptr<const scene::Scene> scene, const QStringList& tasks, std::uint32_t seed, int operators,
                      int executions);
    /// Reads basis files. False while a job runs.
    bool loadBases(const QStringList& files);
    /// Imports recordings (a recording CSV, or a BVH file), maps them onto the robot (IK branches
    /// that collide least in the recorded task's scene, colliding samples left out) and computes
    /// each one's basis, named after its task (or the file); a joint-space table (`demo map`'s
    /// CSV) gives its basis directly. False while a job runs.
    bool importRecordings(std::shared_ptr<const scene::Scene> scene, const QStringList& files);
    /// Virtual glove demonstrations of the 15 grasp types, mapped onto the arm-hand: phases,
    /// families, their synergies and the grasp goals on options.object (`graspsAnalysed`).
    /// False while a job runs.
    bool analyseGrasps(std::shared_ptr<const scene::Scene> scene, const GraspAnalysisOptions& options);
    void cancel() { m_runner.cancel(); }
    bool running() const { return m_runner.running(); }

signals:
    /// done of total steps (tasks or files) and the one under way.
    void progress(const sinergia::app::JobProgress& progress);
    /// The bases made, and one message per failure (empty when all went well).
    void finished(const std::vector<sinergia::app::BasisSource>& bases, const QStringList& errors);
    void graspsAnalysed(const sinergia::app::GraspAnalysis& analysis);

private:
    /// Runs `work` in the background; its bases and errors are delivered by `finished`.
    bool launch(std::function<void(const StopToken&, const JobRunner::Report&, std::vector<BasisSource>&, QStringList&)> work);

    JobRunner m_runner;
};

}  // namespace sinergia::app

Q_DECLARE_METATYPE(std::vector<sinergia::app::BasisSource>)
Q_DECLARE_METATYPE(sinergia::app::GraspAnalysis)
