#pragma once

#include "widgets/scene_view.h"

#include <QString>
#include <QVector3D>

#include <memory>
#include <string>
#include <vector>

namespace sinergia::scene {
class Scene;
}

namespace sinergia::widgets {

/// A training run as the arm workspace edits it: the virtual subjects (seeded), the trial left
/// out of training and replayed (1-based; 0: train on every trial and replay the first), the
/// network's epochs.
struct ArmTrainSettings {
    int subjects = 5;
    int trials = 5;
    int heldOutTrial = 1;
    int seed = 1;
    int epochs = 5000;
};

/// An arm scene as the arm workspace draws it (made by the arm controller from core's display
/// scenes): the arm alone (the method's motion, the subject as a ghost), and a row of arms side by
/// side: the subject's first, then one per method, in `rowArms` order.
struct ArmSceneDisplay {
    QString name;   ///< the scene's name
    QString path;   ///< its file
    std::shared_ptr<const scene::Scene> single;
    std::shared_ptr<const scene::Scene> row;
    std::vector<std::string> rowArms;            ///< "human", then the methods
    std::vector<double> hanging;                 ///< the hanging posture [rad], 5 values
    std::vector<ViewTrace> singleCircle, rowCircle;  ///< the scene's circle on the wall, in each view's world
};

/// One trial replayed: the subject's joints and each method's, their similarity and decisions per
/// frame, and the hand paths in both views' world frames. Every [frame] vector has times.size() entries.
struct ArmPlayback {
    QString title;                                        ///< "subject 2, trial 1 (held out of training)"
    std::vector<double> times;                            ///< [s]
    std::vector<std::string> methods;                     ///< IHMP, CMMP, TPE, LNA
    std::vector<std::vector<double>> human;               ///< [frame][joint] [rad]
    std::vector<std::vector<std::vector<double>>> joints; ///< [method][frame][joint] [rad]
    std::vector<std::vector<double>> similarity;          ///< [method][frame], S of eq. (23)
    std::vector<double> meanSimilarity;                   ///< [method]
    std::vector<std::vector<int>> levels;                 ///< [method][frame]: 1..3, 0 when the method has none
    std::vector<std::vector<int>> primitives;             ///< [method][frame]: index into primitiveNames, -1 when none
    std::vector<std::string> primitiveNames;              ///< the eight movement primitives (Table 1)
    std::vector<std::string> levelNames;                  ///< the three planning levels ("L1 reaching", ...)
    std::vector<ViewTrace> singleTargets, rowTargets;     ///< the trial's hand targets, in each view
    std::vector<std::vector<QVector3D>> singleHands;      ///< [method][frame]: the hand in the single view
    std::vector<std::vector<QVector3D>> rowHands;         ///< [arm of the row][frame]: the subject's, then the methods'
};

}  // namespace sinergia::widgets
