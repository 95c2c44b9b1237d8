#pragma once

#include "app/controllers/hand_ik.h"
#include "app/controllers/path_preview.h"

#include <QMainWindow>

#include <memory>
#include <optional>

class QAction;
class QCheckBox;
class QDockWidget;
class QDoubleSpinBox;
class QLabel;
class QMenu;
class QSortFilterProxyModel;
class QTableView;
class QTreeView;

namespace sinergia::planning {
class PlannerRegistry;
enum class SectorDraw;
}
namespace sinergia::synergy {
struct SectorPartition;
}
namespace sinergia::widgets {
class AnimationBar;
class ArmPanel;
class IkPanel;
class JointPanel;
class LogView;
class PartitionPanel;
class PlannerPanel;
class PlotWidget;
class ResultsModel;
class SceneTreeModel;
class SceneView;
class SynergyPanel;
class TasksPanel;
}

namespace sinergia::app {

class AnalysisController;
class ArmController;
class OmplLogRouter;
class PlanController;
class SessionController;
class Workbench;
class JobRunner;
struct SectorOverlay;

/// The workbench window: assembles the 3-D view, the docks, menus and toolbars, and connects
/// the controllers (which run the work) to the widgets (which show and edit).
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// @param recoveryFile the autosave file (empty: no autosave)
    MainWindow(const planning::PlannerRegistry& registry, const QString& recoveryFile, QWidget* parent = nullptr);
    ~MainWindow() override;

    Workbench& workbench() const { return *m_workbench; }
    SessionController& session() const { return *m_session; }
    PlanController& planner() const { return *m_plan; }
    AnalysisController& analysis() const { return *m_analysis; }
    /// The run shown in the view and the animation, or -1.
    int shownRun() const { return m_shownRun; }
    /// Shows a run: its traces, the animation and the joint plot.
    void showRun(int id);
    /// Exports the shown run to `file` in `format` (json, csv, ros-yaml, urscript) with the CLI's
    /// code; `arm` selects one robot's joints (ros-yaml; required for urscript). The message is
    /// the export's report or the error.
    bool exportShownRun(const QString& file, const QString& format, QString* message, const QString& arm = {});
    /// Loads a sectors.json (a mobile base's annular sectors) in the background; their outlines
    /// show on the floor when done, the current configuration's sector in the status bar.
    /// False while a load runs.
    bool loadSectors(const QString& file);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void buildDocks();
    void createArmWorkspace();  ///< main_window_arm.cpp
    void buildMenus();
    void connectWorkbench();
    void connectPlanning();
    void connectAnalysis();
    void connectKinematics();
    void refreshSynergyViews();
    void connectGrasps();       ///< main_window_grasps.cpp: a hand-arm scene's grasps
    void refreshGraspViews();
    void refreshJointPanel();
    void startRun();
    bool confirmDiscard();
    void saveAs();
    void exportDialog();
    void openDialog();
    void updateTitle();
    void updateRecentMenu();
    // main_window_sectors.cpp: a mobile base's annular sectors
    void buildSectorActions(QMenu* view);
    void refreshTraces();       ///< the shown run's traces and, when shown, the sectors' outlines
    void updateSectorStatus();  ///< the current configuration's sector in the status bar
    /// The loaded sectors when point-to-point runs plan in them (View > Plan in the annular sectors), else null.
    std::shared_ptr<const synergy::SectorPartition> planningSectors() const;
    /// View > Sector draw: how such runs draw from the sectors' boxes.
    planning::SectorDraw sectorDraw() const;
    /// View > Sector draw > kernel width: the demonstrations' kernel, times Silverman's rule.
    double sectorKernelWidth() const;

    const planning::PlannerRegistry& m_registry;
    Workbench* m_workbench = nullptr;
    SessionController* m_session = nullptr;
    PlanController* m_plan = nullptr;
    AnalysisController* m_analysis = nullptr;
    ArmController* m_arm = nullptr;
    widgets::ArmPanel* m_armPanel = nullptr;

    widgets::SceneView* m_view = nullptr;
    widgets::AnimationBar* m_animation = nullptr;
    widgets::SceneTreeModel* m_tree = nullptr;
    QTreeView* m_treeView = nullptr;
    widgets::JointPanel* m_joints = nullptr;
    widgets::IkPanel* m_ik = nullptr;
    std::vector<HandIkSolution> m_ikSolutions;
    widgets::PlannerPanel* m_plannerPanel = nullptr;
    widgets::SynergyPanel* m_synergy = nullptr;
    widgets::TasksPanel* m_tasks = nullptr;
    widgets::ResultsModel* m_results = nullptr;
    QSortFilterProxyModel* m_resultsSort = nullptr;
    QTableView* m_resultsView = nullptr;
    widgets::PlotWidget* m_heatmap = nullptr;
    widgets::PlotWidget* m_taskMap = nullptr;
    QCheckBox* m_taskMap3d = nullptr;
    widgets::PlotWidget* m_jointPlot = nullptr;
    widgets::PlotWidget* m_legend = nullptr;
    widgets::PartitionPanel* m_partition = nullptr;
    widgets::LogView* m_log = nullptr;
    QLabel* m_collisionLabel = nullptr;
    QLabel* m_sectorLabel = nullptr;
    QAction* m_showSectors = nullptr;
    QAction* m_planInSectors = nullptr;  ///< point-to-point runs in the loaded sectors' B_p
    QMenu* m_sectorDrawMenu = nullptr;   ///< View > Sector draw, one checkable action per SectorDraw
    QDoubleSpinBox* m_kernelWidth = nullptr;  ///< in that menu: --kernel-width, for the demonstrations' draw
    JobRunner* m_sectorJob = nullptr;
    std::shared_ptr<const SectorOverlay> m_sectors;  ///< null until loaded
    QMenu* m_recentMenu = nullptr;
    std::unique_ptr<OmplLogRouter> m_omplLog;

    int m_shownRun = -1;
    std::shared_ptr<const PathPreview> m_preview;  ///< of the shown run; never null
};

}  // namespace sinergia::app
