#include "widgets/plots/path_plot.h"

#include "widgets/plots/plot_canvas.h"

#include <QColor>
#include <QFontMetricsF>

#include <algorithm>

namespace sinergia::plots {

void paintJointPlot(QPaintDevice& device, const std::vector<double>& times, const std::vector<std::vector<double>>& values,
                    const std::vector<std::string>& names, const QString& unit, double cursor)
{
    PlotCanvas canvas(device, "Joint values along the path");
    // a legend beside the plot, as wide as the longest name (up to 12 joints)
    const bool legend = !names.empty() && values.size() <= 12;
    double legendWidth = 0;
    if (legend) {
        const QFontMetricsF metrics(canvas.painter().font());
        for (const auto& name : names) legendWidth = std::max(legendWidth, metrics.horizontalAdvance(QString::fromStdString(name)));
        canvas.reserveRight(legendWidth + 36);
    }
    double lo = 0, hi = 0;
    for (const auto& series : values)
        for (double v : series) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    const double t1 = times.empty() ? 1.0 : std::max(times.back(), 1e-6);
    canvas.setAxes(0.0, t1, lo, hi > lo ? hi : lo + 1, "time [s]", unit, 4, 4);
    auto& p = canvas.painter();
    for (size_t j = 0; j < values.size(); ++j) {
        const QColor color = QColor::fromHsvF(float(j) / float(std::max<size_t>(values.size(), 1)), 0.8f, 0.8f);
        p.setPen(QPen(color, 1.5));
        for (size_t i = 1; i < times.size() && i < values[j].size(); ++i)
            p.drawLine(canvas.map(times[i - 1], values[j][i - 1]), canvas.map(times[i], values[j][i]));
        if (legend && j < names.size()) {
            const double x = canvas.area().right() + 12, y = canvas.area().top() + 4 + 16 * double(j);
            p.setPen(QPen(color, 3));
            p.drawLine(QPointF(x, y + 8), QPointF(x + 14, y + 8));
            p.setPen(Qt::black);
            p.drawText(QRectF(x + 20, y, legendWidth + 4, 16), Qt::AlignLeft | Qt::AlignVCenter, QString::fromStdString(names[j]));
        }
    }
    if (cursor >= 0) {
        p.setPen(QPen(Qt::black, 1.5, Qt::DashLine));
        p.drawLine(canvas.map(cursor, lo), canvas.map(cursor, hi > lo ? hi : lo + 1));
    }
}

}  // namespace sinergia::plots
