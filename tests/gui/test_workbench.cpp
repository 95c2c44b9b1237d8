// QtTest of the workbench window under xvfb-run: open the default scene, edit joints (and undo),
// see a collision reported, plan, cancel, animate, export, compute bases and their likeness,
// save and reopen a session, recover an autosave; screenshots go to the test output folder.

#include "app/controllers/analysis_controller.h"
#include "app/controllers/hand_ik.h"
#include "app/controllers/plan_controller.h"
#include "app/controllers/session_controller.h"
#include "app/controllers/workbench.h"
#include "app/gui/main_window.h"
#include "core/base/base_partition.h"
#include "core/common/error.h"
#include "core/base/marker_mapping.h"
#include "core/base/virtual_walker.h"
#include "core/demos/mapping.h"
#include "core/demos/recording.h"
#include "core/demos/virtual_demonstrator.h"
#include "core/planning/planner_registry.h"
#include "core/scene/scene.h"
#include "core/synergy/sector_partition.h"
#include "core/trajectory/exporters.h"
#include "tests/support/screenshots.h"
#include "tests/support/window_parts.h"
#include "tests/support/temp_dir.h"
#include "widgets/animation_bar.h"
#include "widgets/ik_panel.h"
#include "widgets/joint_panel.h"
#include "widgets/log_view.h"
#include "widgets/partition_panel.h"
#include "widgets/plot_widget.h"
#include "widgets/planner_panel.h"
#include "widgets/results_model.h"
#include "widgets/scene_view.h"
#include "widgets/synergy_panel.h"

#include <QAction>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QDir>
#include <QFileInfo>
#include <QDockWidget>
#include <QLabel>
#include <QMenu>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QFile>
#include <QElapsedTimer>
#include <QProcess>
#include <QSlider>
#include <QTableView>
#include <QTreeView>
#include <QTest>
#include <QApplication>
#include <QStandardPaths>
#include <QUndoStack>

#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <thread>

using namespace sinergia;

namespace {

const QString kScene = SINERGIA_SOURCE_DIR "/scenes/dual_arm/scene.yaml";

using test::saveScreenshot;

using test::part;

}  // namespace

class TestWorkbench : public QObject {
    Q_OBJECT
private:
    planning::PlannerRegistry m_registry = planning::PlannerRegistry::withOmplPlanners();
    test::TempDir m_dir;

    std::unique_ptr<app::MainWindow> openWindow(const QString& file = kScene, const QString& recovery = {})
    {
        return test::openWindow(m_registry, file, recovery);
    }

    /// Runs a plan through the panel and waits for the result.
    app::PlanRun runPlan(app::MainWindow& window, int timeoutMs = 60000)
    {
        QSignalSpy finished(&window.planner(), &app::PlanController::finished);
        QTest::mouseClick(part<widgets::PlannerPanel>(window, "plannerPanel")->runButton(), Qt::LeftButton);
        if (!finished.wait(timeoutMs)) return {};
        return finished.takeFirst().at(0).value<app::PlanRun>();
    }

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void opensTheDefaultScene()
    {
        auto window = openWindow();
        const auto scene = window->workbench().scene();
        QVERIFY(scene);
        QCOMPARE(QString::fromStdString(scene->sourcePath()), kScene);
        QTRY_VERIFY(part<widgets::SceneView>(*window, "sceneView")->framesRendered() > 0);
        QCOMPARE(part<QLabel>(*window, "collisionLabel")->text(), QString("collision-free"));
        QVERIFY(window->windowTitle().contains(QString::fromStdString(scene->name())));
        // selecting a robot in the scene tree highlights it in the view
        auto* tree = window->findChild<QTreeView*>();
        QVERIFY(tree);
        const QModelIndex robots = tree->model()->index(0, 0);
        tree->setCurrentIndex(tree->model()->index(0, 0, robots));
        QCOMPARE(part<widgets::SceneView>(*window, "sceneView")->selected(), QString::fromStdString(scene->robots()[0].name));
        saveScreenshot(*window, "01-default-scene");
    }

    void jointSliderMovesTheRobotAndUndoRestores()
    {
        auto window = openWindow();
        app::Workbench& w = window->workbench();
        const Eigen::VectorXd before = w.configuration(app::ConfigSlot::Current);
        QSlider* slider = part<widgets::JointPanel>(*window, "jointPanel")->slider(0);
        slider->setValue(slider->value() + 100);
        const Eigen::VectorXd after = w.configuration(app::ConfigSlot::Current);
        QVERIFY(std::abs(after[0] - before[0]) > 0.1);
        QCOMPARE((after.tail(after.size() - 1) - before.tail(before.size() - 1)).norm(), 0.0);
        QVERIFY(w.modified());
        w.undoStack()->undo();
        QCOMPARE((w.configuration(app::ConfigSlot::Current) - before).norm(), 0.0);
        QCOMPARE(part<widgets::JointPanel>(*window, "jointPanel")->values()[0], before[0]);
        w.undoStack()->redo();
        QCOMPARE(w.configuration(app::ConfigSlot::Current)[0], after[0]);
    }

    void aCollidingPoseIsReported()
    {
        auto window = openWindow();
        app::Workbench& w = window->workbench();
        const auto scene = w.scene();
        std::mt19937 rng(7);
        for (int i = 0; i < 200 && w.collidingPairs().isEmpty(); ++i) {
            Eigen::VectorXd q(scene->dofCount());
            for (int j = 0; j < q.size(); ++j)
                q[j] = std::uniform_real_distribution<double>(scene->lowerLimits()[j], scene->upperLimits()[j])(rng);
            w.setConfiguration(app::ConfigSlot::Current, q);
        }
        QVERIFY(!w.collidingPairs().isEmpty());
        QVERIFY(part<QLabel>(*window, "collisionLabel")->text().startsWith("in collision: "));
        QVERIFY(part<QLabel>(*window, "collisionLabel")->text().contains(w.collidingPairs().first()));
        QVERIFY(!part<widgets::SceneView>(*window, "sceneView")->highlighted().isEmpty());
        saveScreenshot(*part<widgets::SceneView>(*window, "sceneView"), "02-colliding-pose");
        // back to home: free again
        w.setConfiguration(app::ConfigSlot::Current, *scene->namedConfiguration("home"));
        QCOMPARE(part<QLabel>(*window, "collisionLabel")->text(), QString("collision-free"));
        QVERIFY(part<widgets::SceneView>(*window, "sceneView")->highlighted().isEmpty());
    }

