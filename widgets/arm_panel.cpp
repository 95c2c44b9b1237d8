#include "widgets/arm_panel.h"

#include "widgets/animation_bar.h"
#include "widgets/plot_widget.h"
#include "widgets/plots/arm_plots.h"
#include "widgets/scene_view.h"

#include <QComboBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QResizeEvent>
#include <QSpinBox>
#include <QSplitter>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace sinergia::widgets {
namespace {

constexpr int kMethodViews = 4;  // IHMP, CMMP, TPE, LNA; then side by side, one after another
// seen from behind the arm and to its right, a little above the shoulder: the wall ahead
constexpr float kViewYaw = 215.f, kViewPitch = 18.f;

size_t frameAt(const std::vector<double>& times, double t)
{
    if (times.empty()) return 0;
    const auto it = std::upper_bound(times.begin(), times.end(), t + 1e-9);
    return it == times.begin() ? 0 : size_t(it - times.begin()) - 1;
}

// the hand's trail up to frame k, in one colour
ViewTrace trail(const std::vector<QVector3D>& hands, size_t k, const QColor& colour)
{
    ViewTrace t;
    for (size_t i = 0; i <= k && i < hands.size(); ++i) {
        t.points.push_back(hands[i]);
        t.colors.push_back(colour);
    }
    return t;
}

QSpinBox* spin(int lo, int hi, int value, const QString& tip)
{
    auto* s = new QSpinBox;
    s->setRange(lo, hi);
    s->setValue(value);
    s->setToolTip(tip);
    return s;
}

}  // namespace

