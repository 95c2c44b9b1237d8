#pragma once

#include <string>
#include <vector>

namespace sinergia::hands {

/// An object of the grasp demonstrations (SEED_SPECS S4.6 [C]).
struct GraspObject {
    std::string name;
    std::string shape;   ///< "cylinder", "sphere", "disk", "box", "plate", "key"
    double width = 0.0;  ///< what the hand closes on: diameter, side or thickness [m]
};

/// A grasp type of Cutkosky's taxonomy (1989) without the non-prehensile platform/hook: the 15
/// of SEED_SPECS S4.6 [C], with the default family and the object it is demonstrated on.
struct GraspType {
    std::string name;     ///< identifier, e.g. "thumb_2_finger"
    std::string label;    ///< Cutkosky's name, e.g. "Thumb-2 Finger"
    int family = 0;       ///< default family (0-based: F1 ... F4)
    std::string object;   ///< a GraspObject name
};

/// The 15 types in SEED_SPECS S4.6 order (F1's five, F2's four, F3's five, F4's one).
const std::vector<GraspType>& graspTypes();
/// The nine objects.
const std::vector<GraspObject>& graspObjects();
/// Index of a type or object by name, or -1.
int graspTypeIndex(const std::string& name);
int graspObjectIndex(const std::string& name);

/// Which family each grasp type belongs to.
struct GraspFamilies {
    std::vector<std::string> names;  ///< family names, in first-appearance order
    std::vector<int> familyOf;       ///< per type of graspTypes(), an index into names
    /// Types of family f, as indices into graspTypes().
    std::vector<int> members(int f) const;
};

/// SEED_SPECS S4.6's default grouping: power_prismatic, precision_prismatic, circular, lateral_pinch.
GraspFamilies defaultGraspFamilies();

/// A family file: CSV with columns `grasp_type,family`, one row per type, every type of
/// graspTypes() once. @throws InputError naming the file, line and field for an unknown type,
/// a type named twice, a missing type, an empty family name or a missing column.
GraspFamilies readGraspFamilies(const std::string& path);
/// Writes one, atomically.
void writeGraspFamilies(const std::string& path, const GraspFamilies& families);

}  // namespace sinergia::hands
