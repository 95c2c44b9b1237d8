#pragma once

#include "core/common/stop_token.h"

#include <QObject>
#include <QString>

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>

class QThread;
class QTimer;

namespace sinergia::app {

/// Live figures of a background job, as the window shows them. A job fills what it knows.
struct JobProgress {
    double elapsedSeconds = 0.0;        ///< [s] at least the wall clock since the job started
    std::uint64_t samples = 0;          ///< planning: random samples drawn
    std::uint64_t treeGrowth = 0;       ///< planning: collision-free extensions (the trees' growth)
    std::uint64_t collisionChecks = 0;  ///< planning: configurations checked
    int done = 0, total = 0;            ///< steps of a job made of several (tasks, files)
    QString current;                    ///< the step under way

    /// The progress of a job made of steps: `done` of `total`, `current` under way.
    static JobProgress ofSteps(int done, int total, const QString& current)
    {
        JobProgress p;
        p.done = done;
        p.total = total;
        p.current = current;
        return p;
    }
};

/// One background job at a time, on a thread the runner owns: start, typed progress, cancel,
/// done. The job gets a stop token and a report function (callable from any of its threads);
/// the latest report reaches the GUI thread every 100 ms as `progress`. When the job returns,
/// `done` runs on the GUI thread, then `finished` is emitted. Destroying the runner cancels the
/// job and waits for it.
class JobRunner : public QObject {
    Q_OBJECT
public:
    using Report = std::function<void(const JobProgress&)>;
    using Work = std::function<void(const StopToken& stop, const Report& report)>;

    explicit JobRunner(QObject* parent = nullptr);
    ~JobRunner() override;

    /// Starts `work` on a new thread, `done` (may be empty) on the GUI thread after it; false,
    /// and nothing started, while a job runs.
    bool start(Work work, std::function<void()> done = {});
    /// Asks the running job to stop (its stop token); it returns when it notices.
    void cancel();
    bool running() const { return m_thread != nullptr; }

signals:
    void started();
    void progress(const sinergia::app::JobProgress& progress);
    void finished();

private:
    void emitProgress();

    QThread* m_thread = nullptr;
    QTimer* m_timer = nullptr;
    std::unique_ptr<StopSource> m_stop;
    struct Live {
        std::mutex mutex;
        JobProgress latest;
    };
    std::shared_ptr<Live> m_live;
    qint64 m_startedMs = 0;
};

}  // namespace sinergia::app

Q_DECLARE_METATYPE(sinergia::app::JobProgress)
