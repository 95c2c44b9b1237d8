#include "app/controllers/session_controller.h"

#include "app/controllers/workbench.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json_file.h"
#include "core/collision/collision_world.h"
#include "core/scene/scene.h"
#include "core/scene/scene_loader.h"

#include <QFileInfo>
#include <QSettings>
#include <QTimer>

#include <exception>
#include <filesystem>

namespace sinergia::app {

/// What the background part of opening prepares: the scene, its collision world (FCL
/// geometry, meshes read) and its tessellated shapes.
struct SessionController::Opened {
    std::shared_ptr<const scene::Scene> scene;
    std::shared_ptr<const collision::CollisionWorld> world;
    std::shared_ptr<const scene::MeshLibrary> meshes;
};

SessionController::SessionController(Workbench& workbench, QString recoveryFile, QObject* parent)
    : QObject(parent), m_workbench(workbench), m_recoveryFile(std::move(recoveryFile)), m_autosave(new QTimer(this)), m_runner(this)
{
    connect(m_autosave, &QTimer::timeout, this, &SessionController::autosave);
    setAutosaveInterval(60);
}

void SessionController::setAutosaveInterval(int seconds)
{
    if (seconds <= 0 || m_recoveryFile.isEmpty()) {
        m_autosave->stop();
        return;
    }
    m_autosave->start(seconds * 1000);
}

void SessionController::open(const QString& path) { openFile(path, false); }

void SessionController::recover()
{
    if (hasRecovery()) openFile(m_recoveryFile, true);
}

void SessionController::openFile(const QString& path, bool recovered)
{
    struct Read {
        std::shared_ptr<Opened> opened = std::make_shared<Opened>();
        QString sessionText, error;
    };
    auto read = std::make_shared<Read>();
    const bool started = m_runner.start(
        [path, read](const StopToken&, const JobRunner::Report&) {
            try {
                std::string scenePath = path.toStdString();
                if (path.endsWith(".json", Qt::CaseInsensitive)) {
                    const std::string text = readTextFile(path.toStdString());
                    read->sessionText = QString::fromStdString(text);
                    const nlohmann::json json = parseJsonText(text, path.toStdString());
                    if (!json.is_object() || (json.contains("scene") && !json["scene"].is_string()))
                        throw InputError(path.toStdString(), 0, "scene", "not a Sinergia session (expected an object with a scene)");
                    scenePath = json.value("scene", std::string());
                    if (scenePath.empty()) throw std::runtime_error(path.toStdString() + ": the session names no scene");
                    // sessions saved before the scene was written absolute: relative to the session's folder
                    // when it is not where the working folder would put it
                    std::error_code ignored;
                    const std::filesystem::path beside = std::filesystem::path(path.toStdString()).parent_path() / scenePath;
                    if (std::filesystem::path(scenePath).is_relative() && !std::filesystem::exists(scenePath, ignored) &&
                        std::filesystem::exists(beside, ignored))
                        scenePath = beside.lexically_normal().string();
                }
                read->opened->scene = scene::loadScene(scenePath);
                read->opened->world = std::make_shared<const collision::CollisionWorld>(read->opened->scene);
                read->opened->meshes = std::make_shared<const scene::MeshLibrary>(scene::tessellateScene(*read->opened->scene));
            } catch (const std::exception& e) {
                read->error = QString::fromUtf8(e.what());
            }
        },
        [this, path, read, recovered] { finishOpen(path, read->opened, read->sessionText, read->error, recovered); });
    if (!started) emit failed(tr("still opening another file"));
}

void SessionController::finishOpen(const QString& path, std::shared_ptr<const Opened> prepared, const QString& sessionText,
                                   const QString& error, bool recovered)
{
    if (!error.isEmpty()) {
        emit failed(error);
        return;
    }
    try {
        m_workbench.setScene(prepared->scene, prepared->world, prepared->meshes);
        if (!sessionText.isEmpty()) m_workbench.fromJson(parseJsonText(sessionText.toStdString(), path.toStdString()), path.toStdString());
    } catch (const std::exception& e) {
        emit failed(QString::fromUtf8(e.what()));
        return;
    }
    m_sessionPath = sessionText.isEmpty() || recovered ? QString() : path;
    if (recovered) m_workbench.setModified(true);
    else addRecent(path);
    emit opened(path);
}

bool SessionController::save(const QString& path, QString* error)
{
    try {
        writeFileAtomically(path.toStdString(), dumpJson(m_workbench.toJson(), 1) + "\n");
    } catch (const std::exception& e) {
        if (error) *error = QString::fromUtf8(e.what());
        return false;
    }
    m_sessionPath = path;
    m_workbench.setModified(false);
    discardRecovery();
    addRecent(path);
    emit saved(path);
    return true;
}

void SessionController::autosave()
{
    if (m_recoveryFile.isEmpty() || !m_workbench.modified() || !m_workbench.scene()) return;
    try {
        std::filesystem::create_directories(std::filesystem::path(m_recoveryFile.toStdString()).parent_path());
        writeFileAtomically(m_recoveryFile.toStdString(), dumpJson(m_workbench.toJson(), 1) + "\n");
    } catch (const std::exception& e) {
        emit failed(tr("autosave failed: %1").arg(QString::fromUtf8(e.what())));
    }
}

bool SessionController::hasRecovery() const
{
    return !m_recoveryFile.isEmpty() && QFileInfo::exists(m_recoveryFile);
}

void SessionController::discardRecovery()
{
    if (!m_recoveryFile.isEmpty()) QFile::remove(m_recoveryFile);
}

QStringList SessionController::recentFiles() const
{
    return QSettings().value("recentFiles").toStringList();
}

void SessionController::addRecent(const QString& path)
{
    QStringList recent = recentFiles();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    recent.removeAll(absolute);
    recent.prepend(absolute);
    while (recent.size() > 8) recent.removeLast();
    QSettings().setValue("recentFiles", recent);
}

}  // namespace sinergia::app
