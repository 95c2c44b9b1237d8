#pragma once

#include "core/planning/motion_planner.h"
#include "core/planning/planner_registry.h"
#include "core/scene/kautham_problem.h"
#include "core/synergy/synergy_basis.h"

#include <optional>
#include <string>
#include <vector>

namespace sinergia::interop {

/// A problem's <Planner> in the registry's names.
struct KauthamPlanSettings {
    planning::PlanRequest plan;
    std::string mapping;                ///< "omplRRT -> RRT", and what does not carry over
    std::vector<std::string> warnings;  ///< parameters and planners not understood or not reproduced
};

/// Kautham's planner names map to the registry's (omplRRT -> RRT, omplRRTConnect -> RRTConnect,
/// omplRRTStar -> RRTstar, omplPRM -> PRM, omplKPIECE -> KPIECE1, ...; omplFOSRRTStar -> FOSRRTstar
/// and omplFOSVFRRT -> VFRRT follow the problem's synergy tree; the other omplFOS* run as their
/// base planner, named in a warning), and its parameters too ("Range" ->
/// range, "Goal Bias" -> goal_bias, "Max Planning Time" -> the time limit, "Simplify Solution" ->
/// simplify; a leading '_' is dropped). Kautham's defaults hold where the file gives none:
/// a 10 s limit, simplification on, Range 0.05 for its RRTs.
KauthamPlanSettings kauthamPlanSettings(const scene::KauthamProblem& problem, const planning::PlannerRegistry& registry);

/// The controls as a synergy basis over the scene's joints: mean = the configuration at
/// c = 0.5, the control columns as PMDs (sorted by length, sigma_j = |w_j| / (2 lambda) with
/// lambda = 1, so B_q is the control box), the rest of the space as zero-sigma PMDs.
/// None when the controls span exactly the joint limits (plan in the joint space) or when
/// their columns are not orthogonal (`why` says so: Kautham's map is then no subspace box).
std::optional<synergy::SynergyBasis> kauthamControlBasis(const scene::KauthamControlMap& controls,
                                                         const scene::Scene& scene, std::string* why = nullptr);

/// A problem ready to plan: its scene, its controls as a basis (or the joint space), its planner.
struct KauthamPlan {
    std::shared_ptr<const scene::Scene> scene;
    std::optional<synergy::SynergyBasis> basis;  ///< plan in its B_q; none: the joint space
    std::string controlsNote;                    ///< why there is no basis, or ""
    std::vector<std::string> controlNames;       ///< the problem's controls, in file order
    KauthamPlanSettings settings;
    /// The problem's SynergyTree as a velocity partition (its planner follows it, Q_P is measured
    /// against it); null when the problem names none.
    std::shared_ptr<const synergy::VelocityPartition> synergyTree;
    double kauthamMotionStep = 0.0;
    int queryCount = 0;
    std::vector<std::string> warnings;           ///< the problem's and the planner's

    /// Query n's start and goal (1-based). @throws InputError when there is no such query.
    std::pair<Eigen::VectorXd, Eigen::VectorXd> query(int n) const;
};
KauthamPlan prepareKauthamPlan(const scene::KauthamProblem& problem, const planning::PlannerRegistry& registry);

/// `kautham import`: writes into `folder` the scene (scene.yaml, queries as named
/// configurations), the controls as a basis (controls.basis.json, when they are one), the
/// controls as Kautham's file with every DOF's offset (controls.cntr), the planner settings
/// (planner.yaml: planner, params, time_limit, simplify, queries) and IMPORT.md (what maps how,
/// every warning).
struct KauthamImportFiles {
    std::vector<std::string> files;     ///< written, in that order
    std::vector<std::string> warnings;  ///< the problem's and the planner's
};
KauthamImportFiles writeKauthamImport(const std::string& folder, const scene::KauthamProblem& problem,
                                            const planning::PlannerRegistry& registry);

}  // namespace sinergia::interop
