#include "widgets/log_view.h"

#include <QTime>

namespace sinergia::widgets {

LogView::LogView(QWidget* parent) : QPlainTextEdit(parent)
{
    setReadOnly(true);
    setMaximumBlockCount(5000);
    setLineWrapMode(QPlainTextEdit::NoWrap);
}

void LogView::append(Level level, const QString& text)
{
    const char* color = "#303030";
    const char* tag = "info";
    switch (level) {
    case Level::Debug: color = "#808080"; tag = "debug"; break;
    case Level::Info: break;
    case Level::Warning: color = "#b06000"; tag = "warning"; ++m_warnings; break;
    case Level::Error: color = "#c00000"; tag = "error"; ++m_warnings; break;
    }
    appendHtml(QString("<span style='color:%1'>%2 %3: %4</span>")
                   .arg(color, QTime::currentTime().toString("HH:mm:ss"), tag, text.toHtmlEscaped()));
}

}  // namespace sinergia::widgets
