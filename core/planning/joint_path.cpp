#include "core/planning/joint_path.h"

namespace sinergia::planning {

double JointPath::lengthL1() const
{
    double length = 0.0;
    for (size_t i = 1; i < waypoints.size(); ++i) length += (waypoints[i] - waypoints[i - 1]).cwiseAbs().sum();
    return length;
}

}  // namespace sinergia::planning
