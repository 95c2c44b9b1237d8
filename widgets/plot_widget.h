#pragma once

#include <QWidget>

#include <functional>

namespace sinergia::widgets {

/// A widget that paints one of the analytics figures (widgets/plots) at its own size.
class PlotWidget : public QWidget {
    Q_OBJECT
public:
    using Painter = std::function<void(QPaintDevice&)>;
    explicit PlotWidget(QWidget* parent = nullptr);

    /// What to paint; an empty painter shows `placeholder`.
    void setPainter(Painter painter);
    void setPlaceholder(const QString& text);
    bool hasFigure() const { return bool(m_painter); }

signals:
    void clicked(QPointF position, QSize size);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;

private:
    Painter m_painter;
    QString m_placeholder;
};

}  // namespace sinergia::widgets
