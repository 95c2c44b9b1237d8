#pragma once

#include <QPaintDevice>

#include <vector>

namespace sinergia::synergy {
struct VelocityPartition;
}

namespace sinergia::plots {

/// The leaf cells of a velocity partition as boxes projected on joints (a, b), shaded by their
/// sample counts, with an optional path projected on the same joints and coloured by its
/// per-segment eta (`eta` one per segment, empty: blue). `path` holds full configurations.
void paintPartitionCells(QPaintDevice& device, const synergy::VelocityPartition& partition, int a, int b,
                         const std::vector<std::vector<double>>& path, const std::vector<double>& eta);

/// The eta colour scale: bright yellow (0, aligned) to dark red (1, misaligned).
QColor etaColor(double eta);

/// A horizontal legend of the eta scale with a caption, filling the device.
void paintEtaLegend(QPaintDevice& device, const QString& caption);

}  // namespace sinergia::plots