    void plansAnimatesAndExports()
    {
        auto window = openWindow();
        part<widgets::PlannerPanel>(*window, "plannerPanel")->setTimeLimit(20);
        part<widgets::PlannerPanel>(*window, "plannerPanel")->setSeed(3);
        part<widgets::PlannerPanel>(*window, "plannerPanel")->setSimplify(true);
        const app::PlanRun run = runPlan(*window);
        QVERIFY(run.metrics.value("length_rad", 0.0) <= run.metrics.value("length_before_simplify_rad", 0.0) + 1e-9);
        QCOMPARE(run.status, planning::PlanStatus::Exact);
        QVERIFY(run.path.waypoints.size() >= 2);
        QVERIFY(std::isfinite(run.humanLikeness));  // the scene names a Free-movement partition
        QCOMPARE(part<widgets::ResultsModel>(*window, "resultsModel")->rowCount(), 1);
        QCOMPARE(window->shownRun(), window->workbench().runs().back().id);

        // OMPL's messages reach the log dock
        QTRY_VERIFY(part<widgets::LogView>(*window, "logView")->toPlainText().contains("OMPL: RRTConnect"));
        // eta: the legend is shown and the partition panel draws the path over the cells
        QVERIFY(part<widgets::PlotWidget>(*window, "etaLegend")->isVisibleTo(window.get()));
        QVERIFY(part<widgets::PartitionPanel>(*window, "partitionPanel")->plot()->hasFigure());

        // animate: the view follows the time cursor
        widgets::AnimationBar* bar = part<widgets::AnimationBar>(*window, "animationBar");
        QVERIFY(bar->duration() > 0);
        bar->setTime(bar->duration() / 2);
        QSignalSpy ticks(bar, &widgets::AnimationBar::timeChanged);
        bar->setSpeed(4.0);
        bar->setLoop(true);  // short paths end in a fraction of a second at 4x
        bar->play();
        QTRY_VERIFY_WITH_TIMEOUT(ticks.count() > 5, 5000);
        bar->pause();
        bar->setTime(bar->duration() * 0.4);
        saveScreenshot(*window, "03-plan-animated");

        // the same seed gives the same path
        const app::PlanRun again = runPlan(*window);
        QCOMPARE(again.path.waypoints.size(), run.path.waypoints.size());
        QCOMPARE((again.path.waypoints.back() - run.path.waypoints.back()).norm(), 0.0);
        QCOMPARE((again.path.waypoints[1] - run.path.waypoints[1]).norm(), 0.0);

        // export the shown run with the CLI's code, and read it back
        QString message;
        const QString json = QString::fromStdString(m_dir.path("run.json"));
        QVERIFY2(window->exportShownRun(json, "json", &message), qPrintable(message));
        const trajectory::Trajectory t = trajectory::readTrajectoryJson(json.toStdString());
        QVERIFY(t.times.size() > 2);
        QCOMPARE((t.positions.back() - run.path.waypoints.back()).norm() < 1e-9, true);
        const QString yaml = QString::fromStdString(m_dir.path("run.yaml"));
        QVERIFY2(window->exportShownRun(yaml, "ros-yaml", &message), qPrintable(message));
        QCOMPARE(trajectory::readRosJointTrajectoryYaml(yaml.toStdString()).positions.size(), t.positions.size());
        const QString script = QString::fromStdString(m_dir.path("left.script"));
        QVERIFY(!window->exportShownRun(script, "urscript", &message));  // URScript is per arm
        QVERIFY(message.contains("per arm"));
        QVERIFY2(window->exportShownRun(script, "urscript", &message, "left"), qPrintable(message));
        QVERIFY(QFileInfo(script).size() > 100);
        QVERIFY(!window->exportShownRun(QString::fromStdString(m_dir.path("x.txt")), "pdf", &message));
        QVERIFY(message.contains("unknown format"));
    }

    // the panel's motion checks and distance reach the planner, and the session keeps them
    void motionOrderAndDistanceReachThePlanner()
    {
        auto window = openWindow();
        auto* panel = part<widgets::PlannerPanel>(*window, "plannerPanel");
        QCOMPARE(panel->motionOrder(), planning::MotionCheckOrder::Halving);
        QCOMPARE(panel->metric(), planning::JointMetric::Radians);
        panel->setTimeLimit(20);
        panel->setSeed(3);
        panel->setParams({{"range", "0.05"}});
        panel->setMetric(planning::JointMetric::Ranges);
        panel->setMotionOrder(planning::MotionCheckOrder::InOrder);
        const app::PlanRun run = runPlan(*window);
        QCOMPARE(run.status, planning::PlanStatus::Exact);
        QCOMPARE(QString::fromStdString(run.metrics.value("metric", "")), QString("ranges"));
        QCOMPARE(QString::fromStdString(run.metrics.value("motion_order", "")), QString("in-order"));
        const app::PlanSettings back = app::planSettingsFromJson(app::planSettingsToJson(run.settings));
        QCOMPARE(back.metric, planning::JointMetric::Ranges);
        QCOMPARE(back.motionOrder, planning::MotionCheckOrder::InOrder);
        nlohmann::json bad = app::planSettingsToJson(run.settings);
        bad["metric"] = "normalized";
        QVERIFY_THROWS_EXCEPTION(InputError, app::planSettingsFromJson(bad));
        // a session saved before the two were kept plans with the defaults
        bad.erase("metric");
        bad.erase("motion_order");
        QCOMPARE(app::planSettingsFromJson(bad).metric, planning::JointMetric::Radians);
        QCOMPARE(app::planSettingsFromJson(bad).motionOrder, planning::MotionCheckOrder::Halving);
    }

