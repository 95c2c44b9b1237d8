#include "app/controllers/arm_controller.h"

#include "app/controllers/arm_playback_builder.h"
#include "core/common/version.h"
#include "core/experiments/human_like_ik_study.h"
#include "core/motion/arm_scene_loader.h"
#include "core/motion/ihmp_model_file.h"
#include "core/motion/virtual_human.h"

#include <algorithm>
#include <exception>
#include <optional>
#include <stdexcept>

namespace sinergia::app {
namespace {

experiments::HumanLikeIkStudyOptions studyOptions(const widgets::ArmTrainSettings& s)
{
    experiments::HumanLikeIkStudyOptions o;
    o.human.subjects = s.subjects;
    o.human.trials = s.trials;
    o.human.seed = std::uint32_t(s.seed);
    o.training.network.seed = std::uint32_t(s.seed);
    o.training.network.maxEpochs = s.epochs;
    return o;
}


// the replayed trial of `subject`: the held-out one, else the first
std::shared_ptr<const widgets::ArmPlayback> replayOf(const motion::ArmScene& scene, const ArmViews& views,
                                                     const motion::IhmpModel& model, const std::vector<motion::HumanTrial>& trials,
                                                     const widgets::ArmTrainSettings& settings, int subject)
{
    const int trialIndex = settings.heldOutTrial > 0 ? settings.heldOutTrial - 1 : 0;
    for (const auto& t : trials) {
        if (t.subject != subject || t.trial != trialIndex) continue;
        const auto runs = experiments::solveStudyTrial(scene, model, t, studyOptions(settings));
        const std::string title = "subject " + std::to_string(subject + 1) + ", trial " + std::to_string(trialIndex + 1) +
                                  (settings.heldOutTrial > 0 ? " (held out of training)" : " (trained on)");
        return std::make_shared<const widgets::ArmPlayback>(makeArmPlayback(scene, views, t, runs, title));
    }
    throw std::runtime_error("no trial " + std::to_string(trialIndex + 1) + " of subject " + std::to_string(subject + 1));
}

QStringList subjectNames(const widgets::ArmTrainSettings& s)
{
    QStringList names;
    for (const auto& v : motion::makeVirtualSubjects(studyOptions(s).human)) names << QString::fromStdString(v.name);
    return names;
}

QString trainingSummary(const motion::IhmpModel& model, const widgets::ArmTrainSettings& s, size_t demonstrations)
{
    const auto& t = model.training;
    return QObject::tr("IHMP and CMMP trained on %1 trials (%2 subjects, seed %3, %4): %5 epochs (best %6), "
                       "test hand error %7 mm, %8 s")
        .arg(demonstrations)
        .arg(s.subjects)
        .arg(s.seed)
        .arg(s.heldOutTrial > 0 ? QObject::tr("trial %1 held out").arg(s.heldOutTrial) : QObject::tr("no trial held out"))
        .arg(t.epochs)
        .arg(t.bestEpoch)
        .arg(1e3 * t.testPoseError, 0, 'f', 1)
        .arg(t.seconds, 0, 'f', 1);
}

}  // namespace

struct ArmController::Outcome {
    QString error;  ///< non-empty: the job failed
    bool cancelled = false;
    std::shared_ptr<const motion::ArmScene> scene;
    std::shared_ptr<const ArmViews> views;
    std::optional<widgets::ArmSceneDisplay> display;
    std::shared_ptr<const motion::IhmpModel> model;  ///< new models (trained or read)
    std::shared_ptr<const std::vector<motion::HumanTrial>> trials;
    nlohmann::json provenance;
    widgets::ArmTrainSettings settings;
    QString summary;
    std::shared_ptr<const widgets::ArmPlayback> playback;
};

ArmController::ArmController(QObject* parent) : QObject(parent), m_runner(this)
{
    connect(&m_runner, &JobRunner::progress, this, &ArmController::progress);
}

ArmController::~ArmController() = default;

bool ArmController::launch(std::function<void(const StopToken&, const JobRunner::Report&, Outcome&)> work)
{
    auto outcome = std::make_shared<Outcome>();
    return m_runner.start(
        [work = std::move(work), outcome](const StopToken& stop, const JobRunner::Report& report) {
            try {
                work(stop, report, *outcome);
            } catch (const std::exception& e) {
                outcome->error = QString::fromUtf8(e.what());
            } catch (...) {
                outcome->error = tr("unknown error");
            }
        },
        [this, outcome] {
            deliver(*outcome);
            emit finished();
        });
}

void ArmController::deliver(Outcome& o)
{
    if (!o.error.isEmpty()) {
        emit failed(o.error);
        return;
    }
    if (o.cancelled) {
        emit failed(tr("cancelled: the models trained before are kept"));
        return;
    }
    if (o.scene) {
        // a new scene: the models of the old one do not apply
        m_scene = o.scene;
        m_views = o.views;
        m_model.reset();
        m_trials.reset();
        m_playback.reset();
        emit sceneOpened(*o.display);
        emit playbackReady(nullptr);
    }
    if (o.model) {
        m_model = o.model;
        m_trials = o.trials;
        m_provenance = o.provenance;
        m_trained = o.settings;
        emit modelReady(subjectNames(m_trained), o.summary);
    }
    if (o.playback) {
        m_playback = o.playback;
        emit playbackReady(m_playback);
    }
}

bool ArmController::openScene(const QString& path)
{
    return launch([path](const StopToken&, const JobRunner::Report& report, Outcome& o) {
        report(JobProgress::ofSteps(0, 0, tr("reading %1").arg(path)));
        auto scene = std::make_shared<const motion::ArmScene>(motion::loadArmScene(path.toStdString()));
        auto views = std::make_shared<const ArmViews>(makeArmViews(*scene));
        o.display = makeArmSceneDisplay(*scene, *views);
        o.scene = scene;
        o.views = views;
    });
}

bool ArmController::train(const widgets::ArmTrainSettings& settings, int subject)
{
    if (!m_scene) return false;
    return launch([scene = m_scene, views = m_views, settings, subject](const StopToken& stop, const JobRunner::Report& report,
                                                                         Outcome& o) {
        const experiments::HumanLikeIkStudyOptions options = studyOptions(settings);
        report(JobProgress::ofSteps(0, 0, tr("recording %1 virtual trials").arg(settings.subjects * settings.trials)));
        auto trials = std::make_shared<const std::vector<motion::HumanTrial>>(
            motion::recordCircleStudy(*scene, motion::makeVirtualSubjects(options.human), options.human));
        if (stop.stopRequested()) {
            o.cancelled = true;
            return;
        }
        const int fold = settings.heldOutTrial - 1;  // -1: every trial
        const size_t demonstrations = experiments::foldDemonstrations(*trials, fold).size();
        if (demonstrations == 0) throw std::runtime_error("no trial left to train on: hold out none, or record more trials");
        auto model = std::make_shared<const motion::IhmpModel>(experiments::trainStudyFold(
            *scene, *trials, fold, options,
            [&](int epoch, double loss) {
                report(JobProgress::ofSteps(epoch, settings.epochs, tr("training the coupling network: epoch %1, loss %2").arg(epoch).arg(loss, 0, 'g', 4)));
            },
            stop));
        if (model->training.stopped) {
            o.cancelled = true;
            return;
        }
        report(JobProgress::ofSteps(settings.epochs, settings.epochs, tr("solving the trial with IHMP, CMMP, TPE and LNA")));
        o.playback = replayOf(*scene, *views, *model, *trials, settings, std::min(subject, settings.subjects - 1));
        o.summary = trainingSummary(*model, settings, demonstrations);
        o.provenance = {{"made_by", "sinergia workbench"}, {"version", kVersion}, {"scene", scene->path},
                        {"source", "virtual human"}, {"subjects", settings.subjects}, {"trials", settings.trials},
                        {"seed", settings.seed}, {"max_epochs", settings.epochs},
                        {"held_out_trial", settings.heldOutTrial > 0 ? nlohmann::json(settings.heldOutTrial) : nlohmann::json()},
                        {"demonstrations", demonstrations}};
        o.settings = settings;
        o.model = model;
        o.trials = trials;
    });
}

bool ArmController::replay(int subject)
{
    if (!m_scene || !m_model || !m_trials) return false;
    return launch([scene = m_scene, views = m_views, model = m_model, trials = m_trials, settings = m_trained,
                   subject](const StopToken&, const JobRunner::Report& report, Outcome& o) {
        report(JobProgress::ofSteps(0, 0, tr("solving subject %1's trial").arg(subject + 1)));
        o.playback = replayOf(*scene, *views, *model, *trials, settings, subject);
    });
}

bool ArmController::saveModel(const QString& path, QString* error) const
{
    try {
        if (!m_scene || !m_model) throw std::runtime_error("no trained models to save");
        motion::writeIhmpModel(path.toStdString(), m_scene->model, *m_model, m_provenance);
        return true;
    } catch (const std::exception& e) {
        if (error) *error = QString::fromUtf8(e.what());
        return false;
    }
}

bool ArmController::loadModel(const QString& path, int subject)
{
    if (!m_scene) return false;
    return launch([scene = m_scene, views = m_views, fallback = m_trained, path, subject](const StopToken&,
                                                                                       const JobRunner::Report& report, Outcome& o) {
        report(JobProgress::ofSteps(0, 0, tr("reading %1").arg(path)));
        motion::IhmpModelFile file = motion::readIhmpModel(path.toStdString(), scene->model);
        // the subjects the file says it was trained on (else the panel's), to replay a trial of theirs
        const nlohmann::json& p = file.provenance;
        widgets::ArmTrainSettings s = fallback;
        s.subjects = p.value("subjects", s.subjects);
        s.trials = p.value("trials", s.trials);
        s.seed = p.value("seed", s.seed);
        s.epochs = p.value("max_epochs", s.epochs);
        s.heldOutTrial = p.contains("held_out_trial") && p["held_out_trial"].is_number_integer() ? p["held_out_trial"].get<int>() : 0;
        const experiments::HumanLikeIkStudyOptions options = studyOptions(s);
        report(JobProgress::ofSteps(0, 0, tr("recording %1 virtual trials").arg(s.subjects * s.trials)));
        auto trials = std::make_shared<const std::vector<motion::HumanTrial>>(
            motion::recordCircleStudy(*scene, motion::makeVirtualSubjects(options.human), options.human));
        auto model = std::make_shared<const motion::IhmpModel>(std::move(file.model));
        o.playback = replayOf(*scene, *views, *model, *trials, s, std::min(subject, s.subjects - 1));
        o.summary = tr("models read from %1 (%2 subjects, seed %3, %4)")
                        .arg(path)
                        .arg(s.subjects)
                        .arg(s.seed)
                        .arg(s.heldOutTrial > 0 ? tr("trial %1 held out").arg(s.heldOutTrial) : tr("no trial held out"));
        o.provenance = p;
        o.settings = s;
        o.model = model;
        o.trials = trials;
    });
}

}  // namespace sinergia::app
