#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/planning/path_io.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/human_likeness.h"
#include "core/synergy/velocity_partition.h"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace sinergia::cli {

int runHumanLike(const std::vector<std::string>& args, const Services&)
{
    CliArgs cli(args, {{"partition", "out", "worst", "random-walks", "seed"}, {}, {}, 2, 2,
                       "sinergia-cli humanlike SCENE path.json|joints.csv --partition partition.json [--worst 5] "
                       "[--out segments.csv] [--random-walks N [--seed 1]]"});
    // every option read before anything is computed or written
    const size_t worstCount = size_t(cli.integer("worst", 5, 0, 100000));
    const long long walks = cli.integer("random-walks", 0, 0, 10000);
    if (cli.option("seed") && walks == 0) throw InputError("", 0, "--seed", "seeds the random walks: give --random-walks N");
    const auto seed = std::uint32_t(cli.integer("seed", 1, 0, limits::kMaxSeed));
    auto scene = scene::loadScene(cli.positionals()[0]);
    const std::string input = cli.positionals()[1];
    const synergy::VelocityPartition partition = synergy::readVelocityPartition(cli.required("partition"));
    // a planned path, or a joint-space recording scored run by run
    const bool recording = std::filesystem::path(input).extension() == ".csv";
    synergy::JointTable table;
    synergy::HumanLikeness q;
    if (recording) {
        table = synergy::readJointCsv(input);
        if (table.jointNames != scene->jointNames()) throw InputError(input, 0, "header", "the table's joints are not the scene's");
        q = synergy::tableHumanLikeness(partition, table);
    } else {
        const planning::PathFile file = planning::readPathJson(input);
        if (file.path.jointNames != scene->jointNames())
            throw InputError(input, 0, "joint_names", "the path's joints are not the scene's");
        q = synergy::humanLikeness(partition, file.path.waypoints, file.path.jointNames);
        table.jointNames = file.path.jointNames;
        table.samples.resize(Eigen::Index(file.path.waypoints.size()), Eigen::Index(table.jointNames.size()));
        for (size_t i = 0; i < file.path.waypoints.size(); ++i) table.samples.row(Eigen::Index(i)) = file.path.waypoints[i].transpose();
    }
    std::vector<synergy::SegmentHumanLikeness> worst = q.segments;
    std::stable_sort(worst.begin(), worst.end(), [](const auto& a, const auto& b) { return a.eta * a.length > b.eta * b.length; });
    worst.resize(std::min<size_t>(worst.size(), worstCount));
    nlohmann::json worstJson = nlohmann::json::array();
    for (const auto& s : worst) worstJson.push_back({{"segment", s.segment}, {"eta", s.eta}, {"length_rad", s.length}});
    if (auto out = cli.option("out")) {
        std::ostringstream csv;
        csv << std::setprecision(10) << "segment,length_rad,eta\n";
        for (const auto& s : q.segments) csv << s.segment << ',' << s.length << ',' << s.eta << '\n';
        writeFileAtomically(*out, csv.str());
    }
    nlohmann::json json = {{"human_likeness", q.index}, {"length_rad", q.length}, {"segments", q.segments.size()},
                           {"zero_length_steps", q.zeroLengthSteps}, {"worst_segments", worstJson}};
    if (recording) json["runs"] = synergy::tableRuns(table).size();
    if (walks > 0) {
        const synergy::RandomWalkBaseline baseline = synergy::randomWalkBaseline(partition, table, int(walks), seed);
        json["random_walk"] = {{"walks", baseline.walks}, {"seed", seed}, {"mean", baseline.mean}, {"sd", baseline.sd}};
    }
    printJson(json);
    return kExitSuccess;
}

}  // namespace sinergia::cli
