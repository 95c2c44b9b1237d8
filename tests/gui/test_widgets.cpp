// QtTest for the widgets on their own: the parameter editor built from declarations, the item
// models (checked by QAbstractItemModelTester), the joint panel and the animation bar.

#include "core/planning/planner_registry.h"
#include "core/scene/scene.h"
#include "core/scene/scene_loader.h"
#include "widgets/plots/plot_canvas.h"
#include "widgets/plots/synergy_plots.h"
#include "widgets/animation_bar.h"
#include "widgets/joint_panel.h"
#include "widgets/parameter_editor.h"
#include "widgets/results_model.h"
#include "widgets/scene_tree_model.h"

#include <QAbstractItemModelTester>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QSlider>
#include <QSortFilterProxyModel>
#include <QSpinBox>
#include <QTest>

using namespace sinergia;

class TestWidgets : public QObject {
    Q_OBJECT
private slots:
    void parameterEditorFollowsDeclarations()
    {
        const std::vector<planning::ParamDecl> decls = {
            {"range", planning::ParamType::Real, 0.0, 10.0, 0.0, "extension length"},
            {"max_nodes", planning::ParamType::Integer, 1, 1000, 50, "cap"},
            {"intermediate_states", planning::ParamType::Bool, 0, 1, 0, "keep states"}};
        widgets::ParameterEditor editor;
        editor.setDeclarations(decls);
        QCOMPARE(editor.count(), 3);
        auto* range = qobject_cast<QDoubleSpinBox*>(editor.field("range"));
        auto* nodes = qobject_cast<QSpinBox*>(editor.field("max_nodes"));
        auto* flag = qobject_cast<QCheckBox*>(editor.field("intermediate_states"));
        QVERIFY(range && nodes && flag);
        QCOMPARE(range->maximum(), 10.0);
        QCOMPARE(nodes->value(), 50);
        QVERIFY(range->toolTip().contains("extension length"));
        // defaults are not listed: the registry supplies them
        QVERIFY(editor.values().empty());
        range->setValue(20.0);  // clamped to the declared range
        nodes->setValue(7);
        flag->setChecked(true);
        const auto values = editor.values();
        QCOMPARE(QString::fromStdString(values.at("range")), QString("10"));
        QCOMPARE(QString::fromStdString(values.at("max_nodes")), QString("7"));
        QCOMPARE(QString::fromStdString(values.at("intermediate_states")), QString("true"));
        // what the editor gives, the registry takes
        const auto registry = planning::PlannerRegistry::withOmplPlanners();
        widgets::ParameterEditor real;
        real.setDeclarations(registry.find("RRTConnect")->params);
        real.setValues({{"range", "0.5"}});
        QCOMPARE(QString::fromStdString(real.values().at("range")), QString("0.5"));
        QCOMPARE(registry.resolveParams("RRTConnect", real.values()).at("range"), 0.5);
        real.resetToDefaults();
        QVERIFY(real.values().empty());
    }

    void sceneTreeModelIsConsistent()
    {
        auto scene = scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/dual_arm/scene.yaml");
        widgets::SceneTreeModel model;
        QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
        model.setScene(scene.get());
        QCOMPARE(model.rowCount(), 4);  // robots, obstacles, objects, tasks
        const QModelIndex robots = model.index(0, 0);
        QCOMPARE(model.rowCount(robots), int(scene->robots().size()));
        const QModelIndex left = model.index(0, 0, robots);
        QCOMPARE(left.data(Qt::UserRole).toString(), QString::fromStdString(scene->robots()[0].name));
        const QModelIndex tasks = model.index(3, 0);
        QCOMPARE(model.rowCount(tasks), int(scene->tasks().size()));
        model.setScene(nullptr);
        QCOMPARE(model.rowCount(), 0);
    }

