#pragma once

#include "core/motion/arm_model.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace sinergia::motion {

/// The eight movement primitives of seed 002, Table 1, in the table's order.
enum class Primitive { SREPWP, ERWP, SREPRWP, SREPWPR, SRWP, SRWPR, ERWPR, SREPRWPR };
inline constexpr int kPrimitiveCount = 8;
inline constexpr std::array<Primitive, kPrimitiveCount> kPrimitives = {
    Primitive::SREPWP, Primitive::ERWP,  Primitive::SREPRWP, Primitive::SREPWPR,
    Primitive::SRWP,   Primitive::SRWPR, Primitive::ERWPR,   Primitive::SREPRWPR};

/// The motion variables (seed 002 S3.1; recognition neurons N1-N5 of Table 3).
enum class MotionVariable { SR, EP, ER, WP, WR };
inline constexpr int kMotionVariableCount = 5;

/// Planning levels of the hierarchical planning strategy (seed 002 S2.2.2).
enum class PlanningLevel { Reaching = 1, Grasping = 2, OrientationHold = 3 };
inline constexpr int kLevelCount = 3;

const char* primitiveName(Primitive p);
std::optional<Primitive> primitiveFromName(const std::string& name);
const char* levelName(PlanningLevel level);

/// Joints each primitive drives (SEED_SPECS S6.2's mapping): SR with EP -> {1,2,3}, SR alone ->
/// {3}, ER -> {4}, WR -> {5}. The other joints hold theta(t - 1) (eq. 19).
std::array<bool, kArmDof> activeJoints(Primitive p);
int activeJointCount(Primitive p);
/// The motion variables a primitive involves (its active recognition neurons N1-N5).
std::array<bool, kMotionVariableCount> motionVariables(Primitive p);
/// True for the primitives with WR (the wrist leads): levels 2 and 3 use these, level 1 the others.
bool hasWristRotation(Primitive p);
/// The four primitives of a level (S6.4: L1 without WR, L2 and L3 with WR).
std::array<Primitive, 4> levelPrimitives(PlanningLevel level);
/// Index 0..11 of the HPS-MP model (level, primitive): level-major, primitives in levelPrimitives order.
int modelIndex(PlanningLevel level, Primitive p);
inline constexpr int kModelCount = 12;
PlanningLevel modelLevel(int model);
Primitive modelPrimitive(int model);

/// Joint groups of the physiological joints: shoulder {1,2,3}, elbow {4}, wrist {5} (0-based 0..4).
int jointGroup(int joint);

/// The primitive of one level whose active joints are nearest (Hamming distance) to `moving`;
/// ties go to the primitive listed first in Table 1.
Primitive nearestPrimitive(const std::array<bool, kArmDof>& moving, PlanningLevel level);
/// The primitive of all eight nearest to `moving` (ties: Table 1 order).
Primitive nearestPrimitive(const std::array<bool, kArmDof>& moving);

/// Labels of one demonstration (S6.5): a speed group is moving at frame k when its speed (the
/// norm of its joint velocities, central differences over +-span frames: 0.1 s at 100 Hz, which
/// averages out physiological tremor of 8-12 Hz) exceeds `threshold` times the group's peak
/// speed over the trial. Groups: {theta1, theta2} (the shoulder moving the elbow, SR with EP),
/// {theta3} (SR alone), {theta4} (ER), {theta5} (WR). Returns one moving-joint mask per frame.
std::vector<std::array<bool, kArmDof>> movingJoints(const std::vector<ArmVector>& joints, double threshold = 0.05,
                                                   int span = 5);

}  // namespace sinergia::motion
