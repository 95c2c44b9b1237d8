#pragma once

#include "core/synergy/likeness.h"

#include <string>
#include <vector>

namespace sinergia::synergy {

/// One case of a benchmark: task A solved with the PMDs of basis B.
struct TimeRow {
    std::string task;
    std::string basis;
    double likeness = 0.0;  ///< L(S_A, S_B)
    int q = 0;              ///< PMDs used
    double time = 0.0;      ///< mean planning time (any unit)
    double normalisedTime = 0.0;  ///< t-hat of eq. (8), filled by fitPlanningTime
    /// False for the full-space case ("none"): it has no likeness, so it only sets the
    /// task's time range for the normalisation.
    bool inFit = true;
};

/// t-hat = kappa0 + kappaL L + kappaQ q, fitted by least squares (seed 001, §VI-A, Fig. 7).
struct TimeFit {
    double kappa0 = 0.0, kappaL = 0.0, kappaQ = 0.0;
    double rSquared = 0.0;
    std::vector<TimeRow> rows;  ///< with normalised times
};

/// Reads a table with columns task, basis, q, time and optionally likeness; rows whose
/// basis is "none" or empty (full-space planning) only take part in the normalisation.
/// Without a likeness column, L is looked up in `likeness` (which must then be given).
/// @throws InputError naming the file, line and column.
std::vector<TimeRow> readTimeTable(const std::string& path, const LikenessMatrix* likeness = nullptr);

/// Normalises each task's times to [0, 1] over all its rows (eq. 8: t_Amin and t_Amax are the
/// task's fastest and slowest case, full space included; a task whose times are all equal gets
/// t-hat = 0) and fits the plane to the rows in the fit.
/// @throws InputError for fewer than 3 rows in the fit or a singular fit.
TimeFit fitPlanningTime(std::vector<TimeRow> rows);

void writeTimeFitJson(const std::string& path, const TimeFit& fit);

}  // namespace sinergia::synergy
