#include "widgets/plots/sector_plot.h"

#include "core/synergy/sector_partition.h"
#include "widgets/plots/plot_canvas.h"

#include <QFontMetricsF>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace sinergia::plots {

QColor sectorLikenessColor(double likeness)
{
    // linear above 0.1, then by decades down to 1e-6 (the partition's neighbours span them)
    const double l = std::clamp(likeness, 1e-6, 1.0);
    const double t = l >= 0.1 ? 0.5 + 0.5 * (l - 0.1) / 0.9 : 0.5 * (std::log10(l) + 6.0) / 5.0;
    return QColor::fromRgbF(float(0.1 + 0.9 * t), float(0.15 + 0.8 * t), float(0.45 + 0.1 * (1.0 - t)));
}

void paintSectorPartition(QPaintDevice& device, const synergy::SectorPartition& partition, double tableRadius,
                          const std::vector<std::pair<double, double>>& samples, const std::vector<std::pair<double, double>>& path)
{
    const std::vector<int> leaves = partition.leaves();
    PlotCanvas canvas(device, QString("%1 annular sectors: fill = likeness to neighbours, label = samples/m² and p").arg(leaves.size()));
    if (partition.nodes.empty()) return;
    const synergy::Sector& root = partition.nodes.front();
    // the floor extent of the root sector (and the table), square in metres
    double x0 = -tableRadius, x1 = tableRadius, y0 = -tableRadius, y1 = tableRadius;
    for (int k = 0; k <= 64; ++k) {
        const double phi = root.phi0 + (root.phi1 - root.phi0) * k / 64.0;
        for (double rho : {root.rho0, root.rho1}) {
            double x = 0, y = 0;
            partition.frame.point(rho, phi, x, y);
            x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
    }
    const double aspect = canvas.area().width() / canvas.area().height();
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    double w = (x1 - x0) * 1.05, h = (y1 - y0) * 1.05;
    if (w / h > aspect) h = w / aspect;
    else w = h * aspect;
    canvas.setAxes(cx - w / 2, cx + w / 2, cy - h / 2, cy + h / 2, "x [m]", "y [m]");
    QPainter& p = canvas.painter();
    p.setRenderHint(QPainter::Antialiasing, true);

    // each leaf's mean likeness to its neighbours
    std::vector<double> sum(partition.nodes.size(), 0.0);
    std::vector<int> count(partition.nodes.size(), 0);
    for (const auto& n : partition.neighbours()) {
        sum[size_t(n.a)] += n.likeness, sum[size_t(n.b)] += n.likeness;
        ++count[size_t(n.a)], ++count[size_t(n.b)];
    }
    auto outline = [&](const synergy::Sector& s) {
        QPainterPath shape;
        const int steps = std::max(4, int(std::ceil((s.phi1 - s.phi0) / 0.03)));
        for (int k = 0; k <= steps; ++k) {
            double x = 0, y = 0;
            partition.frame.point(s.rho1, s.phi0 + (s.phi1 - s.phi0) * k / steps, x, y);
            k == 0 ? shape.moveTo(canvas.map(x, y)) : shape.lineTo(canvas.map(x, y));
        }
        for (int k = steps; k >= 0; --k) {
            double x = 0, y = 0;
            partition.frame.point(s.rho0, s.phi0 + (s.phi1 - s.phi0) * k / steps, x, y);
            shape.lineTo(canvas.map(x, y));
        }
        shape.closeSubpath();
        return shape;
    };
    for (int leaf : leaves) {
        const synergy::Sector& s = partition.nodes[size_t(leaf)];
        const double meanL = count[size_t(leaf)] ? sum[size_t(leaf)] / count[size_t(leaf)] : 1.0;
        const QPainterPath shape = outline(s);
        p.fillPath(shape, sectorLikenessColor(meanL));
        p.setPen(QPen(QColor(30, 30, 30), 1.2));
        p.drawPath(shape);
    }
    // the samples (density), the table and the path
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(60, 60, 60, 60));
    for (const auto& [x, y] : samples) p.drawEllipse(canvas.map(x, y), 1.2, 1.2);
    const QPointF c = canvas.map(partition.frame.centreX, partition.frame.centreY);
    const double r = canvas.map(partition.frame.centreX + tableRadius, 0).x() - canvas.map(partition.frame.centreX, 0).x();
    p.setBrush(QColor(190, 150, 105));
    p.setPen(QPen(QColor(90, 70, 50), 1.5));
    p.drawEllipse(c, r, r);
    if (path.size() > 1) {
        p.setPen(QPen(QColor(220, 30, 30), 2.5));
        for (size_t i = 1; i < path.size(); ++i)
            p.drawLine(canvas.map(path[i - 1].first, path[i - 1].second), canvas.map(path[i].first, path[i].second));
    }
    // labels: density [samples/m^2] and p
    p.setPen(QColor(0, 0, 0));
    QFont font = p.font();
    font.setPointSizeF(7.5);
    p.setFont(font);
    for (int leaf : leaves) {
        const synergy::Sector& s = partition.nodes[size_t(leaf)];
        const double area = 0.5 * (s.rho1 * s.rho1 - s.rho0 * s.rho0) * (s.phi1 - s.phi0);
        double x = 0, y = 0;
        partition.frame.point(0.5 * (s.rho0 + s.rho1), 0.5 * (s.phi0 + s.phi1), x, y);
        const QPointF at = canvas.map(x, y);
        // only what fits the sector on the figure: both lines, p alone, or nothing (small inner
        // sectors would run their labels into their neighbours')
        const double scale = std::abs(canvas.map(1.0, 0.0).x() - canvas.map(0.0, 0.0).x());  // px per m
        const double arc = 0.5 * (s.rho0 + s.rho1) * (s.phi1 - s.phi0) * scale, radial = (s.rho1 - s.rho0) * scale;
        const double across = std::max(arc, radial), along = std::min(arc, radial);
        const QString density = QString("%1/m²").arg(area > 0 ? double(s.samples) / area : 0.0, 0, 'f', 0), q = QString("p=%1").arg(s.basis.q);
        const QFontMetricsF metrics(p.font());
        const double line = metrics.height();
        QString text;
        if (std::max(metrics.horizontalAdvance(density), metrics.horizontalAdvance(q)) + 4 <= across && 2 * line + 2 <= along)
            text = density + "\n" + q;
        else if (metrics.horizontalAdvance(q) + 4 <= across && line + 2 <= along)
            text = q;
        if (!text.isEmpty()) p.drawText(QRectF(at.x() - 40, at.y() - line, 80, 2 * line), Qt::AlignCenter, text);
    }
    // the scale
    const QRectF bar(canvas.area().right() - 170, canvas.area().top() + 8, 150, 10);
    for (int k = 0; k < 150; ++k) {
        const double t = k / 149.0;
        const double l = t >= 0.5 ? 0.1 + 0.9 * (t - 0.5) / 0.5 : std::pow(10.0, t / 0.5 * 5.0 - 6.0);
        p.fillRect(QRectF(bar.left() + k, bar.top(), 1.0, bar.height()), sectorLikenessColor(l));
    }
    p.drawText(QRectF(bar.left() - 20, bar.bottom() + 1, 60, 14), Qt::AlignCenter, "1e-6");
    p.drawText(QRectF(bar.center().x() - 30, bar.bottom() + 1, 60, 14), Qt::AlignCenter, "0.1");
    p.drawText(QRectF(bar.right() - 30, bar.bottom() + 1, 60, 14), Qt::AlignCenter, "L = 1");
}

}  // namespace sinergia::plots
