// sinergia-cli: every step of the workbench, headless.

#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/common/error.h"
#include "core/common/version.h"
#include "core/planning/planner_registry.h"

#include <functional>
#include <iostream>
#include <map>

namespace {

const char* kUsage = R"(usage: sinergia-cli COMMAND [ARGS]

Every SCENE is a scene file (.yaml) or a bare URDF file (.urdf).

  info SCENE [--json]                       robots, joints, obstacles, named configurations
  check SCENE --config NAME|q1,...          limits and collisions of one configuration
        [--distance]
  plan SCENE --start NAME|q --goal NAME|q   plan a path (prints metrics as JSON)
        [--planner RRTConnect] [--param key=value]... [--seed N]
        [--time-limit S] [--simplify] [--out path.json]
  plan SCENE --task NAME [--basis basis.json] [--queries 100] [--select 10]
        [--threads N] [--planner NAME] [--seed N] [--time-limit S] [--out path.json]
                                            task queries planned in parallel, in B_q of the basis
                                            (or in the full space without --basis)
  validate SCENE path.json                  re-check a path at the scene's resolution
        [--resolution RAD]
  export path.json --format csv|json|ros-yaml|urscript --out FILE [--period S] [--arm NAME]
        [--vel-scale F] [--acc-scale F] [--method optimal|trapezoid] [--max-deviation RAD]
        [--allow-approximate]               the path, or (with --period, ros-yaml, urscript) a timed
                                            trajectory within the joints' limits: time-optimal
                                            through blends of at most RAD (0.05) at the waypoints,
                                            or trapezoids stopping at each
  export-basis basis.json --format cntr --scene SCENE --out FILE.cntr
                                            a synergy basis as a Kautham control file
  simulate SCENE trajectory.json [--planned object,...]
                                            replay a timed trajectory in Bullet: unplanned contacts,
                                            moved objects, peak joint velocity and acceleration
  planners [--json]                         the planners and their parameters
  fk SCENE --config NAME|q --link ROBOT/LINK   pose of a link
  ik SCENE --link ROBOT/LINK --pose x,y,z,qw,qx,qy,qz [--config NAME|q]
                                            every IK solution for a link pose
  demo record SCENE --task NAME [--operators 3] [--executions 10] [--seed N] --out rec.csv
  demo import-bvh SCENE FILE.bvh [--rate 50] --out rec.csv
  demo map SCENE rec.csv [--reference NAME|q] --out joints.csv
  synergies compute joints.csv [--alpha 0.05] [--beta 0.05] [--name TASK] --out basis.json
  synergies show basis.json [--json]        Table I rows: variance per PMD, total, q, lambda
  synergies velocity joints.csv [--min-samples 500] --out partition.json [--kautham-xml tree.xml]
                                            velocity synergies in a k-d partition (seed 000)
  humanlike SCENE path.json --partition partition.json [--out segments.csv]
                                            the human-likeness index Q_P of a path
  likeness basis.json... [--names a,b,...] --out likeness.json
  taskmap likeness.json [--dims 3] [--origin NAME] --out map.json
  fit-time table.csv [--likeness likeness.json] --out fit.json
  plan-new-task SCENE --task NAME --free BASIS --library BASIS...
                                            seed 001 VI-B: plan with free movement, rank the library
                                            by likeness to the path's virtual basis, plan again
  bench EXPERIMENT.yaml --out DIR [--shard K/N] [--threads N] [--jobs N] [--runs N]
                                            Table II: per-run records, summary (md, csv), OMPL logs
  bench merge DIR... --out DIR              combine shards into the tables one run gives
  reproduce [SCENE] --out DIR [--runs 3] [--time-limit 5] [--seed 1] [--study dual-arm]
                                            seed 001's tables and figures as a report folder
  reproduce [ARM_SCENE] --study human-like-ik --out DIR [--subjects 5] [--trials 5] [--seed 1] [--epochs 5000]
                                            seed 002's circle experiment: Tables 5-6, Figs. 10-11, summary.json
  arm ik ARM_SCENE --method IHMP|CMMP|TPE|LNA --targets poses.csv --out joints.csv [--start q1,...,q5]
        [--tolerance 0.005] [--seed 1] [--model model.json]
                                            human-like IK for the 5-DOF arm along hand targets
  arm train ARM_SCENE --out model.json [--seed 1] [--subjects 5] [--trials 5] [--epochs 5000] [--hold-out K]
                                            IHMP's and CMMP's models trained on the virtual human, as a file
  arm import-mot FILE.mot --out joints.csv [--scene ARM_SCENE]
                                            OpenSim upper-limb angles mapped onto the 5-DOF arm
  version

Exit codes: 0 success, 1 the operation ran but failed (no path, invalid), 2 bad input.
)";

}  // namespace

int main(int argc, char** argv)
{
    using namespace sinergia;
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" ||
        std::string(argv[1]) == "help") {
        std::cout << kUsage;
        return argc < 2 ? cli::kExitBadInput : cli::kExitSuccess;
    }
    const std::string command = argv[1];
    const std::vector<std::string> args(argv + 2, argv + argc);
    if (command == "version" || command == "--version") {
        std::cout << "sinergia-cli " << kVersion << "\n";
        return cli::kExitSuccess;
    }

    const planning::PlannerRegistry planners = planning::PlannerRegistry::withOmplPlanners();
    const cli::Services services{planners};
    const std::map<std::string, std::function<int(const std::vector<std::string>&, const cli::Services&)>> commands = {
        {"info", cli::runInfo},         {"check", cli::runCheck},   {"plan", cli::runPlan},
        {"validate", cli::runValidate}, {"export", cli::runExport}, {"export-basis", cli::runExportBasis},
        {"simulate", cli::runSimulate}, {"planners", cli::runPlanners},
        {"fk", cli::runFk},             {"ik", cli::runIk},         {"demo", cli::runDemo},
        {"synergies", cli::runSynergies}, {"likeness", cli::runLikeness}, {"taskmap", cli::runTaskMap},
        {"fit-time", cli::runFitTime},  {"bench", cli::runBench},
        {"plan-new-task", cli::runPlanNewTask}, {"reproduce", cli::runReproduce},
        {"humanlike", cli::runHumanLike}, {"arm", cli::runArm},
    };
    auto found = commands.find(command);
    if (found == commands.end()) {
        std::cerr << "sinergia-cli: unknown command '" << command << "'\n\n" << kUsage;
        return cli::kExitBadInput;
    }
    try {
        return found->second(args, services);
    } catch (const InputError& e) {
        std::cerr << "sinergia-cli " << command << ": " << e.what() << "\n";
        return cli::kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << "sinergia-cli " << command << ": internal error: " << e.what() << "\n";
        return cli::kExitFailed;
    }
}
