#include "widgets/plots/motion_plots.h"

#include "widgets/plots/plot_canvas.h"

#include <QColor>
#include <QFontMetricsF>

#include <algorithm>

namespace sinergia::plots {
namespace {

QColor seriesColor(size_t i)
{
    static const QColor colors[] = {QColor(31, 119, 180), QColor(214, 39, 40), QColor(44, 160, 44), QColor(255, 127, 14),
                                    QColor(148, 103, 189), QColor(140, 86, 75), QColor(227, 119, 194)};
    return colors[i % 7];
}

// a legend at the right of the plotting area; returns nothing, draws entries top-down
void drawLegend(PlotCanvas& canvas, const std::vector<std::string>& names, const std::vector<QColor>& colors, double width)
{
    auto& p = canvas.painter();
    for (size_t i = 0; i < names.size(); ++i) {
        const double x = canvas.area().right() + 12, y = canvas.area().top() + 4 + 18 * double(i);
        p.setPen(QPen(colors[i], 4));
        p.drawLine(QPointF(x, y + 8), QPointF(x + 16, y + 8));
        p.setPen(Qt::black);
        p.drawText(QRectF(x + 22, y, width + 4, 16), Qt::AlignLeft | Qt::AlignVCenter, QString::fromStdString(names[i]));
    }
}

double legendWidth(PlotCanvas& canvas, const std::vector<std::string>& names)
{
    const QFontMetricsF metrics(canvas.painter().font());
    double w = 0;
    for (const auto& n : names) w = std::max(w, metrics.horizontalAdvance(QString::fromStdString(n)));
    return w;
}

}  // namespace

void paintLineChart(QPaintDevice& device, const QString& title, const std::vector<double>& x,
                    const std::vector<std::vector<double>>& series, const std::vector<std::string>& names,
                    const QString& xLabel, const QString& yLabel)
{
    PlotCanvas canvas(device, title);
    const double width = legendWidth(canvas, names);
    canvas.reserveRight(width + 44);
    double lo = 1e300, hi = -1e300;
    for (const auto& s : series)
        for (double v : s) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    if (!(hi > lo)) {
        lo = lo > 1e299 ? 0.0 : lo - 0.5;
        hi = lo + 1.0;
    }
    const double pad = 0.05 * (hi - lo);
    const double x0 = x.empty() ? 0.0 : x.front(), x1 = x.empty() || !(x.back() > x0) ? x0 + 1.0 : x.back();
    canvas.setAxes(x0, x1, lo - pad, hi + pad, xLabel, yLabel, 5, 5);
    auto& p = canvas.painter();
    p.setRenderHint(QPainter::Antialiasing, true);
    std::vector<QColor> colors;
    size_t coloured = 0;
    for (size_t i = 0; i < series.size(); ++i) {
        const bool human = i < names.size() && names[i] == "human";
        colors.push_back(human ? QColor(Qt::black) : seriesColor(coloured++));
    }
    // the human first, under the methods
    for (size_t pass = 0; pass < 2; ++pass)
        for (size_t i = 0; i < series.size(); ++i) {
            const bool human = i < names.size() && names[i] == "human";
            if ((pass == 0) != human) continue;
            p.setPen(QPen(colors[i], human ? 3.0 : 1.6));
            for (size_t k = 1; k < x.size() && k < series[i].size(); ++k)
                p.drawLine(canvas.map(x[k - 1], series[i][k - 1]), canvas.map(x[k], series[i][k]));
        }
    drawLegend(canvas, names, colors, width);
}

void paintGroupedBars(QPaintDevice& device, const QString& title, const std::vector<std::string>& groups,
                      const std::vector<std::string>& series, const std::vector<std::vector<double>>& means,
                      const std::vector<std::vector<double>>& sds, const QString& yLabel, double yMin, double yMax)
{
    PlotCanvas canvas(device, title);
    const double width = legendWidth(canvas, series);
    canvas.reserveRight(width + 44);
    const double n = double(std::max<size_t>(groups.size(), 1));
    canvas.setAxes(0.0, n, yMin, yMax, "", yLabel, 0, 5);
    auto& p = canvas.painter();
    std::vector<QColor> colors;
    for (size_t s = 0; s < series.size(); ++s) colors.push_back(seriesColor(s));
    const double groupWidth = canvas.area().width() / n;
    const double barWidth = groupWidth * 0.8 / double(std::max<size_t>(series.size(), 1));
    for (size_t g = 0; g < groups.size(); ++g) {
        const QPointF label = canvas.map(double(g) + 0.5, yMin);
        p.setPen(Qt::black);
        p.drawText(QRectF(label.x() - groupWidth / 2, label.y() + 6, groupWidth, 18), Qt::AlignCenter,
                   QString::fromStdString(groups[g]));
        for (size_t s = 0; s < series.size() && s < means.size(); ++s) {
            if (g >= means[s].size()) continue;
            const double left = canvas.map(double(g), yMin).x() + groupWidth * 0.1 + barWidth * double(s);
            const double top = canvas.map(0, std::clamp(means[s][g], yMin, yMax)).y();
            const double bottom = canvas.map(0, yMin).y();
            p.fillRect(QRectF(left, top, barWidth * 0.9, bottom - top), colors[s]);
            // the SD whisker
            const double sd = s < sds.size() && g < sds[s].size() ? sds[s][g] : 0.0;
            const double cx = left + barWidth * 0.45;
            const double up = canvas.map(0, std::clamp(means[s][g] + sd, yMin, yMax)).y();
            const double down = canvas.map(0, std::clamp(means[s][g] - sd, yMin, yMax)).y();
            p.setPen(QPen(Qt::black, 1.2));
            p.drawLine(QPointF(cx, up), QPointF(cx, down));
            p.drawLine(QPointF(cx - 3, up), QPointF(cx + 3, up));
            p.drawLine(QPointF(cx - 3, down), QPointF(cx + 3, down));
        }
    }
    drawLegend(canvas, series, colors, width);
}

}  // namespace sinergia::plots
