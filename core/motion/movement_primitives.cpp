#include "core/motion/movement_primitives.h"

#include <algorithm>
#include <cassert>

namespace sinergia::motion {
namespace {

struct PrimitiveInfo {
    Primitive primitive;
    const char* name;
    std::array<bool, kArmDof> joints;
    std::array<bool, kMotionVariableCount> variables;  // SR, EP, ER, WP, WR
};

// seed 002 Table 1 with SEED_SPECS S6.2's active sets
constexpr std::array<PrimitiveInfo, kPrimitiveCount> kInfo = {{
    {Primitive::SREPWP, "SREPWP", {true, true, true, false, false}, {true, true, false, true, false}},
    {Primitive::ERWP, "ERWP", {false, false, false, true, false}, {false, false, true, true, false}},
    {Primitive::SREPRWP, "SREPRWP", {true, true, true, true, false}, {true, true, true, true, false}},
    {Primitive::SREPWPR, "SREPWPR", {true, true, true, false, true}, {true, true, false, true, true}},
    {Primitive::SRWP, "SRWP", {false, false, true, false, false}, {true, false, false, true, false}},
    {Primitive::SRWPR, "SRWPR", {false, false, true, false, true}, {true, false, false, true, true}},
    {Primitive::ERWPR, "ERWPR", {false, false, false, true, true}, {false, false, true, true, true}},
    {Primitive::SREPRWPR, "SREPRWPR", {true, true, true, true, true}, {true, true, true, true, true}},
}};

const PrimitiveInfo& info(Primitive p) { return kInfo[size_t(p)]; }

int hamming(const std::array<bool, kArmDof>& a, const std::array<bool, kArmDof>& b)
{
    int d = 0;
    for (int i = 0; i < kArmDof; ++i) d += a[size_t(i)] != b[size_t(i)];
    return d;
}

}  // namespace

const char* primitiveName(Primitive p) { return info(p).name; }

std::optional<Primitive> primitiveFromName(const std::string& name)
{
    for (const auto& i : kInfo)
        if (name == i.name) return i.primitive;
    return std::nullopt;
}

const char* levelName(PlanningLevel level)
{
    switch (level) {
    case PlanningLevel::Reaching: return "L1";
    case PlanningLevel::Grasping: return "L2";
    case PlanningLevel::OrientationHold: return "L3";
    }
    return "?";
}

std::array<bool, kArmDof> activeJoints(Primitive p) { return info(p).joints; }

int activeJointCount(Primitive p)
{
    const auto j = activeJoints(p);
    return int(std::count(j.begin(), j.end(), true));
}

std::array<bool, kMotionVariableCount> motionVariables(Primitive p) { return info(p).variables; }

bool hasWristRotation(Primitive p) { return info(p).joints[4]; }

std::array<Primitive, 4> levelPrimitives(PlanningLevel level)
{
    if (level == PlanningLevel::Reaching) return {Primitive::SREPWP, Primitive::ERWP, Primitive::SREPRWP, Primitive::SRWP};
    return {Primitive::SREPWPR, Primitive::SRWPR, Primitive::ERWPR, Primitive::SREPRWPR};
}

int modelIndex(PlanningLevel level, Primitive p)
{
    const auto ps = levelPrimitives(level);
    const auto found = std::find(ps.begin(), ps.end(), p);
    assert(found != ps.end());
    return 4 * (int(level) - 1) + int(found - ps.begin());
}

PlanningLevel modelLevel(int model) { return PlanningLevel(model / 4 + 1); }

Primitive modelPrimitive(int model) { return levelPrimitives(modelLevel(model))[size_t(model % 4)]; }

int jointGroup(int joint) { return joint < 3 ? 0 : joint == 3 ? 1 : 2; }

Primitive nearestPrimitive(const std::array<bool, kArmDof>& moving, PlanningLevel level)
{
    const auto candidates = levelPrimitives(level);
    Primitive best = candidates[0];
    int bestDistance = kArmDof + 1;
    // Table 1 order for ties
    for (const auto& i : kInfo) {
        if (std::find(candidates.begin(), candidates.end(), i.primitive) == candidates.end()) continue;
        const int d = hamming(moving, i.joints);
        if (d < bestDistance) {
            bestDistance = d;
            best = i.primitive;
        }
    }
    return best;
}

Primitive nearestPrimitive(const std::array<bool, kArmDof>& moving)
{
    Primitive best = Primitive::SREPWP;
    int bestDistance = kArmDof + 1;
    for (const auto& i : kInfo) {
        const int d = hamming(moving, i.joints);
        if (d < bestDistance) {
            bestDistance = d;
            best = i.primitive;
        }
    }
    return best;
}

std::vector<std::array<bool, kArmDof>> movingJoints(const std::vector<ArmVector>& joints, double threshold, int span)
{
    // speed groups: {theta1, theta2} (they move the elbow: SR with EP), {theta3} (SR alone),
    // {theta4} (ER), {theta5} (WR)
    constexpr std::array<int, kArmDof> kGroup = {0, 0, 1, 2, 3};
    const size_t n = joints.size();
    std::vector<std::array<double, 4>> speed(n, {0.0, 0.0, 0.0, 0.0});
    std::array<double, 4> peak = {0.0, 0.0, 0.0, 0.0};
    for (size_t k = 0; k < n && n > 1; ++k) {
        // central differences over +-span frames (shorter at the ends); the time step cancels in the ratio
        const size_t a = k < size_t(span) ? 0 : k - size_t(span), b = std::min(k + size_t(span), n - 1);
        const ArmVector v = (joints[b] - joints[a]) / double(b - a);
        speed[k] = {v.head<2>().norm(), std::abs(v[2]), std::abs(v[3]), std::abs(v[4])};
        for (size_t g = 0; g < 4; ++g) peak[g] = std::max(peak[g], speed[k][g]);
    }
    std::vector<std::array<bool, kArmDof>> moving(n);
    for (size_t k = 0; k < n; ++k)
        for (size_t j = 0; j < size_t(kArmDof); ++j) {
            const size_t g = size_t(kGroup[j]);
            moving[k][j] = peak[g] > 0.0 && speed[k][g] > threshold * peak[g];
        }
    return moving;
}

}  // namespace sinergia::motion
