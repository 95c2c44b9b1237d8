#pragma once

#include "core/motion/movement_primitives.h"

#include <array>
#include <vector>

namespace sinergia::motion {

/// The wiring of the coupling neural network (seed 002 S4, SEED_SPECS S6.6's sizes): 12 HPS-MP
/// models; model i owns M_i = ceil(sqrt(6 o_i)) coupling neurons (o_i its active joints), 54 in
/// all; the L2 and L3 models of one primitive share 4 + 3 + 3 + 4 of theirs (coupling neurons,
/// C = 1), so the coupling layer has 40. A model's neurons are shared equally by the sub-areas
/// (shoulder, elbow, wrist) of the physiological joints it drives, and a neuron feeds only its
/// sub-area's joints. [C] S6.6 reads "in proportion to its active joints"; measured on the
/// circle study, that leaves the elbow and the wrist one saturating neuron each (IHMP's S 0.950
/// against 0.967 with equal shares, D_E of theta4 0.038 against 0.010).
struct CouplingLayout {
    static constexpr int kInputs = 6;       ///< x, y, z [m], roll, pitch, yaw [rad] of the target
    static constexpr int kRecognition = 8;  ///< N1-N5 motion variables, N6-N8 levels (Table 3)
    int coupling = 0;                       ///< neurons of the coupling layer (40)

    /// X0 of each model: the recognition neurons it activates (Table 3), 0 or 1.
    std::array<std::array<double, kRecognition>, kModelCount> recognitionCode{};
    /// The coupling neurons each model uses (row sums M_i of the mask A).
    std::array<std::vector<int>, kModelCount> neurons;
    /// The sub-area of each coupling neuron: 0 shoulder, 1 elbow, 2 wrist (jointGroup).
    std::vector<int> area;
    /// Neurons used by two models (the coupling neurons).
    int sharedCount() const;

    /// The standard layout above.
    static CouplingLayout standard();
};

/// M_i = ceil(sqrt(n o)) of eq. (12), n = 6 inputs, o the active joints.
int modelNeuronCount(int activeJoints);

}  // namespace sinergia::motion
