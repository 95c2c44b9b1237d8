#pragma once

#include "core/base/mobile_robot.h"
#include "core/base/target_layout.h"
#include "core/synergy/joint_table.h"
#include "core/synergy/sector_partition.h"

#include <set>
#include <string>

namespace sinergia::base {

/// The annular-sector partition (SEED_SPECS S5.5) of a mobile base's joint table: each row's
/// base (x, y) in the polar frame of the targets at theta_t = 0 (the frame mapMarkers expresses
/// every execution in), its 12 arm joints the torso configuration. Columns are found by the
/// robot's joint names; rows of the executions in `leftOut` are not used (held-out queries).
/// The partition names the base joints, so that planning::SectorSpace finds them. Each leaf
/// also gets its base-and-arms basis (synergy::addBaseAndArmBases) from the rows' base
/// position and, with SectorPca::BaseAndArms (the default), their yaw; Arms: the arms' bases alone.
/// @param source  the table's file, for errors ("" when computed)
/// @throws InputError naming the file and the missing column, or the partition's own errors.
synergy::SectorPartition partitionJointTable(const MobileDualArm& robot, const TargetLayout& layout, const synergy::JointTable& table,
                                             const synergy::SectorRules& rules, const std::set<int>& leftOut = {},
                                             const std::string& source = "",
                                             synergy::SectorPca pca = synergy::SectorPca::BaseAndArms);

}  // namespace sinergia::base
