#include "widgets/plots/synergy_plots.h"

#include "widgets/plots/plot_canvas.h"
#include "core/synergy/likeness.h"
#include "core/synergy/synergy_basis.h"
#include "core/synergy/task_map.h"
#include "core/synergy/time_fit.h"

#include <QColor>
#include <QFontMetrics>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace sinergia::plots {
namespace {

QColor paletteColor(int i)
{
    static const QColor colors[] = {QColor(31, 119, 180), QColor(214, 39, 40), QColor(44, 160, 44),
                                    QColor(255, 127, 14), QColor(148, 103, 189), QColor(140, 86, 75),
                                    QColor(227, 119, 194), QColor(127, 127, 127)};
    return colors[i % 8];
}

QString qs(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

void paintVarianceSpectrum(QPaintDevice& device, const synergy::SynergyBasis& basis)
{
    const int m = basis.dimension();
    PlotCanvas canvas(device, "Variance per PMD: " + qs(basis.name.empty() ? "basis" : basis.name));
    canvas.setAxes(0.5, m + 0.5, 0.0, 100.0, "PMD", "variance [%]", 0, 5);
    auto& p = canvas.painter();
    // every PMD's number while they fit side by side, else every step-th (and the first)
    const int step = labelStep(p.fontMetrics().horizontalAdvance(QString::number(m)), canvas.area().width() / m);
    for (int j = 1; j <= m; ++j) {
        if (j != 1 && j % step != 0) continue;
        const QPointF tick = canvas.map(j, 0.0);
        p.drawText(QRectF(tick.x() - 20, tick.y() + 6, 40, 18), Qt::AlignCenter, QString::number(j));
    }
    // bars: variance of each PMD; q PMDs in a darker shade
    const double width = canvas.area().width() / m * 0.6;
    for (int j = 0; j < m; ++j) {
        const QPointF top = canvas.map(j + 1, 100.0 * basis.varianceFraction[j]);
        const QPointF bottom = canvas.map(j + 1, 0.0);
        p.fillRect(QRectF(top.x() - width / 2, top.y(), width, bottom.y() - top.y()),
                   j < basis.q ? QColor(31, 119, 180) : QColor(160, 190, 220));
    }
    // accumulated variance
    p.setPen(QPen(QColor(214, 39, 40), 2.5));
    double accumulated = 0.0;
    QPointF previous;
    for (int j = 0; j < m; ++j) {
        accumulated += basis.varianceFraction[j];
        const QPointF point = canvas.map(j + 1, 100.0 * accumulated);
        if (j > 0) p.drawLine(previous, point);
        p.drawEllipse(point, 3.5, 3.5);
        previous = point;
    }
    // the 1 - beta line and q
    p.setPen(QPen(Qt::darkGray, 1.5, Qt::DashLine));
    const double level = 100.0 * (1.0 - basis.beta);
    p.drawLine(canvas.map(0.5, level), canvas.map(m + 0.5, level));
    // below the line at the right, where the accumulated curve is above it and the bars are low
    const QPointF right = canvas.map(m + 0.5, level);
    p.drawText(QRectF(right.x() - 154, right.y() + 4, 150, 18), Qt::AlignRight | Qt::AlignTop,
               QString("%1% (1 - beta)").arg(level, 0, 'f', 0));
    const QPointF qLine = canvas.map(basis.q + 0.5, 0.0);
    p.drawLine(qLine, canvas.map(basis.q + 0.5, 100.0));
    p.setPen(Qt::black);
    p.drawText(canvas.map(basis.q + 0.55, 60.0), QString("q = %1").arg(basis.q));
    p.drawText(QRectF(canvas.area().right() - 300, canvas.area().top() + 52, 290, 40), Qt::AlignRight,
               QString("total variance %1 rad^2\n%2 samples").arg(basis.totalVariance(), 0, 'f', 3).arg(basis.samples));
}

void paintLikenessHeatmap(QPaintDevice& device, const synergy::LikenessMatrix& matrix)
{
    const int n = static_cast<int>(matrix.tasks.size());
    const QSize cell = heatmapCellSize(QSize(device.width(), device.height()), n);
    PlotCanvas canvas(device, "Task likeness L(S_A, S_B)");
    auto& p = canvas.painter();
    const QPointF origin = heatmapOrigin();
    const QFont labels = p.font();
    // values in a font that fits the cell ("6.4e-12" is the widest)
    QFont values = labels;
    values.setPixelSize(std::clamp(std::min(cell.height() * 2 / 5, cell.width() * 2 / 9), 6, 14));
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            const double v = matrix.values(i, j);
            // colour by log10 L so that small likeness values stay distinguishable
            const double shade = std::clamp(1.0 + std::log10(std::max(v, 1e-12)) / 12.0, 0.0, 1.0);
            const QColor color = QColor::fromHsvF(0.6 - 0.6 * shade, 0.75, 0.95);
            const QRectF rect(origin.x() + j * cell.width(), origin.y() + i * cell.height(), cell.width(), cell.height());
            p.fillRect(rect, color);
            p.setPen(QPen(Qt::white, 1));
            p.drawRect(rect);
            p.setPen(Qt::black);
            p.setFont(values);
            p.drawText(rect, Qt::AlignCenter, v >= 1e-3 ? QString::number(v, 'f', 4) : QString::number(v, 'e', 1));
        }
        p.setFont(labels);
        const QFontMetrics metrics(labels);
        const QString name = qs(matrix.tasks[size_t(i)]);
        p.drawText(QRectF(4, origin.y() + i * cell.height(), origin.x() - 10, cell.height()), Qt::AlignRight | Qt::AlignVCenter,
                   metrics.elidedText(name, Qt::ElideRight, int(origin.x()) - 14));
        p.drawText(QRectF(origin.x() + i * cell.width(), origin.y() + n * cell.height() + 4, cell.width(), 20), Qt::AlignCenter,
                   metrics.elidedText(name, Qt::ElideRight, cell.width() - 2));
    }
    p.drawText(QRectF(origin.x(), origin.y() + n * cell.height() + 26, std::max(n * cell.width(), 420), 20), Qt::AlignLeft,
               "colour: log10 L from -12 (blue) to 0 (red)");
}

