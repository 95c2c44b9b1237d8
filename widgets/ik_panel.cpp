#include "widgets/ik_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

namespace sinergia::widgets {
namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

IkPanel::IkPanel(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    m_robot = new QComboBox;
    layout->addWidget(m_robot);
    auto* grid = new QGridLayout;
    const char* names[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
    for (int i = 0; i < 6; ++i) {
        auto* spin = new QDoubleSpinBox;
        if (i < 3) {
            spin->setRange(-5, 5);
            spin->setDecimals(4);
            spin->setSingleStep(0.01);
            spin->setSuffix(" m");
        } else {
            spin->setRange(-180, 180);
            spin->setDecimals(2);
            spin->setSuffix("°");
        }
        grid->addWidget(new QLabel(names[i]), i % 3, (i / 3) * 2);
        grid->addWidget(spin, i % 3, (i / 3) * 2 + 1);
        m_fields[size_t(i)] = spin;
    }
    layout->addLayout(grid);
    auto* buttons = new QHBoxLayout;
    auto* current = new QPushButton(tr("From current"));
    current->setToolTip(tr("Fill in the hand's pose in the current configuration"));
    m_solve = new QPushButton(tr("Solve IK"));
    buttons->addWidget(current);
    buttons->addWidget(m_solve);
    layout->addLayout(buttons);
    m_solutions = new QListWidget;
    m_solutions->setToolTip(tr("Click a solution to set it as the current configuration"));
    layout->addWidget(m_solutions, 1);
    connect(current, &QPushButton::clicked, this, [this] { emit fromCurrentRequested(robot()); });
    connect(m_solve, &QPushButton::clicked, this, [this] { emit solveRequested(robot(), target()); });
    connect(m_solutions, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
        if (item->flags() & Qt::ItemIsEnabled) emit solutionChosen(m_solutions->row(item));
    });
}

void IkPanel::setRobots(const QStringList& robots)
{
    m_robot->clear();
    m_robot->addItems(robots);
    m_solutions->clear();
}

int IkPanel::robot() const { return m_robot->currentIndex(); }

std::array<double, 6> IkPanel::target() const
{
    std::array<double, 6> t{};
    for (int i = 0; i < 6; ++i) t[size_t(i)] = m_fields[size_t(i)]->value() * (i < 3 ? 1.0 : kDeg);
    return t;
}

void IkPanel::setTarget(const std::array<double, 6>& target)
{
    for (int i = 0; i < 6; ++i) m_fields[size_t(i)]->setValue(target[size_t(i)] / (i < 3 ? 1.0 : kDeg));
}

void IkPanel::setSolutions(const QStringList& labels, const std::vector<bool>& usable)
{
    m_solutions->clear();
    for (int i = 0; i < labels.size(); ++i) {
        auto* item = new QListWidgetItem(labels[i], m_solutions);
        if (size_t(i) < usable.size() && !usable[size_t(i)]) item->setForeground(Qt::gray);
    }
    if (labels.isEmpty()) new QListWidgetItem(tr("no solution: the target is out of reach"), m_solutions);
}

}  // namespace sinergia::widgets
