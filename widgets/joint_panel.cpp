#include "widgets/joint_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace sinergia::widgets {
namespace {
constexpr int kSliderSteps = 2000;
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

/// The length of "robot/" when two or more names all begin with it, else 0.
size_t sharedRobotPrefix(const std::vector<std::string>& names)
{
    if (names.size() < 2) return 0;
    const size_t slash = names.front().find('/');
    if (slash == std::string::npos) return 0;
    const std::string prefix = names.front().substr(0, slash + 1);
    for (const auto& name : names)
        if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return 0;
    return prefix.size();
}
}  // namespace

JointPanel::JointPanel(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    auto* top = new QHBoxLayout;
    m_slot = new QComboBox;
    m_slot->addItems({tr("Current"), tr("Start"), tr("Goal")});
    m_slot->setToolTip(tr("Which configuration the sliders edit"));
    m_degrees = new QCheckBox(tr("degrees"));
    m_degrees->setChecked(true);
    top->addWidget(m_slot);
    top->addWidget(m_degrees);
    top->addStretch();
    layout->addLayout(top);

    auto* named = new QHBoxLayout;
    m_named = new QComboBox;
    m_named->setToolTip(tr("Named configurations of the scene"));
    auto* apply = new QPushButton(tr("Apply"));
    named->addWidget(m_named, 1);
    named->addWidget(apply);
    layout->addLayout(named);

    m_scroll = new QScrollArea;
    m_scroll->setWidgetResizable(true);
    m_rows = new QWidget;
    new QGridLayout(m_rows);
    m_scroll->setWidget(m_rows);
    layout->addWidget(m_scroll, 1);

    connect(m_slot, qOverload<int>(&QComboBox::currentIndexChanged), this, &JointPanel::slotChanged);
    connect(m_degrees, &QCheckBox::toggled, this, [this] { refresh(); });
    connect(apply, &QPushButton::clicked, this, [this] {
        if (m_named->currentIndex() >= 0) emit namedConfigurationChosen(m_named->currentText());
    });
}

void JointPanel::setJoints(const std::vector<std::string>& names, const std::vector<double>& lower, const std::vector<double>& upper,
                           const std::vector<bool>& linear)
{
    auto* grid = static_cast<QGridLayout*>(m_rows->layout());
    while (QLayoutItem* item = grid->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    m_labels.clear();
    m_sliders.clear();
    m_spins.clear();
    m_lower = lower;
    m_upper = upper;
    m_values.assign(names.size(), 0.0);
    m_linear = linear;
    m_linear.resize(names.size(), false);
    const size_t shared = sharedRobotPrefix(names);
    for (int i = 0; i < int(names.size()); ++i) {
        auto* label = new QLabel(QString::fromStdString(names[size_t(i)].substr(shared)));
        label->setToolTip(QString::fromStdString(names[size_t(i)]));
        auto* slider = new QSlider(Qt::Horizontal);
        slider->setRange(0, kSliderSteps);
        slider->setMinimumWidth(120);
        auto* spin = new QDoubleSpinBox;
        spin->setDecimals(3);
        spin->setKeyboardTracking(false);
        grid->addWidget(label, i, 0);
        grid->addWidget(slider, i, 1);
        grid->addWidget(spin, i, 2);
        for (QWidget* part : {static_cast<QWidget*>(label), static_cast<QWidget*>(slider), static_cast<QWidget*>(spin)})
            part->show();  // not hidden: the rows' size below counts them (Qt shows a visible parent's new children later)
        m_labels.push_back(label);
        m_sliders.push_back(slider);
        m_spins.push_back(spin);
        connect(slider, &QSlider::valueChanged, this, [this, i](int step) {
            if (!m_updating) edit(i, m_lower[size_t(i)] + (m_upper[size_t(i)] - m_lower[size_t(i)]) * step / kSliderSteps);
        });
        connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, i](double shown) {
            if (!m_updating) edit(i, fromShown(size_t(i), shown));
        });
    }
    refresh();
    // wide enough for the rows: no value cut off behind a horizontal scroll bar
    m_scroll->setMinimumWidth(m_rows->sizeHint().width() + m_scroll->verticalScrollBar()->sizeHint().width() +
                              2 * m_scroll->frameWidth());
    if (m_setMinimumWidth < 0) m_setMinimumWidth = minimumWidth();  // the window's, kept under every scene's
    setMinimumWidth(std::max(m_setMinimumWidth, minimumSizeHint().width()));
}

void JointPanel::setValues(const std::vector<double>& values)
{
    if (values.size() != m_values.size()) return;
    m_values = values;
    refresh();
}

void JointPanel::setNamedConfigurations(const QStringList& names)
{
    m_named->clear();
    m_named->addItems(names);
}

int JointPanel::slot() const { return m_slot->currentIndex(); }
void JointPanel::setSlot(int slot) { m_slot->setCurrentIndex(slot); }
bool JointPanel::degrees() const { return m_degrees->isChecked(); }
void JointPanel::setDegrees(bool degrees) { m_degrees->setChecked(degrees); }

double JointPanel::toShown(size_t joint, double value) const
{
    return degrees() && !m_linear[joint] ? value * kRadToDeg : value;
}

double JointPanel::fromShown(size_t joint, double shown) const
{
    return degrees() && !m_linear[joint] ? shown / kRadToDeg : shown;
}

void JointPanel::refresh()
{
    m_updating = true;
    for (size_t i = 0; i < m_values.size(); ++i) {
        const double lo = m_lower[i], hi = m_upper[i];
        m_spins[i]->setRange(toShown(i, lo), toShown(i, hi));
        m_spins[i]->setSuffix(m_linear[i] ? QStringLiteral(" m") : degrees() ? QStringLiteral("°") : QStringLiteral(" rad"));
        m_spins[i]->setSingleStep(m_linear[i] ? 0.01 : degrees() ? 1.0 : 0.02);
        m_spins[i]->setValue(toShown(i, m_values[i]));
        m_sliders[i]->setValue(hi > lo ? int(std::lround((m_values[i] - lo) / (hi - lo) * kSliderSteps)) : 0);
    }
    m_updating = false;
}

void JointPanel::edit(int joint, double radians)
{
    m_values[size_t(joint)] = std::clamp(radians, m_lower[size_t(joint)], m_upper[size_t(joint)]);
    refresh();
    emit valuesEdited(m_values);
}

}  // namespace sinergia::widgets
