#pragma once

#include <QWidget>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSpinBox;

namespace sinergia::planning {
class PlannerRegistry;
enum class MotionCheckOrder;
enum class JointMetric;
}

namespace sinergia::widgets {

class ParameterEditor;

/// The planner from the registry with its parameter editor, what to plan (start -> goal, a
/// task's queries, or start -> any of the checked grasp goals with SynergyRRTConnect's
/// guidance), the basis, seed, time limit, threads; Run and Cancel with live progress.
class PlannerPanel : public QWidget {
    Q_OBJECT
public:
    explicit PlannerPanel(const planning::PlannerRegistry& registry, QWidget* parent = nullptr);

    void setTasks(const QStringList& tasks);
    /// Bases offered for task runs ("(none)" = full space is always first).
    void setBases(const QStringList& bases);

    std::string planner() const;
    void setPlanner(const std::string& name);
    std::map<std::string, std::string> params() const;
    void setParams(const std::map<std::string, std::string>& params);
    std::string task() const;  ///< empty: start -> goal, or start -> grasp goals (multiGoal)
    void setTask(const std::string& task);
    /// The grasp goals a multi-goal run may take (the session's GraspSet): each with whether it
    /// can be chosen and, when not, why. Empty: no multi-goal runs.
    void setGoalCandidates(const QStringList& names, const std::vector<bool>& usable, const QStringList& why);
    /// "start → grasp goals" chosen: plan from the start to any of goals().
    bool multiGoal() const;
    void setMultiGoal(bool multiGoal);
    std::vector<std::string> goals() const;  ///< the checked goals
    void setGoals(const std::vector<std::string>& goals);
    /// SynergyRRTConnect's guidance of a multi-goal run: proper, mismatched or none.
    std::string guidance() const;
    void setGuidance(const std::string& guidance);
    QListWidget* goalList() const { return m_goals; }
    std::string basis() const;  ///< the chosen session basis; empty: full space or most alike
    /// The new-task procedure chosen: plan with the "free" basis, then with the most alike one.
    bool mostAlike() const;
    void setBasis(const std::string& basis, bool mostAlike = false);
    std::uint32_t seed() const;
    void setSeed(std::uint32_t seed);
    double timeLimit() const;
    void setTimeLimit(double seconds);
    bool simplify() const;
    void setSimplify(bool simplify);
    /// How motions are checked (the same plans either way) and the distance the planner measures.
    planning::MotionCheckOrder motionOrder() const;
    void setMotionOrder(planning::MotionCheckOrder order);
    planning::JointMetric metric() const;
    void setMetric(planning::JointMetric metric);
    int threads() const;
    void setThreads(int threads);
    int queries() const;
    int select() const;
    void setQueries(int queries);
    void setSelect(int select);

    /// Running: Run disabled, Cancel enabled, progress shown.
    void setRunning(bool running);
    void showProgress(double elapsedSeconds, quint64 iterations, quint64 treeGrowth, quint64 checks);
    void showStatus(const QString& text);
    ParameterEditor* parameterEditor() const { return m_params; }
    QPushButton* runButton() const { return m_run; }
    QPushButton* cancelButton() const { return m_cancel; }

signals:
    void runRequested();
    void cancelRequested();

private:
    void updateModeWidgets();

    const planning::PlannerRegistry& m_registry;
    QComboBox* m_planner = nullptr;
    ParameterEditor* m_params = nullptr;
    QComboBox* m_task = nullptr;
    QComboBox* m_basis = nullptr;
    QListWidget* m_goals = nullptr;
    QComboBox* m_guidance = nullptr;
    QLabel* m_goalsLabel = nullptr;
    QLabel* m_guidanceLabel = nullptr;
    QSpinBox* m_seed = nullptr;
    QDoubleSpinBox* m_timeLimit = nullptr;
    QSpinBox* m_threads = nullptr;
    QCheckBox* m_simplify = nullptr;
    QComboBox* m_motionOrder = nullptr;
    QComboBox* m_metric = nullptr;
    QSpinBox* m_queries = nullptr;
    QSpinBox* m_select = nullptr;
    QPushButton* m_run = nullptr;
    QPushButton* m_cancel = nullptr;
    QLabel* m_progress = nullptr;
    QLabel* m_description = nullptr;
};

}  // namespace sinergia::widgets
