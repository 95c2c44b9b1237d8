// QtTest of the window's arm workspace (seed 002) under xvfb-run: the bundled arm scene opens when
// the workspace is shown; a small training replays a held-out trial with the four methods (the
// study's fold: the same joints as core computes); the motion plays with the similarity plot and
// the decision of each frame; the models go to a file and come back; a training is cancelled.
// Screenshots go to the test output folder.

#include "app/controllers/arm_controller.h"
#include "app/gui/main_window.h"
#include "core/experiments/human_like_ik_study.h"
#include "core/motion/arm_scene_loader.h"
#include "core/motion/virtual_human.h"
#include "core/planning/planner_registry.h"
#include "core/scene/scene.h"
#include "tests/support/screenshots.h"
#include "tests/support/temp_dir.h"
#include "widgets/animation_bar.h"
#include "widgets/arm_panel.h"
#include "widgets/plot_widget.h"
#include "widgets/scene_view.h"

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

using namespace sinergia;

namespace {

const QString kArmScene = SINERGIA_SOURCE_DIR "/scenes/pepper_arm/scene.yaml";

using test::saveScreenshot;

// a training that takes seconds: 2 subjects x 2 trials, trial 1 held out, a few hundred epochs
widgets::ArmTrainSettings smallTraining(int epochs = 200)
{
    widgets::ArmTrainSettings s;
    s.subjects = 2;
    s.trials = 2;
    s.heldOutTrial = 1;
    s.seed = 3;
    s.epochs = epochs;
    return s;
}

}  // namespace

class TestArmWorkspace : public QObject {
    Q_OBJECT
private:
    planning::PlannerRegistry m_registry = planning::PlannerRegistry::withOmplPlanners();
    test::TempDir m_dir;

    struct Workspace {
        std::unique_ptr<app::MainWindow> window;
        QDockWidget* dock = nullptr;
        widgets::ArmPanel* panel = nullptr;
        app::ArmController* arm = nullptr;
        bool openedOnShow = false;  ///< showing the workspace started opening the bundled scene
    };

    /// The window with the arm workspace shown and its scene open.
    Workspace openWorkspace()
    {
        Workspace w;
        w.window = std::make_unique<app::MainWindow>(m_registry, QString());
        w.window->show();
        w.dock = w.window->findChild<QDockWidget*>("armDock");
        w.panel = w.window->findChild<widgets::ArmPanel*>();
        w.arm = w.window->findChild<app::ArmController*>();
        if (!w.dock || !w.panel || !w.arm) return w;
        QSignalSpy finished(w.arm, &app::ArmController::finished);
        w.dock->raise();
        QApplication::processEvents();
        w.openedOnShow = w.arm->running() || w.arm->hasScene();
        if (!w.openedOnShow) w.arm->openScene(kArmScene);
        if (!w.arm->hasScene() && !finished.wait(20000)) qWarning("the arm scene did not open");
        return w;
    }

    /// Trains through the panel and waits for the job.
    bool train(Workspace& w, const widgets::ArmTrainSettings& settings, int timeoutMs = 240000)
    {
        w.panel->setSettings(settings);
        QSignalSpy finished(w.arm, &app::ArmController::finished);
        QTest::mouseClick(w.panel->trainButton(), Qt::LeftButton);
        return finished.wait(timeoutMs) && w.arm->playback();
    }

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void showingTheWorkspaceOpensTheArmScene()
    {
        Workspace w = openWorkspace();
        QVERIFY(w.dock && w.panel && w.arm);
        QVERIFY(w.openedOnShow);
        QVERIFY(w.arm->hasScene());
        QVERIFY(!w.arm->hasModel());
        QCOMPARE(w.dock->windowTitle(), QString("Arm (Pepper, human-like IK)"));
        // the arm, its torso and the wall are in the view; the circle is drawn on the wall
        QTRY_VERIFY(w.panel->sceneView()->framesRendered() > 0);
        QVERIFY(!w.panel->similarityPlot()->hasFigure());
        QVERIFY(w.panel->cancelButton()->isEnabled() == false);
        QTest::qWait(200);
        saveScreenshot(*w.window, "19-arm-workspace-docked");
    }

