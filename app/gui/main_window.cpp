#include "app/gui/main_window.h"

#include "app/gui/vectors.h"
#include "app/controllers/analysis_controller.h"
#include "app/controllers/ompl_log.h"
#include "app/controllers/plan_controller.h"
#include "app/controllers/run_export.h"
#include "app/controllers/session_controller.h"
#include "app/controllers/workbench.h"
#include "core/common/error.h"
#include "core/model/robot_model.h"
#include "core/scene/scene.h"
#include "widgets/animation_bar.h"
#include "widgets/ik_panel.h"
#include "widgets/joint_panel.h"
#include "widgets/log_view.h"
#include "widgets/partition_panel.h"
#include "widgets/planner_panel.h"
#include "widgets/plot_widget.h"
#include "widgets/plots/partition_plot.h"
#include "widgets/plots/path_plot.h"
#include "widgets/plots/synergy_plots.h"
#include "widgets/results_model.h"
#include "widgets/scene_tree_model.h"
#include "widgets/scene_view.h"
#include "widgets/synergy_panel.h"
#include "widgets/tasks_panel.h"

#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QDialog>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSortFilterProxyModel>
#include <QStatusBar>
#include <QTableView>
#include <QToolBar>
#include <QTreeView>
#include <QUndoStack>
#include <QVBoxLayout>

#include <cmath>

namespace sinergia::app {
namespace {

widgets::ResultRow rowOf(const PlanRun& run)
{
    widgets::ResultRow row;
    row.id = run.id;
    row.status = QString::fromUtf8(planning::planStatusName(run.status));
    row.query = run.settings.task.empty() ? QObject::tr("start → goal") : QString::fromStdString(run.settings.task);
    row.planner = QString::fromStdString(run.settings.planner);
    row.basis = run.settings.basis.empty() ? QObject::tr("full space") : QString::fromStdString(run.settings.basis);
    if (!run.settings.goals.empty()) {
        // a multi-goal run: the goal it reached, and the synergies that guided it
        const int reached = run.metrics.value("goal_index", -1);
        row.query = reached >= 0 && size_t(reached) < run.settings.goals.size()
                        ? QObject::tr("start → %1").arg(QString::fromStdString(run.settings.goals[size_t(reached)]))
                        : QObject::tr("start → grasp goals");
        if (run.settings.planner == "SynergyRRTConnect" && run.settings.guidance != "none")
            row.basis = QObject::tr("%1 synergies").arg(QString::fromStdString(run.settings.guidance));
    }
    row.seed = run.settings.seed;
    row.timeSeconds = run.metrics.value("time_s", 0.0);
    row.iterations = run.metrics.value("iterations", 0ull);
    row.treeNodes = run.metrics.value("tree_nodes", 0ull);
    row.collisionChecks = run.metrics.value("collision_checks", 0ull);
    row.lengthRad = run.metrics.value("length_rad", 0.0);
    row.humanLikeness = std::isfinite(run.humanLikeness) ? run.humanLikeness : -1.0;
    row.waypoints = int(run.path.waypoints.size());
    return row;
}

QDockWidget* addDock(QMainWindow* window, const QString& title, const QString& name, QWidget* content, Qt::DockWidgetArea area)
{
    auto* dock = new QDockWidget(title, window);
    dock->setObjectName(name);
    dock->setWidget(content);
    window->addDockWidget(area, dock);
    return dock;
}

}  // namespace

MainWindow::MainWindow(const planning::PlannerRegistry& registry, const QString& recoveryFile, QWidget* parent)
    : QMainWindow(parent), m_registry(registry), m_preview(std::make_shared<const PathPreview>())
{
    m_workbench = new Workbench(this);
    m_session = new SessionController(*m_workbench, registry, recoveryFile, this);
    m_plan = new PlanController(registry, this);
    m_analysis = new AnalysisController(this);

    m_view = new widgets::SceneView;
    m_animation = new widgets::AnimationBar;
    auto* central = new QWidget;
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_view, 1);
    m_legend = new widgets::PlotWidget;
    m_legend->setMinimumSize(200, 24);
    m_legend->setMaximumHeight(24);
    m_legend->setVisible(false);
    layout->addWidget(m_legend);
    layout->addWidget(m_animation);
    setCentralWidget(central);
    m_collisionLabel = new QLabel;
    statusBar()->addPermanentWidget(m_collisionLabel);
    m_sectorLabel = new QLabel;
    statusBar()->addPermanentWidget(m_sectorLabel);

