#include "widgets/plot_widget.h"

#include <QMouseEvent>
#include <QPainter>

namespace sinergia::widgets {

PlotWidget::PlotWidget(QWidget* parent) : QWidget(parent)
{
    setMinimumSize(260, 200);
}

void PlotWidget::setPainter(Painter painter)
{
    m_painter = std::move(painter);
    update();
}

void PlotWidget::setPlaceholder(const QString& text)
{
    m_placeholder = text;
    update();
}

void PlotWidget::paintEvent(QPaintEvent*)
{
    if (m_painter) {
        m_painter(*this);
        return;
    }
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    p.setPen(Qt::gray);
    p.drawText(rect().adjusted(10, 10, -10, -10), Qt::AlignCenter | Qt::TextWordWrap, m_placeholder);
}

void PlotWidget::mousePressEvent(QMouseEvent* event)
{
    emit clicked(event->position(), size());
}

}  // namespace sinergia::widgets
