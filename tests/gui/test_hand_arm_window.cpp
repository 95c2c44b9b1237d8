// QtTest of the window on the hand-arm scene (seed 000, "Including hand movements") under
// xvfb-run: the Tasks panel demonstrates the grasps and shows their phases and families; the
// pre-grasp and family bases cover the hand's joints, and their sliders move the hand alone; the
// planner panel plans to the checked grasp goals with SynergyRRTConnect's guidance (and with plain
// RRTConnect); the session keeps it all. Also the workbench's bases over part of the joints and
// the grasp set's file form on their own. Screenshots go to the test output folder.

#include "app/controllers/analysis_controller.h"
#include "app/controllers/grasp_set.h"
#include "app/controllers/plan_controller.h"
#include "app/controllers/workbench.h"
#include "app/gui/main_window.h"
#include "core/common/error.h"
#include "core/planning/planner_registry.h"
#include "core/planning/synergy_guidance.h"
#include "core/scene/scene.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/subspace.h"
#include "tests/support/screenshots.h"
#include "tests/support/temp_dir.h"
#include "tests/support/window_parts.h"
#include "widgets/planner_panel.h"
#include "widgets/plot_widget.h"
#include "widgets/synergy_panel.h"
#include "widgets/tasks_panel.h"

#include <QAbstractItemModel>
#include <QApplication>
#include <QDockWidget>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTest>

#include <cmath>

using namespace sinergia;

namespace {

const QString kHandArmScene = SINERGIA_SOURCE_DIR "/scenes/hand_arm/scene.yaml";

using test::part;
using test::saveScreenshot;

/// A basis over `joints` of the scene (the first `q` of `joints.size()` unit directions).
synergy::SynergyBasis basisOver(const std::vector<std::string>& joints, const std::string& name, int q = 2)
{
    const int n = int(joints.size());
    synergy::SynergyBasis b;
    b.jointNames = joints;
    b.name = name;
    b.mean = Eigen::VectorXd::Constant(n, 0.1);
    b.sigma = Eigen::VectorXd::LinSpaced(n, 1.0, 0.1);
    b.vectors = Eigen::MatrixXd::Identity(n, n);
    b.varianceFraction = b.sigma.array().square() / b.sigma.array().square().sum();
    b.samples = 100;
    b.q = q;
    b.lambda = 2.0;
    return b;
}

}  // namespace

class TestHandArmWindow : public QObject {
    Q_OBJECT
private:
    planning::PlannerRegistry m_registry = planning::PlannerRegistry::withOmplPlanners();
    test::TempDir m_dir;

    /// Runs a plan through the panel and waits for the result.
    app::PlanRun runPlan(app::MainWindow& window)
    {
        QSignalSpy finished(&window.planner(), &app::PlanController::finished);
        QTest::mouseClick(part<widgets::PlannerPanel>(window, "plannerPanel")->runButton(), Qt::LeftButton);
        if (!finished.wait(120000)) return {};
        return finished.takeFirst().at(0).value<app::PlanRun>();
    }

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    // a basis over some of the scene's joints moves those joints only; its distance is over them;
    // a joint the scene does not have is refused; the likeness groups bases of the same joints
    void basesOverPartOfTheJoints()
    {
        app::Workbench w;
        w.setScene(scene::loadScene(kHandArmScene.toStdString()));
        const auto& names = w.scene()->jointNames();
        const std::vector<std::string> hand(names.begin() + 6, names.end());
        w.addBasis(basisOver(hand, "hand a"));
        const Eigen::VectorXd before = w.configuration(app::ConfigSlot::Current);
        Eigen::VectorXd z(2);
        z << 1.0, -0.5;
        w.moveInSubspace("hand a", z);
        const Eigen::VectorXd after = w.configuration(app::ConfigSlot::Current);
        QCOMPARE((after.head(6) - before.head(6)).norm(), 0.0);  // the arm keeps its joints
        QVERIFY(std::abs(after(6) - (0.1 + 1.0 * 1.0)) < 1e-12);   // mu + z_1 sigma_1 u_1
        QVERIFY(std::abs(after(7) - (0.1 - 0.5 * w.basis("hand a")->sigma(1))) < 1e-12);
        QVERIFY(w.distanceToSubspace("hand a", after) < 1e-12);
        Eigen::VectorXd off = after;
        off(0) += 1.0;  // an arm joint: not the basis's, no distance
        QVERIFY(w.distanceToSubspace("hand a", off) < 1e-12);
        off(20) += 0.5;  // a hand joint outside B_q
        QVERIFY(std::abs(w.distanceToSubspace("hand a", off) - 0.5) < 1e-12);

        QVERIFY_THROWS_EXCEPTION(InputError, w.addBasis(basisOver({"joint_0.0", "no_such_joint"}, "bad")));
        // one full basis and two hand bases: the likeness is the hand's group
        w.addBasis(basisOver(names, "whole", 3));
        QVERIFY(!w.likeness());
        w.addBasis(basisOver(hand, "hand b", 3));
        QVERIFY(w.likeness().has_value());
        QCOMPARE(w.likeness()->tasks, (std::vector<std::string>{"hand a", "hand b"}));
        // two of the scene's joints: those win
        w.addBasis(basisOver(names, "whole 2", 4));
        QCOMPARE(w.likeness()->tasks, (std::vector<std::string>{"whole", "whole 2"}));
    }