    void cancelStopsARunningPlan()
    {
        auto window = openWindow();
        // RRT* with tiny steps: far from a solution when the user cancels
        part<widgets::PlannerPanel>(*window, "plannerPanel")->setPlanner("RRTstar");
        part<widgets::PlannerPanel>(*window, "plannerPanel")->setParams({{"range", "0.002"}});
        part<widgets::PlannerPanel>(*window, "plannerPanel")->setTimeLimit(60);
        QSignalSpy progress(&window->planner(), &app::PlanController::progress);
        QSignalSpy finished(&window->planner(), &app::PlanController::finished);
        QTest::mouseClick(part<widgets::PlannerPanel>(*window, "plannerPanel")->runButton(), Qt::LeftButton);
        QVERIFY(window->planner().running());
        QVERIFY(!part<widgets::PlannerPanel>(*window, "plannerPanel")->runButton()->isEnabled());
        // live progress: samples drawn and checks made grow while it runs
        auto live = [&] { return progress.last().at(0).value<app::JobProgress>(); };
        QTRY_VERIFY_WITH_TIMEOUT(!progress.isEmpty() && live().samples > 0, 5000);
        const quint64 checks = live().collisionChecks;
        QTRY_VERIFY_WITH_TIMEOUT(live().collisionChecks > checks, 5000);
        QTest::mouseClick(part<widgets::PlannerPanel>(*window, "plannerPanel")->cancelButton(), Qt::LeftButton);
        QVERIFY(finished.wait(10000));
        const auto run = finished.takeFirst().at(0).value<app::PlanRun>();
        QCOMPARE(run.status, planning::PlanStatus::Cancelled);
        QVERIFY(!window->planner().running());
        QVERIFY(part<widgets::PlannerPanel>(*window, "plannerPanel")->runButton()->isEnabled());

        // the job itself, without the event loop: stopped from its own progress report, it
        // returns within a few samples of the request (counted, not timed)
        app::PlanJob job;
        job.scene = window->workbench().scene();
        job.settings.planner = "RRTstar";
        job.settings.params = {{"range", "0.002"}};
        job.settings.timeLimit = 60;
        job.start = window->workbench().configuration(app::ConfigSlot::Start);
        job.goal = window->workbench().configuration(app::ConfigSlot::Goal);
        StopSource source;
        std::uint64_t atRequest = 0;
        const app::PlanRun direct = app::PlanController::run(job, m_registry, source.token(), [&](const app::JobProgress& p) {
            if (atRequest == 0 && p.samples >= 200) {
                atRequest = p.samples;
                source.requestStop();
            }
        });
        QCOMPARE(direct.status, planning::PlanStatus::Cancelled);
        QVERIFY(atRequest >= 200);
        const std::uint64_t drawn = direct.metrics.value("iterations", std::uint64_t(0));
        qInfo("stop requested at %llu samples, the planner returned after %llu", (unsigned long long)atRequest,
              (unsigned long long)drawn);
        QVERIFY(drawn >= atRequest);
        QVERIFY(drawn - atRequest <= 10);
    }

    void handIkOffersEverySolution()
    {
        auto window = openWindow();
        app::Workbench& w = window->workbench();
        widgets::IkPanel* ik = part<widgets::IkPanel>(*window, "ikPanel");
        const Eigen::VectorXd current = w.configuration(app::ConfigSlot::Current);
        emit ik->fromCurrentRequested(0);
        QTest::mouseClick(ik->solveButton(), Qt::LeftButton);
        QVERIFY(ik->solutions()->count() >= 2);
        QVERIFY(ik->solutions()->item(0)->text().contains("0.00 rad away"));  // the current one comes first
        const Eigen::Isometry3d hand = app::handPose(*w.scene(), 0, current);
        emit ik->solutionChosen(1);
        const Eigen::VectorXd other = w.configuration(app::ConfigSlot::Current);
        QVERIFY((other - current).norm() > 1e-3);
        // the same hand pose, up to the fields' rounding (0.1 mm, 0.01 deg)
        QVERIFY((app::handPose(*w.scene(), 0, other).matrix() - hand.matrix()).norm() < 1e-3);
        // out of reach: said so
        ik->setTarget({5, 5, 5, 0, 0, 0});
        QTest::mouseClick(ik->solveButton(), Qt::LeftButton);
        QVERIFY(ik->solutions()->item(0)->text().contains("out of reach"));
    }

    void badParametersAreReportedNotThrown()
    {
        auto window = openWindow();
        app::PlanJob job;
        job.scene = window->workbench().scene();
        job.settings.params = {{"no_such_parameter", "1"}};
        job.start = job.goal = window->workbench().configuration(app::ConfigSlot::Current);
        const app::PlanRun run = app::PlanController::run(job, m_registry, StopToken());
        QCOMPARE(run.status, planning::PlanStatus::Error);
        QVERIFY(QString::fromStdString(run.message).contains("no_such_parameter"));
    }

