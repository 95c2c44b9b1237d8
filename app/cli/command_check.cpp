#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/collision/collision_context.h"
#include "core/scene/scene_loader.h"

namespace sinergia::cli {

int runCheck(const std::vector<std::string>& args, const Services&)
{
    CliArgs cli(args, {{"config"}, {}, {"distance"}, 1, 1,
                       "sinergia-cli check SCENE --config NAME|q1,...,qm [--distance]"});
    auto scene = scene::loadScene(cli.positionals()[0]);
    const Eigen::VectorXd q = scene->parseConfiguration(cli.required("config"), "--config");
    collision::CollisionWorld world(scene);
    collision::CollisionContext context(world);

    const bool inLimits = scene->withinLimits(q);
    const collision::CollisionReport report = context.check(q);
    nlohmann::json json;
    json["valid"] = inLimits && !report.inCollision;
    json["in_limits"] = inLimits;
    json["collisions"] = nlohmann::json::array();
    for (const auto& [a, b] : report.pairs) json["collisions"].push_back({a, b});
    if (!inLimits) {
        json["outside_limits"] = nlohmann::json::array();
        for (int i = 0; i < scene->dofCount(); ++i)
            if (q[i] < scene->lowerLimits()[i] - 1e-9 || q[i] > scene->upperLimits()[i] + 1e-9)
                json["outside_limits"].push_back(scene->jointNames()[i]);
    }
    if (cli.flag("distance")) {
        const collision::DistanceReport distance = context.minimumDistance(q);
        json["min_distance"] = finiteOrNull(distance.distance);
        json["closest_pair"] = distance.first.empty() ? nlohmann::json(nullptr) : nlohmann::json({distance.first, distance.second});
    }
    printJson(json);
    return json["valid"].get<bool>() ? kExitSuccess : kExitFailed;
}

}  // namespace sinergia::cli