    buildDocks();
    createArmWorkspace();
    // the parts by name (tests and scripts find them so; the window exposes only its controllers)
    const std::pair<QObject*, const char*> names[] = {
        {m_view, "sceneView"},           {m_animation, "animationBar"},   {m_legend, "etaLegend"},
        {m_collisionLabel, "collisionLabel"}, {m_sectorLabel, "sectorLabel"}, {m_treeView, "sceneTree"}, {m_joints, "jointPanel"},
        {m_ik, "ikPanel"},               {m_plannerPanel, "plannerPanel"}, {m_synergy, "synergyPanel"},
        {m_tasks, "tasksPanel"},         {m_results, "resultsModel"},     {m_resultsView, "resultsView"},
        {m_heatmap, "likenessHeatmap"},  {m_taskMap, "taskMapPlot"},      {m_taskMap3d, "taskMap3d"},
        {m_jointPlot, "jointPlot"},      {m_partition, "partitionPanel"}, {m_log, "logView"},
        {m_plan, "planController"},      {m_analysis, "analysisController"}, {m_session, "sessionController"},
        {m_workbench, "workbench"}};
    for (const auto& [object, name] : names) object->setObjectName(name);
    buildMenus();
    m_omplLog = std::make_unique<OmplLogRouter>(m_log);
    connectWorkbench();
    connectPlanning();
    connectAnalysis();
    connectGrasps();
    connectKinematics();
    updateTitle();
    resize(1500, 950);
}

MainWindow::~MainWindow()
{
    // jobs stop (and their threads join) before the log they may write to goes away
    delete m_plan;
    delete m_analysis;
    m_omplLog.reset();
}

void MainWindow::buildDocks()
{
    m_tree = new widgets::SceneTreeModel(this);
    m_treeView = new QTreeView;
    m_treeView->setModel(m_tree);
    m_treeView->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_joints = new widgets::JointPanel;
    m_plannerPanel = new widgets::PlannerPanel(m_registry);
    m_synergy = new widgets::SynergyPanel;
    m_tasks = new widgets::TasksPanel;
    m_results = new widgets::ResultsModel(this);
    m_resultsSort = new QSortFilterProxyModel(this);
    m_resultsSort->setSourceModel(m_results);
    m_resultsSort->setSortRole(Qt::UserRole);
    m_resultsView = new QTableView;
    m_resultsView->setModel(m_resultsSort);
    m_resultsView->setSortingEnabled(true);
    m_resultsView->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_resultsView->setSelectionMode(QAbstractItemView::SingleSelection);
    m_resultsView->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_heatmap = new widgets::PlotWidget;
    m_heatmap->setPlaceholder(tr("The likeness heatmap appears once the session has two bases or more"));
    m_taskMap = new widgets::PlotWidget;
    m_taskMap->setPlaceholder(tr("The task map appears once the session has three bases or more"));
    m_jointPlot = new widgets::PlotWidget;
    m_jointPlot->setPlaceholder(tr("Select a run to see its joints over time"));
    m_log = new widgets::LogView;
    m_partition = new widgets::PartitionPanel;

    QDockWidget* tree = addDock(this, tr("Scene"), "sceneDock", m_treeView, Qt::LeftDockWidgetArea);
    m_joints->setMinimumWidth(390);  // before a scene; with one, at least as wide as its rows (JointPanel::setJoints)
    QDockWidget* joints = addDock(this, tr("Joints"), "jointsDock", m_joints, Qt::LeftDockWidgetArea);
    m_ik = new widgets::IkPanel;
    QDockWidget* ik = addDock(this, tr("Hand IK"), "ikDock", m_ik, Qt::LeftDockWidgetArea);
    tabifyDockWidget(tree, joints);
    tabifyDockWidget(joints, ik);
    joints->raise();
    QDockWidget* planner = addDock(this, tr("Planner"), "plannerDock", m_plannerPanel, Qt::RightDockWidgetArea);
    QDockWidget* synergy = addDock(this, tr("Synergies"), "synergyDock", m_synergy, Qt::RightDockWidgetArea);
    QDockWidget* tasks = addDock(this, tr("Tasks"), "tasksDock", m_tasks, Qt::RightDockWidgetArea);
    tabifyDockWidget(planner, synergy);
    tabifyDockWidget(synergy, tasks);
    planner->raise();
    QDockWidget* results = addDock(this, tr("Results"), "resultsDock", m_resultsView, Qt::BottomDockWidgetArea);
    QDockWidget* plot = addDock(this, tr("Joint plot"), "jointPlotDock", m_jointPlot, Qt::BottomDockWidgetArea);
    QDockWidget* heatmap = addDock(this, tr("Likeness"), "likenessDock", m_heatmap, Qt::BottomDockWidgetArea);
    auto* mapPanel = new QWidget;
    auto* mapLayout = new QVBoxLayout(mapPanel);
    m_taskMap3d = new QCheckBox(tr("3-D points"));
    connect(m_taskMap3d, &QCheckBox::toggled, m_taskMap, qOverload<>(&QWidget::update));
    mapLayout->addWidget(m_taskMap3d);
    mapLayout->addWidget(m_taskMap, 1);
    QDockWidget* map = addDock(this, tr("Task map"), "taskMapDock", mapPanel, Qt::BottomDockWidgetArea);
    QDockWidget* partition = addDock(this, tr("Velocity partition"), "partitionDock", m_partition, Qt::BottomDockWidgetArea);
    QDockWidget* log = addDock(this, tr("Log"), "logDock", m_log, Qt::BottomDockWidgetArea);
    tabifyDockWidget(results, plot);
    tabifyDockWidget(plot, heatmap);
    tabifyDockWidget(heatmap, map);
    tabifyDockWidget(map, partition);
    tabifyDockWidget(partition, log);
    results->raise();
    // the 3-D view gets most of the window; the bottom docks (empty at start) stay low
    resizeDocks({results}, {220}, Qt::Vertical);
    resizeDocks({planner}, {350}, Qt::Horizontal);
}

