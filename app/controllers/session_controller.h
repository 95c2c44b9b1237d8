#pragma once

#include "app/controllers/job_runner.h"

#include <QObject>
#include <nlohmann/json_fwd.hpp>
#include <QString>
#include <QStringList>

#include <memory>

class QTimer;

namespace sinergia::planning {
class PlannerRegistry;
}
namespace sinergia::scene {
class Scene;
}

namespace sinergia::app {

class Workbench;

/// Opens scenes and sessions (the scene is read off the GUI thread), saves sessions atomically,
/// autosaves modified work to a recovery file and keeps the recent-files list.
class SessionController : public QObject {
    Q_OBJECT
public:
    /// @param registry what a session's planner settings are checked against.
    /// @param recoveryFile where autosave writes; empty: autosave is off.
    SessionController(Workbench& workbench, const planning::PlannerRegistry& registry, QString recoveryFile, QObject* parent = nullptr);

    /// Opens a scene (.yaml) or a session (.json) in the background; `opened` or `failed` follows.
    void open(const QString& path);
    /// Saves the session atomically. Returns false and sets `error` on failure.
    bool save(const QString& path, QString* error = nullptr);
    const QString& sessionPath() const { return m_sessionPath; }
    bool busy() const { return m_runner.running(); }

    /// Autosave every `seconds` while the session is modified (0: off).
    void setAutosaveInterval(int seconds);
    /// Writes the recovery file now when the session is modified.
    void autosave();
    QString recoveryFile() const { return m_recoveryFile; }
    bool hasRecovery() const;
    /// Opens the recovery file as the session (it stays unsaved until the user saves it).
    void recover();
    /// Removes the recovery file (after a clean save or close).
    void discardRecovery();
    /// Moves the recovery file aside (beside it, as `.old`, replacing an older one), so that the
    /// next start does not offer it again and nothing is lost; returns where it went, or "".
    QString setRecoveryAside();

    QStringList recentFiles() const;

signals:
    void opened(const QString& path);
    void failed(const QString& message);
    void saved(const QString& path);

private:
    void addRecent(const QString& path);
    struct Opened;
    void finishOpen(const QString& path, std::shared_ptr<const Opened> prepared, std::shared_ptr<const nlohmann::json> session,
                    const QString& error, bool recovered);
    void openFile(const QString& path, bool recovered);

    Workbench& m_workbench;
    const planning::PlannerRegistry& m_registry;
    QString m_recoveryFile;
    QString m_sessionPath;
    QTimer* m_autosave = nullptr;
    JobRunner m_runner;
};

}  // namespace sinergia::app