    void basesLikenessAndSessionRoundTrip()
    {
        auto window = openWindow();
        QSignalSpy done(&window->analysis(), &app::AnalysisController::finished);
        // the Tasks panel's defaults: 3 operators x 10 executions
        QVERIFY(window->analysis().computeBases(window->workbench().scene(), {"assembly", "pouring", "box", "free"}, 1, 3, 10));
        QVERIFY(!window->analysis().computeBases(window->workbench().scene(), {"box"}, 1, 2, 3));  // one job at a time
        QVERIFY(done.wait(180000));
        // the window adds them on the same signal
        QTRY_COMPARE(int(window->workbench().bases().size()), 4);
        QCOMPARE(QString::fromStdString(window->workbench().demonstrations("pouring").value("source", "")), QString("virtual demonstrator"));
        // how the demonstrations were mapped: 30 executions, at least one continuous run each
        const nlohmann::json mapped = window->workbench().demonstrations("pouring").value("mapped", nlohmann::json::object());
        QCOMPARE(mapped.value("runs", 0) - mapped.value("splits", 0), 30);
        QVERIFY(mapped.value("largest_step_rad", 1.0) <= 0.5);
        QVERIFY(window->workbench().likeness().has_value());
        QVERIFY(part<widgets::PlotWidget>(*window, "likenessHeatmap")->hasFigure());
        part<widgets::SynergyPanel>(*window, "synergyPanel")->setBasisName("pouring");
        QVERIFY(part<widgets::SynergyPanel>(*window, "synergyPanel")->spectrum()->hasFigure());
        // a PMD slider moves the robot inside B_q
        app::Workbench& w = window->workbench();
        const Eigen::VectorXd before = w.configuration(app::ConfigSlot::Current);
        part<widgets::SynergyPanel>(*window, "synergyPanel")->slider(0)->setValue(100);
        QVERIFY((w.configuration(app::ConfigSlot::Current) - before).norm() > 1e-3);
        part<QDockWidget>(*window, "synergyDock")->raise();
        saveScreenshot(*window, "04-synergy-panel");
        part<QDockWidget>(*window, "likenessDock")->raise();
        saveScreenshot(*window, "05-likeness-heatmap");
        QVERIFY(part<widgets::PlotWidget>(*window, "taskMapPlot")->hasFigure());
        part<QDockWidget>(*window, "taskMapDock")->raise();
        part<QCheckBox>(*window, "taskMap3d")->setChecked(true);
        saveScreenshot(*part<QDockWidget>(*window, "taskMapDock"), "06-task-map-3d");
        // clicking a cell shows the two bases side by side
        QTest::mouseClick(part<widgets::PlotWidget>(*window, "likenessHeatmap"), Qt::LeftButton, {}, QPoint(165, 75));
        QWidget* pair = window->findChild<QWidget*>("basesSideBySide");
        QVERIFY2(pair, "no side-by-side dialog");
        QVERIFY(pair->windowTitle().startsWith("assembly and assembly"));  // the top-left cell

        // start -> goal in the subspace of a basis: the run reports the space and its PMDs
        part<widgets::PlannerPanel>(*window, "plannerPanel")->setTask({});
        part<widgets::PlannerPanel>(*window, "plannerPanel")->setBasis("assembly");
        w.setConfiguration(app::ConfigSlot::Start, *w.scene()->namedConfiguration("assembly_start"));
        w.setConfiguration(app::ConfigSlot::Goal, *w.scene()->namedConfiguration("assembly_goal"));
        const app::PlanRun inBasis = runPlan(*window);
        QCOMPARE(inBasis.status, planning::PlanStatus::Exact);
        QCOMPARE(inBasis.settings.basis, std::string("assembly"));
        QCOMPARE(QString::fromStdString(inBasis.metrics.value("space", "")), QString("synergy subspace"));
        QCOMPARE(inBasis.metrics.value("pmds", 0), w.basis("assembly")->q);

        // a task run in the subspace of a basis
        part<widgets::PlannerPanel>(*window, "plannerPanel")->setTask("pouring");
        part<widgets::PlannerPanel>(*window, "plannerPanel")->setBasis("pouring");
        part<widgets::PlannerPanel>(*window, "plannerPanel")->setTimeLimit(20);
        const app::PlanRun run = runPlan(*window);
        QCOMPARE(run.status, planning::PlanStatus::Exact);
        QCOMPARE(run.settings.basis, std::string("pouring"));
        QCOMPARE(run.metrics.value("pmds", 0), window->workbench().basis("pouring")->q);
        QVERIFY(run.metrics.value("path_in_subspace", 0.0) > 0.0);

        // the new-task procedure: plan with "free", then with the most alike basis
        part<widgets::PlannerPanel>(*window, "plannerPanel")->setTask("bottle");
        part<widgets::PlannerPanel>(*window, "plannerPanel")->setBasis({}, true);
        const app::PlanRun alike = runPlan(*window);
        qInfo("most alike: %s, %s", planning::planStatusName(alike.status), alike.message.c_str());
        QCOMPARE(alike.status, planning::PlanStatus::Exact);
        QCOMPARE(alike.settings.basis, std::string(app::kMostAlike));
        QCOMPARE(alike.metrics["ranking"].size(), size_t(3));  // the library without "free"
        const std::string chosen = alike.metrics.value("chosen_basis", "");
        QCOMPARE(chosen, alike.metrics["ranking"][0].value("basis", ""));  // the most alike one was planned with
        QVERIFY(chosen != "free");

        // save, reopen, compare
        const QString file = QString::fromStdString(m_dir.path("session.json"));
        QString error;
        QVERIFY2(window->session().save(file, &error), qPrintable(error));
        QVERIFY(!w.modified());
        const nlohmann::json saved = w.toJson();
        auto reopened = openWindow(file);
        QCOMPARE(QString::fromStdString(reopened->workbench().toJson().dump()), QString::fromStdString(saved.dump()));
        QCOMPARE(part<widgets::ResultsModel>(*reopened, "resultsModel")->rowCount(), int(saved["runs"].size()));
        QCOMPARE(part<widgets::PlannerPanel>(*reopened, "plannerPanel")->task(), std::string("bottle"));  // the planner settings come back too
        QVERIFY(part<widgets::PlannerPanel>(*reopened, "plannerPanel")->mostAlike());
        QVERIFY(!reopened->workbench().modified());
    }

