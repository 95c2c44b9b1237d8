#pragma once

#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QSlider;
class QTimer;

namespace sinergia::widgets {

/// Play, pause, loop, speed, scrub and step through a timed path of `duration` seconds;
/// emits the time cursor [s].
class AnimationBar : public QWidget {
    Q_OBJECT
public:
    explicit AnimationBar(QWidget* parent = nullptr);

    /// A new path: duration [s] and the step for the step buttons [s]; the cursor goes to 0.
    void setDuration(double seconds, double step);
    double duration() const { return m_duration; }
    double time() const { return m_time; }
    void setTime(double seconds);
    bool playing() const;
    void play();
    void pause();
    void setLoop(bool loop);
    void setSpeed(double factor);
    QSlider* scrubber() const { return m_slider; }

signals:
    void timeChanged(double seconds);

private:
    void tick();

    QPushButton* m_play = nullptr;
    QPushButton* m_back = nullptr;
    QPushButton* m_forward = nullptr;
    QCheckBox* m_loop = nullptr;
    QComboBox* m_speed = nullptr;
    QSlider* m_slider = nullptr;
    QLabel* m_label = nullptr;
    QTimer* m_timer = nullptr;
    double m_duration = 0.0, m_step = 0.02, m_time = 0.0;
    qint64 m_lastTick = 0;
    bool m_updating = false;
};

}  // namespace sinergia::widgets
