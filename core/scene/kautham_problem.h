#pragma once

#include "core/scene/scene.h"

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sinergia::scene {

/// A Kautham control file (.cntr): offsets and controls over DOFs named "robot/DOF", where DOF
/// is a base parameter (X, Y, Z, X1, X2, X3) or the child link of a joint.
struct KauthamControlSet {
    struct Weight {
        std::string dof;  ///< "robot/DOF"
        double value = 0.0;
        int line = 0;
    };
    struct Control {
        std::string name;
        double eigValue = 1.0;
        std::vector<Weight> dofs;
        int line = 0;
    };
    std::string path;
    std::vector<Weight> offsets;
    std::vector<Control> controls;
};

/// Reads a .cntr file (root <ControlSet>). Warnings name what is not understood.
/// @throws InputError naming the file, line and element.
KauthamControlSet readKauthamControls(const std::string& path, std::vector<std::string>& warnings);

/// A <Robot> or <Obstacle> of a problem.
struct KauthamBody {
    std::string urdfPath;  ///< resolved
    double scale = 1.0;
    Eigen::Isometry3d home = Eigen::Isometry3d::Identity();
    bool hasLimits[3] = {false, false, false};  ///< X, Y, Z
    double limits[3][2] = {{0, 0}, {0, 0}, {0, 0}};
    bool collides = true;  ///< <Collision enabled="false"/> (obstacles)
    int line = 0;
};

/// A Kautham problem file as read, before it becomes a scene.
struct KauthamProblem {
    std::string path;
    std::vector<KauthamBody> robots, obstacles;
    std::optional<KauthamControlSet> robotControls;  ///< none: Kautham's default controls
    std::string plannerName;                          ///< "omplRRT", ...
    std::vector<std::pair<std::string, std::string>> parameters;  ///< Kautham's names, in file order
    std::vector<int> parameterLines;                              ///< the line of each of parameters
    std::string synergyTreePath;                      ///< resolved, or ""
    struct Query {
        std::vector<double> init, goal;  ///< control values in [0, 1]
        int line = 0;
    };
    std::vector<Query> queries;
    std::vector<std::string> warnings;  ///< "file:line: element: what is not understood"
};

/// Reads a Kautham problem. Model, control and synergy-tree files resolve as Kautham's demos lay
/// them out: relative to the problem's folder, then to each of `modelDirs`, then to a `models/`
/// folder in the nearest ancestor of the problem's folder that has one.
/// @throws InputError naming the file, line and element or attribute.
KauthamProblem readKauthamProblem(const std::string& path, const std::vector<std::string>& modelDirs = {});

/// True when `path` looks like a Kautham problem: an XML file whose root element is <Problem>.
bool isKauthamProblem(const std::string& path);

/// The control map of a problem over the scene's joints: a configuration from control values
/// c in [0, 1]^k as Kautham computes it (Robot::control2Parameters, Link::setParameter):
/// p = offset + sum_k eigValue v (c_k - 0.5) per DOF, a joint at low + clamp(p, 0, 1) (high - low),
/// a base axis at low + p (high - low) of its Limits in the Home frame (not clamped).
struct KauthamControlMap {
    std::vector<std::string> names;  ///< the controls, in file order
    Eigen::VectorXd mean;            ///< the configuration at c = (0.5, ..., 0.5), before clamping
    Eigen::MatrixXd columns;         ///< dq/dc, one column per control (dofCount x k)
    Eigen::VectorXd low, high;       ///< each joint's p = 0 and p = 1 values
    std::vector<bool> clamped;       ///< Kautham clamps p to [0, 1] (joints, not base axes)

    int controlCount() const { return static_cast<int>(columns.cols()); }
    /// The configuration of control values c (size controlCount()).
    Eigen::VectorXd configuration(const Eigen::VectorXd& c) const;
    /// True when the controls' box is the joint-limit box (each control moves one joint over
    /// its whole range): planning in the controls is planning in the joint space.
    bool spansJointLimits(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) const;
};

/// A Kautham problem as a scene.
struct KauthamScene {
    /// Robots with their base joints and locked joints, obstacles, the queries as named
    /// configurations "queryN_init" and "queryN_goal"; motions checked at Kautham's step.
    Scene::Description description;
    KauthamControlMap controls;
    double kauthamMotionStep = 0.0;  ///< Kautham's (OMPL's) longest valid segment [Euclidean, C-space]
    int queryCount = 0;
};

/// Builds the scene of a problem: robots from their URDFs (scaled), a base that moves along the
/// axes its Limits open when the controls name it, every DOF no control moves locked at its
/// offset (0.5 when not listed), obstacles as bodies at their Home poses.
/// @throws InputError for what Kautham would refuse (unknown DOFs, queries of the wrong size)
///         and for what Sinergia cannot plan (controls that turn the base).
KauthamScene buildKauthamScene(const KauthamProblem& problem);

/// Loads a Kautham problem as a scene (warnings are kept in the description).
std::shared_ptr<const Scene> loadKauthamScene(const std::string& path, const std::vector<std::string>& modelDirs = {});

}  // namespace sinergia::scene
