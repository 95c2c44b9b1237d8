#pragma once

#include "core/demos/mapping.h"
#include "core/demos/virtual_demonstrator.h"
#include "core/synergy/synergy_basis.h"

namespace sinergia::demos {

/// A task's synergy basis from the virtual demonstrator: record, map onto the arms (when
/// `collisionAware`, IK branches chosen to avoid collisions in the task's scene, and the
/// samples still in collision left out: a person's arm does not pass through the table), PCA. The basis is
/// named after the task. Same options, same basis.
synergy::SynergyBasis demonstratedBasis(const scene::Scene& scene, const scene::TaskDefinition& task,
                                        const DemonstratorOptions& options, bool collisionAware = true,
                                        MappingResult* mapping = nullptr);

}  // namespace sinergia::demos
