#pragma once

#include <QPaintDevice>
#include <QString>

#include <string>
#include <vector>

namespace sinergia::plots {

/// Lines over a common x: series[i][k] at x[k], one colour per series with a legend beside the
/// plot (seed 002 Fig. 11: the similarity of each method over the motion, or one joint's curve of
/// each method against the human). A series named "human" is drawn black and thicker.
void paintLineChart(QPaintDevice& device, const QString& title, const std::vector<double>& x,
                    const std::vector<std::vector<double>>& series, const std::vector<std::string>& names,
                    const QString& xLabel, const QString& yLabel);

/// Grouped bars with standard-deviation whiskers (seed 002 Fig. 10: the similarity per subject):
/// means[s][g] and sds[s][g] for series s (a method) in group g (a subject), y from yMin to yMax.
void paintGroupedBars(QPaintDevice& device, const QString& title, const std::vector<std::string>& groups,
                      const std::vector<std::string>& series, const std::vector<std::vector<double>>& means,
                      const std::vector<std::vector<double>>& sds, const QString& yLabel, double yMin, double yMax);

}  // namespace sinergia::plots