void MainWindow::buildMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open scene or session…"), QKeySequence::Open, this, [this] { openDialog(); });
    m_recentMenu = file->addMenu(tr("Open &recent"));
    file->addAction(tr("&Save session"), QKeySequence::Save, this, [this] {
        if (m_session->sessionPath().isEmpty()) saveAs();
        else m_session->save(m_session->sessionPath());
    });
    file->addAction(tr("Save session &as…"), QKeySequence::SaveAs, this, [this] { saveAs(); });
    file->addSeparator();
    file->addAction(tr("&Export path…"), this, [this] { exportDialog(); });
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = m_workbench->undoStack()->createUndoAction(this);
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = m_workbench->undoStack()->createRedoAction(this);
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    QToolBar* toolbar = addToolBar(tr("View"));
    toolbar->setObjectName("viewToolbar");
    auto* fit = view->addAction(tr("&Fit to scene"), this, [this] { m_view->fitToScene(); });
    toolbar->addAction(fit);
    for (auto [name, preset] : {std::pair{tr("Front"), widgets::SceneView::Preset::Front}, std::pair{tr("Side"), widgets::SceneView::Preset::Side},
                                std::pair{tr("Top"), widgets::SceneView::Preset::Top}, std::pair{tr("Iso"), widgets::SceneView::Preset::Iso}}) {
        QAction* a = view->addAction(name, this, [this, preset = preset] { m_view->setPreset(preset); });
        toolbar->addAction(a);
    }
    QAction* collision = view->addAction(tr("&Collision geometry"));
    collision->setCheckable(true);
    connect(collision, &QAction::toggled, m_view, &widgets::SceneView::setCollisionGeometry);
    toolbar->addAction(collision);
    QAction* grid = view->addAction(tr("Floor &grid"));
    grid->setCheckable(true);
    grid->setChecked(true);
    connect(grid, &QAction::toggled, m_view, &widgets::SceneView::setGridVisible);
    view->addSeparator();
    buildSectorActions(view);
    view->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());

    QMenu* plan = menuBar()->addMenu(tr("&Plan"));
    plan->addAction(tr("&Run"), QKeySequence(Qt::CTRL | Qt::Key_R), this, [this] { startRun(); });
    plan->addAction(tr("&Cancel"), QKeySequence(Qt::Key_Escape), this, [this] { m_plan->cancel(); });
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    m_recentMenu->clear();
    for (const QString& f : m_session->recentFiles())
        m_recentMenu->addAction(f, this, [this, f] {
            if (confirmDiscard()) m_session->open(f);
        });
    m_recentMenu->setEnabled(!m_recentMenu->isEmpty());
}

