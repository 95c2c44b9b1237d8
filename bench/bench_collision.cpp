// One full collision check of the dual-arm scene (every checked pair, stop at the first
// contact), with the bundled primitive robots and with the real UR5 meshes in the same mount;
// the listed-pairs search against FCL's broadphase trees as the baseline, in the same run.
// The hands (issue 14): the same dual-arm scene with a 16-joint Allegro hand on each arm, and the
// right arm-hand alone at its table (scenes/hand_arm); the issue bounds the dual-arm check with
// hands at well under 3x the check without them (the ratio of BM_DualArmHands to BM_DualArmPrimitives).
// Issue 17: the box hierarchy (PairSearch::Hierarchy: tight boxes, a box hierarchy along the
// kinematic trees; the default unless robot links collide with meshes) against the listed pairs
// (PairSearch::PairList, the search before it): the *PairList benchmarks run the same checks
// through the listed pairs, and every benchmark of the hierarchy reports `vs_pair_list`, the listed pairs' time over its own on the same
// configurations, timed in alternation in the same run (> 1: the hierarchy is faster).
// Run: build/bench/bench_collision   (Release; the binary says which build it is)

#include "core/collision/collision_context.h"
#include "core/scene/scene_loader.h"

#include "bench/bench_scenes.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>

namespace {
using namespace sinergia;

const std::string kScene = bench::kDualArmScene;
using bench::meshScene;

std::vector<Eigen::VectorXd> configurations(const scene::Scene& scene, int count)
{
    // named configurations plus seeded random ones within the limits
    std::vector<Eigen::VectorXd> qs;
    for (const auto& [name, q] : scene.namedConfigurations()) qs.push_back(q);
    std::mt19937 rng(42);
    while (static_cast<int>(qs.size()) < count) {
        Eigen::VectorXd q(scene.dofCount());
        for (int i = 0; i < scene.dofCount(); ++i)
            q[i] = std::uniform_real_distribution<double>(scene.lowerLimits()[i], scene.upperLimits()[i])(rng);
        qs.push_back(q);
    }
    return qs;
}

// only collision-free configurations: every checked pair is tested (no early exit)
std::vector<Eigen::VectorXd> freeConfigurations(const scene::Scene& scene, const collision::CollisionWorld& world, int count)
{
    collision::CollisionContext context(world);
    std::vector<Eigen::VectorXd> qs;
    for (const auto& q : configurations(scene, 20000))
        if (static_cast<int>(qs.size()) < count && !context.inCollision(q)) qs.push_back(q);
    return qs;
}

// seconds per check of `search` over qs, the better of several alternating rounds
double secondsPerCheck(collision::CollisionContext& context, const std::vector<Eigen::VectorXd>& qs, bool fullReport)
{
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    int colliding = 0;
    for (int round = 0; round < 8; ++round)
        for (const auto& q : qs) colliding += fullReport ? context.check(q).inCollision : context.inCollision(q);
    benchmark::DoNotOptimize(colliding);
    return std::chrono::duration<double>(Clock::now() - start).count() / double(8 * qs.size());
}

// the listed pairs' time over `search`'s on the same configurations, each the best of 5 alternating tries
double ratioToPairList(const collision::CollisionWorld& world, collision::PairSearch search,
                       const std::vector<Eigen::VectorXd>& qs, bool fullReport)
{
    collision::CollisionContext listed(world, collision::PairSearch::PairList), other(world, search);
    double bestListed = 1e9, bestOther = 1e9;
    for (int k = 0; k < 5; ++k) {
        bestListed = std::min(bestListed, secondsPerCheck(listed, qs, fullReport));
        bestOther = std::min(bestOther, secondsPerCheck(other, qs, fullReport));
    }
    return bestListed / bestOther;
}

void runChecks(benchmark::State& state, const std::string& path, bool fullReport,
               collision::PairSearch search = collision::PairSearch::Hierarchy, bool onlyFree = false)
{
    if (path.empty()) {
        state.SkipWithError("shared/data not found: no real UR5 meshes");
        return;
    }
    auto scene = scene::loadScene(path);
    collision::CollisionWorld world(scene);
    collision::CollisionContext context(world, search);
    const auto qs = onlyFree ? freeConfigurations(*scene, world, 256) : configurations(*scene, 256);
    size_t i = 0;
    int colliding = 0;
    for (auto _ : state) {
        const auto& q = qs[i++ % qs.size()];
        if (fullReport) colliding += context.check(q).inCollision;
        else colliding += context.inCollision(q);
    }
    state.counters["colliding_share"] = double(colliding) / double(state.iterations());
    state.counters["checked_pairs"] = world.checkedPairCount();
    if (search != collision::PairSearch::PairList) state.counters["vs_pair_list"] = ratioToPairList(world, search, qs, fullReport);
}

void BM_DualArmPrimitives(benchmark::State& state) { runChecks(state, kScene, false); }
void BM_DualArmRealMeshes(benchmark::State& state) { runChecks(state, meshScene(), false); }
void BM_DualArmPrimitivesAllPairs(benchmark::State& state) { runChecks(state, kScene, true); }
void BM_DualArmRealMeshesAllPairs(benchmark::State& state) { runChecks(state, meshScene(), true); }

const std::string kDualArmHands = SINERGIA_SOURCE_DIR "/scenes/dual_arm_hands/scene.yaml";
const std::string kHandArm = SINERGIA_SOURCE_DIR "/scenes/hand_arm/scene.yaml";
void BM_DualArmHands(benchmark::State& state) { runChecks(state, kDualArmHands, false); }
void BM_DualArmHandsAllPairs(benchmark::State& state) { runChecks(state, kDualArmHands, true); }
void BM_HandArm(benchmark::State& state) { runChecks(state, kHandArm, false); }
// the cost of a check that finds no contact: the one every free state of a plan pays
void BM_DualArmFree(benchmark::State& state) { runChecks(state, kScene, false, collision::PairSearch::Hierarchy, true); }
void BM_DualArmHandsFree(benchmark::State& state) { runChecks(state, kDualArmHands, false, collision::PairSearch::Hierarchy, true); }
void BM_HandArmFree(benchmark::State& state) { runChecks(state, kHandArm, false, collision::PairSearch::Hierarchy, true); }

// the baseline of issue 17: the same checks through the listed pairs
const auto kPairList = collision::PairSearch::PairList;
void BM_DualArmHandsPairList(benchmark::State& state) { runChecks(state, kDualArmHands, false, kPairList); }
void BM_DualArmFreePairList(benchmark::State& state) { runChecks(state, kScene, false, kPairList, true); }
void BM_DualArmHandsFreePairList(benchmark::State& state) { runChecks(state, kDualArmHands, false, kPairList, true); }
void BM_HandArmFreePairList(benchmark::State& state) { runChecks(state, kHandArm, false, kPairList, true); }

// the baseline: FCL's broadphase trees instead of the listed pairs
void BM_DualArmPrimitivesBroadphase(benchmark::State& state) { runChecks(state, kScene, false, collision::PairSearch::Broadphase); }
void BM_DualArmRealMeshesBroadphase(benchmark::State& state) { runChecks(state, meshScene(), false, collision::PairSearch::Broadphase); }

BENCHMARK(BM_DualArmPrimitivesBroadphase)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DualArmRealMeshesBroadphase)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DualArmPrimitives)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DualArmRealMeshes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DualArmPrimitivesAllPairs)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DualArmRealMeshesAllPairs)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DualArmHands)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DualArmHandsAllPairs)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HandArm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DualArmFree)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DualArmHandsFree)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HandArmFree)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DualArmHandsPairList)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DualArmFreePairList)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DualArmHandsFreePairList)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HandArmFreePairList)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
