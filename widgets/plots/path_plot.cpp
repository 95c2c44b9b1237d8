#include "widgets/plots/path_plot.h"

#include "widgets/plots/plot_canvas.h"

#include <QColor>

#include <algorithm>

namespace sinergia::plots {

void paintJointPlot(QPaintDevice& device, const std::vector<double>& times, const std::vector<std::vector<double>>& values,
                    const std::vector<std::string>& names, const QString& unit, double cursor)
{
    PlotCanvas canvas(device, "Joint values along the path");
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
        if (j < names.size() && values.size() <= 12) {
            p.drawText(QRectF(canvas.area().right() - 150, canvas.area().top() + 4 + 15 * double(j), 146, 15),
                       Qt::AlignRight, QString::fromStdString(names[j]));
        }
    }
    if (cursor >= 0) {
        p.setPen(QPen(Qt::black, 1.5, Qt::DashLine));
        p.drawLine(canvas.map(cursor, lo), canvas.map(cursor, hi > lo ? hi : lo + 1));
    }
}

}  // namespace sinergia::plots
