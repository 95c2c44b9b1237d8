#pragma once

#include <string>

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

}  // namespace sinergia::plots