ArmPanel::ArmPanel(QWidget* parent) : QWidget(parent)
{
    // the view side: what to show, the 3-D view, the animation, the decision of the frame
    auto* viewSide = new QWidget;
    auto* viewLayout = new QVBoxLayout(viewSide);
    viewLayout->setContentsMargins(0, 0, 0, 0);
    auto* choose = new QHBoxLayout;
    m_viewChoice = new QComboBox;
    m_viewChoice->setObjectName("armViewChoice");
    for (const char* m : {"IHMP", "CMMP", "TPE", "LNA"}) m_viewChoice->addItem(tr("%1 with the subject").arg(m));
    m_viewChoice->addItem(tr("All side by side"));
    m_viewChoice->addItem(tr("One after another"));
    m_subject = new QComboBox;
    m_subject->setObjectName("armSubject");
    m_subject->setToolTip(tr("The virtual subject whose trial is replayed"));
    choose->addWidget(new QLabel(tr("Show")));
    choose->addWidget(m_viewChoice, 1);
    choose->addWidget(new QLabel(tr("Subject")));
    choose->addWidget(m_subject, 1);
    viewLayout->addLayout(choose);
    m_view = new SceneView;
    m_view->setObjectName("armView");
    m_view->setMinimumSize(320, 260);
    viewLayout->addWidget(m_view, 1);
    m_animation = new AnimationBar;
    viewLayout->addWidget(m_animation);
    m_decisionLabel = new QLabel(tr("Train the methods to replay a trial"));
    m_decisionLabel->setObjectName("armDecision");
    m_decisionLabel->setWordWrap(true);
    m_decisionLabel->setMinimumHeight(36);
    viewLayout->addWidget(m_decisionLabel);

    // the work side: scene, training, model files, status, the figures
    auto* workSide = new QWidget;
    auto* workLayout = new QVBoxLayout(workSide);
    workLayout->setContentsMargins(0, 0, 0, 0);
    auto* sceneRow = new QHBoxLayout;
    m_sceneLabel = new QLabel(tr("no arm scene"));
    m_sceneLabel->setWordWrap(true);
    m_open = new QPushButton(tr("Open arm scene…"));
    sceneRow->addWidget(m_sceneLabel, 1);
    sceneRow->addWidget(m_open);
    workLayout->addLayout(sceneRow);
    auto* training = new QGroupBox(tr("Virtual human and training"));
    auto* form = new QGridLayout(training);
    m_subjects = spin(1, 20, 5, tr("Virtual subjects (S6.12)"));
    m_trials = spin(1, 20, 5, tr("Circle trials per subject"));
    m_heldOut = spin(0, 20, 1, tr("The trial left out of training and replayed (0: train on all, replay trial 1)"));
    m_seed = spin(0, 1000000, 1, tr("Seeds the subjects and the network"));
    m_epochs = spin(1, 100000, 5000, tr("Most epochs of the coupling network (early stopping on the validation split)"));
    m_epochs->setSingleStep(500);
    form->addWidget(new QLabel(tr("subjects")), 0, 0);
    form->addWidget(m_subjects, 0, 1);
    form->addWidget(new QLabel(tr("trials")), 0, 2);
    form->addWidget(m_trials, 0, 3);
    form->addWidget(new QLabel(tr("held out")), 0, 4);
    form->addWidget(m_heldOut, 0, 5);
    form->addWidget(new QLabel(tr("seed")), 1, 0);
    form->addWidget(m_seed, 1, 1);
    form->addWidget(new QLabel(tr("epochs")), 1, 2);
    form->addWidget(m_epochs, 1, 3);
    workLayout->addWidget(training);
    auto* buttons = new QHBoxLayout;
    m_train = new QPushButton(tr("Train and compute"));
    m_train->setObjectName("armTrain");
    m_train->setToolTip(tr("Records the virtual subjects, trains IHMP's and CMMP's models on every trial but the held-out "
                           "one, and solves that trial with IHMP, CMMP, TPE and LNA"));
    m_cancel = new QPushButton(tr("Cancel"));
    m_cancel->setObjectName("armCancel");
    m_cancel->setEnabled(false);
    m_saveModel = new QPushButton(tr("Save model…"));
    m_saveModel->setEnabled(false);
    m_loadModel = new QPushButton(tr("Load model…"));
    buttons->addWidget(m_train);
    buttons->addWidget(m_cancel);
    buttons->addStretch(1);
    buttons->addWidget(m_saveModel);
    buttons->addWidget(m_loadModel);
    workLayout->addLayout(buttons);
    m_progress = new QProgressBar;
    m_progress->setTextVisible(true);
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_progress->setFormat(tr("idle"));
    workLayout->addWidget(m_progress);
    m_status = new QLabel;
    m_status->setObjectName("armStatus");
    m_status->setWordWrap(true);
    workLayout->addWidget(m_status);
    m_similarity = new PlotWidget;
    m_similarity->setObjectName("armSimilarityPlot");
    m_similarity->setMinimumSize(300, 150);
    m_similarity->setPlaceholder(tr("The similarity S of each method to the subject appears here after training"));
    workLayout->addWidget(m_similarity, 3);
    m_decisions = new PlotWidget;
    m_decisions->setObjectName("armDecisionPlot");
    m_decisions->setMinimumSize(300, 100);
    m_decisions->setPlaceholder(tr("IHMP's planning level and the primitives IHMP and CMMP choose per frame"));
    workLayout->addWidget(m_decisions, 2);

    m_splitter = new QSplitter(Qt::Vertical);
    m_splitter->addWidget(viewSide);
    m_splitter->addWidget(workSide);
    m_splitter->setStretchFactor(0, 3);
    m_splitter->setStretchFactor(1, 2);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_splitter);

    connect(m_open, &QPushButton::clicked, this, &ArmPanel::openRequested);
    connect(m_train, &QPushButton::clicked, this, &ArmPanel::trainRequested);
    connect(m_cancel, &QPushButton::clicked, this, &ArmPanel::cancelRequested);
    connect(m_saveModel, &QPushButton::clicked, this, &ArmPanel::saveModelRequested);
    connect(m_loadModel, &QPushButton::clicked, this, &ArmPanel::loadModelRequested);
    connect(m_subject, qOverload<int>(&QComboBox::activated), this, &ArmPanel::subjectChosen);
    connect(m_trials, qOverload<int>(&QSpinBox::valueChanged), this, [this](int n) { m_heldOut->setMaximum(n); });
    connect(m_viewChoice, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
        if (i < kMethodViews) setView(Mode::Single, i);
        else setView(i == kMethodViews ? Mode::SideBySide : Mode::OneAfterAnother, m_method);
    });
    connect(m_animation, &AnimationBar::timeChanged, this, &ArmPanel::showTime);
}

void ArmPanel::resizeEvent(QResizeEvent* event)
{
    // wide (a floating or large dock): the view beside the figures; narrow: above them
    m_splitter->setOrientation(event->size().width() > 1.2 * event->size().height() ? Qt::Horizontal : Qt::Vertical);
    QWidget::resizeEvent(event);
}

