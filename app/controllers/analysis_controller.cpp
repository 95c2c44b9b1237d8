#include "app/controllers/analysis_controller.h"

#include "core/demos/task_basis.h"
#include "core/demos/virtual_demonstrator.h"
#include "core/scene/scene.h"

#include <QFileInfo>
#include <QThread>

#include <exception>

namespace sinergia::app {

AnalysisController::AnalysisController(QObject* parent) : QObject(parent)
{
    qRegisterMetaType<std::vector<sinergia::synergy::SynergyBasis>>();
}

AnalysisController::~AnalysisController()
{
    if (!m_thread) return;
    m_stop->requestStop();
    m_thread->wait();
    delete m_thread;
}

void AnalysisController::cancel()
{
    if (m_stop) m_stop->requestStop();
}

bool AnalysisController::launch(std::function<void(const StopToken&)> work)
{
    if (m_thread) return false;
    m_stop = std::make_unique<StopSource>();
    const StopToken token = m_stop->token();
    m_thread = QThread::create([work = std::move(work), token] { work(token); });
    m_thread->start();
    return true;
}

bool AnalysisController::computeBases(std::shared_ptr<const scene::Scene> scene, const QStringList& tasks, std::uint32_t seed,
                                      int operators, int executions)
{
    return launch([this, scene, tasks, seed, operators, executions](const StopToken& stop) {
        std::vector<synergy::SynergyBasis> bases;
        QStringList errors;
        for (int i = 0; i < tasks.size() && !stop.stopRequested(); ++i) {
            QMetaObject::invokeMethod(this, [this, i, n = tasks.size(), t = tasks[i]] { emit progress(i, int(n), t); }, Qt::QueuedConnection);
            try {
                const scene::TaskDefinition* task = scene->task(tasks[i].toStdString());
                if (!task) throw std::runtime_error("no task '" + tasks[i].toStdString() + "' in the scene");
                demos::DemonstratorOptions options;
                options.seed = seed;
                options.operators = operators;
                options.executions = executions;
                synergy::SynergyBasis basis = demos::demonstratedBasis(*scene, *task, options, true);
                basis.name = task->name;
                bases.push_back(std::move(basis));
            } catch (const std::exception& e) {
                errors << tasks[i] + ": " + e.what();
            }
        }
        if (stop.stopRequested()) errors << tr("cancelled");
        QMetaObject::invokeMethod(this, [this, bases = std::move(bases), errors] {
            m_thread->wait();
            delete m_thread;
            m_thread = nullptr;
            emit finished(bases, errors);
        }, Qt::QueuedConnection);
    });
}

bool AnalysisController::loadBases(const QStringList& files)
{
    return launch([this, files](const StopToken& stop) {
        std::vector<synergy::SynergyBasis> bases;
        QStringList errors;
        for (const QString& file : files) {
            if (stop.stopRequested()) break;
            try {
                synergy::SynergyBasis basis = synergy::readBasisJson(file.toStdString());
                if (basis.name.empty()) basis.name = QFileInfo(file).baseName().toStdString();
                bases.push_back(std::move(basis));
            } catch (const std::exception& e) {
                errors << e.what();
            }
        }
        QMetaObject::invokeMethod(this, [this, bases = std::move(bases), errors] {
            m_thread->wait();
            delete m_thread;
            m_thread = nullptr;
            emit finished(bases, errors);
        }, Qt::QueuedConnection);
    });
}

}  // namespace sinergia::app
