#include "core/experiments/mobile_base_study.h"

#include "core/base/base_partition.h"
#include "core/base/marker_mapping.h"
#include "core/common/error.h"
#include "core/common/json_file.h"
#include "core/common/statistics.h"
#include "core/experiments/plan_query.h"
#include "core/planning/sector_space.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/joint_table.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <set>

namespace sinergia::experiments {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

}  // namespace

MobileBaseCase summariseMobileBaseCase(const std::string& name, const std::vector<MobileBaseRun>& runs)
{
    MobileBaseCase c;
    c.name = name;
    std::vector<double> time, iterations, checks, valid, validMotions, length, basePath, pathChecks;
    double motions = 0, allChecks = 0, changes = 0, changesValid = 0, changeChecks = 0;
    for (const auto& r : runs) {
        if (r.planner != name) continue;
        ++c.runs;
        motions += double(r.motionChecks);
        allChecks += double(r.collisionChecks);
        changes += double(r.sectorChangeMotions);
        changesValid += double(r.sectorChangeValidMotions);
        changeChecks += double(r.sectorChangeChecks);
        if (r.status != planning::PlanStatus::Exact) continue;
        ++c.solved;
        time.push_back(r.timeSeconds);
        iterations.push_back(double(r.iterations));
        checks.push_back(double(r.collisionChecks));
        valid.push_back(r.validSegments);
        validMotions.push_back(r.validMotions);
        length.push_back(r.armLengthRad);
        basePath.push_back(r.basePathM);
        pathChecks.push_back(double(r.pathChecks));
    }
    c.successRate = c.runs ? double(c.solved) / double(c.runs) : 0.0;
    c.time = spreadOf(time), c.iterations = spreadOf(iterations), c.checks = spreadOf(checks);
    c.validSegments = spreadOf(valid), c.validMotions = spreadOf(validMotions), c.length = spreadOf(length), c.basePath = spreadOf(basePath);
    c.pathChecks = spreadOf(pathChecks);
    c.sectorChangeMotionShare = motions > 0 ? changes / motions : 0.0;
    c.sectorChangeValidRate = changes > 0 ? changesValid / changes : 0.0;
    c.sectorChangeCheckShare = allChecks > 0 ? changeChecks / allChecks : 0.0;
    return c;
}

double MobileBaseStudyResult::medianStraightChecks() const
{
    std::vector<double> straight;
    for (const auto& q : queries) straight.push_back(double(q.straightChecks));
    return spreadOf(straight).median;
}