void ArmPanel::setSceneDisplay(const ArmSceneDisplay& display)
{
    m_display = display;
    m_sceneLabel->setText(tr("<b>%1</b><br>%2").arg(display.name, display.path));
    m_rowShown = !m_rowShown;  // force the view to take the new scene
    applyView();
}

void ArmPanel::setPlayback(std::shared_ptr<const ArmPlayback> playback)
{
    m_playback = std::move(playback);
    m_saveModel->setEnabled(bool(m_playback));
    m_rowShown = !m_rowShown;
    applyView();
}

void ArmPanel::setSubjects(const QStringList& names, int current)
{
    m_subject->clear();
    m_subject->addItems(names);
    m_subject->setCurrentIndex(std::clamp(current, 0, std::max(0, int(names.size()) - 1)));
}

int ArmPanel::subject() const { return std::max(0, m_subject->currentIndex()); }

ArmTrainSettings ArmPanel::settings() const
{
    ArmTrainSettings s;
    s.subjects = m_subjects->value();
    s.trials = m_trials->value();
    s.heldOutTrial = std::min(m_heldOut->value(), s.trials);
    s.seed = m_seed->value();
    s.epochs = m_epochs->value();
    return s;
}

void ArmPanel::setSettings(const ArmTrainSettings& s)
{
    m_subjects->setValue(s.subjects);
    m_trials->setValue(s.trials);
    m_heldOut->setValue(s.heldOutTrial);
    m_seed->setValue(s.seed);
    m_epochs->setValue(s.epochs);
}

void ArmPanel::setBusy(bool busy)
{
    m_train->setEnabled(!busy);
    m_open->setEnabled(!busy);
    m_loadModel->setEnabled(!busy);
    m_saveModel->setEnabled(!busy && m_playback);
    m_subject->setEnabled(!busy);
    m_cancel->setEnabled(busy);
    if (!busy) {
        m_progress->setRange(0, 1);
        m_progress->setValue(0);
        m_progress->setFormat(tr("idle"));
    }
}

void ArmPanel::showProgress(int done, int total, const QString& text)
{
    m_progress->setRange(0, std::max(total, 0));
    m_progress->setValue(std::clamp(done, 0, std::max(total, 0)));
    m_progress->setFormat(total > 0 ? tr("%1 (%p%)").arg(text) : text);
}

void ArmPanel::showStatus(const QString& text) { m_status->setText(text); }

void ArmPanel::setView(Mode mode, int method)
{
    m_mode = mode;
    m_method = std::clamp(method, 0, kMethodViews - 1);
    const int index = mode == Mode::Single ? m_method : mode == Mode::SideBySide ? kMethodViews : kMethodViews + 1;
    if (m_viewChoice->currentIndex() != index) {
        m_viewChoice->blockSignals(true);
        m_viewChoice->setCurrentIndex(index);
        m_viewChoice->blockSignals(false);
    }
    applyView();
}

double ArmPanel::segmentDuration() const
{
    return m_playback && !m_playback->times.empty() ? m_playback->times.back() : 0.0;
}

int ArmPanel::activeMethod() const
{
    if (m_mode == Mode::SideBySide) return -1;
    if (m_mode == Mode::Single) return m_method;
    const double d = segmentDuration();
    const int methods = m_playback ? int(m_playback->methods.size()) : kMethodViews;
    return d > 0 ? std::clamp(int(std::floor(m_animation->time() / d)), 0, std::max(0, methods - 1)) : 0;
}

void ArmPanel::applyView()
{
    // the scene of the mode: a row of arms side by side, else the arm alone
    const bool row = m_mode == Mode::SideBySide;
    if (row != m_rowShown) {
        m_view->setScene(row ? m_display.row : m_display.single);
        m_view->setViewAngles(kViewYaw, kViewPitch);
        m_rowShown = row;
    }
    const double d = segmentDuration();
    const double total = m_mode == Mode::OneAfterAnother && m_playback ? d * double(m_playback->methods.size()) : d;
    const double keep = m_animation->time();
    m_animation->setDuration(total, 0.01);
    m_animation->setTime(std::min(keep, total));
    showTime(m_animation->time());
}

