#pragma once

#include <QImage>
#include <QPainter>
#include <QRectF>
#include <QString>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

namespace sinergia::plots {

/// A white page with a title and one plotting area with linear axes, painted on an image (the
/// CLI's --plot figures) or a widget (the workbench). Rendering only: the data come from core results.
class PlotCanvas {
public:
    PlotCanvas(QPaintDevice& device, const QString& title);

    /// Narrows the plotting area by `pixels` on the right, for a legend beside it; call before setAxes.
    void reserveRight(double pixels) { m_area.setRight(std::max(m_area.left() + 50.0, m_area.right() - pixels)); }
    /// Sets the data ranges of the plotting area and draws the axes with ticks and labels.
    void setAxes(double xMin, double xMax, double yMin, double yMax, const QString& xLabel, const QString& yLabel,
                 int xTicks = 5, int yTicks = 5);
    QPointF map(double x, double y) const;
    QRectF area() const { return m_area; }
    QPainter& painter() { return m_painter; }

    int width() const { return m_width; }
    int height() const { return m_height; }
    /// The title as drawn: set smaller (from 18 down to 12 px) until it fits the figure's width
    /// less 16 px, then elided.
    const QString& shownTitle() const { return m_shownTitle; }
    int titlePixelSize() const { return m_titlePixelSize; }

private:
    QPainter m_painter;
    int m_width = 0, m_height = 0;
    QString m_shownTitle;
    int m_titlePixelSize = 18;
    QRectF m_area;
    double m_xMin = 0, m_xMax = 1, m_yMin = 0, m_yMax = 1;
};

/// Tick values within [lo, hi] about `about` intervals apart, at multiples of a step of 1, 2 or 5
/// times a power of ten (0.2, 0.5, 1, 2, ...), so that their labels are round numbers.
std::vector<double> niceTicks(double lo, double hi, int about);

/// Every how many ticks a label of `labelAdvance` pixels fits beside the next one, with ticks
/// `spacing` pixels apart (1: every tick; labels keep 6 px between them).
int labelStep(double labelAdvance, double spacing);

/// Paints `paint` on a white image of the given size and writes it as PNG.
/// @throws InputError naming the path on failure.
void savePng(int width, int height, const QString& path, const std::function<void(QPaintDevice&)>& paint);

/// Encodes `image` as `format` (null: the format the file name's suffix names, png when it names
/// none) and writes it atomically (writeFileAtomically: a full disk or a kill never leaves half an
/// image). @throws InputError naming the path and `field` when it cannot be encoded or written.
void writeImageFile(const QImage& image, const QString& path, const std::string& field, const char* format = nullptr);

/// Ensures a QGuiApplication exists (offscreen platform when no display is set), so that
/// fonts render in a headless process.
void ensureGuiApplication();

}  // namespace sinergia::plots
