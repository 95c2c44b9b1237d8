#include "widgets/planner_panel.h"

#include "core/planning/motion_planner.h"
#include "core/planning/planner_registry.h"
#include "core/planning/synergy_guidance.h"
#include "widgets/parameter_editor.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QThread>
#include <QVBoxLayout>

#include <algorithm>

namespace sinergia::widgets {
namespace {
const QString kPointToPoint = QObject::tr("start → goal");
const QString kGraspGoals = QObject::tr("start → grasp goals");
constexpr int kKindRole = Qt::UserRole;  ///< the Plan items that are not tasks: "p2p", "goals" (tasks have none)
const QString kNoBasis = QObject::tr("(none: full space)");
const QString kMostAlikeBasis = QObject::tr("(most alike)");
}  // namespace

PlannerPanel::PlannerPanel(const planning::PlannerRegistry& registry, QWidget* parent) : QWidget(parent), m_registry(registry)
{
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    m_planner = new QComboBox;
    for (const auto& name : registry.names()) m_planner->addItem(QString::fromStdString(name));
    form->addRow(tr("Planner"), m_planner);
    m_description = new QLabel;
    m_description->setWordWrap(true);
    m_description->setStyleSheet("color: gray");
    form->addRow(m_description);
    m_task = new QComboBox;
    m_task->addItem(kPointToPoint, "p2p");
    m_task->setToolTip(tr("Plan from the start to the goal configuration, to any of the grasp goals, or a task's sampled queries"));
    form->addRow(tr("Plan"), m_task);
    m_goals = new QListWidget;
    m_goals->setToolTip(tr("The grasp goals of the run: the path ends at whichever is reached first"));
    m_goals->setMaximumHeight(110);
    m_goalsLabel = new QLabel(tr("Goals"));
    form->addRow(m_goalsLabel, m_goals);
    m_guidance = new QComboBox;
    m_guidance->addItem(tr("proper synergies"), planning::kGuidanceNames[0]);
    m_guidance->addItem(tr("mismatched synergies"), planning::kGuidanceNames[1]);
    m_guidance->addItem(tr("none"), planning::kGuidanceNames[2]);
    m_guidance->setToolTip(tr("SynergyRRTConnect: the start tree steers along the pre-grasp synergies, each goal tree along its family's "
                              "grasp synergies (proper) or the next family's (mismatched, seed 000's control case)"));
    m_guidanceLabel = new QLabel(tr("Guidance"));
    form->addRow(m_guidanceLabel, m_guidance);
    m_basis = new QComboBox;
    m_basis->addItem(kNoBasis);
    m_basis->addItem(kMostAlikeBasis);
    m_basis->setToolTip(tr("Plan in the subspace B_q of this basis (start -> goal: from their projections onto it)"));
    form->addRow(tr("Basis"), m_basis);
    connect(m_basis, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { updateModeWidgets(); });
    m_seed = new QSpinBox;
    m_seed->setRange(0, 2147483647);
    m_seed->setValue(1);
    form->addRow(tr("Seed"), m_seed);
    m_timeLimit = new QDoubleSpinBox;
    m_timeLimit->setRange(0.01, 3600);
    m_timeLimit->setValue(10);
    m_timeLimit->setSuffix(" s");
    form->addRow(tr("Time limit"), m_timeLimit);
    m_simplify = new QCheckBox(tr("shortcut the path"));
    m_simplify->setToolTip(tr("Shortcut the solution after planning; kept only when it does not lengthen the path"));
    form->addRow(QString(), m_simplify);
    m_motionOrder = new QComboBox;
    for (const auto order : {planning::MotionCheckOrder::Halving, planning::MotionCheckOrder::InOrder})
        m_motionOrder->addItem(QString::fromUtf8(planning::motionCheckOrderDescription(order)), int(order));
    m_motionOrder->setToolTip(tr("The order in which a motion's states are checked: the same plans either way, fewer checks on "
                                 "blocked motions end first (sinergia-cli --motion-order)"));
    form->addRow(tr("Motion checks"), m_motionOrder);
    m_metric = new QComboBox;
    m_metric->addItem(tr("radians"), int(planning::JointMetric::Radians));
    m_metric->addItem(tr("joint ranges"), int(planning::JointMetric::Ranges));
    m_metric->setToolTip(tr("The distance of nearest nodes and of the range: in radians, or over the joints each divided by its "
                            "range (sinergia-cli --metric)"));
    form->addRow(tr("Distance"), m_metric);
    m_threads = new QSpinBox;
    m_threads->setRange(1, 256);
    m_threads->setValue(1);
    m_threads->setToolTip(tr("Planner threads for task runs; 1 gives the same path for the same seed"));
    form->addRow(tr("Threads"), m_threads);
    m_queries = new QSpinBox;
    m_queries->setRange(1, 100000);
    m_queries->setValue(100);
    form->addRow(tr("Queries sampled"), m_queries);
    m_select = new QSpinBox;
    m_select->setRange(1, 1000);
    m_select->setValue(10);
    form->addRow(tr("Queries planned"), m_select);
    layout->addLayout(form);

    auto* group = new QGroupBox(tr("Parameters"));
    auto* groupLayout = new QVBoxLayout(group);
    m_params = new ParameterEditor;
    groupLayout->addWidget(m_params);
    layout->addWidget(group);

    auto* buttons = new QHBoxLayout;
    m_run = new QPushButton(tr("Run"));
    m_run->setDefault(true);
    m_cancel = new QPushButton(tr("Cancel"));
    m_cancel->setEnabled(false);
    buttons->addWidget(m_run);
    buttons->addWidget(m_cancel);
    layout->addLayout(buttons);
    m_progress = new QLabel(tr("idle"));
    m_progress->setWordWrap(true);
    layout->addWidget(m_progress);
    layout->addStretch();

    auto plannerChanged = [this] {
        const auto* info = m_registry.find(planner());
        m_params->setDeclarations(info ? info->params : std::vector<planning::ParamDecl>());
        m_description->setText(info ? QString::fromStdString(info->description) : QString());
        updateModeWidgets();
    };
    connect(m_planner, &QComboBox::currentTextChanged, this, plannerChanged);
    connect(m_task, &QComboBox::currentTextChanged, this, [this] { updateModeWidgets(); });
    connect(m_run, &QPushButton::clicked, this, &PlannerPanel::runRequested);
    connect(m_cancel, &QPushButton::clicked, this, &PlannerPanel::cancelRequested);
    setPlanner("RRTConnect");
    plannerChanged();
    updateModeWidgets();
}

void PlannerPanel::updateModeWidgets()
{
    const bool taskRun = !task().empty();
    const bool goalsRun = multiGoal();
    for (QWidget* w : {static_cast<QWidget*>(m_goals), static_cast<QWidget*>(m_goalsLabel)}) w->setVisible(goalsRun);
    for (QWidget* w : {static_cast<QWidget*>(m_guidance), static_cast<QWidget*>(m_guidanceLabel)})
        w->setVisible(goalsRun && planner() == "SynergyRRTConnect");
    m_basis->setEnabled(!goalsRun);
    for (QWidget* w : {static_cast<QWidget*>(m_threads), static_cast<QWidget*>(m_queries), static_cast<QWidget*>(m_select)})
        w->setEnabled(taskRun);
    // start -> goal plans in a basis too; the new-task procedure needs a task
    if (auto* items = qobject_cast<QStandardItemModel*>(m_basis->model()); items && items->rowCount() > 1)
        items->item(1)->setEnabled(taskRun);
    if (!taskRun && m_basis->currentIndex() == 1) m_basis->setCurrentIndex(0);
    m_simplify->setEnabled(!taskRun && m_basis->currentIndex() == 0);  // runs in B_q return the planned path as it is
}

void PlannerPanel::setTasks(const QStringList& tasks)
{
    const QString current = m_task->currentText();
    const bool goals = multiGoal();
    const QSignalBlocker block(m_task);
    m_task->clear();
    m_task->addItem(kPointToPoint, "p2p");
    if (m_goals->count() > 0) m_task->addItem(kGraspGoals, "goals");
    m_task->addItems(tasks);
    if (goals) setMultiGoal(true);
    else m_task->setCurrentText(current);
    updateModeWidgets();
}

void PlannerPanel::setGoalCandidates(const QStringList& names, const std::vector<bool>& usable, const QStringList& why)
{
    const std::vector<std::string> checked = goals();
    m_goals->clear();
    for (int i = 0; i < names.size(); ++i) {
        auto* item = new QListWidgetItem(names[i], m_goals);
        const bool ok = size_t(i) < usable.size() && usable[size_t(i)];
        item->setFlags(ok ? Qt::ItemIsEnabled | Qt::ItemIsUserCheckable : Qt::ItemIsUserCheckable);
        item->setCheckState(ok ? Qt::Checked : Qt::Unchecked);
        if (!ok && i < why.size()) item->setToolTip(why[i]);
    }
    if (!checked.empty()) setGoals(checked);
    // the Plan choice follows: "start → grasp goals" while there are candidates
    const int at = m_task->findData("goals", kKindRole);
    if (names.isEmpty() && at >= 0) {
        if (m_task->currentIndex() == at) m_task->setCurrentIndex(0);  // back to start -> goal, not to whatever follows
        m_task->removeItem(at);
    }
    if (!names.isEmpty() && at < 0) m_task->insertItem(1, kGraspGoals, "goals");
    updateModeWidgets();
}

bool PlannerPanel::multiGoal() const { return m_task->currentData(kKindRole).toString() == "goals"; }

void PlannerPanel::setMultiGoal(bool multiGoal)
{
    const int at = m_task->findData(multiGoal ? "goals" : "p2p", kKindRole);
    if (at >= 0) m_task->setCurrentIndex(at);
}

std::vector<std::string> PlannerPanel::goals() const
{
    std::vector<std::string> out;
    for (int i = 0; i < m_goals->count(); ++i)
        if (m_goals->item(i)->checkState() == Qt::Checked && (m_goals->item(i)->flags() & Qt::ItemIsEnabled))
            out.push_back(m_goals->item(i)->text().toStdString());
    return out;
}

void PlannerPanel::setGoals(const std::vector<std::string>& goals)
{
    for (int i = 0; i < m_goals->count(); ++i) {
        QListWidgetItem* item = m_goals->item(i);
        if (!(item->flags() & Qt::ItemIsEnabled)) continue;
        const bool on = std::find(goals.begin(), goals.end(), item->text().toStdString()) != goals.end();
        item->setCheckState(on ? Qt::Checked : Qt::Unchecked);
    }
}

std::string PlannerPanel::guidance() const { return m_guidance->currentData().toString().toStdString(); }

void PlannerPanel::setGuidance(const std::string& guidance)
{
    const int at = m_guidance->findData(QString::fromStdString(guidance));
    if (at >= 0) m_guidance->setCurrentIndex(at);
}

void PlannerPanel::setBases(const QStringList& bases)
{
    const QString current = m_basis->currentText();
    m_basis->clear();
    m_basis->addItem(kNoBasis);
    m_basis->addItem(kMostAlikeBasis);
    m_basis->setItemData(1, tr("New-task procedure: plan with the 'free' basis, then with the basis most alike to that path"),
                         Qt::ToolTipRole);
    m_basis->addItems(bases);
    m_basis->setCurrentText(current);
}

std::string PlannerPanel::planner() const { return m_planner->currentText().toStdString(); }
void PlannerPanel::setPlanner(const std::string& name) { m_planner->setCurrentText(QString::fromStdString(name)); }
std::map<std::string, std::string> PlannerPanel::params() const { return m_params->values(); }
void PlannerPanel::setParams(const std::map<std::string, std::string>& params) { m_params->setValues(params); }

std::string PlannerPanel::task() const
{
    return m_task->currentIndex() < 0 || m_task->currentData(kKindRole).isValid() ? std::string() : m_task->currentText().toStdString();
}

void PlannerPanel::setTask(const std::string& task)
{
    if (task.empty()) m_task->setCurrentIndex(0);
    else m_task->setCurrentText(QString::fromStdString(task));
}

std::string PlannerPanel::basis() const
{
    return m_basis->currentIndex() <= 1 ? std::string() : m_basis->currentText().toStdString();
}

bool PlannerPanel::mostAlike() const { return m_basis->currentIndex() == 1; }

void PlannerPanel::setBasis(const std::string& basis, bool mostAlike)
{
    if (mostAlike) m_basis->setCurrentIndex(1);
    else if (basis.empty()) m_basis->setCurrentIndex(0);
    else m_basis->setCurrentText(QString::fromStdString(basis));
}

std::uint32_t PlannerPanel::seed() const { return std::uint32_t(m_seed->value()); }
void PlannerPanel::setSeed(std::uint32_t seed) { m_seed->setValue(int(seed)); }
double PlannerPanel::timeLimit() const { return m_timeLimit->value(); }
void PlannerPanel::setTimeLimit(double seconds) { m_timeLimit->setValue(seconds); }
int PlannerPanel::threads() const { return m_threads->value(); }
bool PlannerPanel::simplify() const { return m_simplify->isChecked(); }
void PlannerPanel::setSimplify(bool simplify) { m_simplify->setChecked(simplify); }

planning::MotionCheckOrder PlannerPanel::motionOrder() const { return planning::MotionCheckOrder(m_motionOrder->currentData().toInt()); }
void PlannerPanel::setMotionOrder(planning::MotionCheckOrder order) { m_motionOrder->setCurrentIndex(m_motionOrder->findData(int(order))); }

planning::JointMetric PlannerPanel::metric() const { return planning::JointMetric(m_metric->currentData().toInt()); }
void PlannerPanel::setMetric(planning::JointMetric metric) { m_metric->setCurrentIndex(m_metric->findData(int(metric))); }
void PlannerPanel::setThreads(int threads) { m_threads->setValue(threads); }
int PlannerPanel::queries() const { return m_queries->value(); }
int PlannerPanel::select() const { return m_select->value(); }
void PlannerPanel::setQueries(int queries) { m_queries->setValue(queries); }
void PlannerPanel::setSelect(int select) { m_select->setValue(select); }

void PlannerPanel::setRunning(bool running)
{
    m_run->setEnabled(!running);
    m_cancel->setEnabled(running);
    if (running) m_progress->setText(tr("starting…"));
}

void PlannerPanel::showProgress(double elapsedSeconds, quint64 iterations, quint64 treeGrowth, quint64 checks)
{
    if (iterations == 0 && checks == 0)
        m_progress->setText(tr("running: %1 s").arg(elapsedSeconds, 0, 'f', 1));
    else
        m_progress->setText(tr("running: %1 s, %2 samples, tree +%3, %4 checks")
                                .arg(elapsedSeconds, 0, 'f', 1).arg(iterations).arg(treeGrowth).arg(checks));
}

void PlannerPanel::showStatus(const QString& text) { m_progress->setText(text); }

}  // namespace sinergia::widgets
