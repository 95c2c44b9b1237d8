#pragma once

#include "core/synergy/synergy_basis.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace sinergia::experiments {
struct HandArmSetup;
}
namespace sinergia::planning {
struct SynergyGuidance;
}
namespace sinergia::synergy {
struct VelocityPartition;
}

namespace sinergia::app {

/// One candidate goal of a multi-goal run: a grasp of the session's object by one family.
struct GoalCandidate {
    std::string name;     ///< "grasp <family>"
    std::string family;
    Eigen::VectorXd q;    ///< scene configuration [rad]; empty when not valid
    bool valid = false;
    std::string why;      ///< why it is not valid
    std::string basis;    ///< the session basis of its synergies: the family's grasp phase
};

/// A hand-arm session's grasp analysis (seed 000, "Including hand movements"): the grasp goals
/// on an object, the bases that guide SynergyRRTConnect (the pre-grasp basis for the start
/// tree, a family's grasp basis for each goal tree) and the phases-and-families table. Kept in
/// the session; the bases themselves are session bases over the hand's joints.
struct GraspSet {
    std::string object;
    std::string startBasis;                  ///< the pre-grasp basis
    std::vector<GoalCandidate> goals;
    /// The table the Tasks panel shows: `types` (type, label, family, tau, log_likeness,
    /// samples, q), `families` (name, types, q), `pre_grasp_q`, `hand_joints`,
    /// `clustering_agreement`, `samples`.
    nlohmann::json phases = nlohmann::json::object();
    /// The velocity synergies of the grasp demonstrations (22-D): Q_P of the runs when the scene names no partition.
    std::shared_ptr<const synergy::VelocityPartition> partition;

    bool empty() const { return goals.empty(); }
    const GoalCandidate* goal(const std::string& name) const;
};

/// The session's name of a family's grasp basis, and of the pre-grasp basis.
std::string graspBasisName(const std::string& family);
inline const char* const kPreGraspBasis = "pre-grasp";

/// The grasp set of the hand-arm study's demonstration stage, and the hand bases it names
/// (kPreGraspBasis, then graspBasisName(family) per family, over the hand's scene joints).
GraspSet graspSetOf(const experiments::HandArmSetup& setup, const std::string& object);
std::vector<synergy::SynergyBasis> graspBasesOf(const experiments::HandArmSetup& setup);

nlohmann::json graspSetToJson(const GraspSet& set);
/// @throws InputError (naming `source`, field grasps.*) for a malformed set or goals of another size than `dof`.
GraspSet graspSetFromJson(const nlohmann::json& json, const std::string& source, int dof);

/// SynergyRRTConnect's guidance for a run to the goals named `chosen` (in that order): the
/// start basis's box for the start tree and, per goal, its own basis's box, or with
/// `mismatched` the next family's (the goals' bases in set order, cyclically; seed 000's
/// mismatched case). The bases are looked up in `bases` and must all cover the same joints.
/// @throws InputError for an unknown goal, a basis the session does not have, or bases of different joints.
std::shared_ptr<const planning::SynergyGuidance> graspGuidance(const GraspSet& set, const std::vector<std::string>& chosen,
                                                               bool mismatched, const std::vector<synergy::SynergyBasis>& bases,
                                                               const std::vector<std::string>& jointNames);

}  // namespace sinergia::app