MobileBaseStudyResult runMobileBaseStudy(const planning::PlannerRegistry& registry, const MobileBaseStudyOptions& options,
                                         const StopToken& stop)
{
    if (options.queries < 1 || options.queries > 216) throw InputError("", 0, "queries", "must be in [1, 216]");
    if (options.runs < 1 || options.runs > 100000) throw InputError("", 0, "runs", "must be in [1, 100000]");
    if (!(options.timeLimit > 0.0)) throw InputError("", 0, "time-limit", "must be positive");
    const std::shared_ptr<const scene::Scene> bundled = scene::loadScene(options.scene);
    const base::MobileDualArm robot(*bundled);
    const base::TargetLayout layout;
    MobileBaseStudyResult out;

    // the 216 demonstrations, walked and mapped (normalised to theta_t = 0)
    const std::vector<base::WalkParameters> grid = base::walkParameterGrid();
    auto begin = Clock::now();
    const base::WalkRecording walks = base::recordWalks(robot, layout, grid, options.walker);
    out.walkSeconds = seconds(begin);
    Eigen::VectorXd reference = Eigen::VectorXd::Zero(bundled->dofCount());
    const auto rest = base::restPosture(robot);
    robot.setArmJoints(reference, 0, rest[0]);
    robot.setArmJoints(reference, 1, rest[1]);
    begin = Clock::now();
    out.mapping = base::mapMarkers(robot, walks.markers, reference);
    out.mapSeconds = seconds(begin);
    const synergy::JointTable& table = out.mapping.joints;

    // the held-out queries: evenly over the grid; each the first and last sample of its demonstration
    std::set<int> heldOut;
    for (int i = 0; i < options.queries; ++i) {
        MobileBaseQuery q;
        q.demonstration = (2 * i + 1) * int(grid.size()) / (2 * options.queries);
        q.parameters = grid[size_t(q.demonstration)];
        const int execution = q.demonstration + 1;
        const double reachBegins = walks.demonstrations[size_t(q.demonstration)].reachTime;
        double nearest = 1e300;
        for (Eigen::Index r = 0; r < table.samples.rows(); ++r) {
            if (table.runs[size_t(r)].execution != execution) continue;
            if (q.start.size() == 0) q.start = table.samples.row(r).transpose();
            const double fromReach = std::abs(table.times[size_t(r)] - reachBegins);
            if (options.goal == MobileBaseStudyOptions::Goal::Grasp) q.goal = table.samples.row(r).transpose();
            else if (fromReach < nearest) {
                nearest = fromReach;
                q.goal = table.samples.row(r).transpose();
            }
        }
        if (q.start.size() == 0) throw InputError("", 0, "queries", "demonstration " + std::to_string(execution) + " mapped to no sample");
        heldOut.insert(execution);
        out.queries.push_back(q);
    }
    out.partition = base::partitionJointTable(robot, layout, table, options.rules, {}, "", options.pca);
    out.training = base::partitionJointTable(robot, layout, table, options.rules, heldOut, "", options.pca);

    // the runs: each query in its scene (the pedestals at its heights), both planners alike
    std::vector<std::shared_ptr<const scene::Scene>> scenes;
    const double resolution = options.motionResolution > 0.0 ? options.motionResolution : bundled->motionResolution();
    std::vector<std::unique_ptr<const planning::SectorSpace>> sectorsOf;  // per query: the sectors a path's states are in
    for (auto& q : out.queries) {
        scenes.push_back(layout.placeTargets(*bundled, 0.0, q.parameters.heightLeft, q.parameters.heightRight));
        sectorsOf.push_back(std::make_unique<const planning::SectorSpace>(*scenes.back(), out.training));
        q.straightChecks = planning::JointPath{{}, {q.start, q.goal}}.checkedStates(resolution);
    }
    const int total = 2 * options.runs;
    int done = 0;
    for (int r = 0; r < options.runs && !out.cancelled; ++r) {
        const int qi = r % options.queries;
        const MobileBaseQuery& q = out.queries[size_t(qi)];
        for (const char* name : {"classic", "proposed"}) {
            if (stop.stopRequested()) {
                out.cancelled = true;
                break;
            }
            PlanQuery query;
            query.kind = PlanQuery::Kind::PointToPoint;
            query.start = q.start;
            query.goal = q.goal;
            query.plan.planner = options.planner;
            query.plan.params = options.params;
            query.plan.seed = options.seed + std::uint32_t(r / options.queries);
            query.plan.timeLimit = options.timeLimit;
            query.threads = 1;
            query.motionResolution = options.motionResolution;
            query.plan.motionOrder = options.motionOrder;
            const bool proposed = std::string(name) == "proposed";
            if (proposed) query.sectors = &out.training;
            query.sectorDraw = options.sectorDraw;
            query.sectorKernelWidth = options.sectorKernelWidth;
            const PlanOutcome outcome = runPlanQuery(*scenes[size_t(qi)], registry, query, stop);
            MobileBaseRun run;
            run.planner = name;
            run.query = qi;
            run.seed = query.plan.seed;
            run.status = outcome.status;
            run.message = outcome.message;
            const auto& m = outcome.metrics;
            run.timeSeconds = m.value("time_s", 0.0);
            run.iterations = m.value("iterations", std::uint64_t(0));
            run.collisionChecks = m.value("collision_checks", std::uint64_t(0));
            run.connectChecks = m.value("connect_collision_checks", std::uint64_t(0));
            run.motionChecks = m.value("motion_checks", std::uint64_t(0));
            run.treeNodes = m.value("tree_nodes", std::uint64_t(0));
            run.connectSeconds = m.value("connect_time_s", 0.0);
            run.startSnapped = m.value("start_snapped", true);
            run.goalSnapped = m.value("goal_snapped", true);
            run.validSegments = m.value("valid_segments", 0.0);
            run.validMotions = m.value("valid_motions", 0.0);
            run.sectorChangeMotions = m.value("region_change_motions", std::uint64_t(0));
            run.sectorChangeValidMotions = m.value("region_change_valid_motions", std::uint64_t(0));
            run.sectorChangeChecks = m.value("region_change_collision_checks", std::uint64_t(0));
            run.pathChecks = m.value("path_collision_checks", std::uint64_t(0));
            out.motionResolution = outcome.motionResolution;
            if (outcome.solved()) {
                run.path = outcome.path.waypoints;
                const planning::SectorSpace& sectors = *sectorsOf[size_t(qi)];
                for (size_t k = 1; k < run.path.size(); ++k) {
                    const Eigen::VectorXd& a = run.path[k - 1];
                    const Eigen::VectorXd& b = run.path[k];
                    for (int dof : robot.armDofs()) run.armLengthRad += std::abs(b[dof] - a[dof]);
                    run.basePathM += std::hypot(b[robot.baseDofs()[0]] - a[robot.baseDofs()[0]], b[robot.baseDofs()[1]] - a[robot.baseDofs()[1]]);
                    run.sectorChanges += sectors.sector(a) != sectors.sector(b) ? 1 : 0;
                }
            }
            if (outcome.status == planning::PlanStatus::Cancelled) out.cancelled = true;
            out.runs.push_back(std::move(run));
            if (options.progress) options.progress(++done, total, name, planning::planStatusName(outcome.status));
        }
    }
    out.cases = {summariseMobileBaseCase("classic", out.runs), summariseMobileBaseCase("proposed", out.runs)};
    return out;
}

