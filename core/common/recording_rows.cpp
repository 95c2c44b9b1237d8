#include "core/common/recording_rows.h"

#include <cmath>

namespace sinergia {

Eigen::Quaterniond unitQuaternion(double w, double x, double y, double z, const std::string& path, int line, const std::string& field)
{
    const Eigen::Quaterniond q(w, x, y, z);
    if (!(std::abs(q.norm() - 1.0) <= 1e-3))
        throw InputError(path, line, field, "not a unit quaternion (norm " + std::to_string(q.norm()) + ")");
    return q.normalized();
}

}  // namespace sinergia