    void trainsReplaysAndPlots()
    {
        Workspace w = openWorkspace();
        QVERIFY(w.arm && w.arm->hasScene());
        w.dock->setFloating(true);
        w.dock->resize(1500, 900);
        QVERIFY(train(w, smallTraining()));
        const auto playback = w.arm->playback();
        QVERIFY(playback->methods == experiments::kHumanLikeIkMethods);
        QVERIFY(playback->times.size() > 100);
        QCOMPARE(playback->joints.size(), size_t(4));
        QCOMPARE(playback->similarity[0].size(), playback->times.size());
        QVERIFY(w.panel->similarityPlot()->hasFigure());
        QVERIFY(w.panel->decisionPlot()->hasFigure());
        QVERIFY(w.arm->hasModel());

        // the replay is the study's fold 1 on subject 1's first trial: the same joints as core gives
        {
            const motion::ArmScene scene = motion::loadArmScene(kArmScene.toStdString());
            experiments::HumanLikeIkStudyOptions options;
            options.human.subjects = 2;
            options.human.trials = 2;
            options.human.seed = 3;
            options.training.network.seed = 3;
            options.training.network.maxEpochs = 200;
            const auto trials = motion::recordCircleStudy(scene, motion::makeVirtualSubjects(options.human), options.human);
            const auto model = experiments::trainStudyFold(scene, trials, 0, options);
            const auto runs = experiments::solveStudyTrial(scene, model, trials[0], options);
            for (size_t m = 0; m < runs.size(); ++m)
                for (size_t k = 0; k < runs[m].result.frames.size(); k += 37)
                    for (int j = 0; j < motion::kArmDof; ++j)
                        QCOMPARE(playback->joints[m][k][size_t(j)], runs[m].result.frames[k].q[j]);
        }

        // IHMP at 0.8 s: the decision of the frame is shown, level and primitive
        widgets::AnimationBar* bar = w.panel->animationBar();
        QVERIFY(bar->duration() > 1.0);
        bar->setTime(0.8);
        const QString label = w.panel->decisionLabel()->text();
        QVERIFY2(label.contains("IHMP: level"), qPrintable(label));
        bool named = false;
        for (const auto& p : playback->primitiveNames) named = named || label.contains(QString::fromStdString(p));
        QVERIFY2(named, qPrintable(label));
        QVERIFY(label.contains("S = "));

        // play: the time advances and the frame shown follows
        QSignalSpy ticks(bar, &widgets::AnimationBar::timeChanged);
        bar->setSpeed(4.0);
        bar->play();
        QTRY_VERIFY_WITH_TIMEOUT(ticks.count() > 5 && bar->time() > 1.2, 30000);  // a sanitizer build renders slowly
        bar->pause();
        QVERIFY(w.panel->decisionLabel()->text() != label);
        bar->setTime(0.45 * bar->duration());
        QTest::qWait(200);
        saveScreenshot(*w.dock, "20-arm-workspace-ihmp");

        // all side by side: the subject's arm and one per method in one view
        w.panel->setView(widgets::ArmPanel::Mode::SideBySide);
        QTest::qWait(200);
        QVERIFY(w.panel->decisionLabel()->text().contains("CMMP: "));
        QVERIFY(w.panel->decisionLabel()->text().contains("LNA: no primitives"));
        saveScreenshot(*w.dock, "21-arm-workspace-side-by-side");

        // one after another: the second quarter of the animation is CMMP's
        w.panel->setView(widgets::ArmPanel::Mode::OneAfterAnother);
        QVERIFY(bar->duration() > 3.9 * playback->times.back());
        bar->setTime(1.5 * playback->times.back());
        QCOMPARE(w.panel->activeMethod(), 1);
        QVERIFY(w.panel->decisionLabel()->text().contains("<b>CMMP: "));
        bar->setTime(3.5 * playback->times.back());
        QCOMPARE(w.panel->activeMethod(), 3);

        // another subject: replayed with the same models
        QSignalSpy replayed(w.arm, &app::ArmController::finished);
        QVERIFY(w.arm->replay(1));
        QVERIFY(replayed.wait(60000));
        QVERIFY(w.arm->playback()->title.startsWith("subject 2"));
    }

