#pragma once

#include "core/motion/coupling_network.h"
#include "core/motion/decision_model.h"
#include "core/motion/potential_energy_ik.h"

#include <functional>
#include <memory>
#include <vector>

namespace sinergia::motion {

/// One demonstration for training: the demonstrated joints and the hand poses they give.
struct Demonstration {
    std::vector<ArmVector> joints;
    std::vector<ArmTarget> targets;
};

/// Settings of IHMP's training (S6.5-S6.6, S6.12).
struct IhmpTrainOptions {
    HpsParameters hps;
    DecisionOptions decision;
    CouplingTrainOptions network;
    double movingThreshold = 0.05;  ///< share of the peak speed above which a joint group moves
    int simpleModelSets = 100;      ///< sets per model of the two simple primitives of each level (S4.3)
    int otherModelSets = 300;       ///< sets per other model: 6 x 100 + 6 x 300 = 2400
};

/// A trained IHMP: the planning levels, the decision model (one network per level) and the
/// coupling network; and the pooled decision model CMMP uses. Constant once trained.
struct IhmpModel {
    HpsParameters hps;
    DecisionModel decision;        ///< per level
    DecisionModel pooledDecision;  ///< one network, no levels (CMMP)
    std::shared_ptr<const CouplingNetwork> network;
    CouplingTrainReport training;
    std::array<int, kModelCount> setsPerModel{};    ///< training sets drawn per HPS-MP model
    std::array<int, kModelCount> framesPerModel{};  ///< labelled frames per model in the demonstrations
    size_t labelledFrames = 0;
};

/// The simple primitives of S4.3's 100-set models (ERWP, SRWP at L1; ERWPR, SRWPR at L2 and L3).
bool isSimpleModel(int model);

/// Labels the demonstrations, fits both decision models, draws the training sets of each model
/// from its labelled frames (with replacement when it has fewer), trains the network. A stop
/// request ends the network's training early (`training.stopped`).
IhmpModel trainIhmp(const ArmModel& arm, const std::vector<Demonstration>& demonstrations, const IhmpTrainOptions& options,
                    const std::function<void(int epoch, double loss)>& progress = {}, const StopToken& stop = {});

/// A decision given from outside, for diagnostics (the demonstrator's own labels).
struct ForcedDecision {
    PlanningLevel level = PlanningLevel::Reaching;
    Primitive primitive = Primitive::SREPWP;
};

/// The demonstrator's labels of one demonstration as decisions, one per frame (the first frame
/// takes the second's): (level, primitive) for IHMP and the eight-primitive label for CMMP.
std::vector<ForcedDecision> labelledDecisions(const ArmModel& arm, const Demonstration& demonstration,
                                              const IhmpTrainOptions& options, bool pooled);

/// IHMP along a path (S6.1): at each point the level by the HPS, the primitive of maximal g
/// under that level's network, the joints by the coupling network for (level, primitive).
/// With `forced`, its decisions replace the HPS and the decision model (diagnostics).
ArmIkResult solveIhmp(const ArmModel& arm, const IhmpModel& model, const std::vector<ArmTarget>& targets,
                      const ArmVector& start, double tolerance = 1e-3, const std::vector<ForcedDecision>* forced = nullptr);

/// CMMP (S6.10): the primitive by the pooled network, then the TPE index minimised over that
/// primitive's active joints, the others frozen at theta(t-1).
/// With `forced`, its primitives replace the pooled network's (diagnostics).
ArmIkResult solveCmmp(const ArmModel& arm, const DecisionModel& pooled, const std::vector<ArmTarget>& targets,
                      const ArmVector& start, const PotentialEnergyOptions& options,
                      const std::vector<ForcedDecision>* forced = nullptr);

}  // namespace sinergia::motion
