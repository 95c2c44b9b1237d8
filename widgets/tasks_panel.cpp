#include "widgets/tasks_panel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

namespace sinergia::widgets {

TasksPanel::TasksPanel(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    m_list = new QListWidget;
    m_list->setSelectionMode(QAbstractItemView::ExtendedSelection);
    layout->addWidget(m_list, 1);
    auto* form = new QFormLayout;
    m_seed = new QSpinBox;
    m_seed->setRange(0, 2147483647);
    m_seed->setValue(1);
    m_operators = new QSpinBox;
    m_operators->setRange(1, 50);
    m_operators->setValue(3);
    m_executions = new QSpinBox;
    m_executions->setRange(1, 200);
    m_executions->setValue(10);
    form->addRow(tr("Seed"), m_seed);
    form->addRow(tr("Operators"), m_operators);
    form->addRow(tr("Executions each"), m_executions);
    layout->addLayout(form);
    auto* buttons = new QHBoxLayout;
    m_compute = new QPushButton(tr("Demonstrate + basis"));
    m_compute->setToolTip(tr("Virtual demonstrations of the selected tasks, mapped onto the robot, and their synergy bases"));
    m_all = new QPushButton(tr("All tasks"));
    m_open = new QPushButton(tr("Open basis…"));
    m_import = new QPushButton(tr("Import recording…"));
    m_import->setToolTip(tr("A recording (CSV) or motion capture (BVH): mapped onto the robot, then its basis"));
    m_cancel = new QPushButton(tr("Cancel"));
    m_cancel->setEnabled(false);
    buttons->addWidget(m_compute);
    buttons->addWidget(m_all);
    layout->addLayout(buttons);
    auto* buttons2 = new QHBoxLayout;
    buttons2->addWidget(m_open);
    buttons2->addWidget(m_import);
    buttons2->addWidget(m_cancel);
    layout->addLayout(buttons2);
    m_progress = new QProgressBar;
    m_progress->setVisible(false);
    layout->addWidget(m_progress);
    m_status = new QLabel;
    m_status->setWordWrap(true);
    layout->addWidget(m_status);

    m_grasps = new QGroupBox(tr("Grasps: phases and families"));
    auto* graspLayout = new QVBoxLayout(m_grasps);
    auto* graspForm = new QFormLayout;
    m_graspObject = new QComboBox;
    m_graspObject->setToolTip(tr("The object the grasp goals take (one goal per family)"));
    m_repetitions = new QSpinBox;
    m_repetitions->setRange(1, 50);
    m_repetitions->setValue(4);
    m_repetitions->setToolTip(tr("Virtual glove demonstrations per operator and grasp type (seed and operators as above)"));
    m_graspHand = new QComboBox;
    m_graspHand->addItem(tr("closed onto the object"));
    m_graspHand->addItem(tr("the family's mean posture"));
    m_graspHand->setToolTip(tr("Each goal's hand: the family's mean final posture with the fingers that stop short of the object "
                               "closed on until they touch it, or the mean posture itself (sinergia-cli --goal-hand contact|mean)"));
    graspForm->addRow(tr("Goal object"), m_graspObject);
    graspForm->addRow(tr("Goal hands"), m_graspHand);
    graspForm->addRow(tr("Repetitions each"), m_repetitions);
    graspLayout->addLayout(graspForm);
    m_grasp = new QPushButton(tr("Demonstrate grasps"));
    m_grasp->setToolTip(tr("Virtual glove demonstrations of the 15 grasp types, mapped onto the arm and hand: the phase split per type, "
                           "the pre-grasp and family synergies (sliders in Synergies) and the grasp goals (Planner)"));
    graspLayout->addWidget(m_grasp);
    m_graspTable = new QTableWidget;
    m_graspTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_graspTable->verticalHeader()->setVisible(false);
    m_graspTable->horizontalHeader()->setStretchLastSection(true);
    m_graspTable->setMinimumHeight(160);
    graspLayout->addWidget(m_graspTable, 1);
    m_graspSummary = new QLabel;
    m_graspSummary->setWordWrap(true);
    graspLayout->addWidget(m_graspSummary);
    m_grasps->setVisible(false);
    layout->addWidget(m_grasps, 1);
    connect(m_grasp, &QPushButton::clicked, this, &TasksPanel::graspsRequested);
    connect(m_compute, &QPushButton::clicked, this, [this] {
        if (!selectedTasks().isEmpty()) emit computeRequested(selectedTasks());
    });
    connect(m_all, &QPushButton::clicked, this, [this] {
        QStringList all;
        for (int i = 0; i < m_list->count(); ++i) all << m_list->item(i)->text();
        emit computeRequested(all);
    });
    connect(m_open, &QPushButton::clicked, this, &TasksPanel::openBasesRequested);
    connect(m_import, &QPushButton::clicked, this, &TasksPanel::importRequested);
    connect(m_cancel, &QPushButton::clicked, this, &TasksPanel::cancelRequested);
}

void TasksPanel::setTasks(const QStringList& tasks)
{
    m_list->clear();
    m_list->addItems(tasks);
    if (m_list->count() > 0) m_list->setCurrentRow(0);
    // a scene without tasks (the hand-arm one) has nothing to demonstrate there
    for (QWidget* w : {static_cast<QWidget*>(m_list), static_cast<QWidget*>(m_compute), static_cast<QWidget*>(m_all)})
        w->setVisible(!tasks.isEmpty());
}

QStringList TasksPanel::selectedTasks() const
{
    QStringList tasks;
    for (auto* item : m_list->selectedItems()) tasks << item->text();
    return tasks;
}

quint32 TasksPanel::seed() const { return quint32(m_seed->value()); }
int TasksPanel::operators() const { return m_operators->value(); }
void TasksPanel::setOperators(int operators) { m_operators->setValue(operators); }
int TasksPanel::executions() const { return m_executions->value(); }

void TasksPanel::setBusy(bool busy)
{
    m_compute->setEnabled(!busy);
    m_all->setEnabled(!busy);
    m_open->setEnabled(!busy);
    m_import->setEnabled(!busy);
    m_grasp->setEnabled(!busy);
    m_cancel->setEnabled(busy);
    m_progress->setVisible(busy);
}

void TasksPanel::showProgress(int done, int total, const QString& current)
{
    m_progress->setRange(0, total);
    m_progress->setValue(done);
    m_status->setText(tr("demonstrating and computing: %1 (%2 of %3)").arg(current).arg(done + 1).arg(total));
}

void TasksPanel::showStatus(const QString& text) { m_status->setText(text); }

void TasksPanel::setGraspObjects(const QStringList& objects)
{
    const QString current = m_graspObject->currentText();
    m_graspObject->clear();
    m_graspObject->addItems(objects);
    if (objects.contains(current)) m_graspObject->setCurrentText(current);
    m_grasps->setVisible(!objects.isEmpty());
}

QString TasksPanel::graspObject() const { return m_graspObject->currentText(); }
int TasksPanel::graspRepetitions() const { return m_repetitions->value(); }
bool TasksPanel::graspContact() const { return m_graspHand->currentIndex() == 0; }
void TasksPanel::setGraspContact(bool contact) { m_graspHand->setCurrentIndex(contact ? 0 : 1); }
void TasksPanel::setGraspRepetitions(int repetitions) { m_repetitions->setValue(repetitions); }

void TasksPanel::showGraspTable(const QStringList& headers, const std::vector<QStringList>& rows, const QString& summary)
{
    m_graspTable->clear();
    m_graspTable->setColumnCount(int(headers.size()));
    m_graspTable->setHorizontalHeaderLabels(headers);
    m_graspTable->setRowCount(int(rows.size()));
    for (size_t r = 0; r < rows.size(); ++r)
        for (int c = 0; c < rows[r].size() && c < headers.size(); ++c) m_graspTable->setItem(int(r), c, new QTableWidgetItem(rows[r][c]));
    m_graspTable->resizeColumnsToContents();
    m_graspSummary->setText(summary);
}

}  // namespace sinergia::widgets
