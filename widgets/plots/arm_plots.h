#pragma once

#include <QColor>
#include <QPaintDevice>
#include <QString>

#include <string>
#include <vector>

namespace sinergia::plots {

/// The colour of the i-th compared method in the arm figures and the arm workspace's 3-D view
/// (IHMP blue, CMMP red, TPE green, LNA orange, as in paintLineChart).
QColor methodColour(size_t index);

/// The similarity S of each method over the motion (seed 002 Fig. 11, live): series[m][k] at
/// times[k] [s], y from the lowest value to 1, a dashed cursor at `cursor` [s] (< 0: none) with
/// each method's value there in the legend; `active` (>= 0) draws that method thicker and the
/// others paler.
void paintSimilarityOverTime(QPaintDevice& device, const QString& title, const std::vector<double>& times,
                             const std::vector<std::vector<double>>& series, const std::vector<std::string>& names,
                             double cursor, int active = -1);

/// Categorical values over time, one strip per row (the planning level and the movement primitive
/// each method chose per frame): rows[r][k] is the category of frame k at times[k] (-1: none),
/// coloured by category, with the categories' names as a legend below and a cursor at `cursor` [s].
void paintCategoryStrips(QPaintDevice& device, const QString& title, const std::vector<double>& times,
                         const std::vector<std::string>& rowLabels, const std::vector<std::vector<int>>& rows,
                         const std::vector<std::string>& categoryNames, double cursor);

}  // namespace sinergia::plots
