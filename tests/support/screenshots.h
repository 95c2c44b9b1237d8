#pragma once

// GUI tests save what they show into build/tests/screenshots/ (SINERGIA_SCREENSHOT_DIR), to look at.

#include <QDir>
#include <QString>
#include <QTest>
#include <QWidget>

namespace sinergia::test {

/// Saves `widget` as NAME.png in the screenshot folder; fails the test when it cannot.
inline void saveScreenshot(QWidget& widget, const QString& name)
{
    QDir().mkpath(SINERGIA_SCREENSHOT_DIR);
    const QString file = QString(SINERGIA_SCREENSHOT_DIR) + "/" + name + ".png";
    QVERIFY2(widget.grab().save(file), qPrintable("cannot write " + file));
    qInfo("screenshot: %s", qPrintable(file));
}

}  // namespace sinergia::test