void paintTaskMap(QPaintDevice& device, const synergy::TaskMap& map)
{
    PlotCanvas canvas(device, "Task map (D = 1 - L), origin at " + qs(map.origin));
    double lo = 0.0, hi = 0.0;
    for (Eigen::Index i = 0; i < map.points2d.rows(); ++i)
        for (int k = 0; k < 2; ++k) {
            lo = std::min(lo, map.points2d(i, k));
            hi = std::max(hi, map.points2d(i, k));
        }
    const double pad = 0.15 * std::max(hi - lo, 1e-6);
    canvas.setAxes(lo - pad, hi + pad, lo - pad, hi + pad, "plane axis 1", "plane axis 2");
    auto& p = canvas.painter();
    std::map<std::string, int> family;
    for (size_t f = 0; f < map.families.size(); ++f)
        for (const auto& t : map.families[f]) family[t] = int(f);
    for (size_t i = 0; i < map.tasks.size(); ++i) {
        const QPointF point = canvas.map(map.points2d(Eigen::Index(i), 0), map.points2d(Eigen::Index(i), 1));
        p.setBrush(paletteColor(family[map.tasks[i]]));
        p.setPen(QPen(Qt::black, 1));
        p.drawEllipse(point, 9, 9);
        p.drawText(point + QPointF(12, -10), qs(map.tasks[i]));
    }
    p.setBrush(Qt::NoBrush);
    p.drawText(QRectF(canvas.area().left() + 8, canvas.area().top() + 8, 500, 40), Qt::AlignLeft,
               QString("max relative error %1 (MDS %2), colours: families at D < %3")
                   .arg(map.maxRelativeError, 0, 'g', 3)
                   .arg(map.mdsMaxRelativeError, 0, 'g', 3)
                   .arg(map.familyThreshold));
}

void paintTimeFit(QPaintDevice& device, const synergy::TimeFit& fit)
{
    PlotCanvas canvas(device, "Normalised planning time vs likeness");
    canvas.setAxes(0.0, 1.0, -0.1, 1.1, "likeness L", "normalised time t-hat");
    auto& p = canvas.painter();
    std::set<int> qs_;
    for (const auto& r : fit.rows)
        if (r.inFit) qs_.insert(r.q);
    int index = 0;
    for (int q : qs_) {
        const QColor color = paletteColor(index);
        // the plane's line at this q
        p.setPen(QPen(color, 2, Qt::DashLine));
        p.save();
        p.setClipRect(canvas.area());  // a steep line leaves the axes' range
        p.drawLine(canvas.map(0.0, fit.kappa0 + fit.kappaQ * q), canvas.map(1.0, fit.kappa0 + fit.kappaL + fit.kappaQ * q));
        p.restore();
        p.setPen(QPen(Qt::black, 1));
        p.setBrush(color);
        for (const auto& r : fit.rows)
            if (r.inFit && r.q == q) p.drawEllipse(canvas.map(r.likeness, r.normalisedTime), 6, 6);
        // legend: the colour's marker, then its q
        const QRectF label(canvas.area().right() - 80, canvas.area().top() + 10 + 20 * index, 70, 18);
        p.drawEllipse(QPointF(label.left() - 4, label.center().y()), 5, 5);
        p.drawText(label.adjusted(6, 0, 0, 0), Qt::AlignLeft | Qt::AlignVCenter, QString("q = %1").arg(q));
        ++index;
    }
    p.setBrush(Qt::NoBrush);
    p.drawText(QRectF(canvas.area().left() + 8, canvas.area().top() + 8, 600, 20), Qt::AlignLeft,
               QString("t-hat = %1 %2 %3 L %4 %5 q   (R^2 = %6)")
                   .arg(fit.kappa0, 0, 'f', 3)
                   .arg(fit.kappaL < 0 ? "-" : "+")
                   .arg(std::abs(fit.kappaL), 0, 'f', 3)
                   .arg(fit.kappaQ < 0 ? "-" : "+")
                   .arg(std::abs(fit.kappaQ), 0, 'f', 3)
                   .arg(fit.rSquared, 0, 'f', 3));
}