void ArmPanel::showTime(double t)
{
    const bool row = m_mode == Mode::SideBySide;
    if (!m_playback || m_playback->times.empty()) {
        // the arm hanging before the wall, and the circle
        const size_t arms = row ? m_display.rowArms.size() : 1;
        std::vector<double> q;
        for (size_t a = 0; a < arms; ++a) q.insert(q.end(), m_display.hanging.begin(), m_display.hanging.end());
        m_view->setConfiguration(q);
        m_view->setGhost(SceneView::Ghost::Start, {}, false);
        m_view->setTraces(row ? m_display.rowCircle : m_display.singleCircle);
        return;
    }
    const ArmPlayback& p = *m_playback;
    const int active = activeMethod();
    const double local = m_mode == Mode::OneAfterAnother ? t - double(active) * segmentDuration() : t;
    const size_t k = frameAt(p.times, local);

    std::vector<ViewTrace> traces = row ? p.rowTargets : p.singleTargets;
    if (row) {
        std::vector<double> q = p.human[k];
        for (const auto& m : p.joints) q.insert(q.end(), m[k].begin(), m[k].end());
        m_view->setConfiguration(q);
        m_view->setGhost(SceneView::Ghost::Start, {}, false);
        for (size_t a = 0; a < p.rowHands.size(); ++a)
            traces.push_back(trail(p.rowHands[a], k, a == 0 ? QColor(40, 40, 40) : plots::methodColour(a - 1)));
    } else {
        m_view->setConfiguration(p.joints[size_t(active)][k]);
        m_view->setGhost(SceneView::Ghost::Start, p.human[k], true);
        traces.push_back(trail(p.singleHands[size_t(active)], k, plots::methodColour(size_t(active))));
    }
    m_view->setTraces(std::move(traces));

    // the decision of the frame, and S
    auto decision = [&](size_t m) {
        const int level = p.levels[m][k], primitive = p.primitives[m][k];
        QString text = QString::fromStdString(p.methods[m]) + ": ";
        if (level > 0 && size_t(level - 1) < p.levelNames.size())
            text += tr("level %1, ").arg(QString::fromStdString(p.levelNames[size_t(level - 1)]));
        text += primitive >= 0 ? tr("primitive %1").arg(QString::fromStdString(p.primitiveNames[size_t(primitive)]))
                               : tr("no primitives");
        return text + tr(", S = %1").arg(p.similarity[m][k], 0, 'f', 3);
    };
    QString text = tr("%1 · t = %2 s · frame %3 of %4<br>").arg(p.title).arg(p.times[k], 0, 'f', 2).arg(k + 1).arg(p.times.size());
    if (active >= 0) text += "<b>" + decision(size_t(active)) + "</b>";
    else {
        QStringList parts;
        for (size_t m = 0; m < p.methods.size(); ++m) parts << decision(m);
        text += parts.join(" · ");
    }
    m_decisionLabel->setText(text);

    const double cursor = p.times[k];
    m_similarity->setPainter([playback = m_playback, cursor, active](QPaintDevice& d) {
        plots::paintSimilarityOverTime(d, playback->title, playback->times, playback->similarity, playback->methods, cursor, active);
    });
    m_decisions->setPainter([playback = m_playback, cursor](QPaintDevice& d) {
        // rows: IHMP's level, then the primitive of each method that has decisions
        std::vector<std::string> labels, names;
        std::vector<std::vector<int>> rows;
        const int levels = int(playback->levelNames.size());
        for (const auto& l : playback->levelNames) names.push_back(l);
        for (const auto& n : playback->primitiveNames) names.push_back(n);
        for (size_t m = 0; m < playback->methods.size(); ++m) {
            const auto& ls = playback->levels[m];
            if (std::any_of(ls.begin(), ls.end(), [](int l) { return l > 0; })) {
                labels.push_back(playback->methods[m] + " level");
                rows.emplace_back();
                for (int l : ls) rows.back().push_back(l > 0 ? l - 1 : -1);
            }
            const auto& ps = playback->primitives[m];
            if (std::any_of(ps.begin(), ps.end(), [](int x) { return x >= 0; })) {
                labels.push_back(playback->methods[m] + " primitive");
                rows.emplace_back();
                for (int x : ps) rows.back().push_back(x >= 0 ? levels + x : -1);
            }
        }
        plots::paintCategoryStrips(d, QObject::tr("Planning level and movement primitive per frame"), playback->times, labels, rows,
                                   names, cursor);
    });
}

}  // namespace sinergia::widgets
