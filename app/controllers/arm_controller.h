#pragma once

#include "app/controllers/job_runner.h"
#include "widgets/arm_playback.h"

#include <nlohmann/json.hpp>

#include <QObject>
#include <QStringList>

#include <memory>
#include <vector>

namespace sinergia::motion {
struct ArmScene;
struct HumanTrial;
struct IhmpModel;
}

namespace sinergia::app {

struct ArmViews;

/// The arm workspace's jobs (seed 002), one at a time through a JobRunner: open an arm scene;
/// record the virtual subjects, train IHMP's and CMMP's models on every trial but the held-out
/// one (the study's fold, so the replay is the study's) and solve that trial with the four
/// methods; replay another subject's trial with the trained models; read a model file. Cancel
/// stops training after the epoch under way (the models trained before stay). Errors become
/// `failed` messages; nothing a job throws leaves the controller.
class ArmController : public QObject {
    Q_OBJECT
public:
    explicit ArmController(QObject* parent = nullptr);
    ~ArmController() override;

    /// Reads an arm scene (scenes/pepper_arm/scene.yaml) in the background. False while a job runs.
    bool openScene(const QString& path);
    /// Records the subjects, trains and solves the replayed trial of the panel's subject. False
    /// while a job runs or without a scene.
    bool train(const widgets::ArmTrainSettings& settings, int subject);
    /// Solves the replayed trial of `subject` with the models there are. False while a job runs or without models.
    bool replay(int subject);
    /// Writes the models to a file (`sinergia-cli arm ik --model` reads it). False with the error in `error`.
    bool saveModel(const QString& path, QString* error = nullptr) const;
    /// Reads a model file (`sinergia-cli arm train`'s), records the subjects it names and replays `subject`.
    bool loadModel(const QString& path, int subject);
    void cancel() { m_runner.cancel(); }
    bool running() const { return m_runner.running(); }

    bool hasScene() const { return bool(m_scene); }
    bool hasModel() const { return bool(m_model); }
    /// The settings the current models were trained with (or read from their file).
    const widgets::ArmTrainSettings& trainedSettings() const { return m_trained; }
    const std::shared_ptr<const widgets::ArmPlayback>& playback() const { return m_playback; }

signals:
    void sceneOpened(const sinergia::widgets::ArmSceneDisplay& display);
    /// Models trained or read: the subjects' names, and one line on what training reported.
    void modelReady(const QStringList& subjects, const QString& summary);
    void playbackReady(std::shared_ptr<const sinergia::widgets::ArmPlayback> playback);
    void progress(const sinergia::app::JobProgress& progress);
    /// A job failed or was cancelled; the message says which and why.
    void failed(const QString& message);
    /// A job returned (after the signals above).
    void finished();

private:
    struct Outcome;
    bool launch(std::function<void(const StopToken&, const JobRunner::Report&, Outcome&)> work);
    void deliver(Outcome& outcome);

    JobRunner m_runner;
    std::shared_ptr<const motion::ArmScene> m_scene;
    std::shared_ptr<const ArmViews> m_views;
    std::shared_ptr<const motion::IhmpModel> m_model;
    std::shared_ptr<const std::vector<motion::HumanTrial>> m_trials;
    nlohmann::json m_provenance;
    widgets::ArmTrainSettings m_trained;
    std::shared_ptr<const widgets::ArmPlayback> m_playback;
};

}  // namespace sinergia::app
