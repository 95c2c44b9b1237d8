#include "app/controllers/job_runner.h"

#include <QDateTime>
#include <QThread>
#include <QTimer>

#include <algorithm>

namespace sinergia::app {

JobRunner::JobRunner(QObject* parent) : QObject(parent), m_timer(new QTimer(this))
{
    qRegisterMetaType<sinergia::app::JobProgress>();
    m_timer->setInterval(100);
    connect(m_timer, &QTimer::timeout, this, &JobRunner::emitProgress);
}

JobRunner::~JobRunner()
{
    if (!m_thread) return;
    m_stop->requestStop();
    m_thread->wait();
    delete m_thread;
}

bool JobRunner::start(Work work, std::function<void()> done)
{
    if (m_thread) return false;
    m_stop = std::make_unique<StopSource>();
    m_live = std::make_shared<Live>();
    m_startedMs = QDateTime::currentMSecsSinceEpoch();
    const StopToken token = m_stop->token();
    auto live = m_live;
    m_thread = QThread::create([this, work = std::move(work), done = std::move(done), token, live]() mutable {
        work(token, [live](const JobProgress& p) {
            std::lock_guard<std::mutex> lock(live->mutex);
            live->latest = p;
        });
        // back on the GUI thread
        QMetaObject::invokeMethod(this, [this, done = std::move(done)] {
            m_timer->stop();
            m_thread->wait();
            delete m_thread;
            m_thread = nullptr;
            emitProgress();  // the job's last figures
            m_live.reset();
            if (done) done();
            emit finished();
        }, Qt::QueuedConnection);
    });
    m_thread->start();
    m_timer->start();
    emit started();
    return true;
}

void JobRunner::cancel()
{
    if (m_stop) m_stop->requestStop();
}

void JobRunner::emitProgress()
{
    if (!m_live) return;
    JobProgress p;
    {
        std::lock_guard<std::mutex> lock(m_live->mutex);
        p = m_live->latest;
    }
    // jobs that do not report from inside still show the clock advancing
    p.elapsedSeconds = std::max(p.elapsedSeconds, double(QDateTime::currentMSecsSinceEpoch() - m_startedMs) / 1000.0);
    emit progress(p);
}

}  // namespace sinergia::app
