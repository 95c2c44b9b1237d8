#pragma once

#include <QPaintDevice>
#include <QPointF>
#include <QSize>

#include <string>
#include <utility>

namespace sinergia::synergy {
struct SynergyBasis;
struct LikenessMatrix;
struct TaskMap;
struct TimeFit;
}  // namespace sinergia::synergy

namespace sinergia::plots {

/// Variance per PMD (bars), accumulated variance (line), the 1 - beta line and q (seed 001, Fig. 5).
void plotVarianceSpectrum(const synergy::SynergyBasis& basis, const std::string& path);
/// The likeness matrix as a heatmap with the values in the cells and the task names (Table III).
void plotLikenessHeatmap(const synergy::LikenessMatrix& matrix, const std::string& path);
/// The 2-D task map with labels, families coloured, origin marked (Fig. 6).
void plotTaskMap(const synergy::TaskMap& map, const std::string& path);
/// t-hat against L for each q, with the fitted plane's lines t-hat = k0 + kL L + kq q (Fig. 7).
void plotTimeFit(const synergy::TimeFit& fit, const std::string& path);

/// The same figures painted on any device (an image, a widget), filling it.
void paintVarianceSpectrum(QPaintDevice& device, const synergy::SynergyBasis& basis);
void paintLikenessHeatmap(QPaintDevice& device, const synergy::LikenessMatrix& matrix);
void paintTaskMap(QPaintDevice& device, const synergy::TaskMap& map);
/// The task map's 3-D points in an oblique projection, with their coordinates.
void paintTaskMap3d(QPaintDevice& device, const synergy::TaskMap& map);
void paintTimeFit(QPaintDevice& device, const synergy::TimeFit& fit);

/// The heatmap's layout on a device of `size` for n tasks: the cell (row, column) under a point, or (-1, -1).
QSize heatmapCellSize(QSize size, int n);
QPointF heatmapOrigin();
std::pair<int, int> heatmapCellAt(QSize size, int n, QPointF point);

}  // namespace sinergia::plots
