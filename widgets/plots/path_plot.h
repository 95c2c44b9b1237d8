#pragma once

#include <QPaintDevice>
#include <QString>

#include <string>
#include <vector>

namespace sinergia::plots {

/// Joint values over time: one line per joint, a vertical time cursor (`cursor` < 0: none).
/// `values[j]` holds joint j at `times` [s]; values in the unit named by `unit`.
void paintJointPlot(QPaintDevice& device, const std::vector<double>& times, const std::vector<std::vector<double>>& values,
                    const std::vector<std::string>& names, const QString& unit, double cursor);

}  // namespace sinergia::plots
