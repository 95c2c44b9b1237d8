#pragma once

#include "core/synergy/sector_partition.h"
#include "widgets/scene_view.h"

#include <QString>

#include <memory>
#include <string>
#include <vector>

namespace sinergia::scene {
class Scene;
}

namespace sinergia::app {

/// What the window shows of a mobile base's annular-sector partition (seed 000, "Including
/// base movements"): the sectors' outlines on the floor, coloured by their likeness to their
/// neighbours, and the sector a configuration's base is in.
struct SectorOverlay {
    std::shared_ptr<const synergy::SectorPartition> partition;  ///< null: none loaded
    std::vector<widgets::ViewTrace> outlines;                   ///< one closed line per sector, 5 mm above the floor
};

/// Reads a sectors.json (sinergia-cli base partition, reproduce --study mobile-base) and builds
/// its outlines; for a background job.
/// @throws InputError naming the file and field.
SectorOverlay loadSectorOverlay(const std::string& path);

/// The outlines of a partition's leaves.
std::vector<widgets::ViewTrace> sectorOutlines(const synergy::SectorPartition& partition);

/// "sector N (p = P)" for the base of `q` (the partition's base joints looked up in the scene),
/// "outside the sectors" beyond the root, "" when no partition is loaded or the scene lacks
/// the base joints.
QString sectorStatus(const SectorOverlay& overlay, const scene::Scene& scene, const std::vector<double>& q);

/// A path's base positions on the floor, 1 cm above it, as a trace (empty when the scene has no
/// joints named base_x and base_y).
widgets::ViewTrace basePathTrace(const scene::Scene& scene, const std::vector<Eigen::VectorXd>& waypoints);

}  // namespace sinergia::app
