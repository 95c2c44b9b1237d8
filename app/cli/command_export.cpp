#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/common/error.h"
#include "core/planning/path_io.h"
#include "core/scene/scene_loader.h"
#include "core/trajectory/path_export.h"
#include "core/interop/kautham_controls.h"
#include "core/synergy/synergy_basis.h"

#include <iostream>
#include <memory>

namespace sinergia::cli {

int runExport(const std::vector<std::string>& args, const Services&)
{
    CliArgs cli(args, {{"format", "out", "arm", "period", "vel-scale", "acc-scale", "acc-limit", "scene", "lookahead", "gain", "blend", "method",
                        "max-deviation"},
                       {},
                       {"allow-approximate", "movej", "derivatives"},
                       1,
                       1,
                       "sinergia-cli export path.json --format csv|json|ros-yaml|urscript --out FILE [--period S] [--arm NAME] "
                       "[--vel-scale F] [--acc-scale F] [--acc-limit RAD/S2] [--method optimal|trapezoid] [--max-deviation RAD] "
                       "[--scene SCENE] [--movej] [--lookahead S] [--gain G] [--blend M] [--derivatives] [--allow-approximate]"});
    const std::string input = cli.positionals()[0];
    const planning::PathFile file = planning::readPathJson(input);
    trajectory::PathExportOptions options;
    options.format = cli.required("format");
    options.timed = options.format == "ros-yaml" || options.format == "urscript" || cli.option("period").has_value();
    options.period = cli.number("period", 0.008, 1e-4, 10.0);
    options.velocityScale = cli.number("vel-scale", 1.0, 1e-3, 1.0);
    options.accelerationScale = cli.number("acc-scale", 1.0, 1e-3, 1.0);
    options.acceleration = cli.number("acc-limit", 2.0, 1e-3, 1000.0);
    options.arm = cli.option("arm").value_or("");
    if (!options.arm.empty() && options.format != "ros-yaml" && options.format != "urscript")
        throw InputError("", 0, "--arm", "names the robot of a ros-yaml or urscript export; " + options.format + " writes every joint");
    const std::string method = cli.option("method").value_or("optimal");
    if (method != "optimal" && method != "trapezoid")
        throw InputError("", 0, "--method", "unknown timing '" + method + "' (optimal, trapezoid)");
    options.timeOptimal = method == "optimal";
    options.maxDeviation = cli.number("max-deviation", 0.05, 1e-4, 1.0);
    options.derivatives = cli.flag("derivatives");
    options.allowApproximate = cli.flag("allow-approximate");
    options.urscript.servo = !cli.flag("movej");
    options.urscript.lookahead = cli.number("lookahead", 0.1, 0.03, 0.2);  // URScript servoj's range
    options.urscript.gain = cli.number("gain", 300.0, 100.0, 2000.0);
    options.urscript.blend = cli.number("blend", 0.01, 0.0, 1.0);

    // timed exports take the limits of the scene the path was planned in
    std::shared_ptr<const scene::Scene> scene;
    if (options.timed) {
        // metadata.scene is absolute, or relative to the path file's folder
        const std::string scenePath = cli.option("scene").value_or(planning::resolveScenePath(file, input));
        if (scenePath.empty()) throw InputError("", 0, "--scene", "the path names no scene: give --scene for the joint limits");
        scene = scene::loadScene(scenePath);
    }
    const nlohmann::json report = trajectory::exportPath(file, scene.get(), input, cli.required("out"), options);
    printJson(report);
    if (report.contains("default_velocity_limit_joints") && !report["default_velocity_limit_joints"].empty())
        std::cerr << "sinergia-cli export: warning: no velocity limit in the URDF for " << report["default_velocity_limit_joints"].dump()
                  << ": timed at 1 rad/s (x --vel-scale)\n";
    if (!report.value("collision_free", true)) {
        std::cerr << "sinergia-cli export: the timed trajectory collides at sample " << report["collision"]["sample"] << " (t = "
                  << report["collision"]["time_s"] << " s: " << report["collision"]["reason"].get<std::string>()
                  << "); not written. --method trapezoid stays on the path's segments; a smaller --max-deviation keeps the blends nearer\n";
        return kExitFailed;
    }
    return kExitSuccess;
}

}  // namespace sinergia::cli

namespace sinergia::cli {

int runExportBasis(const std::vector<std::string>& args, const Services&)
{
    CliArgs cli(args, {{"format", "scene", "out"}, {}, {}, 1, 1,
                       "sinergia-cli export-basis basis.json --format cntr --scene SCENE --out FILE.cntr"});
    const std::string format = cli.required("format");
    if (format != "cntr") throw InputError("", 0, "--format", "unknown format '" + format + "' (cntr)");
    const synergy::SynergyBasis basis = synergy::readBasisJson(cli.positionals()[0]);
    auto scene = scene::loadScene(cli.required("scene"));
    const std::string out = cli.required("out");
    interop::writeKauthamControls(out, basis, *scene);
    printJson({{"out", out}, {"format", format}, {"controls", basis.q}, {"dofs", basis.dimension()}});
    return kExitSuccess;
}

}  // namespace sinergia::cli
