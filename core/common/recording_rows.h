#pragma once

#include "core/common/error.h"

#include <Eigen/Geometry>

#include <limits>
#include <map>
#include <string>

namespace sinergia {

/// The rules every recording's rows keep, whatever the device (wrist trackers, markers, glove).

/// The orientation (w, x, y, z) of a row, normalised.
/// @throws InputError naming the file, line and field when its norm is off 1 by more than 1e-3.
Eigen::Quaterniond unitQuaternion(double w, double x, double y, double z, const std::string& path, int line, const std::string& field);

/// The last time of each run of a recording (a run keyed by operator, execution, ...): a row's
/// time may not go back within its run, nor (with a `maxGap`) jump further ahead than it.
template <class Key>
class RunClock {
public:
    /// @param maxGap  [s] the longest step between two rows of one run (a device's dropout; a
    ///                larger one is two runs in one, which resampling would fill with invented rows)
    explicit RunClock(double maxGap = std::numeric_limits<double>::infinity()) : m_maxGap(maxGap) {}

    /// @throws InputError naming the file and line ("time") when `time` is before the run's last,
    ///         or more than maxGap after it.
    void advance(const Key& run, double time, const std::string& path, int line, const std::string& runName)
    {
        if (auto it = m_last.find(run); it != m_last.end()) {
            if (time < it->second) throw InputError(path, line, "time", "goes backwards within " + runName);
            if (time - it->second > m_maxGap)
                throw InputError(path, line, "time",
                                 "jumps " + std::to_string(time - it->second) + " s after the previous row of " + runName +
                                     " (rows of one run are at most " + std::to_string(m_maxGap) + " s apart: number a new run otherwise)");
        }
        m_last[run] = time;
    }

private:
    double m_maxGap;
    std::map<Key, double> m_last;
};

}  // namespace sinergia
