#pragma once

#include "core/motion/arm_model.h"
#include "core/common/stop_token.h"
#include "core/motion/coupling_layout.h"

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

namespace sinergia::motion {

/// One training set of the network (SEED_SPECS S6.6): (X0 of `model`, pose(t), theta(t-1)) -> theta(t).
struct CouplingSample {
    int model = 0;                                            ///< HPS-MP model 0..11 (modelIndex)
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity(); ///< world <- hand at t
    ArmVector previous = ArmVector::Zero();                   ///< theta(t-1): the joints the model does not drive [rad]
    ArmVector human = ArmVector::Zero();                      ///< theta(t) demonstrated [rad]
};

/// Training settings ([C] of S6.6): Adam, full batch, early stopping on the validation split.
struct CouplingTrainOptions {
    std::uint32_t seed = 1;
    double learningRate = 1e-2;
    int maxEpochs = 5000;
    int patience = 200;
    double jointWeight = 1.0;    ///< lambda_J of the joint term; 0 is the literal paper
    double trainShare = 0.70;
    double validationShare = 0.15;  ///< the rest is the test split
};

/// What training did.
struct CouplingTrainReport {
    int epochs = 0;                     ///< run
    int bestEpoch = 0;                  ///< whose weights were kept
    size_t trainSamples = 0, validationSamples = 0, testSamples = 0;
    std::vector<double> trainLoss;      ///< mean loss per epoch on the training split
    std::vector<double> validationLoss; ///< per epoch
    double testLoss = 0.0;              ///< with the kept weights
    double testPoseError = 0.0;         ///< mean |p - p_d| on the test split [m]
    double seconds = 0.0;               ///< wall clock
    double cpuSeconds = 0.0;            ///< processor time of this process (training is single-threaded)
    bool stopped = false;               ///< asked to stop before it converged or ran its epochs
};

/// The coupling neural network of seed 002 S4 (eqs. 14-19), in Eigen: the target's 6 pose
/// values (standardised) -> recognition layer of 8 sigmoid neurons gated by X0 (eq. 15) ->
/// coupling layer (eq. 17) of which each model uses its own neurons -> the joints the model drives
/// (eq. 19, scaled to the joint ranges), the others theta(t-1). Learnable slopes s_j, s_k
/// (initially 1) and biases ([C]). Trained through the arm's FK on
/// E = 1/2 |pose error|^2 (eq. 20, orientation as a rotation vector) + lambda_J |theta - theta_h|^2.
class CouplingNetwork {
public:
    CouplingNetwork(const ArmModel& model, CouplingLayout layout, std::uint32_t seed);

    const CouplingLayout& layout() const { return m_layout; }
    /// theta(t) for `model` at `target`, the undriven joints `previous`, clamped to the limits.
    ArmVector predict(int model, const Eigen::Isometry3d& target, const ArmVector& previous) const;
    /// Loss of one sample with the current weights (the training objective).
    double loss(const CouplingSample& sample, double jointWeight) const;

    /// Trains on `samples` (split 70/15/15 by the seed); keeps the weights of the best validation
    /// epoch. Deterministic for a seed. `progress` (optional) is called after every epoch; a stop
    /// request ends training after the epoch under way (the report says `stopped`).
    CouplingTrainReport train(const std::vector<CouplingSample>& samples, const CouplingTrainOptions& options,
                              const std::function<void(int epoch, double trainLoss)>& progress = {},
                              const StopToken& stop = {});

    const Eigen::VectorXd& parameters() const { return m_params; }
    /// The standardisation of the six inputs, set by training: x' = (x - mean) / scale.
    const Eigen::Matrix<double, 6, 1>& inputMean() const { return m_inputMean; }
    const Eigen::Matrix<double, 6, 1>& inputScale() const { return m_inputScale; }
    /// Trained weights from a model file. False (nothing changed) when `parameters` is not
    /// parameters().size() long or a scale is not positive.
    bool setWeights(const Eigen::VectorXd& parameters, const Eigen::Matrix<double, 6, 1>& inputMean,
                    const Eigen::Matrix<double, 6, 1>& inputScale);

private:
    struct Forward;
    void forward(int model, const Eigen::Isometry3d& target, const ArmVector& previous, Forward& f) const;
    double lossAndGradient(const CouplingSample& s, double jointWeight, Eigen::VectorXd* gradient) const;

    ArmModel m_arm;
    CouplingLayout m_layout;
    Eigen::VectorXd m_params;
    // offsets of the parameter blocks in m_params
    int m_w1 = 0, m_b1 = 0, m_s1 = 0, m_w2 = 0, m_b2 = 0, m_s2 = 0, m_w3 = 0, m_b3 = 0;
    Eigen::Matrix<double, 6, 1> m_inputMean = Eigen::Matrix<double, 6, 1>::Zero();
    Eigen::Matrix<double, 6, 1> m_inputScale = Eigen::Matrix<double, 6, 1>::Ones();
};

/// The six network inputs of a target: position [m] and roll, pitch, yaw [rad] (eq. 14).
Eigen::Matrix<double, 6, 1> networkInput(const Eigen::Isometry3d& target);

}  // namespace sinergia::motion