nlohmann::json mobileBaseSummaryJson(const MobileBaseStudyResult& r, const MobileBaseStudyOptions& options)
{
    nlohmann::json cases = nlohmann::json::object();
    for (const auto& c : r.cases) {
        nlohmann::json& j = cases[c.name];
        j = {{"success_rate", c.successRate},
             {"valid_segment_rate", c.validSegments.mean / 100.0},
             {"valid_motion_rate", c.validMotions.mean / 100.0},
             {"sector_change_motion_share", c.sectorChangeMotionShare},
             {"sector_change_valid_rate", c.sectorChangeValidRate},
             {"sector_change_check_share", c.sectorChangeCheckShare},
             {"runs", c.runs},
             {"solved", c.solved}};
        putRunFigures(j, c);
        putSpread(j, "valid_segments_pct", c.validSegments);
        putSpread(j, "base_path_m", c.basePath);
        putSpread(j, "path_collision_checks", c.pathChecks);
    }
    const auto& classic = r.cases.at(0);
    const auto& proposed = r.cases.at(1);
    const planning::SectorDraw drawn = planning::effectiveSectorDraw(options.sectorDraw, r.training);  // the draw made
    return {{"study", "mobile-base"},
            {"scene", options.scene},
            {"seed", options.seed},
            {"walker_seed", options.walker.seed},
            {"runs_per_case", options.runs},
            {"time_limit_s", options.timeLimit},
            {"planner", options.planner},
            {"goal", options.goal == MobileBaseStudyOptions::Goal::Grasp ? "grasp" : "pre-grasp"},
            {"pca", synergy::sectorPcaName(r.training.pca())},
            {"sector_draw", planning::sectorDrawName(drawn)},
            {"kernel_width", drawn == planning::SectorDraw::Demonstrations ? nlohmann::json(options.sectorKernelWidth) : nlohmann::json(nullptr)},
            {"motion_resolution", {{"joints_rad", r.motionResolution}, {"base_m", r.motionResolution}}},
            {"motion_order", planning::motionCheckOrderName(options.motionOrder)},
            {"cases", cases},
            {"speedup_median_time", proposed.time.median > 0 ? classic.time.median / proposed.time.median : 0.0},
            {"sectors", r.partition.leaves().size()},
            {"training_sectors", r.training.leaves().size()},
            {"partition_seconds", r.partition.buildSeconds},
            {"demonstrations", 216},
            {"samples", r.mapping.mapped},
            {"mapping", {{"runs", r.mapping.runs}, {"splits", r.mapping.splits}, {"dropped", r.mapping.dropped}}},
            {"queries", r.queries.size()},
            {"median_straight_collision_checks", r.medianStraightChecks()},
            {"cancelled", r.cancelled}};
}

}  // namespace sinergia::experiments
