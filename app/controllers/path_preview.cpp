#include "app/controllers/path_preview.h"

#include "app/controllers/plan_run.h"
#include "app/controllers/sector_overlay.h"
#include "core/model/kinematics.h"
#include "core/model/robot_model.h"
#include "core/scene/scene.h"
#include "core/trajectory/scene_limits.h"
#include "core/trajectory/time_optimal.h"
#include "widgets/plots/partition_plot.h"

#include <algorithm>
#include <cmath>

namespace sinergia::app {

std::vector<double> sampleAt(const trajectory::Trajectory& timed, double t)
{
    if (timed.positions.empty()) return {};
    const auto it = std::upper_bound(timed.times.begin(), timed.times.end(), t);
    if (it == timed.times.begin()) return {timed.positions.front().data(), timed.positions.front().data() + timed.positions.front().size()};
    if (it == timed.times.end()) return {timed.positions.back().data(), timed.positions.back().data() + timed.positions.back().size()};
    const size_t i = size_t(it - timed.times.begin());
    const double t0 = timed.times[i - 1], t1 = timed.times[i];
    const double s = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
    const Eigen::VectorXd q = (1 - s) * timed.positions[i - 1] + s * timed.positions[i];
    return {q.data(), q.data() + q.size()};
}

PathPreview makePathPreview(const scene::Scene& scene, const PlanRun& run, double period)
{
    PathPreview preview;
    if (run.path.waypoints.empty()) return preview;
    preview.timed = trajectory::timeParameterise(run.path, trajectory::sceneJointLimits(scene), period);
    preview.jointSeries.assign(preview.timed.jointNames.size(), {});
    for (size_t j = 0; j < preview.jointSeries.size(); ++j)
        for (const auto& q : preview.timed.positions) preview.jointSeries[j].push_back(q[Eigen::Index(j)]);

    // each robot's hand: its "tcp" link, or its last link
    const bool coloured = run.eta.size() + 1 == run.path.waypoints.size();
    std::vector<Eigen::Isometry3d> poses;
    for (const auto& robot : scene.robots()) {
        int tip = robot.model->linkIndex("tcp");
        if (tip < 0) tip = int(robot.model->links().size()) - 1;
        widgets::ViewTrace trace;
        // densify between waypoints so the trace follows the joint-space path's curve in Cartesian space
        for (size_t w = 0; w + 1 < run.path.waypoints.size(); ++w) {
            const Eigen::VectorXd& a = run.path.waypoints[w];
            const Eigen::VectorXd& b = run.path.waypoints[w + 1];
            const int steps = std::max(1, int(std::ceil((b - a).lpNorm<Eigen::Infinity>() / 0.05)));
            const QColor color = coloured ? plots::etaColor(run.eta[w]) : QColor(40, 110, 220);
            for (int k = (w == 0 ? 0 : 1); k <= steps; ++k) {
                const Eigen::VectorXd q = a + (b - a) * (double(k) / steps);
                model::computeLinkPoses(*robot.model, robot.base, q.data() + robot.dofOffset, poses);
                const Eigen::Vector3d p = poses[size_t(tip)].translation();
                trace.points.emplace_back(float(p.x()), float(p.y()), float(p.z()));
                trace.colors.push_back(color);
            }
        }
        preview.traces.push_back(std::move(trace));
    }
    // a mobile base's path on the floor
    widgets::ViewTrace base = basePathTrace(scene, run.path.waypoints);
    if (!base.points.empty()) preview.traces.push_back(std::move(base));
    return preview;
}

}  // namespace sinergia::app
