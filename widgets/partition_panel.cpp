#include "widgets/partition_panel.h"

#include "core/synergy/velocity_partition.h"
#include "widgets/plot_widget.h"
#include "widgets/plots/partition_plot.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace sinergia::widgets {

PartitionPanel::PartitionPanel(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    auto* row = new QHBoxLayout;
    m_a = new QComboBox;
    m_b = new QComboBox;
    row->addWidget(new QLabel(tr("joints")));
    row->addWidget(m_a);
    row->addWidget(m_b);
    row->addStretch();
    layout->addLayout(row);
    m_plot = new PlotWidget;
    m_plot->setPlaceholder(tr("The scene names no velocity partition"));
    layout->addWidget(m_plot, 1);
    connect(m_a, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { refresh(); });
    connect(m_b, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { refresh(); });
}

void PartitionPanel::setPartition(std::shared_ptr<const synergy::VelocityPartition> partition)
{
    m_partition = std::move(partition);
    const QSignalBlocker ba(m_a), bb(m_b);
    m_a->clear();
    m_b->clear();
    if (m_partition) {
        for (const auto& n : m_partition->jointNames) {
            m_a->addItem(QString::fromStdString(n));
            m_b->addItem(QString::fromStdString(n));
        }
        // the first split axes of the tree show the most structure
        const int first = m_partition->nodes.empty() ? 0 : std::max(0, m_partition->nodes[0].axis);
        int second = first == 0 ? 1 : 0;
        if (!m_partition->nodes.empty() && m_partition->nodes[0].left >= 0) {
            const int child = m_partition->nodes[size_t(m_partition->nodes[0].left)].axis;
            if (child >= 0 && child != first) second = child;
        }
        m_a->setCurrentIndex(first);
        m_b->setCurrentIndex(second);
    }
    m_path.clear();
    m_eta.clear();
    refresh();
}

void PartitionPanel::setPath(std::vector<std::vector<double>> path, std::vector<double> eta)
{
    m_path = std::move(path);
    m_eta = std::move(eta);
    refresh();
}

void PartitionPanel::setJoints(int a, int b)
{
    m_a->setCurrentIndex(a);
    m_b->setCurrentIndex(b);
}

void PartitionPanel::refresh()
{
    if (!m_partition) {
        m_plot->setPainter({});
        return;
    }
    m_plot->setPainter([partition = m_partition, a = m_a->currentIndex(), b = m_b->currentIndex(), path = m_path,
                        eta = m_eta](QPaintDevice& d) { plots::paintPartitionCells(d, *partition, a, b, path, eta); });
}

}  // namespace sinergia::widgets
