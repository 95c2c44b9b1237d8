#include "widgets/synergy_panel.h"

#include "core/synergy/synergy_basis.h"
#include "widgets/plot_widget.h"
#include "widgets/plots/synergy_plots.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QVBoxLayout>

namespace sinergia::widgets {
namespace {
constexpr int kSteps = 200;  ///< slider steps per side
}

SynergyPanel::SynergyPanel(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    m_basis = new QComboBox;
    m_basis->setToolTip(tr("Synergy basis of the session"));
    layout->addWidget(m_basis);
    m_plot = new PlotWidget;
    m_plot->setPlaceholder(tr("No basis yet: compute one in the Tasks panel or open a basis file"));
    layout->addWidget(m_plot, 1);
    m_sliderLayout = new QVBoxLayout;
    layout->addLayout(m_sliderLayout);
    m_distance = new QLabel;
    layout->addWidget(m_distance);
    connect(m_basis, &QComboBox::currentTextChanged, this, &SynergyPanel::basisChosen);
}

void SynergyPanel::setBasisNames(const QStringList& names)
{
    const QString current = m_basis->currentText();
    const QSignalBlocker block(m_basis);
    m_basis->clear();
    m_basis->addItems(names);
    if (names.contains(current)) m_basis->setCurrentText(current);
}

QString SynergyPanel::basisName() const { return m_basis->currentText(); }
void SynergyPanel::setBasisName(const QString& name) { m_basis->setCurrentText(name); }

void SynergyPanel::showBasis(const synergy::SynergyBasis* basis)
{
    while (QLayoutItem* item = m_sliderLayout->takeAt(0)) {
        if (QLayout* row = item->layout()) {
            while (QLayoutItem* inner = row->takeAt(0)) {
                delete inner->widget();
                delete inner;
            }
            delete row;  // the row is the item itself
        } else {
            delete item->widget();
            delete item;
        }
    }
    m_sliders.clear();
    m_labels.clear();
    if (!basis) {
        m_plot->setPainter({});
        m_distance->clear();
        return;
    }
    const synergy::SynergyBasis copy = *basis;
    m_plot->setPainter([copy](QPaintDevice& device) { plots::paintVarianceSpectrum(device, copy); });
    m_lambda = basis->lambda;
    for (int j = 0; j < basis->q; ++j) {
        auto* row = new QHBoxLayout;
        auto* name = new QLabel(QString("PMD %1 (%2%)").arg(j + 1).arg(100.0 * basis->varianceFraction[j], 0, 'f', 1));
        auto* slider = new QSlider(Qt::Horizontal);
        slider->setRange(-kSteps, kSteps);
        slider->setToolTip(tr("z in [-λ, λ] = [%1, %2] standard deviations").arg(-m_lambda, 0, 'f', 2).arg(m_lambda, 0, 'f', 2));
        auto* value = new QLabel("0.00");
        value->setMinimumWidth(40);
        row->addWidget(name);
        row->addWidget(slider, 1);
        row->addWidget(value);
        m_sliderLayout->addLayout(row);
        m_sliders.push_back(slider);
        m_labels.push_back(value);
        connect(slider, &QSlider::valueChanged, this, [this, j](int v) {
            m_labels[size_t(j)]->setText(QString::number(m_lambda * v / kSteps, 'f', 2));
            emit coordinatesEdited(coordinates());
        });
    }
}

void SynergyPanel::setDistance(double distance)
{
    m_distance->setText(distance < 0 ? QString() : tr("distance of the current configuration to B_q: %1 rad").arg(distance, 0, 'f', 3));
}

std::vector<double> SynergyPanel::coordinates() const
{
    std::vector<double> z;
    for (auto* s : m_sliders) z.push_back(m_lambda * s->value() / kSteps);
    return z;
}

}  // namespace sinergia::widgets
