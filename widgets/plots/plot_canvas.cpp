#include "widgets/plots/plot_canvas.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"

#include <QBuffer>
#include <QFileInfo>
#include <QImageWriter>

#include <QFontMetrics>
#include <QGuiApplication>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <memory>

namespace sinergia::plots {

void ensureGuiApplication()
{
    if (QGuiApplication::instance()) return;
    if (!std::getenv("QT_QPA_PLATFORM") && !std::getenv("DISPLAY")) setenv("QT_QPA_PLATFORM", "offscreen", 0);
    if (!std::getenv("XDG_RUNTIME_DIR")) {
        const std::string runtime =
            (std::filesystem::temp_directory_path() / ("sinergia-runtime-" + std::to_string(::getuid()))).string();
        ::mkdir(runtime.c_str(), 0700);
        setenv("XDG_RUNTIME_DIR", runtime.c_str(), 0);
    }
    static int argc = 1;
    static char name[] = "sinergia-cli";
    static char* argv[] = {name, nullptr};
    static std::unique_ptr<QGuiApplication> app = std::make_unique<QGuiApplication>(argc, argv);
}

PlotCanvas::PlotCanvas(QPaintDevice& device, const QString& title) : m_width(device.width()), m_height(device.height())
{
    const int width = m_width, height = m_height;
    m_painter.begin(&device);
    m_painter.fillRect(QRectF(0, 0, width, height), Qt::white);
    m_painter.setRenderHint(QPainter::Antialiasing);
    QFont font = m_painter.font();
    font.setPixelSize(18);
    font.setBold(true);
    // a title too wide for the figure is set smaller, down to 12 px, then elided
    const int room = width - 16;
    while (font.pixelSize() > 12 && QFontMetrics(font).horizontalAdvance(title) > room) font.setPixelSize(font.pixelSize() - 1);
    m_painter.setFont(font);
    m_titlePixelSize = font.pixelSize();
    m_shownTitle = QFontMetrics(font).elidedText(title, Qt::ElideRight, room);
    m_painter.drawText(QRectF(0, 8, width, 30), Qt::AlignCenter, m_shownTitle);
    font.setPixelSize(13);
    font.setBold(false);
    m_painter.setFont(font);
    m_area = QRectF(80, 50, width - 120, height - 110);
}

std::vector<double> niceTicks(double lo, double hi, int about)
{
    std::vector<double> ticks;
    if (about <= 0 || !(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
    // the step of 1, 2 or 5 times a power of ten nearest (hi - lo) / about
    const double raw = (hi - lo) / about, power = std::pow(10.0, std::floor(std::log10(raw)));
    double step = 10.0 * power;
    for (const double f : {1.0, 2.0, 5.0})
        if (f * power >= raw * 0.75) {
            step = f * power;
            break;
        }
    const double first = std::ceil(lo / step - 1e-9);
    for (int k = 0; k <= 4 * about + 4; ++k) {
        const double t = (first + k) * step;
        if (t > hi + 1e-9 * step) break;
        ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
    }
    return ticks;
}

int labelStep(double labelAdvance, double spacing)
{
    if (!(spacing > 0)) return 1;
    return std::max(1, int(std::ceil((labelAdvance + 6) / spacing)));
}

void PlotCanvas::setAxes(double xMin, double xMax, double yMin, double yMax, const QString& xLabel,
                         const QString& yLabel, int xTicks, int yTicks)
{
    m_xMin = xMin;
    m_xMax = xMax > xMin ? xMax : xMin + 1;
    m_yMin = yMin;
    m_yMax = yMax > yMin ? yMax : yMin + 1;
    m_painter.setPen(QPen(Qt::black, 1.2));
    m_painter.drawRect(m_area);
    for (const double x : niceTicks(m_xMin, m_xMax, xTicks)) {
        const QPointF p = map(x, m_yMin);
        m_painter.drawLine(p, p + QPointF(0, 5));
        m_painter.drawText(QRectF(p.x() - 40, p.y() + 6, 80, 18), Qt::AlignCenter, QString::number(x, 'g', 4));
    }
    for (const double y : niceTicks(m_yMin, m_yMax, yTicks)) {
        const QPointF p = map(m_xMin, y);
        m_painter.drawLine(p, p - QPointF(5, 0));
        m_painter.drawText(QRectF(p.x() - 75, p.y() - 9, 68, 18), Qt::AlignRight | Qt::AlignVCenter, QString::number(y, 'g', 4));
    }
    m_painter.drawText(QRectF(m_area.left(), m_area.bottom() + 26, m_area.width(), 20), Qt::AlignCenter, xLabel);
    m_painter.save();
    m_painter.translate(18, m_area.center().y());
    m_painter.rotate(-90);
    m_painter.drawText(QRectF(-m_area.height() / 2, -10, m_area.height(), 20), Qt::AlignCenter, yLabel);
    m_painter.restore();
}

QPointF PlotCanvas::map(double x, double y) const
{
    return {m_area.left() + (x - m_xMin) / (m_xMax - m_xMin) * m_area.width(),
            m_area.bottom() - (y - m_yMin) / (m_yMax - m_yMin) * m_area.height()};
}

void savePng(int width, int height, const QString& path, const std::function<void(QPaintDevice&)>& paint)
{
    ensureGuiApplication();
    QImage image(width, height, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    paint(image);
    writeImageFile(image, path, "--plot", "png");
}

void writeImageFile(const QImage& image, const QString& path, const std::string& field, const char* given)
{
    QByteArray format = given ? QByteArray(given) : QFileInfo(path).suffix().toLower().toLatin1();
    if (format.isEmpty()) format = "png";
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QImageWriter writer(&buffer, format);
    if (!writer.write(image))
        throw InputError(path.toStdString(), 0, field, "cannot encode the image as " + format.toStdString() + ": " +
                                                           writer.errorString().toStdString() + " (formats: png, jpg, bmp, ...)");
    try {
        writeFileAtomically(path.toStdString(), bytes.toStdString());
    } catch (const InputError& e) {
        throw InputError(path.toStdString(), 0, field, e.message());
    }
}

}  // namespace sinergia::plots
