// sinergia-cli: every step of the workbench, headless.

#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/common/error.h"
#include "core/common/version.h"
#include "core/planning/planner_registry.h"
#include "core/scene/scene_loader.h"

#include <functional>
#include <iostream>
#include <map>

namespace {

const char* kUsage = R"(usage: sinergia-cli COMMAND [ARGS]    (sinergia-cli COMMAND --help: its options)

Every SCENE is a scene file (.yaml), a bare URDF file (.urdf) or a Kautham problem (.xml;
--models DIR, with any command, adds a folder where its models are looked for).

  info SCENE                 robots, joints, obstacles, named configurations
  check SCENE                limits and collisions of one configuration
  plan SCENE                 a path start -> goal or a task's queries, in the full space or a basis's B_q
  validate SCENE path.json   re-check a path at the scene's (or a given) resolution
  export path.json           the path, or a timed trajectory: CSV, JSON, ROS JointTrajectory YAML, URScript
  export-basis basis.json    a synergy basis as a Kautham control file
  simulate SCENE traj.json   replay a timed trajectory in Bullet: contacts, moved objects, peaks
  planners                   the planners and their declared parameters
  fk SCENE                   the pose of a link
  ik SCENE                   every IK solution for a link pose
  demo record|import-bvh|map demonstrations: virtual demonstrator, BVH motion capture, mapping onto the arms
  synergies compute|show|velocity
                             synergy bases (Table I), velocity synergies in a k-d partition (seed 000)
  humanlike SCENE FILE       the human-likeness index Q_P of a path or a joint table
  likeness basis.json...     Table III: likeness between bases
  taskmap likeness.json      Fig. 6: the task map
  fit-time table.csv         Fig. 7: planning time against likeness and PMDs
  plan-new-task SCENE        seed 001 VI-B: free movement, the most alike basis, plan again
  bench EXPERIMENT.yaml      Table II: records, summaries, OMPL logs (bench merge DIR...: shards into one)
  reproduce                  a seed's study as a report folder (--study dual-arm | human-like-ik | hand-arm | mobile-base | all)
  grasp record|analyse       grasp demonstrations (virtual CyberGlove), their phases, families and hand synergies
  base walk|map|partition    the mobile base: walker marker recordings, their mapping, the annular-sector partition
  arm ik|train|import-mot    human-like IK for the 5-DOF arm, its trained models as files, OpenSim motions onto it
  kautham import PROBLEM.xml a Kautham problem as a scene, a control basis and planner settings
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
    std::vector<std::string> args;
    std::vector<std::string> models;  // --models DIR: folders of Kautham problems' models, for every command
    for (int i = 2; i < argc; ++i) {
        if (std::string(argv[i]) == "--models") {
            if (i + 1 >= argc) {
                std::cerr << "sinergia-cli " << command << ": --models: expected a folder\n";
                return cli::kExitBadInput;
            }
            models.push_back(argv[++i]);
        } else {
            args.push_back(argv[i]);
        }
    }
    scene::setKauthamModelFolders(models);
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
        {"humanlike", cli::runHumanLike}, {"arm", cli::runArm},   {"grasp", cli::runGrasp}, {"base", cli::runBase},
        {"kautham", cli::runKautham},
    };
    auto found = commands.find(command);
    if (found == commands.end()) {
        std::cerr << "sinergia-cli: unknown command '" << command << "'\n\n" << kUsage;
        return cli::kExitBadInput;
    }
    try {
        return found->second(args, services);
    } catch (const cli::HelpRequested& help) {
        std::cout << help.what();
        return cli::kExitSuccess;
    } catch (const InputError& e) {
        std::cerr << "sinergia-cli " << command << ": " << e.what() << "\n";
        return cli::kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << "sinergia-cli " << command << ": internal error: " << e.what() << "\n";
        return cli::kExitFailed;
    }
}
