#pragma once

#include "core/common/error.h"

#include <Eigen/Geometry>

#include <map>
#include <string>

namespace sinergia {

/// The rules every recording's rows keep, whatever the device (wrist trackers, markers, glove).

/// The orientation (w, x, y, z) of a row, normalised.
/// @throws InputError naming the file, line and field when its norm is off 1 by more than 1e-3.
Eigen::Quaterniond unitQuaternion(double w, double x, double y, double z, const std::string& path, int line, const std::string& field);

/// The last time of each run of a recording (a run keyed by operator, execution, ...): a row's
/// time may not go back within its run.
template <class Key>
class RunClock {
public:
    /// @throws InputError naming the file and line ("time") when `time` is before the run's last.
    void advance(const Key& run, double time, const std::string& path, int line, const std::string& runName)
    {
        if (auto it = m_last.find(run); it != m_last.end() && time < it->second)
            throw InputError(path, line, "time", "goes backwards within " + runName);
        m_last[run] = time;
    }

private:
    std::map<Key, double> m_last;
};

}  // namespace sinergia
