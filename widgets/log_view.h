#pragma once

#include <QPlainTextEdit>

namespace sinergia::widgets {

/// Messages from the core and OMPL; warnings in amber, errors in red, with the time.
class LogView : public QPlainTextEdit {
    Q_OBJECT
public:
    enum class Level { Debug, Info, Warning, Error };
    explicit LogView(QWidget* parent = nullptr);

    void append(Level level, const QString& text);
    int warningCount() const { return m_warnings; }

private:
    int m_warnings = 0;
};

}  // namespace sinergia::widgets
