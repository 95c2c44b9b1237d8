// Q_P of a 1,000-waypoint path against a 64-cell velocity partition (issue: well under 10 ms),
// with the same path against a one-cell partition as the baseline in the same run.

#include "core/synergy/human_likeness.h"

#include <benchmark/benchmark.h>

#include <random>

namespace {
using namespace sinergia::synergy;

/// Synthetic 12-D velocity samples: positions uniform in [-1, 1]^12, velocities depending on
/// the region (so cells differ), 40 000 of them.
VelocitySamples samples()
{
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> unit(-1, 1);
    std::normal_distribution<double> normal;
    VelocitySamples s;
    for (int j = 0; j < 12; ++j) s.jointNames.push_back("j" + std::to_string(j));
    const int n = 40000;
    s.positions.resize(n, 12);
    s.velocities.resize(n, 12);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < 12; ++j) {
            s.positions(i, j) = unit(rng);
            s.velocities(i, j) = 0.3 * normal(rng) + (s.positions(i, (j + 1) % 12) > 0 ? 0.5 : -0.5);
        }
    return s;
}

std::vector<Eigen::VectorXd> path(int waypoints)
{
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> unit(-0.9, 0.9);
    std::vector<Eigen::VectorXd> out;
    for (int i = 0; i < waypoints; ++i) {
        Eigen::VectorXd q(12);
        for (int j = 0; j < 12; ++j) q[j] = unit(rng);
        out.push_back(q);
    }
    return out;
}

void run(benchmark::State& state, int depth)
{
    static const VelocitySamples data = samples();
    const VelocityPartition partition = buildVelocityPartition(data, 100, depth);
    const auto waypoints = path(1000);
    double q = 0.0;
    for (auto _ : state) {
        q = humanLikeness(partition, waypoints, data.jointNames).index;
        benchmark::DoNotOptimize(q);
    }
    state.counters["cells"] = double(partition.leaves().size());
    state.counters["Q_P"] = q;
}

void BM_HumanLikeness64Cells(benchmark::State& state) { run(state, 6); }
void BM_HumanLikenessOneCell(benchmark::State& state) { run(state, 0); }

BENCHMARK(BM_HumanLikeness64Cells)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HumanLikenessOneCell)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