    void importsARecording()
    {
        auto window = openWindow();
        const auto scene = window->workbench().scene();
        demos::DemonstratorOptions options;
        options.operators = 1;
        options.executions = 3;
        const std::string file = m_dir.path("box.recording.csv");
        demos::writeRecordingCsv(file, demos::recordDemonstrations(*scene, *scene->task("box"), options));
        QSignalSpy done(&window->analysis(), &app::AnalysisController::finished);
        QVERIFY(window->analysis().importRecordings(scene, {QString::fromStdString(file), QString::fromStdString(m_dir.path("none.bvh"))}));
        QVERIFY(done.wait(60000));
        const auto errors = done.first().at(1).toStringList();
        QCOMPARE(errors.size(), 1);  // the missing BVH file, named
        QVERIFY(errors.first().contains("none.bvh"));
        QTRY_VERIFY(window->workbench().basis("box") != nullptr);
        QCOMPARE(QString::fromStdString(window->workbench().demonstrations("box").value("source", "")), QString("recording"));
        QCOMPARE(window->workbench().demonstrations("box")["mapped"].value("runs", 0), 3);

        // a joint-space table (demo map's CSV) gives its basis directly, its runs kept
        demos::DemonstratorOptions two;
        two.operators = 1;
        two.executions = 2;
        const std::string table = m_dir.path("pouring.joints.csv");
        synergy::writeJointCsv(table, demos::mapRecording(*scene, demos::recordDemonstrations(*scene, *scene->task("pouring"), two),
                                                          *scene->namedConfiguration("home"))
                                          .joints);
        QSignalSpy again(&window->analysis(), &app::AnalysisController::finished);
        QVERIFY(window->analysis().importRecordings(scene, {QString::fromStdString(table)}));
        QVERIFY(again.wait(60000));
        QCOMPARE(again.first().at(1).toStringList().size(), 0);
        QTRY_VERIFY(window->workbench().basis("pouring.joints") != nullptr);
        const nlohmann::json made = window->workbench().demonstrations("pouring.joints");
        QCOMPARE(QString::fromStdString(made.value("source", "")), QString("joint table"));
        QCOMPARE(made.value("runs", 0), 2);
    }

    void autosaveRecoversAfterACrash()
    {
        const QString recovery = QString::fromStdString(m_dir.path("recovery/autosave.json"));
        Eigen::VectorXd edited;
        {
            auto window = openWindow(kScene, recovery);
            app::Workbench& w = window->workbench();
            edited = w.configuration(app::ConfigSlot::Goal);
            edited[3] += 0.3;
            w.setConfiguration(app::ConfigSlot::Goal, edited);
            window->session().autosave();
            QVERIFY(window->session().hasRecovery());
            // a crash: the window goes away without closing
            window.release()->deleteLater();
        }
        auto window = std::make_unique<app::MainWindow>(m_registry, recovery);
        QVERIFY(window->session().hasRecovery());
        QSignalSpy opened(&window->session(), &app::SessionController::opened);
        window->session().recover();
        QVERIFY(opened.wait(20000));
        QCOMPARE((window->workbench().configuration(app::ConfigSlot::Goal) - edited).norm(), 0.0);
        QVERIFY(window->workbench().modified());  // recovered work is unsaved until the user saves it
        window->session().discardRecovery();
        QVERIFY(!window->session().hasRecovery());
    }

    // the window's save killed (SIGKILL) at moments spread over a run of `sinergia FILE
    // --save-session OUT`: OUT is the old session or a whole new one the window opens, never a
    // half file; a later save leaves no temporary file behind
    void saveSurvivesKill()
    {
        const QString source = QString::fromStdString(m_dir.path("kill-source.session.json"));
        {
            auto window = openWindow(kScene);
            QString error;
            QVERIFY2(window->session().save(source, &error), qPrintable(error));
        }
        const QString out = QString::fromStdString(m_dir.path("kill-out.session.json"));
        auto run = [&](int killAfterMs) {
            QProcess p;
            p.setProcessChannelMode(QProcess::MergedChannels);
            p.start(SINERGIA_WINDOW, {source, "--save-session", out});
            if (!p.waitForStarted(10000)) return -2;
            if (killAfterMs >= 0 && !p.waitForFinished(killAfterMs)) {
                p.kill();  // SIGKILL
                p.waitForFinished(10000);
                return -1;
            }
            p.waitForFinished(60000);
            // a child that fails says why (a sanitizer's report, a Qt warning)
            if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
                qWarning("saveSurvivesKill: the child exited %d:\n%s", p.exitCode(), p.readAll().constData());
            return p.exitCode();
        };
        QElapsedTimer clock;
        clock.start();
        QCOMPARE(run(-1), 0);  // a whole run: its length spreads the kills
        const qint64 whole = clock.elapsed();
        QFile::remove(out);
        auto opens = [&](const QString& file) {
            auto window = std::make_unique<app::MainWindow>(m_registry, QString());
            QSignalSpy opened(&window->session(), &app::SessionController::opened);
            QSignalSpy failed(&window->session(), &app::SessionController::failed);
            window->session().open(file);
            return opened.wait(20000) && failed.isEmpty();
        };
        int killed = 0, replaced = 0;
        // from the window opening to past its save and exit (the save comes last)
        const int kills = 12;
        for (int i = 0; i < kills; ++i) {
            if (run(int(whole * (0.4 + 0.8 * i / (kills - 1)))) == -1) ++killed;
            if (QFile::exists(out)) {
                ++replaced;
                QVERIFY2(opens(out), "a killed save left a file the window does not open");
            }
        }
        qInfo("saveSurvivesKill: %d of %d runs killed, the file there after %d (a run takes %lld ms)", killed, kills, replaced,
              static_cast<long long>(whole));
        QVERIFY(killed > 0);
        QCOMPARE(run(-1), 0);
        QVERIFY(opens(out));
        const QStringList leftovers = QDir(QFileInfo(out).absolutePath()).entryList({"kill-out.session.json.tmp-*"}, QDir::Files);
        QVERIFY2(leftovers.isEmpty(), qPrintable(leftovers.join(", ")));
    }

