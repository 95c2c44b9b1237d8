#pragma once

#include "core/demos/mapping.h"
#include "core/demos/virtual_demonstrator.h"
#include "core/experiments/benchmark.h"
#include "core/experiments/new_task.h"
#include "core/synergy/likeness.h"
#include "core/synergy/synergy_basis.h"
#include "core/synergy/task_map.h"
#include "core/synergy/time_fit.h"
#include "core/synergy/velocity_partition.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace sinergia::scene {
class Scene;
}

namespace sinergia::experiments {

/// Seed 001's study on a dual-arm scene with the tasks assembly, pouring, box and free, step by
/// step: each step computes one part of the report; `reproduce` writes the tables and figures.
/// The demonstrated tasks of Table II.
inline const std::vector<std::string> kDualArmTasks = {"assembly", "pouring", "box"};
/// They and Free movement: the bases of Tables I and III.
inline const std::vector<std::string> kDualArmBases = {"assembly", "pouring", "box", "free"};

/// @throws InputError naming the scene when it lacks one of kDualArmBases.
void checkDualArmScene(const scene::Scene& scene);

/// Q_P of one task's demonstrations against the Free-movement partition, next to random walks.
struct DemonstrationLikeness {
    std::string task;
    std::uint32_t seed = 0;  ///< of the demonstrations scored (free movement: another than the partition's)
    double humanLikeness = 0.0;
    double randomWalk = 0.0;  ///< mean of 5 walks with the same step lengths
};

/// Table I and Fig. 5: every base's demonstrations, mapping and basis; the Free-movement velocity
/// partition (cells of at least max(100, samples / 40)); Q_P of the demonstrations.
struct DemonstrationStep {
    std::map<std::string, synergy::SynergyBasis> bases;
    std::map<std::string, demos::MappingResult> mappings;
    synergy::VelocityPartition partition;
    std::vector<DemonstrationLikeness> likeness;  ///< per base, in name order
};
DemonstrationStep demonstrateDualArmTasks(const scene::Scene& scene, const demos::DemonstratorOptions& options);

/// Table III and Fig. 6.
struct LikenessStep {
    synergy::LikenessMatrix likeness;
    synergy::TaskMap map;  ///< 3-D, origin at free
};
LikenessStep compareDualArmTasks(const DemonstrationStep& demonstrations);

/// Table II's experiment: each task in the full space and with every base's PMDs, RRTConnect.
Experiment dualArmExperiment(const std::string& scenePath, std::uint32_t seed, int runs, double timeLimit, int threads,
                             int queries, int select);

/// Fig. 7's rows for a time metric of the records (cpu_ms: the whole run; planning_cpu_ms: the
/// planners alone): the full space sets each task's time range, every PMD case is a point.
std::vector<synergy::TimeRow> dualArmTimeRows(const std::vector<RunRecord>& records, const synergy::LikenessMatrix& likeness,
                                              const std::string& metric);

/// Table IV and the Bottle task: the new-task procedure on every demonstrated task and on
/// bottle (when the scene has it), with the Free-movement basis and the task bases as library.
std::vector<std::pair<std::string, NewTaskResult>> planDualArmNewTasks(const scene::Scene& scene,
                                                                       const planning::PlannerRegistry& registry,
                                                                       const std::map<std::string, synergy::SynergyBasis>& bases,
                                                                       const Experiment& experiment);

}  // namespace sinergia::experiments
