#include "widgets/plots/partition_plot.h"

#include "core/synergy/velocity_partition.h"
#include "widgets/plots/plot_canvas.h"

#include <QFontMetrics>
#include <QLinearGradient>

#include <algorithm>
#include <cmath>

namespace sinergia::plots {

QColor etaColor(double eta)
{
    const double e = std::clamp(eta, 0.0, 1.0);
    return QColor::fromRgbF(float(1.0 - 0.55 * e), float(0.95 * (1.0 - e)), float(0.15 * (1.0 - e)));
}

void paintPartitionCells(QPaintDevice& device, const synergy::VelocityPartition& partition, int a, int b,
                         const std::vector<std::vector<double>>& path, const std::vector<double>& eta)
{
    const auto& names = partition.jointNames;
    PlotCanvas canvas(device, QString("Velocity partition: %1 leaf cells on two joints").arg(partition.leaves().size()));
    if (partition.nodes.empty() || a < 0 || b < 0 || a >= int(names.size()) || b >= int(names.size())) return;
    const auto& root = partition.nodes.front();
    double x0 = root.lower[a], x1 = root.upper[a], y0 = root.lower[b], y1 = root.upper[b];
    for (const auto& q : path)
        if (int(q.size()) > std::max(a, b)) {
            x0 = std::min(x0, q[size_t(a)]);
            x1 = std::max(x1, q[size_t(a)]);
            y0 = std::min(y0, q[size_t(b)]);
            y1 = std::max(y1, q[size_t(b)]);
        }
    canvas.setAxes(x0, x1, y0, y1, QString::fromStdString(names[size_t(a)]) + " [rad]", QString::fromStdString(names[size_t(b)]) + " [rad]", 4, 4);
    auto& p = canvas.painter();
    long long most = 1;
    for (int leaf : partition.leaves()) most = std::max(most, partition.nodes[size_t(leaf)].samples);
    for (int leaf : partition.leaves()) {
        const auto& cell = partition.nodes[size_t(leaf)];
        const QRectF box(canvas.map(cell.lower[a], cell.upper[b]), canvas.map(cell.upper[a], cell.lower[b]));
        const double share = double(cell.samples) / double(most);
        p.fillRect(box, QColor(70, 120, 200, int(25 + 70 * share)));
        p.setPen(QPen(QColor(40, 70, 140), 1));
        p.drawRect(box);
    }
    const bool coloured = eta.size() + 1 == path.size();
    for (size_t i = 1; i < path.size(); ++i) {
        p.setPen(QPen(coloured ? etaColor(eta[i - 1]) : QColor(30, 90, 220), 3));
        p.drawLine(canvas.map(path[i - 1][size_t(a)], path[i - 1][size_t(b)]), canvas.map(path[i][size_t(a)], path[i][size_t(b)]));
    }
}

void paintEtaLegend(QPaintDevice& device, const QString& caption)
{
    QPainter p(&device);
    p.fillRect(QRect(0, 0, device.width(), device.height()), Qt::white);
    const QRectF bar(90, 4, std::clamp(device.width() / 5, 60, 200), device.height() - 8.0);  // room for the caption
    QLinearGradient gradient(bar.topLeft(), bar.topRight());
    for (double e : {0.0, 0.25, 0.5, 0.75, 1.0}) gradient.setColorAt(e, etaColor(e));
    p.fillRect(bar, gradient);
    p.setPen(Qt::black);
    p.drawText(QRectF(0, 0, 86, device.height()), Qt::AlignRight | Qt::AlignVCenter, "η 0 aligned");
    p.drawText(QRectF(bar.right() + 4, 0, 120, device.height()), Qt::AlignLeft | Qt::AlignVCenter, "1 misaligned");
    const QRectF room(bar.right() + 110, 0, device.width() - bar.right() - 110, device.height());
    p.drawText(room, Qt::AlignLeft | Qt::AlignVCenter, p.fontMetrics().elidedText(caption, Qt::ElideRight, int(room.width())));
}

}  // namespace sinergia::plots
