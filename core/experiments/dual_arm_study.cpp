#include "core/experiments/dual_arm_study.h"

#include "core/common/error.h"
#include "core/demos/task_basis.h"
#include "core/experiments/plan_query.h"
#include "core/scene/scene.h"
#include "core/synergy/human_likeness.h"

#include <algorithm>

namespace sinergia::experiments {

void checkDualArmScene(const scene::Scene& scene)
{
    for (const auto& t : kDualArmBases)
        if (!scene.task(t)) throw InputError(scene.sourcePath(), 0, "tasks", "reproduce needs the tasks assembly, pouring, box, free");
}

DemonstrationStep demonstrateDualArmTasks(const scene::Scene& scene, const demos::DemonstratorOptions& options)
{
    checkDualArmScene(scene);
    DemonstrationStep out;
    for (const auto& t : kDualArmBases) {
        demos::MappingResult& mapping = out.mappings[t];
        out.bases[t] = demos::demonstratedBasis(scene, *scene.task(t), options, true, &mapping);
    }
    // the reference of the human-likeness index: velocity synergies of free movement
    const synergy::JointTable& free = out.mappings.at("free").joints;
    out.partition = synergy::buildVelocityPartition(synergy::jointVelocities(free), std::max<int>(100, int(free.samples.rows() / 40)));
    // the demonstrations against it; free movement from another seed than the partition's
    demos::DemonstratorOptions heldOut = options;
    heldOut.seed = options.seed + 1;
    demos::MappingResult freeHeldOut;
    demos::demonstratedBasis(scene, *scene.task("free"), heldOut, true, &freeHeldOut);
    for (const auto& [task, mapping] : out.mappings) {
        const bool isFree = task == "free";
        const synergy::JointTable& table = isFree ? freeHeldOut.joints : mapping.joints;
        DemonstrationLikeness l;
        l.task = task;
        l.seed = isFree ? heldOut.seed : options.seed;
        l.humanLikeness = synergy::tableHumanLikeness(out.partition, table).index;
        l.randomWalk = synergy::randomWalkBaseline(out.partition, table, 5, options.seed).mean;
        out.likeness.push_back(l);
    }
    return out;
}

LikenessStep compareDualArmTasks(const DemonstrationStep& demonstrations)
{
    std::vector<synergy::SynergyBasis> library;
    for (const auto& t : kDualArmBases) library.push_back(demonstrations.bases.at(t));
    LikenessStep out;
    out.likeness = synergy::likenessMatrix(library, kDualArmBases);
    out.map = synergy::computeTaskMap(out.likeness, 3, "free");
    return out;
}

Experiment dualArmExperiment(const std::string& scenePath, std::uint32_t seed, int runs, double timeLimit, int threads,
                             int queries, int select)
{
    Experiment experiment;
    experiment.name = "reproduce";
    experiment.path = "(reproduce)";
    experiment.scenePath = scenePath;
    experiment.runs = runs;
    experiment.timeLimit = timeLimit;
    experiment.seed = seed;
    experiment.threads = threads;
    experiment.queries = queries;
    experiment.select = select;
    for (const auto& t : kDualArmTasks) {
        experiment.cases.push_back({t, "none", "RRTConnect", {}});
        for (const auto& b : kDualArmBases) experiment.cases.push_back({t, b, "RRTConnect", {}});
    }
    return experiment;
}

std::vector<synergy::TimeRow> dualArmTimeRows(const std::vector<RunRecord>& records, const synergy::LikenessMatrix& likeness,
                                              const std::string& metric)
{
    auto index = [](const std::string& name) { return std::find(kDualArmBases.begin(), kDualArmBases.end(), name) - kDualArmBases.begin(); };
    std::vector<synergy::TimeRow> rows;
    for (const auto& s : summarize(records)) {
        if (s.solved == 0) continue;
        if (s.benchCase.basis == "none") {
            // the full space only sets the task's time range (eq. 8)
            rows.push_back({s.benchCase.task, "none", 0.0, 0, s.mean.at(metric), 0.0, false});
            continue;
        }
        rows.push_back({s.benchCase.task, s.benchCase.basis, likeness.values(index(s.benchCase.task), index(s.benchCase.basis)), s.pmds,
                        s.mean.at(metric), 0.0, true});
    }
    return rows;
}

std::vector<std::pair<std::string, NewTaskResult>> planDualArmNewTasks(const scene::Scene& scene,
                                                                       const planning::PlannerRegistry& registry,
                                                                       const std::map<std::string, synergy::SynergyBasis>& bases,
                                                                       const Experiment& experiment)
{
    PlanQuery query;
    query.kind = PlanQuery::Kind::NewTask;
    query.plan.seed = experiment.seed;
    query.plan.timeLimit = experiment.timeLimit;
    query.plan.motionOrder = experiment.motionOrder;
    query.threads = experiment.threads;
    query.queries.sampled = experiment.queries;
    query.queries.selected = experiment.select;
    query.free = &bases.at("free");
    for (const auto& t : kDualArmTasks) {
        query.library.push_back(bases.at(t));
        query.library.back().name = t;
    }
    std::vector<std::pair<std::string, NewTaskResult>> out;
    for (const std::string t : {"assembly", "pouring", "box", "bottle"}) {
        if (!scene.task(t)) continue;
        query.task = t;
        out.emplace_back(t, *runPlanQuery(scene, registry, query).newTask);
    }
    return out;
}

}  // namespace sinergia::experiments
