#pragma once

#include "core/motion/arm_model.h"

#include <vector>

namespace sinergia::motion {

/// Range-normalised joint distance between a robot and a human posture (seed 002, eq. 24):
/// sqrt(sum_i ((theta_r,i - theta_h,i) / (theta_i,max - theta_i,min))^2), the ranges those of the
/// robot's joints.
double postureDistance(const ArmVector& robot, const ArmVector& human, const ArmVector& ranges);
/// Posture similarity S = 1 / (1 + dist) in (0, 1] (seed 002, eq. 23).
double postureSimilarity(const ArmVector& robot, const ArmVector& human, const ArmVector& ranges);
/// Per-frame similarity of two equally long joint curves.
std::vector<double> similarityCurve(const std::vector<ArmVector>& robot, const std::vector<ArmVector>& human,
                                    const ArmVector& ranges);

/// Curve distance D_E of one joint (seed 002, eq. 25 with p = 1): the mean over the n frames of
/// |a_k - b_k| / range, i.e. range-normalised as S6.9 reads Table 5. Size: one value per joint.
ArmVector curveDistancePerJoint(const std::vector<ArmVector>& robot, const std::vector<ArmVector>& human,
                                const ArmVector& ranges);
/// D_E of curves of any dimension p (eq. 25): (1/n) sum_k ||a_k - b_k||.
double curveDistance(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b);

/// Mean and sample standard deviation (n - 1; 0 for fewer than two values).
struct MeanSd {
    double mean = 0.0;
    double sd = 0.0;
    size_t count = 0;
};
MeanSd meanSd(const std::vector<double>& values);

}  // namespace sinergia::motion
