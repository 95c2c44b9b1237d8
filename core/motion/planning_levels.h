#pragma once

#include "core/motion/movement_primitives.h"

#include <Eigen/Geometry>

namespace sinergia::motion {

/// Parameters of the hierarchical planning strategy (seed 002 S2.2; the defaults are SEED_SPECS
/// S6.3's choices: the paper gives no values but Table 2's orientation difference).
struct HpsParameters {
    double fittsA = 0.10;                  ///< a of Fitts' law [s]
    double fittsB = 0.15;                  ///< b of Fitts' law [s/bit]
    double wristTime = 0.20;               ///< t_wrist [s]
    double targetWidth = 0.02;             ///< W [m]
    double orientationWeight = 0.75;       ///< n of eq. (3), in [0.5, 1]
    double orientationDifference = 0.0625; ///< Delta R-hat of Table 2 [rad]
};

/// Movement time of Fitts' law, a + b log2(2d / W) [s]; the logarithm's argument is kept >= 1.
double fittsDuration(double distance, const HpsParameters& p);
/// The distance threshold Delta E_P = d t_wrist / (a + b log2(2d / W)) [m] (eq. 1).
double distanceThreshold(double distance, const HpsParameters& p);
/// The orientation threshold Delta E_R = n Delta R-hat [rad] (eq. 3).
double orientationThreshold(const HpsParameters& p);

/// The goal of one motion: where its path ends, and how far the hand started from it.
struct HpsGoal {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< world <- goal hand pose
    double initialDistance = 0.0;                             ///< d of eq. (1) [m]
};

/// The planning level at one path point (S6.3's precedence): level 3 when the hand's orientation
/// is within Delta E_R of the goal's (geodesic angle, eq. 4), otherwise level 2 when the hand is
/// within Delta E_P of the goal's position (eq. 2), otherwise level 1.
PlanningLevel planningLevel(const Eigen::Isometry3d& hand, const HpsGoal& goal, const HpsParameters& p);

}  // namespace sinergia::motion