    void heatmapCellLookupMatchesTheDrawing()
    {
        // cells start at the heatmap's origin, one cell size apart; outside is (-1, -1)
        const QSize size(900, 700);
        const int n = 4;
        const QPointF origin = plots::heatmapOrigin();
        const QSize cell = plots::heatmapCellSize(size, n);
        QVERIFY(cell.width() >= 8 && cell.height() >= 8);
        const double w = cell.width(), h = cell.height();
        QCOMPARE(plots::heatmapCellAt(size, n, origin + QPointF(1, 1)), std::make_pair(0, 0));
        QCOMPARE(plots::heatmapCellAt(size, n, origin + QPointF(2.5 * w, 0.5 * h)), std::make_pair(0, 2));
        QCOMPARE(plots::heatmapCellAt(size, n, origin + QPointF(0.5 * w, 3.5 * h)), std::make_pair(3, 0));
        QCOMPARE(plots::heatmapCellAt(size, n, origin + QPointF(4.5 * w, 0.5 * h)), std::make_pair(-1, -1));
        QCOMPARE(plots::heatmapCellAt(size, n, origin - QPointF(1, 1)), std::make_pair(-1, -1));
    }

    void plotTitlesAndLabelsFitTheFigure()
    {
        const QString title = "Variance per PMD: pre-grasp synergies of the right hand, 16 joints";
        {
            QImage wide(1200, 400, QImage::Format_ARGB32);
            plots::PlotCanvas canvas(wide, title);
            QCOMPARE(canvas.titlePixelSize(), 18);
            QCOMPARE(canvas.shownTitle(), title);
        }
        QImage narrow(300, 200, QImage::Format_ARGB32);
        plots::PlotCanvas canvas(narrow, title);
        QCOMPARE(canvas.titlePixelSize(), 12);
        QVERIFY(canvas.shownTitle().endsWith(QChar(0x2026)));
        QFont font = canvas.painter().font();
        font.setBold(true);
        font.setPixelSize(12);
        QVERIFY(QFontMetrics(font).horizontalAdvance(canvas.shownTitle()) <= 300 - 16);
        // a title that fits once smaller is set smaller, not elided
        QImage middle(420, 200, QImage::Format_ARGB32);
        const QString shorter = "Variance per PMD: pre-grasp synergies, 16 joints";
        plots::PlotCanvas smaller(middle, shorter);
        QVERIFY(smaller.titlePixelSize() < 18);
        QCOMPARE(smaller.shownTitle(), shorter);

        // tick labels: every one while they fit, else every step-th
        QCOMPARE(plots::labelStep(14, 40), 1);
        QCOMPARE(plots::labelStep(14, 20), 1);
        QCOMPARE(plots::labelStep(14, 19.9), 2);
        QCOMPARE(plots::labelStep(14, 7), 3);
        QCOMPARE(plots::labelStep(14, 0), 1);
        // ticks at round numbers, within the range
        const std::vector<double> unit = plots::niceTicks(0.0, 1.0, 5);
        QCOMPARE(unit.size(), size_t(6));
        for (size_t k = 0; k < unit.size(); ++k) QVERIFY(std::abs(unit[k] - 0.2 * double(k)) < 1e-12);
        const std::vector<double> wide = plots::niceTicks(-5.26, 2.46, 5);
        QCOMPARE(wide.front(), -4.0);
        QCOMPARE(wide.back(), 2.0);
        QCOMPARE(wide.size(), size_t(4));
        QVERIFY(plots::niceTicks(1.0, 1.0, 5).empty());
    }

    void resultsModelSortsByValue()
    {
        widgets::ResultsModel model;
        QSortFilterProxyModel sorted;
        sorted.setSourceModel(&model);
        sorted.setSortRole(Qt::UserRole);
        QAbstractItemModelTester tester(&sorted, QAbstractItemModelTester::FailureReportingMode::QtTest);
        for (double t : {0.5, 12.0, 3.0}) {
            widgets::ResultRow row;
            row.id = model.rowCount() + 1;
            row.status = "exact";
            row.timeSeconds = t;
            model.addRow(row);
        }
        sorted.sort(widgets::ResultsModel::Time, Qt::AscendingOrder);
        // numeric, not text order ("12" < "3" as text)
        QCOMPARE(sorted.index(0, widgets::ResultsModel::Time).data(Qt::UserRole).toDouble(), 0.5);
        QCOMPARE(sorted.index(2, widgets::ResultsModel::Time).data(Qt::UserRole).toDouble(), 12.0);
        QCOMPARE(model.rowOfId(2), 1);
        model.setRows({});
        QCOMPARE(sorted.rowCount(), 0);
    }

