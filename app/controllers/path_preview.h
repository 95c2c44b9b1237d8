#pragma once

#include "core/trajectory/trajectory.h"
#include "widgets/scene_view.h"

#include <vector>

namespace sinergia::scene {
class Scene;
}

namespace sinergia::app {

struct PlanRun;

/// What the window shows of a run's path: the path timed for the animation (the same timing
/// as the controllers' export) and each hand's trace, coloured by eta when the run has it
/// (bright yellow: aligned with the free-movement synergies, dark red: misaligned) or blue.
struct PathPreview {
    trajectory::Trajectory timed;
    std::vector<std::vector<double>> jointSeries;  ///< [joint][sample] of `timed`, for the joint plot
    std::vector<widgets::ViewTrace> traces;
};

/// @param period sample period of the animation [s]
PathPreview makePathPreview(const scene::Scene& scene, const PlanRun& run, double period = 0.02);

/// The configuration of `timed` at time t [s] (linear between samples), size == joints.
std::vector<double> sampleAt(const trajectory::Trajectory& timed, double t);

}  // namespace sinergia::app