    void modelsGoToAFileAndComeBack()
    {
        Workspace w = openWorkspace();
        QVERIFY(w.arm && w.arm->hasScene());
        QVERIFY(train(w, smallTraining(100)));
        const auto trained = w.arm->playback();
        const QString file = QString::fromStdString(m_dir.path("arm_model.json"));
        QString error;
        QVERIFY2(w.arm->saveModel(file, &error), qPrintable(error));

        Workspace other = openWorkspace();
        QSignalSpy finished(other.arm, &app::ArmController::finished);
        QVERIFY(other.arm->loadModel(file, 0));
        QVERIFY(finished.wait(60000));
        QVERIFY(other.arm->hasModel());
        QCOMPARE(other.arm->trainedSettings().subjects, 2);
        QCOMPARE(other.arm->trainedSettings().heldOutTrial, 1);
        // the same motions, to the last digit
        const auto loaded = other.arm->playback();
        QVERIFY(loaded);
        for (size_t m = 0; m < trained->joints.size(); ++m) QVERIFY(loaded->joints[m] == trained->joints[m]);

        // a bad file is reported, the models stay
        QSignalSpy failed(other.arm, &app::ArmController::failed);
        QVERIFY(other.arm->loadModel(QString::fromStdString(m_dir.write("bad.json", "{\"format\": \"something else\"}")), 0));
        QVERIFY(failed.wait(20000));
        QVERIFY2(failed.first().at(0).toString().contains("bad.json"), qPrintable(failed.first().at(0).toString()));
        QVERIFY(failed.first().at(0).toString().contains("format"));
        QVERIFY(other.arm->hasModel());
    }

    void aTrainingIsCancelled()
    {
        Workspace w = openWorkspace();
        QVERIFY(w.arm && w.arm->hasScene());
        w.panel->setSettings(smallTraining(1000000));
        QSignalSpy progress(w.arm, &app::ArmController::progress);
        QSignalSpy failed(w.arm, &app::ArmController::failed);
        QSignalSpy finished(w.arm, &app::ArmController::finished);
        QTest::mouseClick(w.panel->trainButton(), Qt::LeftButton);
        QVERIFY(w.arm->running());
        QVERIFY(w.panel->cancelButton()->isEnabled());
        QVERIFY(!w.panel->trainButton()->isEnabled());
        // wait until the network trains, then cancel
        auto epochs = [&] { return progress.isEmpty() ? 0 : progress.last().at(0).value<app::JobProgress>().done; };
        QTRY_VERIFY_WITH_TIMEOUT(epochs() > 2, 120000);
        QTest::mouseClick(w.panel->cancelButton(), Qt::LeftButton);
        QVERIFY(finished.wait(30000));
        QVERIFY(!w.arm->running());
        QCOMPARE(failed.count(), 1);
        QVERIFY(failed.first().at(0).toString().startsWith("cancelled"));
        QVERIFY(!w.arm->hasModel());
        QVERIFY(w.panel->trainButton()->isEnabled());
        QVERIFY(!w.panel->cancelButton()->isEnabled());
    }
};

int main(int argc, char** argv)
{
    sinergia::widgets::setDefaultSurfaceFormat();  // OpenGL 3.3 core, before the application exists
    QApplication app(argc, argv);
    TestArmWorkspace test;
    return QTest::qExec(&test, argc, argv);
}
#include "test_arm_workspace.moc"