    void jointPanelEditsInChosenUnits()
    {
        widgets::JointPanel panel;
        panel.setJoints({"a", "b"}, {-3.14, -1.0}, {3.14, 1.0});
        QSignalSpy edited(&panel, &widgets::JointPanel::valuesEdited);
        panel.setValues({0.5, -0.25});
        QCOMPARE(edited.count(), 0);  // programmatic updates are not edits
        QVERIFY(panel.degrees());
        QVERIFY(std::abs(panel.spinBox(0)->value() - 0.5 * 180 / M_PI) < 1e-3);
        panel.spinBox(1)->setValue(30.0);  // degrees, clamped to 1 rad = 57.3 deg
        QCOMPARE(edited.count(), 1);
        QVERIFY(std::abs(panel.values()[1] - 30.0 * M_PI / 180) < 1e-6);
        panel.setDegrees(false);
        QVERIFY(std::abs(panel.spinBox(1)->value() - 30.0 * M_PI / 180) < 1e-3);
        panel.slider(0)->setValue(panel.slider(0)->maximum());
        QVERIFY(std::abs(panel.values()[0] - 3.14) < 1e-9);
    }

    // one robot's joints are labelled without its prefix (named in full in the tool tip); two
    // robots' keep theirs; the rows fit without a horizontal scroll bar
    void jointPanelLabelsFitTheirRows()
    {
        widgets::JointPanel panel;
        panel.setMinimumWidth(150);  // as a window might
        panel.setJoints({"a"}, {-1.0}, {1.0});
        panel.show();  // rows replaced while shown, as when the window opens another scene
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        panel.setJoints({"mobile/base_x", "mobile/left_shoulder_pan_joint"}, {-3.0, -6.28}, {3.0, 6.28}, {true, false});
        QCOMPARE(panel.label(0)->text(), QString("base_x"));
        QCOMPARE(panel.label(1)->text(), QString("left_shoulder_pan_joint"));
        QCOMPARE(panel.label(1)->toolTip(), QString("mobile/left_shoulder_pan_joint"));
        panel.setValues({-2.5, -6.0});
        panel.resize(panel.minimumWidth(), 400);
        QTest::qWait(50);
        QVERIFY(panel.minimumWidth() > 150);
        QVERIFY(!panel.rowsArea()->horizontalScrollBar()->isVisible());
        const int wide = panel.minimumWidth();
        panel.setJoints({"left/a", "right/a"}, {-1.0, -1.0}, {1.0, 1.0});
        QCOMPARE(panel.label(0)->text(), QString("left/a"));
        QVERIFY(panel.minimumWidth() < wide && panel.minimumWidth() >= 150);  // narrower rows, a narrower panel
        panel.setJoints({"arm/a"}, {-1.0}, {1.0});
        QCOMPARE(panel.label(0)->text(), QString("arm/a"));  // one joint: nothing to share
    }

    void animationBarScrubsAndLoops()
    {
        widgets::AnimationBar bar;
        QSignalSpy times(&bar, &widgets::AnimationBar::timeChanged);
        bar.setDuration(2.0, 0.1);
        QVERIFY(bar.isEnabled());
        bar.scrubber()->setValue(bar.scrubber()->maximum() / 2);
        QVERIFY(std::abs(bar.time() - 1.0) < 1e-2);
        bar.setSpeed(4.0);
        bar.setLoop(true);
        bar.play();
        QTRY_VERIFY_WITH_TIMEOUT(times.count() > 10, 3000);
        QVERIFY(bar.playing());  // looping keeps playing past the end
        bar.pause();
        QVERIFY(!bar.playing());
        QVERIFY(bar.time() >= 0.0 && bar.time() <= 2.0);
    }
};

QTEST_MAIN(TestWidgets)
#include "test_widgets.moc"
