// The annular-sector partition of the virtual walker's 216 demonstrations (seed 000, "Including
// base movements"; the issue: under 10 s on one core), and the walk and mapping before it.

#include "core/base/base_partition.h"
#include "core/base/marker_mapping.h"
#include "core/base/virtual_walker.h"
#include "core/scene/scene_loader.h"

#include <benchmark/benchmark.h>

namespace {

using namespace sinergia;

struct Walked {
    std::shared_ptr<const scene::Scene> scene;
    std::unique_ptr<base::MobileDualArm> robot;
    base::WalkRecording walks;
    demos::MappingResult mapping;
    Eigen::VectorXd reference;
};

const Walked& walked()
{
    static const Walked w = [] {
        Walked out;
        out.scene = scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/mobile_base/scene.yaml");
        out.robot = std::make_unique<base::MobileDualArm>(*out.scene);
        out.walks = base::recordWalks(*out.robot, base::TargetLayout{}, base::walkParameterGrid());
        out.reference = Eigen::VectorXd::Zero(out.scene->dofCount());
        const auto rest = base::restPosture(*out.robot);
        out.robot->setArmJoints(out.reference, 0, rest[0]);
        out.robot->setArmJoints(out.reference, 1, rest[1]);
        out.mapping = base::mapMarkers(*out.robot, out.walks.markers, out.reference);
        return out;
    }();
    return w;
}

void BM_PartitionOf216Demonstrations(benchmark::State& state)
{
    const Walked& w = walked();
    size_t sectors = 0;
    for (auto _ : state) {
        const synergy::SectorPartition p = base::partitionJointTable(*w.robot, base::TargetLayout{}, w.mapping.joints, {});
        sectors = p.leaves().size();
        benchmark::DoNotOptimize(sectors);
    }
    state.counters["samples"] = double(w.mapping.joints.samples.rows());
    state.counters["sectors"] = double(sectors);
}
BENCHMARK(BM_PartitionOf216Demonstrations)->Unit(benchmark::kMillisecond);

void BM_MapMarkersOf216Demonstrations(benchmark::State& state)
{
    const Walked& w = walked();
    for (auto _ : state) benchmark::DoNotOptimize(base::mapMarkers(*w.robot, w.walks.markers, w.reference).mapped);
}
BENCHMARK(BM_MapMarkersOf216Demonstrations)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_Walk216Demonstrations(benchmark::State& state)
{
    const Walked& w = walked();
    for (auto _ : state)
        benchmark::DoNotOptimize(base::recordWalks(*w.robot, base::TargetLayout{}, base::walkParameterGrid()).markers.samples.size());
}
BENCHMARK(BM_Walk216Demonstrations)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
