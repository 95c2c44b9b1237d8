#pragma once

#include "core/planning/motion_planner.h"
#include "core/planning/sector_space.h"
#include "core/synergy/sector_partition.h"

#include <functional>
#include <string>
#include <vector>

namespace sinergia::planning {
class PlannerRegistry;
}
namespace sinergia::synergy {
struct SectorRules;
}

namespace sinergia::cli {

class CliArgs;

/// Services built once in main() and handed to the commands.
struct Services {
    const planning::PlannerRegistry& planners;
};

/// Each returns the process exit code; InputError escapes to main(), which reports it.
int runInfo(const std::vector<std::string>& args, const Services& services);
int runCheck(const std::vector<std::string>& args, const Services& services);
int runPlan(const std::vector<std::string>& args, const Services& services);
int runValidate(const std::vector<std::string>& args, const Services& services);
int runExport(const std::vector<std::string>& args, const Services& services);
int runExportBasis(const std::vector<std::string>& args, const Services& services);
int runSimulate(const std::vector<std::string>& args, const Services& services);
int runPlanners(const std::vector<std::string>& args, const Services& services);
int runFk(const std::vector<std::string>& args, const Services& services);
int runIk(const std::vector<std::string>& args, const Services& services);
int runDemo(const std::vector<std::string>& args, const Services& services);
int runSynergies(const std::vector<std::string>& args, const Services& services);
int runLikeness(const std::vector<std::string>& args, const Services& services);
int runTaskMap(const std::vector<std::string>& args, const Services& services);
int runFitTime(const std::vector<std::string>& args, const Services& services);
int runBench(const std::vector<std::string>& args, const Services& services);
int runPlanNewTask(const std::vector<std::string>& args, const Services& services);
int runReproduce(const std::vector<std::string>& args, const Services& services);
/// `kautham import`: a Kautham problem as a scene, a control basis and planner settings.
int runKautham(const std::vector<std::string>& args, const Services& services);
/// `base walk|map|partition`: the mobile base of seed 000.
int runBase(const std::vector<std::string>& args, const Services& services);
/// `--min-samples`, `--likeness-stop`, `--f parent|siblings` and `--pca
/// base+arms|position+arms|arms` of the annular-sector partition, for `base partition` and
/// `reproduce --study mobile-base`.
/// @return what the sectors' bases hold (base+arms when not given)
synergy::SectorPca readSectorRuleOptions(const CliArgs& cli, synergy::SectorRules& rules);
/// `--kernel-width F` (a multiple of Silverman's rule, 1 when not given) of `plan --sectors` and
/// `reproduce --study mobile-base`; exit 2 naming it for a value out of (0, 100] or with a draw
/// other than demonstrations.
double readKernelWidth(const CliArgs& cli, planning::SectorDraw draw);
/// `--motion-order halving|in-order` of every command that plans (halving when not given).
/// @throws InputError naming --motion-order for any other value.
planning::MotionCheckOrder readMotionOrder(const CliArgs& cli);
/// --metric radians|ranges, `fallback` when not given; exit 2 naming --metric otherwise.
planning::JointMetric readMetric(const CliArgs& cli, planning::JointMetric fallback = planning::JointMetric::Radians);
/// `reproduce --study mobile-base` (the arguments without --study).
int runReproduceMobileBase(const std::vector<std::string>& args, const Services& services);

/// A study `reproduce --study NAME` runs: it computes in core/experiments and writes its report
/// folder (README.md, figures, summary.json) from the arguments that follow.
struct Study {
    std::string name;
    std::string summary;
    std::function<int(const std::vector<std::string>& args, const Services& services)> run;
};
/// Every study, the default (dual-arm) first.
const std::vector<Study>& studies();
int runHumanLike(const std::vector<std::string>& args, const Services& services);
/// `arm ik` and `arm import-mot`: the 5-DOF arm of seed 002.
int runArm(const std::vector<std::string>& args, const Services& services);
/// `reproduce --study human-like-ik` (the arguments without --study).
int runReproduceHumanLikeIk(const std::vector<std::string>& args);
/// `reproduce --study hand-arm` (the arguments without --study).
int runReproduceHandArm(const std::vector<std::string>& args, const Services& services);
/// `grasp record|analyse`: grasp demonstrations with the virtual glove, and their phases, families and synergies.
int runGrasp(const std::vector<std::string>& args, const Services& services);

}  // namespace sinergia::cli
