#include "core/motion/planning_levels.h"

#include "core/motion/arm_model.h"

#include <algorithm>
#include <cmath>

namespace sinergia::motion {

double fittsDuration(double distance, const HpsParameters& p)
{
    return p.fittsA + p.fittsB * std::log2(std::max(1.0, 2.0 * distance / p.targetWidth));
}

double distanceThreshold(double distance, const HpsParameters& p)
{
    return distance * p.wristTime / fittsDuration(distance, p);
}

double orientationThreshold(const HpsParameters& p) { return p.orientationWeight * p.orientationDifference; }

PlanningLevel planningLevel(const Eigen::Isometry3d& hand, const HpsGoal& goal, const HpsParameters& p)
{
    if (rotationAngle(hand.linear(), goal.pose.linear()) <= orientationThreshold(p)) return PlanningLevel::OrientationHold;
    if ((hand.translation() - goal.pose.translation()).norm() <= distanceThreshold(goal.initialDistance, p))
        return PlanningLevel::Grasping;
    return PlanningLevel::Reaching;
}

}  // namespace sinergia::motion
