#pragma once

#include "widgets/arm_playback.h"

#include <QWidget>

#include <memory>

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QSplitter;

namespace sinergia::widgets {

class AnimationBar;
class PlotWidget;
class SceneView;

/// The arm workspace (seed 002): its own 3-D view of the arm before the wall with the circle
/// targets, the training settings with Train / Cancel and progress, and a trial replayed: one
/// method's motion with the subject as a translucent ghost, all methods side by side after the
/// subject, or the methods one after another; the similarity S over time and the planning level
/// and movement primitive chosen per frame, with a cursor at the animation's time. Shows and
/// edits only: the arm controller computes.
class ArmPanel : public QWidget {
    Q_OBJECT
public:
    /// What the view shows: one method (with the subject as a ghost), every arm side by side, or
    /// the methods one after another (the animation runs through each in turn).
    enum class Mode { Single, SideBySide, OneAfterAnother };

    explicit ArmPanel(QWidget* parent = nullptr);

    void setSceneDisplay(const ArmSceneDisplay& display);
    /// A trial to replay (null: none); the animation goes to its start.
    void setPlayback(std::shared_ptr<const ArmPlayback> playback);
    void setSubjects(const QStringList& names, int current);
    int subject() const;

    ArmTrainSettings settings() const;
    void setSettings(const ArmTrainSettings& settings);
    /// While a job runs: Train, Open and the model buttons are disabled, Cancel enabled.
    void setBusy(bool busy);
    /// done of total (total 0: busy without a count) and what is under way.
    void showProgress(int done, int total, const QString& text);
    void showStatus(const QString& text);

    /// Single with method `method` (0..3), or the other two modes.
    void setView(Mode mode, int method = 0);
    Mode mode() const { return m_mode; }
    int method() const { return m_method; }
    /// The method shown at the animation's time (Single and OneAfterAnother), or -1.
    int activeMethod() const;

    SceneView* sceneView() const { return m_view; }
    AnimationBar* animationBar() const { return m_animation; }
    PlotWidget* similarityPlot() const { return m_similarity; }
    PlotWidget* decisionPlot() const { return m_decisions; }
    QLabel* decisionLabel() const { return m_decisionLabel; }
    QPushButton* trainButton() const { return m_train; }
    QPushButton* cancelButton() const { return m_cancel; }

signals:
    void openRequested();
    void trainRequested();
    void cancelRequested();
    void saveModelRequested();
    void loadModelRequested();
    void subjectChosen(int subject);

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    void showTime(double t);
    void applyView();
    double segmentDuration() const;

    ArmSceneDisplay m_display;
    std::shared_ptr<const ArmPlayback> m_playback;
    Mode m_mode = Mode::Single;
    int m_method = 0;
    bool m_rowShown = false;

    QSplitter* m_splitter = nullptr;
    SceneView* m_view = nullptr;
    AnimationBar* m_animation = nullptr;
    QComboBox* m_viewChoice = nullptr;
    QComboBox* m_subject = nullptr;
    QLabel* m_sceneLabel = nullptr;
    QLabel* m_decisionLabel = nullptr;
    QLabel* m_status = nullptr;
    QPushButton* m_open = nullptr;
    QPushButton* m_train = nullptr;
    QPushButton* m_cancel = nullptr;
    QPushButton* m_saveModel = nullptr;
    QPushButton* m_loadModel = nullptr;
    QProgressBar* m_progress = nullptr;
    QSpinBox* m_subjects = nullptr;
    QSpinBox* m_trials = nullptr;
    QSpinBox* m_heldOut = nullptr;
    QSpinBox* m_seed = nullptr;
    QSpinBox* m_epochs = nullptr;
    PlotWidget* m_similarity = nullptr;
    PlotWidget* m_decisions = nullptr;
};

}  // namespace sinergia::widgets