    // a mobile base: its annular sectors load in the background, show on the floor, and the
    // status bar names the sector of the current configuration's base
    void showsTheSectorOfTheMobileBase()
    {
        auto window = openWindow(SINERGIA_SOURCE_DIR "/scenes/mobile_base/scene.yaml");
        app::Workbench& w = window->workbench();
        QVERIFY(w.scene());
        // a partition of 4000 samples over the root sector, two synergies either side of phi = 0
        const std::vector<std::string> arms = {"mobile/left_shoulder_pan_joint", "mobile/left_shoulder_lift_joint",
                                               "mobile/left_elbow_joint",        "mobile/left_wrist_1_joint",
                                               "mobile/left_wrist_2_joint",      "mobile/left_wrist_3_joint",
                                               "mobile/right_shoulder_pan_joint", "mobile/right_shoulder_lift_joint",
                                               "mobile/right_elbow_joint",       "mobile/right_wrist_1_joint",
                                               "mobile/right_wrist_2_joint",     "mobile/right_wrist_3_joint"};
        const int n = 4000;
        Eigen::VectorXd rho(n), phi(n);
        Eigen::MatrixXd q = Eigen::MatrixXd::Random(n, 12) * 0.01;
        for (int i = 0; i < n; ++i) {
            rho[i] = 0.5 + 2.7 * (i % 97) / 96.0;
            phi[i] = -1.5 + 3.0 * (i % 89) / 88.0;
            const double s = std::sin(0.37 * i);
            q(i, phi[i] < 0 ? 0 : 3) += s;
        }
        synergy::PolarFrame frame;
        frame.azimuth = M_PI;
        synergy::SectorPartition partition = synergy::buildSectorPartition(rho, phi, q, arms, {}, frame);
        partition.baseJoints = {"mobile/base_x", "mobile/base_y", "mobile/base_yaw"};
        const std::string file = m_dir.path("sectors.json");
        synergy::writeSectorPartitionJson(file, partition);
        QVERIFY(window->loadSectors(QString::fromStdString(file)));
        auto* label = part<QLabel>(*window, "sectorLabel");
        QTRY_VERIFY_WITH_TIMEOUT(!label->text().isEmpty(), 10000);  // the base at the origin: the table centre, outside
        Eigen::VectorXd current = w.configuration(app::ConfigSlot::Current);
        const auto& names = w.scene()->jointNames();
        const auto ix = std::find(names.begin(), names.end(), "mobile/base_x") - names.begin();
        const auto iy = std::find(names.begin(), names.end(), "mobile/base_y") - names.begin();
        current[ix] = -2.0, current[iy] = 0.5;
        w.setConfiguration(app::ConfigSlot::Current, current);
        double r = 0, a = 0;
        frame.polar(-2.0, 0.5, r, a);
        const int leaf = partition.locate(r, a);
        QCOMPARE(label->text(), QString("sector %1 (p = %2)").arg(leaf).arg(partition.nodes[size_t(leaf)].basis.q));
        current[ix] = 0.3, current[iy] = 3.0;  // behind the table's centre: outside the root sector
        w.setConfiguration(app::ConfigSlot::Current, current);
        QCOMPARE(label->text(), QString("outside the sectors"));
        QVERIFY(window->findChild<QAction*>("showSectors")->isEnabled());
        QVERIFY(window->findChild<QAction*>("planInSectors")->isEnabled());  // start -> goal runs in the sectors' B_p
        // how they draw from the sectors' boxes: from the demonstrations unless another is chosen
        QVERIFY(window->findChild<QMenu*>("sectorDrawMenu")->isEnabled());
        QVERIFY(window->findChild<QAction*>("sectorDraw_demonstrations")->isChecked());
        auto* kernelWidth = window->findChild<QDoubleSpinBox*>("sectorKernelWidth");  // --kernel-width
        QVERIFY(kernelWidth);
        QCOMPARE(kernelWidth->value(), 1.0);
        QVERIFY(kernelWidth->isEnabled());
        QCOMPARE(kernelWidth->minimum() > 0.0 && kernelWidth->maximum() == 100.0, true);
        window->findChild<QAction*>("sectorDraw_uniform")->trigger();
        QVERIFY(window->findChild<QAction*>("sectorDraw_uniform")->isChecked());
        QVERIFY(!window->findChild<QAction*>("sectorDraw_demonstrations")->isChecked());  // one at a time
        QVERIFY(!kernelWidth->isEnabled());  // the demonstrations' draw only
        window->findChild<QAction*>("sectorDraw_demonstrations")->trigger();
        QVERIFY(kernelWidth->isEnabled());
        window->findChild<QAction*>("sectorDraw_uniform")->trigger();
        // the base's x and y in metres, its yaw and the arms in degrees
        auto* joints = part<widgets::JointPanel>(*window, "jointPanel");
        QCOMPARE(joints->spinBox(int(ix))->suffix(), QString(" m"));
        QCOMPARE(joints->spinBox(int(ix + 2))->suffix(), QString("°"));
        saveScreenshot(*window, "09-mobile-base-sectors");
    }