void MainWindow::connectWorkbench()
{
    Workbench* w = m_workbench;
    connect(w, &Workbench::sceneChanged, this, [this, w] {
        const auto scene = w->scene();
        m_view->setScene(scene, w->meshes());
        m_tree->setScene(scene.get());
        m_treeView->expandToDepth(0);
        m_shownRun = -1;
        m_preview = std::make_shared<const PathPreview>();
        m_legend->setVisible(false);
        m_partition->setPartition(w->partition());
        m_animation->setDuration(0, 0.02);
        QStringList tasks, named;
        if (scene) {
            // prismatic joints (a mobile base's x and y) in metres
            std::vector<bool> linear(size_t(scene->dofCount()), false);
            for (const auto& robot : scene->robots())
                for (const auto& joint : robot.model->joints())
                    if (joint.type == model::JointType::Prismatic && joint.dofIndex >= 0) linear[size_t(robot.dofOffset + joint.dofIndex)] = true;
            m_joints->setJoints(scene->jointNames(), toStd(scene->lowerLimits()), toStd(scene->upperLimits()), linear);
            for (const auto& t : scene->tasks()) tasks << QString::fromStdString(t.name);
            for (const auto& [name, q] : scene->namedConfigurations()) named << QString::fromStdString(name);
            m_log->append(widgets::LogView::Level::Info, tr("scene %1: %2 joints, %3 tasks").arg(QString::fromStdString(scene->sourcePath())).arg(scene->dofCount()).arg(tasks.size()));
        }
        m_joints->setNamedConfigurations(named);
        QStringList robots;
        for (const auto& r : scene ? scene->robots() : std::vector<scene::SceneRobot>()) robots << QString::fromStdString(r.name);
        m_ik->setRobots(robots);
        m_plannerPanel->setTasks(tasks);
        m_tasks->setTasks(tasks);
        updateTitle();
    });
    connect(w, &Workbench::configurationChanged, this, [this, w](ConfigSlot slot) {
        if (slot == ConfigSlot::Current) {
            m_view->setConfiguration(toStd(w->configuration(slot)));
            updateSectorStatus();
            m_synergy->setDistance(w->distanceToSubspace(m_synergy->basisName().toStdString(), w->configuration(slot)));
        } else {
            m_view->setGhost(slot == ConfigSlot::Start ? widgets::SceneView::Ghost::Start : widgets::SceneView::Ghost::Goal,
                             toStd(w->configuration(slot)), true);
        }
        if (int(slot) == m_joints->slot()) refreshJointPanel();
    });
    connect(w, &Workbench::collisionChanged, this, [this, w](const QStringList& pairs) {
        m_view->setHighlighted(w->collidingBodies());
        m_collisionLabel->setText(pairs.isEmpty() ? tr("collision-free") : tr("in collision: %1").arg(pairs.join(", ")));
        m_collisionLabel->setStyleSheet(pairs.isEmpty() ? "color: #207030" : "color: #c00000; font-weight: bold");
    });
    connect(w, &Workbench::basesChanged, this, [this] { refreshSynergyViews(); });
    connect(w, &Workbench::runAdded, this, [this, w](int id) {
        const PlanRun* run = w->run(id);
        m_results->addRow(rowOf(*run));
        const QString qp = std::isfinite(run->humanLikeness) ? QString(", Q_P %1").arg(run->humanLikeness, 0, 'f', 3) : QString();
        m_log->append(run->solved() ? widgets::LogView::Level::Info : widgets::LogView::Level::Warning,
                      tr("run %1: %2 %3%4").arg(id).arg(QString::fromUtf8(planning::planStatusName(run->status))).arg(QString::fromStdString(run->message)).arg(qp));
        if (run->solved()) {
            const int row = m_resultsSort->mapFromSource(m_results->index(m_results->rowOfId(id), 0)).row();
            m_resultsView->selectRow(row);
        }
    });
    connect(w, &Workbench::runsReset, this, [this, w] {
        std::vector<widgets::ResultRow> rows;
        for (const auto& r : w->runs()) rows.push_back(rowOf(r));
        m_results->setRows(std::move(rows));
    });
    connect(w, &Workbench::modifiedChanged, this, [this] { updateTitle(); });
    connect(w, &Workbench::warning, this, [this](const QString& message) { m_log->append(widgets::LogView::Level::Warning, message); });

    connect(m_joints, &widgets::JointPanel::valuesEdited, this,
            [this, w](const std::vector<double>& q) { w->setConfiguration(ConfigSlot(m_joints->slot()), toEigen(q)); });
    connect(m_joints, &widgets::JointPanel::slotChanged, this, [this] { refreshJointPanel(); });
    connect(m_joints, &widgets::JointPanel::namedConfigurationChosen, this, [this, w](const QString& name) {
        if (auto q = w->scene()->namedConfiguration(name.toStdString())) w->setConfiguration(ConfigSlot(m_joints->slot()), *q);
    });
    connect(m_treeView->selectionModel(), &QItemSelectionModel::currentChanged, this,
            [this](const QModelIndex& index) { m_view->setSelected(index.data(Qt::UserRole).toString()); });

    connect(m_resultsView->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& index) {
        if (!index.isValid()) return;
        showRun(m_results->row(m_resultsSort->mapToSource(index).row()).id);
    });
    connect(m_animation, &widgets::AnimationBar::timeChanged, this, [this](double t) {
        if (m_preview->timed.positions.empty()) return;
        m_view->setConfiguration(sampleAt(m_preview->timed, t));
        // the series were made once with the preview; each tick only moves the cursor
        m_jointPlot->setPainter([preview = m_preview, t](QPaintDevice& d) {
            plots::paintJointPlot(d, preview->timed.times, preview->jointSeries, preview->timed.jointNames, "rad", t);
        });
    });

    connect(m_session, &SessionController::opened, this, [this](const QString& path) {
        m_log->append(widgets::LogView::Level::Info, tr("opened %1").arg(path));
        // the session's planner settings back in the panel
        const PlanSettings& s = m_workbench->planSettings();
        m_plannerPanel->setPlanner(s.planner);
        m_plannerPanel->setParams(s.params);
        m_plannerPanel->setSeed(s.seed);
        m_plannerPanel->setTimeLimit(s.timeLimit);
        m_plannerPanel->setSimplify(s.simplify);
        m_plannerPanel->setMotionOrder(s.motionOrder);
        m_plannerPanel->setMetric(s.metric);
        m_plannerPanel->setThreads(s.threads);
        m_plannerPanel->setQueries(s.queries);
        m_plannerPanel->setSelect(s.select);
        m_plannerPanel->setTask(s.task);
        m_plannerPanel->setBasis(s.basis == kMostAlike ? std::string() : s.basis, s.basis == kMostAlike);
        m_plannerPanel->setGuidance(s.guidance);
        if (!s.goals.empty()) {
            m_plannerPanel->setGoals(s.goals);
            m_plannerPanel->setMultiGoal(true);
        }
        updateRecentMenu();
        updateTitle();
    });
    connect(m_session, &SessionController::saved, this, [this](const QString& path) {
        m_log->append(widgets::LogView::Level::Info, tr("saved %1").arg(path));
        updateRecentMenu();
        updateTitle();
    });
    connect(m_session, &SessionController::failed, this, [this](const QString& message) {
        m_log->append(widgets::LogView::Level::Error, message);
        statusBar()->showMessage(message, 10000);
    });
}

