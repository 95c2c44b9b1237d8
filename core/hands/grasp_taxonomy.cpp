#include "core/hands/grasp_taxonomy.h"

#include "core/common/atomic_file.h"
#include "core/common/csv.h"
#include "core/common/error.h"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace sinergia::hands {

const std::vector<GraspType>& graspTypes()
{
    // [C] families as SEED_SPECS S4.6; each type on the object it is most typical for
    static const std::vector<GraspType> types = {
        {"large_diameter", "Large Diameter (heavy wrap)", 0, "cylinder_80"},
        {"small_diameter", "Small Diameter (heavy wrap)", 0, "cylinder_20"},
        {"medium_wrap", "Medium Wrap", 0, "cylinder_50"},
        {"adducted_thumb", "Adducted Thumb", 0, "cylinder_50"},
        {"light_tool", "Light Tool", 0, "cylinder_20"},
        {"thumb_4_finger", "Thumb-4 Finger", 1, "plate"},
        {"thumb_3_finger", "Thumb-3 Finger", 1, "cylinder_20"},
        {"thumb_2_finger", "Thumb-2 Finger", 1, "cube_30"},
        {"thumb_index_finger", "Thumb-Index Finger", 1, "key"},
        {"power_disk", "Power Disk", 2, "disk_100"},
        {"power_sphere", "Power Sphere", 2, "sphere_80"},
        {"precision_disk", "Precision Disk", 2, "disk_100"},
        {"precision_sphere", "Precision Sphere", 2, "sphere_40"},
        {"tripod", "Tripod", 2, "sphere_40"},
        {"lateral_pinch", "Lateral Pinch", 3, "key"},
    };
    return types;
}

const std::vector<GraspObject>& graspObjects()
{
    static const std::vector<GraspObject> objects = {
        {"cylinder_80", "cylinder", 0.08}, {"cylinder_50", "cylinder", 0.05}, {"cylinder_20", "cylinder", 0.02},
        {"sphere_80", "sphere", 0.08},     {"sphere_40", "sphere", 0.04},     {"disk_100", "disk", 0.10},
        {"cube_30", "box", 0.03},          {"plate", "plate", 0.004},         {"key", "key", 0.003},
    };
    return objects;
}

int graspTypeIndex(const std::string& name)
{
    const auto& types = graspTypes();
    for (size_t i = 0; i < types.size(); ++i)
        if (types[i].name == name) return int(i);
    return -1;
}

int graspObjectIndex(const std::string& name)
{
    const auto& objects = graspObjects();
    for (size_t i = 0; i < objects.size(); ++i)
        if (objects[i].name == name) return int(i);
    return -1;
}

std::vector<int> GraspFamilies::members(int f) const
{
    std::vector<int> out;
    for (size_t t = 0; t < familyOf.size(); ++t)
        if (familyOf[t] == f) out.push_back(int(t));
    return out;
}

GraspFamilies defaultGraspFamilies()
{
    GraspFamilies families;
    families.names = {"power_prismatic", "precision_prismatic", "circular", "lateral_pinch"};
    for (const auto& type : graspTypes()) families.familyOf.push_back(type.family);
    return families;
}

GraspFamilies readGraspFamilies(const std::string& path)
{
    const CsvFile csv = readCsv(path);
    const int typeColumn = csv.column("grasp_type"), familyColumn = csv.column("family");
    if (typeColumn < 0) throw InputError(path, csv.headerLine, "grasp_type", "missing column (columns: grasp_type,family)");
    if (familyColumn < 0) throw InputError(path, csv.headerLine, "family", "missing column (columns: grasp_type,family)");
    const auto& types = graspTypes();
    GraspFamilies families;
    families.familyOf.assign(types.size(), -1);
    std::vector<int> namedAt(types.size(), 0);
    for (size_t r = 0; r < csv.rows.size(); ++r) {
        const std::string& type = csv.rows[r][size_t(typeColumn)];
        const std::string& family = csv.rows[r][size_t(familyColumn)];
        const int line = csv.lines[r];
        const int t = graspTypeIndex(type);
        if (t < 0) {
            std::string known;
            for (const auto& g : types) known += (known.empty() ? "" : ", ") + g.name;
            throw InputError(path, line, "grasp_type", "unknown grasp type '" + type + "' (types: " + known + ")");
        }
        if (namedAt[size_t(t)] != 0)
            throw InputError(path, line, "grasp_type",
                             "grasp type '" + type + "' is named twice (first on line " + std::to_string(namedAt[size_t(t)]) + ")");
        if (family.empty()) throw InputError(path, line, "family", "empty family name");
        // a family's basis is written as FAMILY.basis.json beside pre_grasp.basis.json
        const bool plain = family.size() <= 64 && family.front() != '.' &&
                           std::all_of(family.begin(), family.end(), [](char c) { return std::isalnum((unsigned char)c) || c == '_' || c == '-' || c == '.'; });
        if (!plain)
            throw InputError(path, line, "family",
                             "'" + family + "' is not a plain name (letters, digits, '_', '-', '.'; up to 64, not starting with '.'): it names the family's basis file");
        if (family == "pre_grasp" || family == "pre-grasp")
            throw InputError(path, line, "family", "'" + family + "' is the pre-grasp basis's name: name the family otherwise");
        namedAt[size_t(t)] = line;
        auto at = std::find(families.names.begin(), families.names.end(), family);
        if (at == families.names.end()) at = families.names.insert(families.names.end(), family);
        families.familyOf[size_t(t)] = int(at - families.names.begin());
    }
    for (size_t t = 0; t < types.size(); ++t)
        if (families.familyOf[t] < 0)
            throw InputError(path, 0, "grasp_type", "grasp type '" + types[t].name + "' is in no family (every type must be named once)");
    return families;
}

void writeGraspFamilies(const std::string& path, const GraspFamilies& families)
{
    std::ostringstream out;
    out << "grasp_type,family\n";
    for (size_t t = 0; t < graspTypes().size(); ++t)
        out << graspTypes()[t].name << "," << families.names[size_t(families.familyOf[t])] << "\n";
    writeFileAtomically(path, out.str());
}

}  // namespace sinergia::hands
