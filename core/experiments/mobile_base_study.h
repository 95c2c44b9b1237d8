#pragma once

#include "core/base/virtual_walker.h"
#include "core/common/stop_token.h"
#include "core/experiments/case_figures.h"
#include "core/demos/mapping.h"
#include "core/planning/motion_planner.h"
#include "core/planning/sector_space.h"
#include "core/synergy/sector_partition.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace sinergia::planning {
class PlannerRegistry;
}

namespace sinergia::experiments {

/// What the mobile-base study of seed 000 ("Including base movements"; SEED_SPECS S5) does.
struct MobileBaseStudyOptions {
    std::string scene;                  ///< the mobile-base scene file (scenes/mobile_base/scene.yaml)
    base::WalkerOptions walker;         ///< the virtual walker (its seed: the demonstrations')
    synergy::SectorRules rules;         ///< the partition's rules
    /// Each sector also gets its base-and-arms basis (synergy::addBaseAndArmBases), in which the
    /// proposed planner draws base and arms together: the base's position and yaw
    /// (`--pca base+arms`, the default) or its position alone (`position+arms`); Arms: the arms'
    /// B_p alone, SEED_SPECS S5.6's sampler (`--pca arms`).
    synergy::SectorPca pca = synergy::SectorPca::BaseAndArms;
    /// How the proposed planner draws from the sectors' boxes (`--sector-draw`)
    planning::SectorDraw sectorDraw = planning::SectorDraw::Demonstrations;
    /// The kernel width of `--sector-draw demonstrations`, a multiple of Silverman's rule (`--kernel-width`)
    double sectorKernelWidth = 1.0;
    int queries = 10;                   ///< held-out demonstrations planned (SEED_SPECS S5.6: 10)
    /// Each query's goal: the demonstration's grasp (its last sample: the palms 5 mm from the
    /// cylinders; its projection onto B_p touches them, so the proposed planner roots its goal
    /// tree at the grasp itself) or its pre-grasp (its sample where the reach begins: the hands
    /// raised before the cylinders, the base at the stand point; a straight line from the start
    /// is free there, so both planners solve it in one iteration).
    enum class Goal { Grasp, PreGrasp } goal = Goal::Grasp;
    int runs = 100;                     ///< runs per planner (SEED_SPECS S5.6: 10 queries x 10 seeds): query r mod `queries`, seed r / `queries` + 1
    double timeLimit = 100.0;           ///< [s] per run (the seed's 100 s)
    std::uint32_t seed = 1;             ///< planners' seeds start here
    std::string planner = "RRTConnect"; ///< both cases: the same planner, parameters and resolution
    std::map<std::string, std::string> params;  ///< the planner's parameters (both cases)
    double motionResolution = 0.0;      ///< [rad and m] 0: the scene's (0.01)
    planning::MotionCheckOrder motionOrder = planning::MotionCheckOrder::Halving;  ///< both cases
    /// Called after each run with (run index, runs in all, case name, status name).
    std::function<void(int, int, const std::string&, const std::string&)> progress;
};

/// One planning run of one case.
struct MobileBaseRun {
    std::string planner;                ///< "classic" or "proposed"
    int query = 0;                      ///< index into the held-out queries
    std::uint32_t seed = 0;
    planning::PlanStatus status = planning::PlanStatus::Error;
    std::string message;                ///< why, when it did not solve
    double timeSeconds = 0.0;           ///< planning, with the proposed planner's connecting segments
    std::uint64_t iterations = 0;
    std::uint64_t collisionChecks = 0;
    std::uint64_t connectChecks = 0;    ///< of collisionChecks: the proposed planner's connecting segments (start, goal to B_p)
    std::uint64_t motionChecks = 0;     ///< motions (tree extensions) checked
    std::uint64_t treeNodes = 0;        ///< states in the trees
    double connectSeconds = 0.0;        ///< of timeSeconds: checking the connecting segments
    bool startSnapped = true, goalSnapped = true;  ///< proposed: the start (goal) joined to its sector's B_p (else it roots its tree itself)
    double validSegments = 0.0;         ///< [%]
    double validMotions = 0.0;          ///< [%] extensions refused by their end included (PlanMetrics::validMotions)
    double armLengthRad = 0.0;          ///< sum of |delta theta| of the 12 arm joints along the path
    double basePathM = 0.0;             ///< length of the base's path on the floor [m]
    int sectorChanges = 0;              ///< proposed: times the path's base enters another sector
    /// proposed: the checked motions whose ends are in different sectors, those found free, and
    /// the configurations they checked (of motionChecks and collisionChecks)
    std::uint64_t sectorChangeMotions = 0, sectorChangeValidMotions = 0, sectorChangeChecks = 0;
    std::vector<Eigen::VectorXd> path;  ///< waypoints (scene configurations) when solved
    /// The configurations a check of the returned path at the motion resolution takes (the sum
    /// over its segments of their steps): what the planner spent on the path it returned
    std::uint64_t pathChecks = 0;
};

/// The figures of one case over its runs (solved runs for times, counts and lengths; `length` is
/// the arm path [rad]).
struct MobileBaseCase : RunFigures {
    std::string name;
    int runs = 0, solved = 0;
    double successRate = 0.0;            ///< [0, 1]
    Spread validSegments;  ///< [%]
    Spread validMotions;   ///< [%] PlanMetrics::validMotions
    Spread basePath;       ///< [m]
    Spread pathChecks;     ///< MobileBaseRun::pathChecks
    /// Over all runs: of the motions checked, the share between two sectors, the share of
    /// those that were free, and their share of the collision checks (0 for the full space)
    double sectorChangeMotionShare = 0.0, sectorChangeValidRate = 0.0, sectorChangeCheckShare = 0.0;
};

/// A held-out query: a demonstration's first mapped sample (walking in) and its pre-grasp or grasp.
struct MobileBaseQuery {
    int demonstration = 0;              ///< index into the parameter grid
    base::WalkParameters parameters;
    Eigen::VectorXd start, goal;        ///< in the normalised frame (theta_t = 0), scene configurations
    /// The configurations a check of the straight segment start -> goal takes at the motion
    /// resolution: no path between the two checks fewer (a path's steps are at least its largest
    /// coordinate change over the resolution, and that is at least the straight segment's)
    std::uint64_t straightChecks = 0;
};

struct MobileBaseStudyResult {
    demos::MappingResult mapping;       ///< all 216 demonstrations, mapped
    double walkSeconds = 0.0, mapSeconds = 0.0;
    synergy::SectorPartition partition; ///< of all 216 demonstrations (the figure)
    synergy::SectorPartition training;  ///< without the held-out demonstrations (the planner's)
    std::vector<MobileBaseQuery> queries;
    std::vector<MobileBaseRun> runs;
    std::vector<MobileBaseCase> cases;  ///< classic, proposed
    /// The median over the queries of MobileBaseQuery::straightChecks
    double medianStraightChecks() const;
    double motionResolution = 0.0;
    bool cancelled = false;
};

/// Runs the study: the walker's 216 demonstrations mapped onto the robot; the annular-sector
/// partition of all of them (and, for planning, of all but the held-out ones); then each run
/// plans one held-out query with RRT-Connect in the full 15-D space ("classic") and in the
/// sector synergy space ("proposed", planning::SectorSpace), with the same planner, time limit,
/// seed and motion resolution, through runPlanQuery. Statuses, not exceptions, for outcomes.
/// @throws InputError for a bad scene or options.
MobileBaseStudyResult runMobileBaseStudy(const planning::PlannerRegistry& registry, const MobileBaseStudyOptions& options,
                                         const StopToken& stop = {});

/// The figures of the runs of one case.
MobileBaseCase summariseMobileBaseCase(const std::string& name, const std::vector<MobileBaseRun>& runs);

/// `summary.json`: cases classic and proposed with success_rate, median_time_s, mean_time_s,
/// median_iterations, median_collision_checks, valid_segment_rate (the mean share of
/// collision-free tree extensions, in [0, 1] like success_rate; also as mean and median [%]),
/// median_length_rad (the arm joints' path), runs (and more), plus sectors, the partition's time
/// and the mapping's figures.
nlohmann::json mobileBaseSummaryJson(const MobileBaseStudyResult& result, const MobileBaseStudyOptions& options);

}  // namespace sinergia::experiments
