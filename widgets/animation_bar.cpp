#include "widgets/animation_bar.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QStyle>
#include <QTimer>

#include <algorithm>
#include <cmath>

namespace sinergia::widgets {
namespace {
constexpr int kSliderSteps = 1000;
}

AnimationBar::AnimationBar(QWidget* parent) : QWidget(parent), m_timer(new QTimer(this))
{
    auto* layout = new QHBoxLayout(this);
    m_back = new QPushButton(style()->standardIcon(QStyle::SP_MediaSeekBackward), QString());
    m_back->setToolTip(tr("Step back"));
    m_play = new QPushButton(style()->standardIcon(QStyle::SP_MediaPlay), QString());
    m_play->setToolTip(tr("Play / pause"));
    m_forward = new QPushButton(style()->standardIcon(QStyle::SP_MediaSeekForward), QString());
    m_forward->setToolTip(tr("Step forward"));
    m_slider = new QSlider(Qt::Horizontal);
    m_slider->setRange(0, kSliderSteps);
    m_loop = new QCheckBox(tr("loop"));
    m_speed = new QComboBox;
    for (double s : {0.25, 0.5, 1.0, 2.0, 4.0}) m_speed->addItem(QString("%1×").arg(s), s);
    m_speed->setCurrentIndex(2);
    m_label = new QLabel("0.00 / 0.00 s");
    layout->addWidget(m_back);
    layout->addWidget(m_play);
    layout->addWidget(m_forward);
    layout->addWidget(m_slider, 1);
    layout->addWidget(m_label);
    layout->addWidget(m_speed);
    layout->addWidget(m_loop);
    m_timer->setInterval(16);
    connect(m_timer, &QTimer::timeout, this, &AnimationBar::tick);
    connect(m_play, &QPushButton::clicked, this, [this] { playing() ? pause() : play(); });
    connect(m_back, &QPushButton::clicked, this, [this] { pause(); setTime(m_time - m_step); });
    connect(m_forward, &QPushButton::clicked, this, [this] { pause(); setTime(m_time + m_step); });
    connect(m_slider, &QSlider::valueChanged, this, [this](int v) {
        if (!m_updating) setTime(m_duration * v / kSliderSteps);
    });
    setEnabled(false);
}

void AnimationBar::setDuration(double seconds, double step)
{
    pause();
    m_duration = std::max(0.0, seconds);
    m_step = step > 0 ? step : 0.02;
    setEnabled(m_duration > 0);
    setTime(0.0);
}

void AnimationBar::setTime(double seconds)
{
    m_time = std::clamp(seconds, 0.0, m_duration);
    m_updating = true;
    m_slider->setValue(m_duration > 0 ? int(std::lround(m_time / m_duration * kSliderSteps)) : 0);
    m_updating = false;
    m_label->setText(QString("%1 / %2 s").arg(m_time, 0, 'f', 2).arg(m_duration, 0, 'f', 2));
    emit timeChanged(m_time);
}

bool AnimationBar::playing() const { return m_timer->isActive(); }

void AnimationBar::play()
{
    if (m_duration <= 0) return;
    if (m_time >= m_duration) setTime(0.0);
    m_lastTick = QDateTime::currentMSecsSinceEpoch();
    m_timer->start();
    m_play->setIcon(style()->standardIcon(QStyle::SP_MediaPause));
}

void AnimationBar::pause()
{
    m_timer->stop();
    m_play->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
}

void AnimationBar::setLoop(bool loop) { m_loop->setChecked(loop); }

void AnimationBar::setSpeed(double factor)
{
    const int i = m_speed->findData(factor);
    if (i >= 0) m_speed->setCurrentIndex(i);
}

void AnimationBar::tick()
{
    const qint64 now = QDateTime::currentMSecsSinceEpoch();
    const double dt = double(now - m_lastTick) / 1000.0 * m_speed->currentData().toDouble();
    m_lastTick = now;
    double t = m_time + dt;
    if (t >= m_duration) {
        if (m_loop->isChecked()) t = std::fmod(t, m_duration);
        else {
            t = m_duration;
            pause();
        }
    }
    setTime(t);
}

}  // namespace sinergia::widgets
