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
#include <optional>

namespace sinergia::app {

/// What the background part of opening prepares: the scene, its collision world (FCL
/// geometry, meshes read) and its tessellated shapes.
struct SessionController::Opened {
    std::shared_ptr<const scene::Scene> scene;
    std::shared_ptr<const collision::CollisionWorld> world;
    std::shared_ptr<const scene::MeshLibrary> meshes;
};

SessionController::SessionController(Workbench& workbench, const planning::PlannerRegistry& registry, QString recoveryFile,
                                     QObject* parent)
    : QObject(parent), m_workbench(workbench), m_registry(registry), m_recoveryFile(std::move(recoveryFile)), m_autosave(new QTimer(this)), m_runner(this)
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
        std::shared_ptr<const nlohmann::json> session;  ///< parsed once, on the worker
        QString error;
    };
    auto read = std::make_shared<Read>();
    const bool started = m_runner.start(
        [path, read](const StopToken&, const JobRunner::Report&) {
            try {
                std::string scenePath = path.toStdString();
                if (path.endsWith(".json", Qt::CaseInsensitive)) {
                    auto parsed = std::make_shared<nlohmann::json>(parseJsonText(readTextFile(path.toStdString()), path.toStdString()));
                    const nlohmann::json& json = *parsed;
                    read->session = parsed;
                    checkSessionFormat(json, path.toStdString());
                    if (json.contains("scene") && !json["scene"].is_string())
                        throw InputError(path.toStdString(), 0, "scene", "expected the path of the session's scene");
                    scenePath = json.value("scene", std::string());
                    if (scenePath.empty()) throw std::runtime_error(path.toStdString() + ": the session names no scene");
                    // sessions saved before the scene was written absolute: relative to the session's folder
                    scenePath = sessionScenePath(path.toStdString(), scenePath);
                }
                try {
                    read->opened->scene = scene::loadScene(scenePath);
                } catch (const std::exception& e) {
                    if (!read->session) throw;
                    // the scene a session names: the session and its field, then why
                    throw InputError(path.toStdString(), 0, "scene", std::string("the session's scene could not be opened: ") + e.what());
                }
                read->opened->world = std::make_shared<const collision::CollisionWorld>(read->opened->scene);
                read->opened->meshes = std::make_shared<const scene::MeshLibrary>(scene::tessellateScene(*read->opened->scene));
            } catch (const std::exception& e) {
                read->error = QString::fromUtf8(e.what());
            }
        },
        [this, path, read, recovered] { finishOpen(path, read->opened, read->session, read->error, recovered); });
    if (!started) emit failed(tr("still opening another file"));
}

void SessionController::finishOpen(const QString& path, std::shared_ptr<const Opened> prepared,
                                   std::shared_ptr<const nlohmann::json> session, const QString& error, bool recovered)
{
    if (!error.isEmpty()) {
        emit failed(error);
        return;
    }
    try {
        // the whole session read and checked against its scene before anything open is replaced
        std::optional<SessionContent> content;
        if (session) content = readSession(*session, path.toStdString(), *prepared->scene, m_registry);
        m_workbench.setScene(prepared->scene, prepared->world, prepared->meshes);
        if (content) m_workbench.apply(std::move(*content));
    } catch (const std::exception& e) {
        emit failed(QString::fromUtf8(e.what()));
        return;
    }
    m_sessionPath = !session || recovered ? QString() : path;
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

QString SessionController::setRecoveryAside()
{
    if (!hasRecovery()) return {};
    const QString aside = m_recoveryFile + ".old";
    QFile::remove(aside);
    return QFile::rename(m_recoveryFile, aside) ? aside : QString();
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
