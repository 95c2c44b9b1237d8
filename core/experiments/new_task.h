#pragma once

#include "core/planning/task_planner.h"
#include "core/synergy/synergy_basis.h"
#include "core/synergy/virtual_basis.h"

#include <string>
#include <vector>

namespace sinergia::scene {
class Scene;
}

namespace sinergia::experiments {

struct NewTaskRequest {
    planning::TaskPlanRequest plan;
    planning::TaskQueryOptions queries;
};

/// The new-task procedure of seed 001, §VI-B, and what it found.
struct NewTaskResult {
    planning::TaskPlanResult withFree;                      ///< the plan with the Free-movement basis
    bool virtualBasisComputed = false;
    synergy::SynergyBasis virtualBasis;           ///< PCA of that path, densely resampled
    std::vector<synergy::RankedBasis> ranking;    ///< the library by likeness to it (Table IV's row)
    std::string chosen;                           ///< the most alike basis
    planning::TaskPlanResult withChosen;                    ///< the plan with it
    int queriesFree = 0, queriesChosen = 0;       ///< queries kept near each subspace
};

/// Plans `task` with the Free-movement basis, computes the path's virtual basis, ranks the
/// library by likeness to it (the basis named `freeName` left out) and plans again with the
/// most alike. Stops early, with what it has, when the first plan finds no path.
NewTaskResult planNewTask(const scene::Scene& scene, const scene::TaskDefinition& task, const planning::PlannerRegistry& registry,
                          const synergy::SynergyBasis& free, const std::string& freeName,
                          const std::vector<synergy::SynergyBasis>& library, const std::vector<std::string>& names,
                          const NewTaskRequest& request, const StopToken& stop = {});

}  // namespace sinergia::experiments
