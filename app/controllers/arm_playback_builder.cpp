#include "app/controllers/arm_playback_builder.h"

#include "core/motion/movement_primitives.h"
#include "core/scene/scene.h"
#include "widgets/plots/arm_plots.h"

#include <cmath>

namespace sinergia::app {
namespace {

constexpr double kPi = 3.14159265358979323846;
const QColor kCircleColour(150, 30, 90);
const QColor kTargetColour(205, 120, 160);

Eigen::Vector4f rgba(const QColor& c) { return {float(c.redF()), float(c.greenF()), float(c.blueF()), 1.0f}; }

QVector3D toQt(const Eigen::Vector3d& p) { return QVector3D(float(p.x()), float(p.y()), float(p.z())); }

std::vector<double> toStd(const motion::ArmVector& q) { return std::vector<double>(q.data(), q.data() + motion::kArmDof); }

// a polyline in the arm frame, drawn for every arm of a display scene
std::vector<widgets::ViewTrace> traces(const motion::ArmDisplayScene& display, const std::vector<Eigen::Vector3d>& points,
                                       const QColor& colour)
{
    std::vector<widgets::ViewTrace> all;
    for (size_t a = 0; a < display.placements.size(); ++a) {
        widgets::ViewTrace t;
        for (const auto& p : points) {
            t.points.push_back(toQt(display.toWorld(a, p)));
            t.colors.push_back(colour);
        }
        all.push_back(std::move(t));
    }
    return all;
}

}  // namespace

ArmViews makeArmViews(const motion::ArmScene& scene)
{
    std::vector<motion::ArmDisplayArm> row = {{"human", Eigen::Vector4f(0.30f, 0.30f, 0.33f, 1.0f)}};
    for (size_t m = 0; m < experiments::kHumanLikeIkMethods.size(); ++m)
        row.push_back({experiments::kHumanLikeIkMethods[m], rgba(plots::methodColour(m))});
    return {motion::makeArmDisplayScene(scene, {{"arm", Eigen::Vector4f(0.72f, 0.74f, 0.80f, 1.0f)}}),
            motion::makeArmDisplayScene(scene, row)};
}

widgets::ArmSceneDisplay makeArmSceneDisplay(const motion::ArmScene& scene, const ArmViews& views)
{
    widgets::ArmSceneDisplay d;
    d.name = QString::fromStdString(scene.name);
    d.path = QString::fromStdString(scene.path);
    d.single = views.single.scene;
    d.row = views.row.scene;
    for (const auto& r : views.row.scene->robots()) d.rowArms.push_back(r.name);
    d.hanging = toStd(scene.hanging);
    // the circle on the wall, a hair in front of it
    std::vector<Eigen::Vector3d> circle;
    for (int i = 0; i <= 96; ++i) {
        const double a = 2.0 * kPi * i / 96.0;
        circle.push_back(scene.circle.centre + Eigen::Vector3d(-0.004, scene.circle.radius * std::cos(a), scene.circle.radius * std::sin(a)));
    }
    d.singleCircle = traces(views.single, circle, kCircleColour);
    d.rowCircle = traces(views.row, circle, kCircleColour);
    return d;
}

widgets::ArmPlayback makeArmPlayback(const motion::ArmScene& scene, const ArmViews& views, const motion::HumanTrial& trial,
                                     const std::vector<experiments::StudyRun>& runs, const std::string& title)
{
    const motion::ArmModel& arm = scene.model;
    widgets::ArmPlayback p;
    p.title = QString::fromStdString(title);
    for (const auto& t : trial.targets) p.times.push_back(t.time);
    p.methods = experiments::kHumanLikeIkMethods;
    for (motion::Primitive x : motion::kPrimitives) p.primitiveNames.push_back(motion::primitiveName(x));
    // the levels of the hierarchical planning strategy (seed 002 S2.2.2) by their role
    const char* roles[] = {"reaching", "grasping", "orientation hold"};
    for (int l = 1; l <= motion::kLevelCount; ++l)
        p.levelNames.push_back(std::string(motion::levelName(motion::PlanningLevel(l))) + " " + roles[l - 1]);
    std::vector<Eigen::Vector3d> human;
    for (const auto& q : trial.joints) {
        p.human.push_back(toStd(q));
        human.push_back(arm.toolPose(q).translation());
    }
    std::vector<Eigen::Vector3d> targets;
    for (const auto& t : trial.targets) targets.push_back(t.pose.translation());
    p.singleTargets = traces(views.single, targets, kTargetColour);
    p.rowTargets = traces(views.row, targets, kTargetColour);
    p.rowHands.emplace_back();
    for (const auto& h : human) p.rowHands.back().push_back(toQt(views.row.toWorld(0, h)));
    for (size_t m = 0; m < runs.size(); ++m) {
        const auto& frames = runs[m].result.frames;
        p.joints.emplace_back();
        p.levels.emplace_back();
        p.primitives.emplace_back();
        p.singleHands.emplace_back();
        p.rowHands.emplace_back();
        double sum = 0.0;
        for (const auto& f : frames) {
            p.joints.back().push_back(toStd(f.q));
            p.levels.back().push_back(f.level);
            p.primitives.back().push_back(f.primitive);
            const Eigen::Vector3d hand = arm.toolPose(f.q).translation();
            p.singleHands.back().push_back(toQt(views.single.toWorld(0, hand)));
            p.rowHands.back().push_back(toQt(views.row.toWorld(m + 1, hand)));
        }
        p.similarity.push_back(runs[m].similarity);
        for (double s : runs[m].similarity) sum += s;
        p.meanSimilarity.push_back(runs[m].similarity.empty() ? 0.0 : sum / double(runs[m].similarity.size()));
    }
    return p;
}

}  // namespace sinergia::app
