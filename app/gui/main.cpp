// sinergia: the workbench window. `sinergia` opens the bundled dual-arm scene, `sinergia FILE`
// a scene (.yaml) or a saved session (.json). `--screenshot PNG` saves the window once the
// file is open and quits (for scripts and headless checks under xvfb-run); `--save-session JSON`
// saves the session as File > Save does, and quits.

#include "app/controllers/session_controller.h"
#include "app/controllers/workbench.h"
#include "app/gui/main_window.h"
#include "widgets/plots/plot_canvas.h"
#include "widgets/scene_view.h"
#include "core/common/version.h"
#include "core/planning/planner_registry.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QMessageBox>
#include <QStandardPaths>
#include <QTimer>

#include <iostream>
#include <memory>

int main(int argc, char** argv)
{
    sinergia::widgets::setDefaultSurfaceFormat();  // OpenGL 3.3 core, before the application exists

    QApplication app(argc, argv);
    QApplication::setApplicationName("sinergia");
    QApplication::setOrganizationName("sinergia");
    QApplication::setApplicationVersion(sinergia::kVersion);

    QCommandLineParser parser;
    parser.setApplicationDescription("Sinergia: human-like motion planning with synergies");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("file", "scene (.yaml) or session (.json); default: the bundled dual-arm scene");
    QCommandLineOption screenshot("screenshot", "save the window as PNG once the file is open, then quit", "png");
    parser.addOption(screenshot);
    QCommandLineOption saveSession("save-session", "save the session once the file is open (as File > Save), then quit", "json");
    parser.addOption(saveSession);
    parser.process(app);

    const sinergia::planning::PlannerRegistry registry = sinergia::planning::PlannerRegistry::withOmplPlanners();
    const QString recovery = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/recovery.session.json";
    const bool scripted = parser.isSet(screenshot) || parser.isSet(saveSession);
    sinergia::app::MainWindow window(registry, scripted ? QString() : recovery);
    window.show();

    const QString file = parser.positionalArguments().value(0, SINERGIA_DEFAULT_SCENE);
    auto& session = window.session();
    if (scripted)  // what the Log dock would show, where a script sees it
        QObject::connect(&window.workbench(), &sinergia::app::Workbench::warning, &window,
                         [](const QString& message) { std::cerr << "warning: " << message.toStdString() << std::endl; });
    if (parser.isSet(screenshot)) {
        const QString png = parser.value(screenshot);
        QObject::connect(&session, &sinergia::app::SessionController::opened, &window, [&window, png] {
            QTimer::singleShot(500, &window, [&window, png] {
                try {
                    sinergia::plots::writeImageFile(window.grab().toImage(), png, "--screenshot");
                } catch (const std::exception& e) {
                    // an output that cannot be written is bad input, as the CLI's --out
                    std::cerr << e.what() << std::endl;
                    QApplication::exit(2);
                    return;
                }
                std::cout << "saved " << png.toStdString() << std::endl;
                QApplication::exit(0);
            });
        });
        QObject::connect(&session, &sinergia::app::SessionController::failed, &window, [](const QString& message) {
            std::cerr << message.toStdString() << std::endl;
            QApplication::exit(2);
        });
    }
    if (parser.isSet(saveSession)) {
        const QString out = parser.value(saveSession);
        QObject::connect(&session, &sinergia::app::SessionController::opened, &window, [&session, out] {
            QString error;
            if (!session.save(out, &error)) {
                std::cerr << "--save-session: could not save: " << error.toStdString() << std::endl;
                QApplication::exit(2);
                return;
            }
            std::cout << "saved " << out.toStdString() << std::endl;
            QApplication::exit(0);
        });
        QObject::connect(&session, &sinergia::app::SessionController::failed, &window, [](const QString& message) {
            std::cerr << message.toStdString() << std::endl;
            QApplication::exit(2);
        });
    }
    if (!session.hasRecovery()) {
        session.open(file);
    } else if (QMessageBox::question(&window, "Recover", "Sinergia did not close cleanly. Recover the autosaved session?") ==
               QMessageBox::Yes) {
        // a recovery file that cannot be opened is set aside, and the file asked for opens instead
        auto once = std::make_shared<QMetaObject::Connection>();
        *once = QObject::connect(&session, &sinergia::app::SessionController::failed, &window, [&session, file, once] {
            QObject::disconnect(*once);
            const QString aside = session.setRecoveryAside();
            std::cerr << "the autosaved session could not be opened" << (aside.isEmpty() ? "" : "; it is kept as " + aside.toStdString())
                      << std::endl;
            session.open(file);
        });
        QObject::connect(&session, &sinergia::app::SessionController::opened, &window, [once] { QObject::disconnect(*once); });
        session.recover();
    } else {
        session.setRecoveryAside();  // declined: not offered again, and kept
        session.open(file);
    }
    return app.exec();
}
