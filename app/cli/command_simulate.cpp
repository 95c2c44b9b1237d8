#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/scene/scene_loader.h"
#include "core/sim/execution_check.h"
#include "core/trajectory/exporters.h"

#include <sstream>

namespace sinergia::cli {

int runSimulate(const std::vector<std::string>& args, const Services&)
{
    CliArgs cli(args, {{"planned", "contact-tolerance", "settle"}, {}, {}, 2, 2,
                       "sinergia-cli simulate SCENE trajectory.json [--planned object,...] [--contact-tolerance M] [--settle S]"});
    auto scene = scene::loadScene(cli.positionals()[0]);
    const trajectory::Trajectory t = trajectory::readTrajectoryJson(cli.positionals()[1]);
    sim::ExecutionOptions options;
    options.contactTolerance = cli.number("contact-tolerance", options.contactTolerance, 0.0, 0.1);
    options.settleSeconds = cli.number("settle", options.settleSeconds, 0.0, 60.0);
    options.plannedObjects = cli.list("planned");
    const collision::CollisionWorld world(scene);
    sim::ExecutionReport report;
    try {
        report = sim::checkExecution(world, t, options);
    } catch (const InputError& e) {
        throw inFile(e, cli.positionals()[1]);  // the trajectory does not fit the scene
    }
    nlohmann::json contacts = nlohmann::json::array();
    for (const auto& c : report.contacts)
        contacts.push_back({{"pair", {c.first, c.second}}, {"time_s", c.time}, {"depth_m", c.depth}});
    nlohmann::json moved = nlohmann::json::array();
    for (const auto& m : report.movedObjects) moved.push_back({{"object", m.name}, {"displacement_m", m.displacement}, {"fell", m.fell}});
    auto violations = [](const std::vector<sim::LimitViolation>& list) {
        nlohmann::json out = nlohmann::json::array();
        for (const auto& v : list) out.push_back({{"joint", v.joint}, {"time_s", v.time}, {"value", v.value}, {"limit", v.limit}});
        return out;
    };
    printJson({{"clean", report.clean()}, {"unplanned_contacts", contacts}, {"moved_objects", moved},
               {"outside_limits", violations(report.outsideLimits)}, {"over_velocity_limits", violations(report.overVelocity)},
               {"peak_velocity_rad_s", report.peakVelocity}, {"peak_acceleration_rad_s2", report.peakAcceleration},
               {"simulated_s", report.simulatedSeconds}});
    return report.clean() ? kExitSuccess : kExitFailed;
}

}  // namespace sinergia::cli
