#pragma once

#include "core/common/json_file.h"
#include "core/common/statistics.h"

#include <nlohmann/json.hpp>

namespace sinergia::experiments {

/// What every study's case reports over its solved runs, as the seeds' tables have them.
struct RunFigures {
    Spread time;        ///< [s]
    Spread iterations;  ///< samples drawn
    Spread checks;      ///< collision checks
    Spread length;      ///< [rad]
};

/// `median_` and `mean_` of time_s, iterations, collision_checks and length_rad, as summary.json has them.
inline void putRunFigures(nlohmann::json& object, const RunFigures& f)
{
    putSpread(object, "time_s", f.time);
    putSpread(object, "iterations", f.iterations);
    putSpread(object, "collision_checks", f.checks);
    putSpread(object, "length_rad", f.length);
}

}  // namespace sinergia::experiments