void MainWindow::refreshJointPanel()
{
    m_joints->setValues(toStd(m_workbench->configuration(ConfigSlot(m_joints->slot()))));
}

void MainWindow::openDialog()
{
    if (!confirmDiscard()) return;
    const QString file = QFileDialog::getOpenFileName(this, tr("Open scene or session"), QString(),
                                                      tr("Scenes and sessions (*.yaml *.yml *.json);;All files (*)"));
    if (!file.isEmpty()) m_session->open(file);
}

void MainWindow::saveAs()
{
    const QString file = QFileDialog::getSaveFileName(this, tr("Save session"), m_session->sessionPath(), tr("Sinergia session (*.json)"));
    if (file.isEmpty()) return;
    QString error;
    if (!m_session->save(file, &error)) QMessageBox::warning(this, tr("Save failed"), error);
}

bool MainWindow::confirmDiscard()
{
    if (!m_workbench->modified()) return true;
    const auto answer = QMessageBox::question(this, tr("Unsaved work"), tr("The session has unsaved changes. Save them first?"),
                                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Cancel) return false;
    if (answer == QMessageBox::Save) {
        if (m_session->sessionPath().isEmpty()) saveAs();
        else m_session->save(m_session->sessionPath());
        return !m_workbench->modified();
    }
    return true;
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!confirmDiscard()) {
        event->ignore();
        return;
    }
    m_session->discardRecovery();
    event->accept();
}

void MainWindow::updateTitle()
{
    const auto scene = m_workbench->scene();
    QString title = "Sinergia";
    if (scene) title += " — " + QString::fromStdString(scene->name());
    if (!m_session->sessionPath().isEmpty()) title += " (" + QFileInfo(m_session->sessionPath()).fileName() + ")";
    setWindowTitle(title + (m_workbench->modified() ? " *" : ""));
}

}  // namespace sinergia::app
