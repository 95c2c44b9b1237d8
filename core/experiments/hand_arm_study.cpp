#include "core/experiments/hand_arm_study.h"

#include "core/collision/collision_context.h"
#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/common/statistics.h"
#include "core/planning/joint_path.h"
#include "core/planning/synergy_guidance.h"
#include "core/scene/scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

namespace sinergia::experiments {
namespace {

using Clock = std::chrono::steady_clock;

void summarise(HandArmCase& c, const std::vector<PlanOutcome>& outcomes)
{
    std::vector<double> time, iterations, checks, valid, length, likeness, hand, pathChecks;
    for (const auto& o : outcomes) {
        if (!o.solved()) continue;
        ++c.solved;
        time.push_back(o.metrics.value("time_s", 0.0));
        iterations.push_back(o.metrics.value("iterations", 0.0));
        checks.push_back(o.metrics.value("collision_checks", 0.0));
        valid.push_back(o.metrics.value("valid_motions", 0.0));  // extensions refused by their end included
        length.push_back(o.metrics.value("length_rad", 0.0));
        pathChecks.push_back(o.metrics.value("path_collision_checks", 0.0));
        if (o.humanLikeness) likeness.push_back(o.humanLikeness->index);
        if (o.metrics.contains("human_likeness_hand")) hand.push_back(o.metrics["human_likeness_hand"].get<double>());
        const int goal = o.metrics.value("goal_index", -1);
        if (goal >= 0 && size_t(goal) < c.goalsReached.size()) ++c.goalsReached[size_t(goal)];
    }
    c.runs = int(outcomes.size());
    c.successRate = c.runs ? double(c.solved) / c.runs : 0.0;
    c.time = spreadOf(time), c.iterations = spreadOf(iterations), c.checks = spreadOf(checks);
    c.validRate = spreadOf(valid), c.length = spreadOf(length);
    c.humanLikeness = spreadOf(likeness), c.handLikeness = spreadOf(hand), c.pathChecks = spreadOf(pathChecks);
}

/// The hand's columns of a joint table (times and runs kept).
synergy::JointTable handColumns(const synergy::JointTable& table, const std::vector<int>& columns)
{
    synergy::JointTable out;
    out.times = table.times;
    out.runs = table.runs;
    out.samples.resize(table.samples.rows(), Eigen::Index(columns.size()));
    for (size_t j = 0; j < columns.size(); ++j) {
        out.jointNames.push_back(table.jointNames[size_t(columns[j])]);
        out.samples.col(Eigen::Index(j)) = table.samples.col(columns[j]);
    }
    return out;
}

/// Q_P of a solved path's hand joints (`columns`: the robot is the scene's only one, so the
/// mapping's columns are the path's) against the hand's own partition, when the hand moves.
std::optional<double> handLikeness(const synergy::VelocityPartition& partition, const planning::JointPath& path,
                                   const std::vector<int>& columns)
{
    std::vector<Eigen::VectorXd> waypoints;
    double length = 0.0;
    for (const auto& q : path.waypoints) {
        Eigen::VectorXd h(Eigen::Index(columns.size()));
        for (size_t j = 0; j < columns.size(); ++j) h[Eigen::Index(j)] = q[columns[j]];
        if (!waypoints.empty()) length += (h - waypoints.back()).cwiseAbs().sum();
        waypoints.push_back(std::move(h));
    }
    if (waypoints.size() < 2 || !(length > 0.0)) return std::nullopt;
    return synergy::humanLikeness(partition, waypoints, partition.jointNames).index;
}

}  // namespace

std::shared_ptr<const planning::SynergyGuidance> handArmGuidance(const hands::GraspSynergies& synergies,
                                                                 const hands::GraspMapping& mapping,
                                                                 const std::vector<GraspGoal>& goals, bool mismatched)
{
    auto guidance = std::make_shared<planning::SynergyGuidance>();
    guidance->handCoordinates = mapping.handColumns;  // the robot is the scene's only one: columns are coordinates
    guidance->start = std::make_shared<synergy::SubspaceBox>(synergies.preGrasp);
    const int families = int(synergies.families.size());
    for (const auto& goal : goals) {
        if (!goal.valid) continue;
        const int f = mismatched ? (goal.family + 1) % families : goal.family;
        guidance->goals.push_back(std::make_shared<synergy::SubspaceBox>(synergies.families[size_t(f)]));
    }
    return guidance;
}

std::uint64_t HandArmSetup::straightChecksToNearestGoal() const
{
    std::uint64_t floor = 0;
    for (const auto& g : goals)
        if (g.valid && (floor == 0 || g.straightChecks < floor)) floor = g.straightChecks;
    return floor;
}

HandArmSetup prepareHandArm(const scene::Scene& scene, const HandArmStudyOptions& options,
                            const std::function<void(const std::string&)>& progress, const StopToken& stop)
{
    auto say = [&](const std::string& line) {
        if (progress) progress(line);
    };
    if (scene.robots().size() != 1 || scene.robotIndex(options.robot) != 0)
        throw InputError(scene.sourcePath(), 0, "robots", "the hand-arm study plans a scene whose only robot is '" + options.robot + "'");
    const auto home = scene.namedConfiguration("home");
    if (!home) throw InputError(scene.sourcePath(), 0, "configurations", "the hand-arm study starts from a configuration named 'home'");

    HandArmSetup out;
    // false when cancelled: `out` is returned as far as it got
    auto stage = [&](const std::string& line) {
        if (stop.stopRequested()) {
            out.cancelled = true;
            return false;
        }
        say(line);
        return true;
    };
    const auto begin = Clock::now();
    if (!stage("recording the grasp demonstrations")) return out;
    out.recording = options.recording ? *options.recording : hands::recordGraspDemonstrations(scene, options.robot, *home, options.glove);
    if (!stage("mapping " + std::to_string(out.recording.samples.size()) + " glove samples onto the arm and hand")) return out;
    out.mapping = hands::mapGloveRecording(scene, options.robot, out.recording, *home);
    if (out.mapping.mapped < 2) throw InputError("", 0, "glove", "no glove sample could be mapped onto the arm");
    if (!stage("phases, families and their synergies")) return out;
    out.synergies = hands::computeGraspSynergies(out.mapping, options.families, options.phases);
    out.partition = synergy::buildVelocityPartition(synergy::jointVelocities(out.mapping.joints, out.recording.rate),
                                                    std::min<int>(options.partitionMinSamples, int(out.mapping.mapped / 2)));
    // the start: home with the hand at the mean of the first 5% of the pre-grasp samples
    const hands::AllegroHand hand(*scene.robots()[0].model);
    std::vector<int> all;
    for (size_t t = 0; t < hands::graspTypes().size(); ++t) all.push_back(int(t));
    double earliest = 1.0;
    for (const auto& s : out.synergies.splits) earliest = std::min(earliest, s.tau);
    out.start = *home;
    hand.toRobot(hand.clamp(meanHandPosture(out.mapping, all, 0.0, 0.05 * earliest)), out.start);
    {
        // every run would end invalid_start: say why once
        const collision::CollisionWorld world(scene.shared_from_this());
        collision::CollisionContext context(world);
        const auto report = context.check(out.start);
        if (!scene.withinLimits(out.start))
            throw InputError(scene.sourcePath(), 0, "configurations",
                             "the study's start (home with the hand's rest posture) is outside the joint limits");
        if (report.inCollision)
            throw InputError(scene.sourcePath(), 0, "configurations", "the study's start (home with the hand's rest posture) is in collision: " +
                                                                          report.pairs.front().first + " - " + report.pairs.front().second);
    }
    if (!stage("the start and the grasp goals on " + options.object)) return out;
    out.goals = graspGoals(scene, options.robot, options.object, out.mapping, options.families, out.start, options.goalHand);
    {
        // how hard the query is: the straight segment from the start to each goal
        const collision::CollisionWorld world(scene.shared_from_this());
        collision::CollisionContext context(world);
        for (auto& g : out.goals) {
            if (!g.valid) continue;
            const Eigen::VectorXd d = g.q - out.start;
            g.straightLength = d.cwiseAbs().sum();
            g.straightChecks = planning::JointPath{{}, {out.start, g.q}}.checkedStates(scene.motionResolution());
            const long long steps = (long long)g.straightChecks;
            for (long long i = 1; i <= steps && g.straightBlocked.empty(); ++i) {
                const Eigen::VectorXd q = out.start + (double(i) / double(steps)) * d;
                if (const auto report = context.check(q); report.inCollision)
                    g.straightBlocked = report.pairs.front().first + " - " + report.pairs.front().second;
            }
        }
    }
    out.demonstrationSeconds = std::chrono::duration<double>(Clock::now() - begin).count();
    return out;
}

HandArmStudyResult runHandArmStudy(const scene::Scene& scene, const planning::PlannerRegistry& registry,
                                   const HandArmStudyOptions& options, const std::function<void(const std::string&)>& progress)
{
    auto say = [&](const std::string& line) {
        if (progress) progress(line);
    };
    if (options.runs < 1 || options.runs > 10000) throw InputError("", 0, "runs", "must be in [1, 10000]");
    if (!(options.timeLimit > 0.0)) throw InputError("", 0, "time-limit", "must be positive");
    HandArmStudyResult out;
    static_cast<HandArmSetup&>(out) = prepareHandArm(scene, options, progress);

    std::vector<Eigen::VectorXd> goals;
    for (const auto& g : out.goals)
        if (g.valid) goals.push_back(g.q);
    if (goals.empty()) {
        std::string why;
        for (const auto& g : out.goals) why += "; family " + options.families.names[size_t(g.family)] + ": " + g.why;
        throw InputError(scene.sourcePath(), 0, "object", "no grasp of '" + options.object + "' is collision-free" + why);
    }
    out.handPartition = synergy::buildVelocityPartition(
        synergy::jointVelocities(handColumns(out.mapping.joints, out.mapping.handColumns), out.recording.rate),
        std::min<int>(options.partitionMinSamples, int(out.mapping.mapped / 2)));
    const auto planningBegin = Clock::now();
    std::vector<std::string> caseNames = kHandArmCases;
    if (options.ablation) caseNames.insert(caseNames.end(), kHandArmAblationCases.begin(), kHandArmAblationCases.end());
    for (const std::string& name : caseNames) {
        HandArmCase c;
        c.name = name;
        c.planner = name == "classic" ? "RRTConnect" : "SynergyRRTConnect";
        c.goalsReached.assign(out.goals.size(), 0);
        PlanQuery query;
        query.kind = PlanQuery::Kind::MultiGoal;
        query.start = out.start;
        query.goals = goals;
        query.partition = &out.partition;
        query.plan.planner = c.planner;
        query.plan.timeLimit = options.timeLimit;
        query.plan.motionOrder = options.motionOrder;
        query.plan.metric = options.metric;
        query.plan.params = {{"range", std::to_string(options.range)}};
        if (name != "classic" && name != "unguided") {
            query.plan.params["steer"] = std::to_string(options.steer);
            query.plan.guidance = handArmGuidance(out.synergies, out.mapping, out.goals, name == "mismatched");
        }
        if (name == "proper_uniform") query.plan.params["synergy_sampling"] = "0";
        if (name == "proper_in_turn" || name == "proper_s47") query.plan.params["nearest_goal_tree"] = "0";
        if (name == "proper_fail_trapped" || name == "proper_s47") query.plan.params["alone_when_trapped"] = "0";
        std::vector<PlanOutcome> outcomes;
        for (int run = 1; run <= options.runs; ++run) {
            query.plan.seed = std::uint32_t(run);
            PlanOutcome o = runPlanQuery(scene, registry, query);
            if (o.solved())
                if (const auto hand = handLikeness(out.handPartition, o.path, out.mapping.handColumns)) o.metrics["human_likeness_hand"] = *hand;
            // goal_index counts the valid goals: back to the study's goals
            if (int k = o.metrics.value("goal_index", -1); k >= 0) {
                int valid = -1;
                for (size_t g = 0; g < out.goals.size(); ++g)
                    if (out.goals[g].valid && ++valid == k) o.metrics["goal_index"] = int(g);
            }
            nlohmann::json record = o.metrics;
            record["seed"] = run;
            record["status"] = planning::planStatusName(o.status);
            c.records.push_back(record);
            outcomes.push_back(std::move(o));
            say(name + " run " + std::to_string(run) + "/" + std::to_string(options.runs) + ": " + record["status"].get<std::string>() +
                ", " + std::to_string(record.value("time_s", 0.0)) + " s");
        }
        summarise(c, outcomes);
        out.cases.push_back(std::move(c));
    }
    out.planningSeconds = std::chrono::duration<double>(Clock::now() - planningBegin).count();
    return out;
}

}  // namespace sinergia::experiments
