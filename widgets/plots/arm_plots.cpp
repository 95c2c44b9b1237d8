#include "widgets/plots/arm_plots.h"

#include "widgets/plots/plot_canvas.h"

#include <QFontMetricsF>

#include <algorithm>
#include <cmath>

namespace sinergia::plots {
namespace {

// the frame shown at time t: the last one at or before it
size_t frameAt(const std::vector<double>& times, double t)
{
    if (times.empty()) return 0;
    const auto it = std::upper_bound(times.begin(), times.end(), t);
    return it == times.begin() ? 0 : size_t(it - times.begin()) - 1;
}

QColor categoryColour(size_t i)
{
    static const QColor colours[] = {QColor(120, 120, 120), QColor(70, 70, 160),  QColor(200, 160, 30), QColor(31, 119, 180),
                                     QColor(214, 39, 40),   QColor(44, 160, 44),  QColor(255, 127, 14), QColor(148, 103, 189),
                                     QColor(140, 86, 75),   QColor(227, 119, 194), QColor(23, 190, 207), QColor(188, 189, 34)};
    return colours[i % 12];
}

}  // namespace

QColor methodColour(size_t index)
{
    static const QColor colours[] = {QColor(31, 119, 180), QColor(214, 39, 40), QColor(44, 160, 44), QColor(255, 127, 14),
                                     QColor(148, 103, 189), QColor(140, 86, 75), QColor(227, 119, 194)};
    return colours[index % 7];
}

void paintSimilarityOverTime(QPaintDevice& device, const QString& title, const std::vector<double>& times,
                             const std::vector<std::vector<double>>& series, const std::vector<std::string>& names,
                             double cursor, int active)
{
    PlotCanvas canvas(device, title);
    auto& p = canvas.painter();
    const size_t at = frameAt(times, cursor);
    // the legend names each method with its value at the cursor
    std::vector<QString> labels;
    double legendWidth = 0;
    const QFontMetricsF metrics(p.font());
    for (size_t i = 0; i < series.size(); ++i) {
        QString label = i < names.size() ? QString::fromStdString(names[i]) : QString();
        if (cursor >= 0 && at < series[i].size()) label += QString("  %1").arg(series[i][at], 0, 'f', 3);
        labels.push_back(label);
        legendWidth = std::max(legendWidth, metrics.horizontalAdvance(label));
    }
    canvas.reserveRight(legendWidth + 44);
    double lo = 1.0;
    for (const auto& s : series)
        for (double v : s) lo = std::min(lo, v);
    lo = std::max(0.0, std::floor(lo * 20.0) / 20.0);
    if (lo > 0.95) lo = 0.95;
    const double t0 = times.empty() ? 0.0 : times.front(), t1 = times.empty() || !(times.back() > t0) ? t0 + 1.0 : times.back();
    canvas.setAxes(t0, t1, lo, 1.0, "time [s]", "similarity S", 5, 4);
    p.setRenderHint(QPainter::Antialiasing, true);
    for (size_t i = 0; i < series.size(); ++i) {
        QColor c = methodColour(i);
        const bool highlighted = active < 0 || int(i) == active;
        if (!highlighted) c.setAlpha(90);
        p.setPen(QPen(c, highlighted && active >= 0 ? 2.6 : 1.6));
        for (size_t k = 1; k < times.size() && k < series[i].size(); ++k)
            p.drawLine(canvas.map(times[k - 1], std::max(lo, series[i][k - 1])), canvas.map(times[k], std::max(lo, series[i][k])));
    }
    if (cursor >= 0 && !times.empty()) {
        p.setPen(QPen(Qt::black, 1.2, Qt::DashLine));
        p.drawLine(canvas.map(times[at], lo), canvas.map(times[at], 1.0));
        for (size_t i = 0; i < series.size(); ++i) {
            if (at >= series[i].size()) continue;
            p.setPen(Qt::NoPen);
            p.setBrush(methodColour(i));
            p.drawEllipse(canvas.map(times[at], std::max(lo, series[i][at])), 4.0, 4.0);
        }
        p.setBrush(Qt::NoBrush);
    }
    for (size_t i = 0; i < labels.size(); ++i) {
        const double x = canvas.area().right() + 12, y = canvas.area().top() + 4 + 18 * double(i);
        p.setPen(QPen(methodColour(i), 4));
        p.drawLine(QPointF(x, y + 8), QPointF(x + 16, y + 8));
        QFont font = p.font();
        font.setBold(int(i) == active);
        p.setFont(font);
        p.setPen(Qt::black);
        p.drawText(QRectF(x + 22, y, legendWidth + 8, 16), Qt::AlignLeft | Qt::AlignVCenter, labels[i]);
        font.setBold(false);
        p.setFont(font);
    }
}

void paintCategoryStrips(QPaintDevice& device, const QString& title, const std::vector<double>& times,
                         const std::vector<std::string>& rowLabels, const std::vector<std::vector<int>>& rows,
                         const std::vector<std::string>& categoryNames, double cursor)
{
    QPainter p(&device);
    const double width = device.width(), height = device.height();
    p.fillRect(QRectF(0, 0, width, height), Qt::white);
    QFont font = p.font();
    font.setPixelSize(13);
    font.setBold(true);
    p.setFont(font);
    p.drawText(QRectF(0, 2, width, 20), Qt::AlignCenter, title);
    font.setBold(false);
    font.setPixelSize(11);
    p.setFont(font);
    const QFontMetricsF metrics(font);
    double labelWidth = 0;
    for (const auto& l : rowLabels) labelWidth = std::max(labelWidth, metrics.horizontalAdvance(QString::fromStdString(l)));
    // the legend: which categories occur, in rows below the strips
    std::vector<bool> used(categoryNames.size(), false);
    for (const auto& row : rows)
        for (int c : row)
            if (c >= 0 && size_t(c) < used.size()) used[size_t(c)] = true;
    double lx = labelWidth + 16, ly = 0;
    const double itemHeight = 15;
    std::vector<std::pair<size_t, QPointF>> items;
    for (size_t c = 0; c < categoryNames.size(); ++c) {
        if (!used[c]) continue;
        const double w = 16 + metrics.horizontalAdvance(QString::fromStdString(categoryNames[c])) + 14;
        if (lx + w > width - 8) {
            lx = labelWidth + 16;
            ly += itemHeight;
        }
        items.emplace_back(c, QPointF(lx, ly));
        lx += w;
    }
    const double legendHeight = items.empty() ? 0 : ly + itemHeight + 6;
    const QRectF area(labelWidth + 16, 26, std::max(20.0, width - labelWidth - 28), std::max(10.0, height - 34 - legendHeight));
    const double rowHeight = area.height() / double(std::max<size_t>(rows.size(), 1));
    const double t0 = times.empty() ? 0.0 : times.front(), t1 = times.empty() || !(times.back() > t0) ? t0 + 1.0 : times.back();
    auto xOf = [&](double t) { return area.left() + (t - t0) / (t1 - t0) * area.width(); };
    for (size_t r = 0; r < rows.size(); ++r) {
        const QRectF band(area.left(), area.top() + rowHeight * double(r) + 2, area.width(), rowHeight - 4);
        p.fillRect(band, QColor(245, 245, 245));
        // runs of one category drawn as one rectangle each
        size_t k = 0;
        while (k < rows[r].size() && k < times.size()) {
            size_t e = k;
            while (e + 1 < rows[r].size() && e + 1 < times.size() && rows[r][e + 1] == rows[r][k]) ++e;
            if (rows[r][k] >= 0) {
                const double xa = xOf(times[k]), xb = e + 1 < times.size() ? xOf(times[e + 1]) : area.right();
                p.fillRect(QRectF(xa, band.top(), std::max(1.0, xb - xa), band.height()), categoryColour(size_t(rows[r][k])));
            }
            k = e + 1;
        }
        p.setPen(Qt::black);
        if (r < rowLabels.size())
            p.drawText(QRectF(4, band.top(), labelWidth + 8, band.height()), Qt::AlignRight | Qt::AlignVCenter,
                       QString::fromStdString(rowLabels[r]));
    }
    if (cursor >= 0) {
        p.setPen(QPen(Qt::black, 1.5, Qt::DashLine));
        const double x = xOf(std::clamp(cursor, t0, t1));
        p.drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
    }
    for (const auto& [c, at] : items) {
        const QPointF o(at.x(), area.bottom() + 6 + at.y());
        p.fillRect(QRectF(o.x(), o.y() + 3, 12, 9), categoryColour(c));
        p.setPen(Qt::black);
        p.drawText(QRectF(o.x() + 16, o.y(), 400, itemHeight), Qt::AlignLeft | Qt::AlignVCenter, QString::fromStdString(categoryNames[c]));
    }
}

}  // namespace sinergia::plots