    // the grasp set in a session: round trip, and bad input named
    void graspSetFileForm()
    {
        app::GraspSet set;
        set.object = "soda_can";
        set.startBasis = app::kPreGraspBasis;
        set.goals.push_back({"grasp a", "a", Eigen::VectorXd::LinSpaced(22, 0.0, 1.0), true, "", app::graspBasisName("a")});
        set.goals.push_back({"grasp b", "b", Eigen::VectorXd(), false, "in collision", app::graspBasisName("b")});
        set.phases = {{"pre_grasp_q", 6}};
        const app::GraspSet back = app::graspSetFromJson(app::graspSetToJson(set), "s.json", 22);
        QCOMPARE(app::graspSetToJson(back).dump(), app::graspSetToJson(set).dump());
        QVERIFY(back.goal("grasp a")->q.isApprox(set.goals[0].q));

        auto refused = [](const nlohmann::json& j, const char* field) {
            try {
                app::graspSetFromJson(j, "s.json", 22);
            } catch (const InputError& e) {
                return QString::fromStdString(e.what()).contains("s.json") && QString::fromStdString(e.what()).contains(field);
            }
            return false;
        };
        nlohmann::json j = app::graspSetToJson(set);
        j["goals"][0]["q"] = std::vector<double>(5, 0.0);
        QVERIFY(refused(j, "grasps.goals.q"));
        j = app::graspSetToJson(set);
        j["goals"][1]["name"] = "grasp a";
        QVERIFY(refused(j, "grasps.goals.name"));
        j = app::graspSetToJson(set);
        j["goals"] = "none";
        QVERIFY(refused(j, "grasps.goals"));
        j = app::graspSetToJson(set);
        j["goals"][0]["name"] = 3;
        QVERIFY(refused(j, "grasps"));
        j = app::graspSetToJson(set);
        j["partition"] = {{"cells", 3}};
        QVERIFY(refused(j, "grasps.partition"));
        j = app::graspSetToJson(set);
        j["phases"] = {{"types", {1}}};
        QVERIFY(refused(j, "grasps.phases.types"));
        j["phases"] = {{"types", {{{"label", 3}}}}};
        QVERIFY(refused(j, "grasps.phases.types.label"));
        j["phases"] = {{"families", "x"}};
        QVERIFY(refused(j, "grasps.phases.families"));
        j["phases"] = {{"pre_grasp_q", "six"}};
        QVERIFY(refused(j, "grasps.phases.pre_grasp_q"));

        // guidance: proper takes each goal's basis, mismatched the next family's; a missing basis is named
        const std::vector<std::string> names = scene::loadScene(kHandArmScene.toStdString())->jointNames();
        const std::vector<std::string> hand(names.begin() + 6, names.end());
        std::vector<synergy::SynergyBasis> bases = {basisOver(hand, app::kPreGraspBasis, 3), basisOver(hand, "grasp a", 4),
                                                    basisOver(hand, "grasp b", 5)};
        const auto proper = app::graspGuidance(set, {"grasp a"}, false, bases, names);
        QCOMPARE(int(proper->handCoordinates.size()), 16);
        QCOMPARE(proper->handCoordinates.front(), 6);
        QCOMPARE(proper->start->dimension(), 3);
        QCOMPARE(proper->goals.at(0)->dimension(), 4);
        QCOMPARE(app::graspGuidance(set, {"grasp a"}, true, bases, names)->goals.at(0)->dimension(), 5);
        bases.pop_back();
        QVERIFY_THROWS_EXCEPTION(InputError, app::graspGuidance(set, {"grasp a"}, true, bases, names));
        QVERIFY_THROWS_EXCEPTION(InputError, app::graspGuidance(set, {"grasp z"}, false, bases, names));
    }