void paintTaskMap3d(QPaintDevice& device, const synergy::TaskMap& map)
{
    PlotCanvas canvas(device, QString("Task map in 3-D (max relative error %1)").arg(map.maxRelativeError, 0, 'g', 3));
    // an oblique projection: x to the right, y up, z receding at 30 degrees, half length
    const double c = 0.5 * std::cos(0.5236), s = 0.5 * std::sin(0.5236);
    auto project = [&](double x, double y, double z) { return QPointF(x + c * z, y + s * z); };
    double lo = 0.0, hi = 0.0;
    for (Eigen::Index i = 0; i < map.points.rows(); ++i)
        for (Eigen::Index k = 0; k < std::min<Eigen::Index>(3, map.points.cols()); ++k) {
            lo = std::min(lo, map.points(i, k));
            hi = std::max(hi, map.points(i, k));
        }
    const double pad = 0.2 * std::max(hi - lo, 1e-6);
    const QPointF a = project(lo - pad, lo - pad, lo - pad), b = project(hi + pad, hi + pad, hi + pad);
    canvas.setAxes(a.x(), b.x(), a.y(), b.y(), "", "", 0, 0);
    auto& p = canvas.painter();
    auto coordinate = [&](Eigen::Index i, Eigen::Index k) { return k < map.points.cols() ? map.points(i, k) : 0.0; };
    // the axes through the origin
    const char* names[3] = {"1", "2", "3"};
    for (int k = 0; k < 3; ++k) {
        double e[3] = {0, 0, 0};
        e[k] = hi + pad * 0.5;
        p.setPen(QPen(Qt::darkGray, 1.2));
        p.drawLine(canvas.map(0, 0), canvas.map(project(e[0], e[1], e[2]).x(), project(e[0], e[1], e[2]).y()));
        p.drawText(canvas.map(project(e[0], e[1], e[2]).x(), project(e[0], e[1], e[2]).y()) + QPointF(4, -4), QString("axis %1").arg(names[k]));
    }
    std::map<std::string, int> family;
    for (size_t f = 0; f < map.families.size(); ++f)
        for (const auto& t : map.families[f]) family[t] = int(f);
    for (size_t i = 0; i < map.tasks.size(); ++i) {
        const auto I = Eigen::Index(i);
        const QPointF top = project(coordinate(I, 0), coordinate(I, 1), coordinate(I, 2));
        const QPointF floor = project(coordinate(I, 0), 0.0, coordinate(I, 2));
        p.setPen(QPen(Qt::gray, 1, Qt::DotLine));
        p.drawLine(canvas.map(floor.x(), floor.y()), canvas.map(top.x(), top.y()));
        p.setPen(QPen(Qt::black, 1));
        p.setBrush(paletteColor(family[map.tasks[i]]));
        const QPointF point = canvas.map(top.x(), top.y());
        p.drawEllipse(point, 8, 8);
        p.drawText(point + QPointF(11, -9),
                   QString("%1 (%2, %3, %4)").arg(qs(map.tasks[i])).arg(coordinate(I, 0), 0, 'f', 2).arg(coordinate(I, 1), 0, 'f', 2).arg(coordinate(I, 2), 0, 'f', 2));
    }
    p.setBrush(Qt::NoBrush);
}

QSize heatmapCellSize(QSize size, int n)
{
    const int count = std::max(n, 1);
    return {std::clamp((size.width() - 170) / count, 8, 160), std::clamp((size.height() - 100) / count, 8, 90)};
}

QPointF heatmapOrigin() { return {150, 45}; }

std::pair<int, int> heatmapCellAt(QSize size, int n, QPointF point)
{
    const QSize cell = heatmapCellSize(size, n);
    const QPointF local = point - heatmapOrigin();
    const int row = int(std::floor(local.y() / cell.height())), column = int(std::floor(local.x() / cell.width()));
    if (row < 0 || column < 0 || row >= n || column >= n) return {-1, -1};
    return {row, column};
}

void plotVarianceSpectrum(const synergy::SynergyBasis& basis, const std::string& path)
{
    savePng(900, 560, qs(path), [&](QPaintDevice& d) { paintVarianceSpectrum(d, basis); });
}

void plotLikenessHeatmap(const synergy::LikenessMatrix& matrix, const std::string& path)
{
    const int n = static_cast<int>(matrix.tasks.size());
    const int cell = std::clamp(560 / std::max(n, 1), 50, 140);
    // as tall as its rows: heatmapCellSize keeps a cell at most 90 px high
    savePng(170 + n * cell, 100 + n * std::min(cell, 90), qs(path), [&](QPaintDevice& d) { paintLikenessHeatmap(d, matrix); });
}

void plotTaskMap(const synergy::TaskMap& map, const std::string& path)
{
    savePng(800, 700, qs(path), [&](QPaintDevice& d) { paintTaskMap(d, map); });
}

void plotTimeFit(const synergy::TimeFit& fit, const std::string& path)
{
    savePng(860, 600, qs(path), [&](QPaintDevice& d) { paintTimeFit(d, fit); });
}

}  // namespace sinergia::plots
