// One IK query of each method of seed 002 on a target of the circle study (issue: under 1 ms):
// the frame after one step along a virtual subject's trial, warm-started from the frame before,
// as the methods run along a path. IHMP and CMMP on models trained once (fewer epochs: the cost
// of a query does not depend on them).

#include "core/motion/ihmp.h"
#include "core/motion/least_norm_ik.h"
#include "core/motion/virtual_human.h"

#include <benchmark/benchmark.h>

namespace {
using namespace sinergia::motion;

struct Fixture {
    ArmScene scene = pepperArmScene();
    HumanTrial trial;
    IhmpModel model;
    PotentialEnergyOptions energy;

    Fixture()
    {
        VirtualHumanOptions human;
        human.subjects = 2;
        human.trials = 2;
        const auto trials = recordCircleStudy(scene, makeVirtualSubjects(human), human);
        std::vector<Demonstration> demonstrations;
        for (const auto& t : trials) demonstrations.push_back({t.joints, t.targets});
        IhmpTrainOptions options;
        options.network.maxEpochs = 200;
        model = trainIhmp(scene.model, demonstrations, options);
        trial = trials.front();
        energy.rest = scene.hanging;
    }
};

const Fixture& fixture()
{
    static const Fixture f;
    return f;
}

// frame k of the trial, solved from the subject's frame k - 1
void BM_Ihmp(benchmark::State& state)
{
    const Fixture& f = fixture();
    size_t k = 1;
    for (auto _ : state) {
        const std::vector<ArmTarget> one = {f.trial.targets[k]};
        benchmark::DoNotOptimize(solveIhmp(f.scene.model, f.model, one, f.trial.joints[k - 1]));
        k = k + 1 < f.trial.targets.size() ? k + 1 : 1;
    }
}

void BM_Cmmp(benchmark::State& state)
{
    const Fixture& f = fixture();
    size_t k = 1;
    for (auto _ : state) {
        const std::vector<ArmTarget> one = {f.trial.targets[k]};
        benchmark::DoNotOptimize(solveCmmp(f.scene.model, f.model.pooledDecision, one, f.trial.joints[k - 1], f.energy));
        k = k + 1 < f.trial.targets.size() ? k + 1 : 1;
    }
}

void BM_Tpe(benchmark::State& state)
{
    const Fixture& f = fixture();
    size_t k = 1;
    for (auto _ : state) {
        benchmark::DoNotOptimize(
            solvePotentialEnergyFrame(f.scene.model, f.trial.targets[k], f.trial.joints[k - 1], {true, true, true, true, true}, f.energy));
        k = k + 1 < f.trial.targets.size() ? k + 1 : 1;
    }
}

// LNA: one 10 ms step of the rate law (10 substeps of 1 ms)
void BM_Lna(benchmark::State& state)
{
    const Fixture& f = fixture();
    size_t k = 1;
    for (auto _ : state) {
        const std::vector<ArmTarget> two = {f.trial.targets[k - 1], f.trial.targets[k]};
        LeastNormOptions o;
        o.settleTime = 0.0;
        benchmark::DoNotOptimize(solveLeastNorm(f.scene.model, two, f.trial.joints[k - 1], o));
        k = k + 1 < f.trial.targets.size() ? k + 1 : 1;
    }
}

}  // namespace

BENCHMARK(BM_Ihmp)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Cmmp)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Tpe)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Lna)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