    void demonstratesGraspsAndPlansToTheirGoals()
    {
        auto window = test::openWindow(m_registry, kHandArmScene);
        app::Workbench& w = window->workbench();
        auto* tasks = part<widgets::TasksPanel>(*window, "tasksPanel");
        QVERIFY(tasks->graspButton()->isVisibleTo(tasks));  // the scene's robot has a hand
        QCOMPARE(tasks->graspObject(), QString("soda_can"));
        // a small set: 1 operator x 2 repetitions of each of the 15 types
        tasks->setOperators(1);
        tasks->setGraspRepetitions(2);
        QSignalSpy analysed(&window->analysis(), &app::AnalysisController::graspsAnalysed);
        QTest::mouseClick(tasks->graspButton(), Qt::LeftButton);
        QVERIFY(analysed.wait(180000));
        const auto analysis = analysed.first().at(0).value<app::GraspAnalysis>();
        QVERIFY2(analysis.error.isEmpty(), qPrintable(analysis.error));

        // the phases and families: a row per type, the bases over the hand's 16 joints
        QCOMPARE(tasks->graspTable()->rowCount(), 15);
        QVERIFY(w.basis(app::kPreGraspBasis));
        QCOMPARE(int(w.basis(app::kPreGraspBasis)->jointNames.size()), 16);
        const app::GraspSet& set = w.grasps();
        QCOMPARE(int(set.goals.size()), 4);
        for (const auto& g : set.goals) QVERIFY2(w.basis(g.basis), g.basis.c_str());
        QVERIFY(w.likeness().has_value());  // the five hand bases: pre-grasp and the families
        QCOMPARE(int(w.likeness()->tasks.size()), 5);
        QVERIFY(part<widgets::PlotWidget>(*window, "likenessHeatmap")->hasFigure());
        QVERIFY(w.configuration(app::ConfigSlot::Start).isApprox(analysis.start));

        // a family's slider moves the hand, never the arm
        auto* synergy = part<widgets::SynergyPanel>(*window, "synergyPanel");
        QCOMPARE(synergy->basisName(), QString(app::kPreGraspBasis));
        synergy->setBasisName(QString::fromStdString(set.goals.front().basis));
        const Eigen::VectorXd before = w.configuration(app::ConfigSlot::Current);
        synergy->slider(0)->setValue(150);
        const Eigen::VectorXd after = w.configuration(app::ConfigSlot::Current);
        QCOMPARE((after.head(6) - before.head(6)).norm(), 0.0);
        QVERIFY((after.tail(16) - before.tail(16)).norm() > 1e-3);
        part<QDockWidget>(*window, "synergyDock")->raise();
        QTest::qWait(200);  // the sliders were made while the dock was hidden: let it lay them out
        saveScreenshot(*window, "hand-arm-01-family-synergy");
        part<QDockWidget>(*window, "tasksDock")->raise();
        QTest::qWait(200);
        saveScreenshot(*window, "hand-arm-00-phases-and-families");

        // the planner panel: start -> grasp goals, the valid ones checked
        auto* planner = part<widgets::PlannerPanel>(*window, "plannerPanel");
        QVERIFY(planner->multiGoal());
        std::vector<std::string> valid;
        for (const auto& g : set.goals)
            if (g.valid) valid.push_back(g.name);
        QVERIFY(!valid.empty());
        QCOMPARE(planner->goals(), valid);
        planner->setPlanner("SynergyRRTConnect");
        planner->setGuidance("proper");
        planner->setTimeLimit(60);
        part<QDockWidget>(*window, "plannerDock")->raise();
        QTest::qWait(200);
        saveScreenshot(*window, "hand-arm-02-grasp-goals");
        const app::PlanRun guided = runPlan(*window);
        QCOMPARE(guided.status, planning::PlanStatus::Exact);
        QCOMPARE(guided.settings.goals, valid);
        QCOMPARE(guided.settings.guidance, std::string("proper"));
        QVERIFY(guided.path.waypoints.front().isApprox(analysis.start));
        bool atAGoal = false;
        for (const auto& name : valid) atAGoal = atAGoal || (guided.path.waypoints.back() - set.goal(name)->q).norm() < 1e-9;
        QVERIFY(atAGoal);
        QVERIFY(std::isfinite(guided.humanLikeness));  // Q_P against the grasp demonstrations' velocity synergies
        // the results name the goal reached and the guidance
        auto* results = part<QAbstractItemModel>(*window, "resultsModel");
        const int reached = guided.metrics.value("goal_index", -1);
        QVERIFY(reached >= 0 && size_t(reached) < valid.size());
        QCOMPARE(results->data(results->index(results->rowCount() - 1, 2)).toString(),
                 QString::fromStdString("start → " + valid[size_t(reached)]));
        QCOMPARE(results->data(results->index(results->rowCount() - 1, 4)).toString(), QString("proper synergies"));
        window->showRun(w.runs().back().id);
        QTest::qWait(200);
        saveScreenshot(*window, "hand-arm-03-planned-grasp");

        // one goal, the classic planner: ends there
        planner->setGoals({valid.front()});
        planner->setPlanner("RRTConnect");
        const app::PlanRun classic = runPlan(*window);
        QCOMPARE(classic.status, planning::PlanStatus::Exact);
        QVERIFY((classic.path.waypoints.back() - set.goal(valid.front())->q).norm() < 1e-9);

        // nothing checked: said, nothing run
        planner->setGoals({});
        QSignalSpy started(&window->planner(), &app::PlanController::started);
        QTest::mouseClick(planner->runButton(), Qt::LeftButton);
        QTest::qWait(200);
        QCOMPARE(started.count(), 0);

        // the session keeps the grasps, their bases and the multi-goal settings
        planner->setGoals(valid);
        planner->setPlanner("SynergyRRTConnect");
        planner->setGuidance("mismatched");
        const app::PlanRun mismatched = runPlan(*window);
        QCOMPARE(mismatched.status, planning::PlanStatus::Exact);
        const QString file = QString::fromStdString(m_dir.path("grasps.session.json"));
        QString error;
        QVERIFY2(window->session().save(file, &error), qPrintable(error));
        const nlohmann::json saved = w.toJson();
        auto reopened = test::openWindow(m_registry, file);
        QCOMPARE(QString::fromStdString(reopened->workbench().toJson().dump()), QString::fromStdString(saved.dump()));
        auto* again = part<widgets::PlannerPanel>(*reopened, "plannerPanel");
        QVERIFY(again->multiGoal());
        QCOMPARE(again->goals(), valid);
        QCOMPARE(again->guidance(), std::string("mismatched"));
        QCOMPARE(part<widgets::TasksPanel>(*reopened, "tasksPanel")->graspTable()->rowCount(), 15);

        // the goals' hands at the families' mean postures: the same arm, the fingers less closed
        QVERIFY(tasks->graspContact());
        const app::GraspSet contact = set;  // `set` is the workbench's, replaced by the next analysis
        tasks->setGraspContact(false);
        QSignalSpy again2(&window->analysis(), &app::AnalysisController::graspsAnalysed);
        QTest::mouseClick(tasks->graspButton(), Qt::LeftButton);
        QVERIFY(again2.wait(180000));
        const app::GraspSet& mean = window->workbench().grasps();
        QCOMPARE(mean.goals.size(), contact.goals.size());
        bool handDiffers = false;
        for (size_t k = 0; k < contact.goals.size(); ++k) {
            if (!contact.goals[k].valid || !mean.goals[k].valid) continue;
            QCOMPARE((mean.goals[k].q.head(6) - contact.goals[k].q.head(6)).norm(), 0.0);
            handDiffers = handDiffers || (mean.goals[k].q.tail(16) - contact.goals[k].q.tail(16)).norm() > 1e-6;
        }
        QVERIFY(handDiffers);
    }
};

int main(int argc, char** argv)
{
    sinergia::widgets::setDefaultSurfaceFormat();  // OpenGL 3.3 core, before the application exists
    QApplication app(argc, argv);
    TestHandArmWindow test;
    return QTest::qExec(&test, argc, argv);
}
#include "test_hand_arm_window.moc"
