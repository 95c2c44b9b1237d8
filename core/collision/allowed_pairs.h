#pragma once

#include "core/collision/collision_world.h"

#include <vector>

namespace sinergia::collision {

/// Computes the pair exclusions for the bodies of a scene (see CollisionWorld), a
/// bodies.size()^2 matrix. Done once per world.
/// @throws InputError when the scene's allowed_collisions name an unknown body.
std::vector<ExclusionReason> computeExclusions(const scene::Scene& scene,
                                               const std::vector<CollisionBody>& bodies);

}  // namespace sinergia::collision
