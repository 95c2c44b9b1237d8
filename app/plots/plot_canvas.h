#pragma once

#include <QImage>
#include <QPainter>
#include <QRectF>
#include <QString>

namespace sinergia::plots {

/// A white image with a title and one plotting area with linear axes, for the CLI's
/// --plot figures. Rendering only: the data come from core results.
class PlotCanvas {
public:
    PlotCanvas(int width, int height, const QString& title);

    /// Sets the data ranges of the plotting area and draws the axes with ticks and labels.
    void setAxes(double xMin, double xMax, double yMin, double yMax, const QString& xLabel, const QString& yLabel,
                 int xTicks = 5, int yTicks = 5);
    QPointF map(double x, double y) const;
    QRectF area() const { return m_area; }
    QPainter& painter() { return m_painter; }

    /// Finishes painting and writes a PNG. @throws InputError naming the path on failure.
    void save(const QString& path);

private:
    QImage m_image;
    QPainter m_painter;
    QRectF m_area;
    double m_xMin = 0, m_xMax = 1, m_yMin = 0, m_yMax = 1;
};

/// Ensures a QGuiApplication exists (offscreen platform when no display is set), so that
/// fonts render in a headless process.
void ensureGuiApplication();

}  // namespace sinergia::plots