    // a run with the loaded sectors plans a walk's start -> grasp with the arms in the B_p of
    // the sector the base is in, off the GUI thread like any run
    void plansInTheSectorsOfTheMobileBase()
    {
        auto window = openWindow(SINERGIA_SOURCE_DIR "/scenes/mobile_base/scene.yaml");
        const auto scene = window->workbench().scene();
        QVERIFY(scene);
        const base::MobileDualArm robot(*scene);
        const base::TargetLayout layout;
        std::vector<base::WalkParameters> grid = base::walkParameterGrid();
        grid.resize(24);  // theta_t = -pi/4 (normalised away by the mapping): both rho, phi, psi and heights
        const base::WalkRecording walks = base::recordWalks(robot, layout, grid);
        Eigen::VectorXd reference = Eigen::VectorXd::Zero(scene->dofCount());
        const auto rest = base::restPosture(robot);
        robot.setArmJoints(reference, 0, rest[0]);
        robot.setArmJoints(reference, 1, rest[1]);
        const demos::MappingResult mapped = base::mapMarkers(robot, walks.markers, reference);
        synergy::SectorRules rules;
        rules.minSamples = 150;
        app::PlanJob job;
        job.sectors = std::make_shared<const synergy::SectorPartition>(base::partitionJointTable(robot, layout, mapped.joints, rules));
        QVERIFY(job.sectors->leaves().size() >= 2);
        // the first demonstration's first sample (walking in) and its last (the grasp)
        for (Eigen::Index r = 0; r < mapped.joints.samples.rows(); ++r)
            if (mapped.joints.runs[size_t(r)].execution == 1) {
                if (job.start.size() == 0) job.start = mapped.joints.samples.row(r).transpose();
                job.goal = mapped.joints.samples.row(r).transpose();
            }
        job.scene = layout.placeTargets(*scene, 0.0, grid[0].heightLeft, grid[0].heightRight);
        job.settings.planner = "RRTConnect";
        job.settings.seed = 1;
        job.settings.timeLimit = 30.0;
        app::PlanController controller(m_registry);
        QSignalSpy finished(&controller, &app::PlanController::finished);
        QVERIFY(controller.start(job));
        QVERIFY(finished.wait(60000));
        const auto run = finished.first().at(0).value<app::PlanRun>();
        QCOMPARE(run.status, planning::PlanStatus::Exact);
        QVERIFY(run.metrics.contains("start_sector"));  // the sector synergy space's run
        QCOMPARE((run.path.waypoints.front() - job.start).norm(), 0.0);
        QCOMPARE((run.path.waypoints.back() - job.goal).norm(), 0.0);
        // the sectors' fitted Gaussians instead of the demonstrations (View > Sector draw): another run, solved
        job.sectorDraw = planning::SectorDraw::Gaussian;
        QVERIFY(controller.start(job));
        QVERIFY(finished.wait(60000));
        const auto gaussian = finished.at(1).at(0).value<app::PlanRun>();
        QCOMPARE(gaussian.status, planning::PlanStatus::Exact);
        auto sameAsFirst = [&run](const app::PlanRun& other) {
            bool same = other.path.waypoints.size() == run.path.waypoints.size();
            for (size_t i = 0; same && i < run.path.waypoints.size(); ++i)
                same = (other.path.waypoints[i] - run.path.waypoints[i]).norm() < 1e-12;
            return same;
        };
        QVERIFY(!sameAsFirst(gaussian));  // drawn otherwise
        // the demonstrations' draw with a wider kernel (View > Sector draw > kernel width): another path
        job.sectorDraw = planning::SectorDraw::Demonstrations;
        job.sectorKernelWidth = 3.0;
        QVERIFY(controller.start(job));
        QVERIFY(finished.wait(60000));
        const auto wide = finished.at(2).at(0).value<app::PlanRun>();
        QCOMPARE(wide.status, planning::PlanStatus::Exact);
        QVERIFY(!sameAsFirst(wide));
    }

    void aBadFileIsReported()
    {
        auto window = std::make_unique<app::MainWindow>(m_registry, QString());
        QSignalSpy failed(&window->session(), &app::SessionController::failed);
        window->session().open(QString::fromStdString(m_dir.path("missing.yaml")));
        QVERIFY(failed.wait(10000));
        QVERIFY(failed.first().at(0).toString().contains("missing.yaml"));
    }

    // malformed sessions (wrong types, deep nesting, overflow, a device) are reported with the
    // file's name, and the open session stays as it was
    void malformedSessionsAreReported()
    {
        auto window = std::make_unique<app::MainWindow>(m_registry, QString());
        const std::string scene = SINERGIA_SOURCE_DIR "/scenes/single_arm/scene.yaml";
        const std::string head = "{\"format\": \"sinergia-session\", \"scene\": \"" + scene + "\", ";
        const std::string zeros = "[0, 0, 0, 0, 0, 0]";
        const std::vector<std::string> sessions = {
            "[1, 2]",
            "{\"format\": \"sinergia-session\", \"scene\": 3}",
            head + "\"configurations\": 5}",
            head + "\"configurations\": {\"current\": " + zeros + ", \"start\": " + zeros + ", \"goal\": " + zeros +
                "}, \"bases\": [{\"basis\": {\"q\": \"two\"}}]}",
            head + "\"configurations\": {\"current\": " + zeros + ", \"start\": " + zeros + ", \"goal\": " + zeros +
                "}, \"runs\": [{\"id\": \"one\", \"status\": 3}]}",
            std::string(100000, '[') + std::string(100000, ']'),
            "{\"format\": 1e400}"};
        QSignalSpy failed(&window->session(), &app::SessionController::failed);
        for (size_t i = 0; i < sessions.size(); ++i) {
            const std::string file = m_dir.path("malformed-" + std::to_string(i) + ".json");
            std::ofstream(file) << sessions[i];
            failed.clear();
            window->session().open(QString::fromStdString(file));
            QVERIFY2(failed.wait(10000), file.c_str());
            QVERIFY2(failed.first().at(0).toString().contains(QString::fromStdString(file)), qPrintable(failed.first().at(0).toString()));
        }
        failed.clear();
        window->session().open("/dev/zero");
        QVERIFY(failed.wait(10000));
        QVERIFY(failed.first().at(0).toString().contains("/dev/zero"));
    }

