#pragma once

#include "core/synergy/subspace.h"

#include <memory>
#include <vector>

namespace sinergia::planning {

/// What a SynergyRRTConnect steers along (seed 000, "Planning Approach"; SEED_SPECS S4.7): the
/// coordinates of the space that are the hand's joints, and the subspace B_q of the synergies
/// that tag each tree: the start tree's (pre-grasp) and one per goal state, in the goals' order
/// (the grasp family of that goal).
struct SynergyGuidance {
    std::vector<int> handCoordinates;  ///< space coordinates of the basis's joints, in basis order
    std::shared_ptr<const synergy::SubspaceBox> start;
    std::vector<std::shared_ptr<const synergy::SubspaceBox>> goals;
};

/// How a multi-goal run is guided, by name (the window's choice, kept in sessions): each goal
/// tree along its own family's synergies, along the next family's (seed 000's mismatched
/// case), or not at all.
inline const char* const kGuidanceNames[] = {"proper", "mismatched", "none"};

}  // namespace sinergia::planning
