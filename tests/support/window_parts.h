#pragma once

// The workbench window in GUI tests: its parts found by object name (the window exposes only its
// controllers), and the window opened on a file.

#include "app/controllers/session_controller.h"
#include "app/gui/main_window.h"

#include <QSignalSpy>
#include <QString>
#include <QWidget>

#include <memory>

namespace sinergia::test {

/// A part of the window, found by its object name; a missing part ends the test program.
template <typename T>
T* part(const QWidget& window, const char* name)
{
    T* found = window.findChild<T*>(QString::fromLatin1(name));
    if (!found) qFatal("the window has no %s named %s", T::staticMetaObject.className(), name);
    return found;
}

/// The window, shown, with `file` (a scene or a session) opened; a file that does not open is
/// reported as a warning (the test's own checks then fail).
inline std::unique_ptr<app::MainWindow> openWindow(const planning::PlannerRegistry& registry, const QString& file,
                                                   const QString& recovery = {})
{
    auto window = std::make_unique<app::MainWindow>(registry, recovery);
    window->show();
    QSignalSpy opened(&window->session(), &app::SessionController::opened);
    QSignalSpy failed(&window->session(), &app::SessionController::failed);
    window->session().open(file);
    if (!opened.wait(20000)) qWarning("the file did not open: %s", failed.isEmpty() ? "" : qPrintable(failed.first().at(0).toString()));
    return window;
}

}  // namespace sinergia::test
