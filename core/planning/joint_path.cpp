#include "core/planning/joint_path.h"

#include "core/common/input_limits.h"

namespace sinergia::planning {

double JointPath::lengthL1() const
{
    double length = 0.0;
    for (size_t i = 1; i < waypoints.size(); ++i) length += (waypoints[i] - waypoints[i - 1]).cwiseAbs().sum();
    return length;
}

std::uint64_t JointPath::checkedStates(double resolution) const
{
    std::uint64_t states = 0;
    for (size_t i = 1; i < waypoints.size(); ++i) states += std::uint64_t(motionSteps((waypoints[i] - waypoints[i - 1]).cwiseAbs().maxCoeff(), resolution));
    return states;
}

}  // namespace sinergia::planning
