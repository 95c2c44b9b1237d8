#include "core/base/target_layout.h"

#include "core/common/error.h"

#include <cmath>

namespace sinergia::base {

synergy::PolarFrame TargetLayout::frame(double thetaT) const
{
    synergy::PolarFrame f;
    f.azimuth = wrapAngle(M_PI + thetaT);
    return f;
}

BasePose TargetLayout::standPose(double thetaT) const
{
    double x = 0, y = 0;
    frame(thetaT).point(standDistance, 0.0, x, y);
    return {x, y, wrapAngle(thetaT)};
}

Eigen::Vector3d TargetLayout::pedestalTop(double thetaT, int side, double height) const
{
    const double a = M_PI + thetaT;
    const Eigen::Vector2d outward(std::cos(a), std::sin(a));
    const Eigen::Vector2d facing = -outward;
    const Eigen::Vector2d left(-facing.y(), facing.x());
    const Eigen::Vector2d p = tableRadius * outward + (side == 0 ? 1.0 : -1.0) * pedestalOffset * left;
    return {p.x(), p.y(), height};
}

Eigen::Vector3d TargetLayout::cylinderCentre(double thetaT, int side, double height) const
{
    return pedestalTop(thetaT, side, height) + Eigen::Vector3d(0, 0, 0.5 * cylinderLength);
}

std::shared_ptr<const scene::Scene> TargetLayout::placeTargets(const scene::Scene& scene, double thetaT, double heightLeft,
                                                               double heightRight) const
{
    scene::Scene::Description d;
    d.name = scene.name();
    d.sourcePath = scene.sourcePath();
    d.robots = scene.robots();
    d.obstacles = scene.obstacles();
    d.objects = scene.objects();
    d.allowedCollisions = scene.allowedCollisions();
    d.configurations = scene.namedConfigurations();
    d.tasks = scene.tasks();
    d.motionResolution = scene.motionResolution();
    d.velocityPartitionPath = scene.velocityPartitionPath();
    const double heights[2] = {heightLeft, heightRight};
    for (int side = 0; side < 2; ++side) {
        const std::string prefix = side == 0 ? "left_" : "right_";
        bool pedestal = false, cylinder = false;
        for (auto& body : d.obstacles)
            if (body.name == prefix + "pedestal") {
                const Eigen::Vector3d top = pedestalTop(thetaT, side, heights[side]);
                body.shape.shape.length = heights[side];
                body.shape.shape.radius = pedestalRadius;
                body.shape.origin = Eigen::Isometry3d::Identity();
                body.shape.origin.translation() = Eigen::Vector3d(top.x(), top.y(), 0.5 * heights[side]);
                pedestal = true;
            }
        for (auto& body : d.objects)
            if (body.name == prefix + "cylinder") {
                body.shape.shape.length = cylinderLength;
                body.shape.shape.radius = cylinderRadius;
                body.shape.origin = Eigen::Isometry3d::Identity();
                body.shape.origin.translation() = cylinderCentre(thetaT, side, heights[side]);
                cylinder = true;
            }
        if (!pedestal || !cylinder)
            throw InputError(scene.sourcePath(), 0, prefix + (pedestal ? "cylinder" : "pedestal"),
                             "the mobile-base scene needs the obstacles left_pedestal, right_pedestal and the objects left_cylinder, right_cylinder");
    }
    return std::make_shared<const scene::Scene>(std::move(d));
}

}  // namespace sinergia::base
