#pragma once

#include <QColor>
#include <QPaintDevice>

#include <utility>
#include <vector>

namespace sinergia::synergy {
struct SectorPartition;
}

namespace sinergia::plots {

/// The annular sectors of a mobile base's partition on the floor (world x, y [m]; seed 000,
/// "Synergies"): each sector filled by the mean likeness to its neighbours (dark blue: unlike
/// its neighbours, light yellow: like them) and labelled with its sample density [samples/m^2]
/// and p; the table as a circle of `tableRadius` [m]; `samples` (floor points [m], e.g. a subset
/// of the demonstrations' base positions) as grey dots; `path` (floor points) as a line.
void paintSectorPartition(QPaintDevice& device, const synergy::SectorPartition& partition, double tableRadius,
                          const std::vector<std::pair<double, double>>& samples,
                          const std::vector<std::pair<double, double>>& path = {});

/// The neighbour-likeness colour scale: L = 0 dark blue to L = 1 light yellow (log scale below 1e-3).
QColor sectorLikenessColor(double likeness);

}  // namespace sinergia::plots
