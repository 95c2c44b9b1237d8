#include "core/motion/coupling_layout.h"

#include <algorithm>
#include <cmath>

namespace sinergia::motion {
namespace {

// neurons a model shares with the same primitive's model one level up (L2 -> L3), S6.6
int sharedWithNextLevel(Primitive p)
{
    switch (p) {
    case Primitive::SREPWPR: return 4;
    case Primitive::SRWPR: return 3;
    case Primitive::ERWPR: return 3;
    case Primitive::SREPRWPR: return 4;
    default: return 0;
    }
}

// sub-areas for M neurons: shared equally by the physiological joints (shoulder, elbow, wrist)
// the primitive drives, the remainder to the shoulder first; interleaved, so that any leading
// share (the neurons an L3 model takes over from L2) covers every sub-area
std::vector<int> allotAreas(Primitive p, int m)
{
    const auto joints = activeJoints(p);
    std::array<bool, 3> driven = {false, false, false};
    for (int j = 0; j < kArmDof; ++j)
        if (joints[size_t(j)]) driven[size_t(jointGroup(j))] = true;
    const int groups = int(driven[0]) + int(driven[1]) + int(driven[2]);
    std::array<int, 3> count = {0, 0, 0};
    int given = 0;
    for (size_t g = 0; g < 3; ++g)
        if (driven[g]) given += count[g] = m / groups;
    for (size_t g = 0; g < 3 && given < m; ++g)
        if (driven[g]) {
            ++count[g];
            ++given;
        }
    std::vector<int> areas;
    while (int(areas.size()) < m)
        for (int g = 0; g < 3; ++g)
            if (count[size_t(g)] > 0) {
                areas.push_back(g);
                --count[size_t(g)];
            }
    return areas;
}

}  // namespace

int modelNeuronCount(int activeJoints) { return int(std::ceil(std::sqrt(6.0 * activeJoints) - 1e-12)); }

int CouplingLayout::sharedCount() const
{
    std::vector<int> uses(size_t(coupling), 0);
    for (const auto& n : neurons)
        for (int k : n) ++uses[size_t(k)];
    return int(std::count_if(uses.begin(), uses.end(), [](int u) { return u > 1; }));
}

CouplingLayout CouplingLayout::standard()
{
    CouplingLayout layout;
    for (int i = 0; i < kModelCount; ++i) {
        const Primitive p = modelPrimitive(i);
        const PlanningLevel level = modelLevel(i);
        auto& code = layout.recognitionCode[size_t(i)];
        const auto variables = motionVariables(p);
        for (int v = 0; v < kMotionVariableCount; ++v) code[size_t(v)] = variables[size_t(v)] ? 1.0 : 0.0;
        code[size_t(kMotionVariableCount + int(level) - 1)] = 1.0;

        const int m = modelNeuronCount(activeJointCount(p));
        const std::vector<int> areas = allotAreas(p, m);
        int shared = 0;
        if (level == PlanningLevel::OrientationHold) shared = sharedWithNextLevel(p);
        auto& mine = layout.neurons[size_t(i)];
        // the L3 model reuses the first `shared` neurons of the same primitive's L2 model
        if (shared > 0) {
            const auto& l2 = layout.neurons[size_t(modelIndex(PlanningLevel::Grasping, p))];
            mine.assign(l2.begin(), l2.begin() + shared);
        }
        for (int k = shared; k < m; ++k) {
            mine.push_back(layout.coupling++);
            layout.area.push_back(areas[size_t(k)]);
        }
    }
    return layout;
}

}  // namespace sinergia::motion