    // a session is read whole against its scene before anything is replaced: values outside the
    // scene's limits, paths over other joints, ids given twice, unknown fields and out-of-range
    // settings are refused naming the file and the field, and the open scene and runs stay; a
    // relative scene is the session's folder's; queries and select come back to the panel
    void sessionsAreCheckedAgainstTheirScene()
    {
        auto window = openWindow();
        const auto* before = window->workbench().scene().get();
        const std::string scene = SINERGIA_SOURCE_DIR "/scenes/single_arm/scene.yaml";
        nlohmann::json good = {{"format", "sinergia-session"}, {"version", 1}, {"scene", scene},
                               {"configurations", {{"current", std::vector<double>(6, 0.0)}, {"start", std::vector<double>(6, 0.0)},
                                                   {"goal", std::vector<double>(6, 0.0)}}},
                               {"plan_settings", {{"queries", 50}, {"select", 5}}}};
        auto variant = [&](const std::function<void(nlohmann::json&)>& change) {
            nlohmann::json j = good;
            change(j);
            return j;
        };
        const nlohmann::json path = {{"joint_names", {"arm/shoulder_pan_joint", "arm/shoulder_lift_joint", "arm/elbow_joint",
                                                      "arm/wrist_1_joint", "arm/wrist_2_joint", "arm/wrist_3_joint"}},
                                     {"waypoints", {std::vector<double>(6, 0.0), std::vector<double>(6, 999999.0)}}};
        const std::vector<std::pair<nlohmann::json, std::string>> bad = {
            {variant([](nlohmann::json& j) { j["configurations"]["start"][0] = 1e300; }), "configurations.start"},
            {variant([](nlohmann::json& j) { j["junk"] = nlohmann::json::array(); }), "junk"},
            {variant([](nlohmann::json& j) { j["version"] = 999; }), "version"},
            {variant([](nlohmann::json& j) { j["plan_settings"]["threads"] = -5; }), "plan_settings.threads"},
            {variant([&](nlohmann::json& j) { j["runs"] = {{{"id", 1}, {"status", "exact"}, {"path", path}}}; }),
             "runs[0].path.waypoints[1]"},
            {variant([](nlohmann::json& j) { j["runs"] = {{{"id", 1}, {"status", "exact"}}, {{"id", 1}, {"status", "exact"}}}; }),
             "runs[1].id"},
            {variant([](nlohmann::json& j) {
                 j["runs"] = {{{"id", 3}, {"status", "exact"}}};
                 j["next_run_id"] = 2;
             }),
             "next_run_id"},
            {variant([](nlohmann::json& j) { j["runs"] = {{{"id", 1}, {"status", "exact"}, {"metrics", {{"time_s", "fast"}}}}}; }),
             "runs[0].metrics.time_s"},
            // what the next Run would plan with is never silently replaced
            {variant([](nlohmann::json& j) { j["plan_settings"]["planner"] = "NoSuchPlanner"; }), "plan_settings.planner"},
            {variant([](nlohmann::json& j) { j["plan_settings"]["params"] = {{"range", "-1"}}; }), "plan_settings.params.range"},
            {variant([](nlohmann::json& j) { j["plan_settings"]["params"] = {{"junk", "1"}}; }), "plan_settings.params.junk"},
            {variant([](nlohmann::json& j) { j["plan_settings"]["task"] = "NoSuchTask"; }), "plan_settings.task"},
            {variant([](nlohmann::json& j) { j["plan_settings"]["basis"] = "no-such-basis"; }), "plan_settings.basis"},
            {variant([](nlohmann::json& j) { j["plan_settings"]["guidance"] = "sideways"; }), "plan_settings.guidance"},
            {variant([](nlohmann::json& j) { j["plan_settings"]["goals"] = {"grasp nowhere"}; }), "plan_settings.goals[0]"}};
        QSignalSpy failed(&window->session(), &app::SessionController::failed);
        for (size_t i = 0; i < bad.size(); ++i) {
            const std::string file = m_dir.path("checked-" + std::to_string(i) + ".json");
            std::ofstream(file) << bad[i].first.dump();
            failed.clear();
            window->session().open(QString::fromStdString(file));
            QVERIFY2(failed.wait(10000), file.c_str());
            const QString message = failed.first().at(0).toString();
            QVERIFY2(message.contains(QString::fromStdString(file)) && message.contains(QString::fromStdString("'" + bad[i].second)),
                     qPrintable(message));
            QCOMPARE(window->workbench().scene().get(), before);  // the open scene stays
        }
        // relative to the session's folder, wherever the working folder is
        const std::string folder = m_dir.path("beside");
        std::filesystem::create_directories(folder);
        {
            std::ifstream in(scene);
            std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            const std::string urdf = "../robots/";
            text.replace(text.find(urdf), urdf.size(), SINERGIA_SOURCE_DIR "/scenes/robots/");
            std::ofstream(folder + "/scene.yaml") << text;
        }
        nlohmann::json relative = good;
        relative["scene"] = "scene.yaml";
        relative["plan_settings"]["planner"] = "RRT";
        relative["plan_settings"]["params"] = {{"range", "0.5"}};
        std::ofstream(folder + "/session.json") << relative.dump();
        auto reopened = openWindow(QString::fromStdString(folder + "/session.json"));
        QCOMPARE(QString::fromStdString(reopened->workbench().scene()->sourcePath()),
                 QString::fromStdString(folder + "/scene.yaml"));
        QCOMPARE(part<widgets::PlannerPanel>(*reopened, "plannerPanel")->queries(), 50);
        QCOMPARE(part<widgets::PlannerPanel>(*reopened, "plannerPanel")->select(), 5);
        // settings naming what the session no longer has (another scene's task, a basis since
        // removed) are saved without it: the window opens what it saved
        reopened->workbench().planSettings().task = "another scene's task";
        reopened->workbench().planSettings().basis = "a basis since removed";
        reopened->workbench().planSettings().goals = {"grasp gone"};
        const QString saved = QString::fromStdString(m_dir.path("saved-stale.json"));
        QVERIFY(reopened->session().save(saved));
        QSignalSpy savedFailed(&reopened->session(), &app::SessionController::failed);
        QSignalSpy savedOpened(&reopened->session(), &app::SessionController::opened);
        reopened->session().open(saved);
        QVERIFY2(savedOpened.wait(10000), savedFailed.isEmpty() ? "" : qPrintable(savedFailed.first().at(0).toString()));
        QCOMPARE(part<widgets::PlannerPanel>(*reopened, "plannerPanel")->planner(), std::string("RRT"));
        QCOMPARE(part<widgets::PlannerPanel>(*reopened, "plannerPanel")->params().at("range"), std::string("0.5"));
    }
};

int main(int argc, char** argv)
{
    sinergia::widgets::setDefaultSurfaceFormat();  // OpenGL 3.3 core, before the application exists
    QApplication app(argc, argv);
    TestWorkbench test;
    return QTest::qExec(&test, argc, argv);
}
#include "test_workbench.moc"
