#pragma once

#include "core/scene/scene.h"
#include "core/synergy/synergy_basis.h"

#include <string>

namespace sinergia::interop {

/// Writes a synergy basis as a Kautham control file (.cntr): a <ControlSet> with one <Offset>
/// and a <Control name="PMDj" eigValue="e_j"> per kept PMD, each with <DOF name="robot/link"
/// value="v_ij"/> weights (a DOF is named as Kautham names it: the URDF's robot name -- the
/// scene's when robots share a URDF -- and the child link of its joint, or X, Y, Z for a base joint). The offsets also hold every joint the
/// scene locks, at its value. Kautham maps
/// controls c in [0, 1]^q to normalised joints q^ = K (c - 0.5) + o, K_ij = e_j v_ij, and
/// q = lo + q^ (hi - lo). Here c_j = 0.5 + z_j / (2 lambda) covers the box B_q, so
///   o_i = (mu_i - lo_i) / (hi_i - lo_i),   e_j = 2 lambda sigma_j,   v_ij = u_ij / (hi_i - lo_i),
/// and Kautham's controls span exactly B_q. Atomic.
/// @throws InputError when the basis's joints are not the scene's.
void writeKauthamControls(const std::string& file, const synergy::SynergyBasis& basis, const scene::Scene& scene);

}  // namespace sinergia::interop
