// The corpus's JSON inputs (bases, likeness, paths, partitions, trajectories) and
// command-line arguments.

#include "tests/corpus/corpus_builder.h"

#include <nlohmann/json.hpp>

#include <functional>

namespace sinergia::corpus {
namespace {

using Json = nlohmann::json;


Json validBasis()
{
    const double total = 4.0 + 1.0 + 0.25;
    return {{"joint_names", {"a", "b", "c"}},
            {"mean", {0.0, 0.1, 0.2}},
            {"sigma", {2.0, 1.0, 0.5}},
            {"vectors", {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
            {"variance_fraction", {4.0 / total, 1.0 / total, 0.25 / total}},
            {"samples", 100},
            {"alpha", 0.05},
            {"beta", 0.05},
            {"q", 2},
            {"lambda", 2.3},
            {"data_hash", "0"}};
}

void jsonMutations(Corpus& c, const std::string& reader, const std::string& extension, const Json& valid,
                   const std::vector<std::pair<std::string, std::function<void(Json&)>>>& mutations,
                   const std::vector<std::string>& args)
{
    for (const auto& [name, mutate] : mutations) {
        Json j = valid;
        mutate(j);
        c.add(reader + "/" + name, reader + "-" + name + extension, j.dump(1), args);
    }
}

void jsonTextCases(Corpus& c, const std::string& reader, const std::string& extension, const std::vector<std::string>& args)
{
    c.add(reader + "/empty", reader + "-empty" + extension, "", args);
    c.add(reader + "/syntax", reader + "-syntax" + extension, "{\"a\": [1, 2", args);
    c.add(reader + "/array", reader + "-array" + extension, "[1, 2, 3]", args);
    c.add(reader + "/overflow", reader + "-overflow" + extension, "{\"joint_names\": [\"a\"], \"x\": 1e400}", args);
    c.add(reader + "/deep", reader + "-deep" + extension, repeat("[", 100000) + repeat("]", 100000), args);
    c.add(reader + "/not-utf8", reader + "-not-utf8" + extension, "{\"joint_names\": [\"\xff\xfe\"]}", args);
    c.add(reader + "/nan-literal", reader + "-nan-literal" + extension, "{\"joint_names\": [\"a\"], \"mean\": [NaN]}", args);
    c.addSpecials(reader, extension, args);
}

void basisCases(Corpus& c)
{
    const std::vector<std::string> show = {"synergies", "show", "{file}"};
    jsonTextCases(c, "basis", ".json", show);
    jsonMutations(c, "basis", ".json", validBasis(),
                  {{"q-text", [](Json& j) { j["q"] = "two"; }},
                   {"q-zero", [](Json& j) { j["q"] = 0; }},
                   {"q-too-big", [](Json& j) { j["q"] = 7; }},
                   {"q-fraction", [](Json& j) { j["q"] = 1.5; }},
                   {"names-numbers", [](Json& j) { j["joint_names"] = {1, 2, 3}; }},
                   {"names-duplicate", [](Json& j) { j["joint_names"] = {"a", "a", "c"}; }},
                   {"names-empty", [](Json& j) { j["joint_names"] = Json::array(); }},
                   {"names-missing", [](Json& j) { j.erase("joint_names"); }},
                   {"mean-short", [](Json& j) { j["mean"] = {0.0, 0.1}; }},
                   {"mean-text", [](Json& j) { j["mean"] = {"a", 0.1, 0.2}; }},
                   {"mean-null", [](Json& j) { j["mean"][0] = nullptr; }},
                   {"mean-huge", [](Json& j) { j["mean"][0] = 1e300; }},
                   {"sigma-negative", [](Json& j) { j["sigma"] = {2.0, -1.0, 0.5}; }},
                   {"sigma-ascending", [](Json& j) { j["sigma"] = {0.5, 1.0, 2.0}; }},
                   {"vectors-not-orthogonal", [](Json& j) { j["vectors"] = {{1, 0, 0}, {1, 0, 0}, {0, 0, 1}}; }},
                   {"vectors-zero", [](Json& j) { j["vectors"][2] = {0, 0, 0}; }},
                   {"vectors-not-unit", [](Json& j) { j["vectors"][0] = {2, 0, 0}; }},
                   {"vectors-object", [](Json& j) { j["vectors"] = {{"a", 1}}; }},
                   {"variance-not-1", [](Json& j) { j["variance_fraction"] = {0.5, 0.3, 0.1}; }},
                   {"alpha-2", [](Json& j) { j["alpha"] = 2; }},
                   {"beta-negative", [](Json& j) { j["beta"] = -0.5; }},
                   {"lambda-negative", [](Json& j) { j["lambda"] = -1; }},
                   {"samples-fraction", [](Json& j) { j["samples"] = 2.5; }},
                   {"samples-negative", [](Json& j) { j["samples"] = -3; }},
                   {"name-number", [](Json& j) { j["name"] = 5; }},
                   {"hash-object", [](Json& j) { j["data_hash"] = Json::object(); }}},
                  show);
}

void likenessCases(Corpus& c)
{
    const std::vector<std::string> args = {"taskmap", "{file}", "--out", "{dir}/map.json"};
    const Json valid = {{"tasks", {"a", "b", "c"}}, {"likeness", {{1.0, 0.2, 0.1}, {0.2, 1.0, 0.3}, {0.1, 0.3, 1.0}}}};
    jsonTextCases(c, "likeness", ".json", args);
    jsonMutations(c, "likeness", ".json", valid,
                  {{"asymmetric", [](Json& j) { j["likeness"][0][1] = 0.9; }},
                   {"zero-diagonal", [](Json& j) { j["likeness"][1][1] = 0.0; }},
                   {"above-1", [](Json& j) { j["likeness"][0][2] = j["likeness"][2][0] = 1.5; }},
                   {"negative", [](Json& j) { j["likeness"][0][2] = j["likeness"][2][0] = -0.1; }},
                   {"not-square", [](Json& j) { j["likeness"][2] = {0.1, 0.3}; }},
                   {"tasks-numbers", [](Json& j) { j["tasks"] = {1, 2, 3}; }},
                   {"tasks-duplicate", [](Json& j) { j["tasks"] = {"a", "a", "c"}; }},
                   {"one-task", [](Json& j) { j = {{"tasks", {"a"}}, {"likeness", {{1.0}}}}; }},
                   {"null-value", [](Json& j) { j["likeness"][0][1] = nullptr; }},
                   {"rows-text", [](Json& j) { j["likeness"] = "none"; }}},
                  args);
}

Json validPath(int joints)
{
    Json names = Json::array(), a = Json::array(), b = Json::array();
    const char* ur5[] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"};
    for (int i = 0; i < joints; ++i) {
        names.push_back(std::string("arm/") + ur5[i % 6]);
        a.push_back(0.0);
        b.push_back(0.1);
    }
    return {{"joint_names", names}, {"waypoints", {a, b}}, {"metadata", {{"scene", "single_arm"}, {"status", "exact"}}}};
}

void pathCases(Corpus& c)
{
    const std::vector<std::string> validate = {"validate", c.singleArm(), "{file}"};
    const std::vector<std::string> exportCsv = {"export", "{file}", "--format", "csv", "--out", "{dir}/path.csv"};
    jsonTextCases(c, "path", ".json", validate);
    const std::vector<std::pair<std::string, std::function<void(Json&)>>> mutations = {
        {"metadata-array", [](Json& j) { j["metadata"] = Json::array(); }},
        {"metadata-scene-number", [](Json& j) { j["metadata"]["scene"] = 3; }},
        {"metadata-status-number", [](Json& j) { j["metadata"]["status"] = 3; }},
        {"metadata-task-number", [](Json& j) { j["metadata"]["task"] = 7; }},
        {"metadata-planner-object", [](Json& j) { j["metadata"]["planner"] = Json::object(); }},
        {"waypoints-empty", [](Json& j) { j["waypoints"] = Json::array(); }},
        {"names-numbers", [](Json& j) { j["joint_names"] = {1, 2, 3, 4, 5, 6}; }},
        {"names-duplicate", [](Json& j) { j["joint_names"][1] = j["joint_names"][0]; }},
        {"names-missing", [](Json& j) { j.erase("joint_names"); }},
        {"waypoints-missing", [](Json& j) { j.erase("waypoints"); }},
        {"waypoints-object", [](Json& j) { j["waypoints"] = Json::object(); }},
        {"waypoint-short", [](Json& j) { j["waypoints"][1] = {0.1}; }},
        {"waypoint-text", [](Json& j) { j["waypoints"][1][0] = "x"; }},
        {"waypoint-null", [](Json& j) { j["waypoints"][1][0] = nullptr; }},
        {"waypoint-huge", [](Json& j) { j["waypoints"][1][0] = 1e300; }},
        {"waypoint-bool", [](Json& j) { j["waypoints"][1][0] = true; }}};
    jsonMutations(c, "path", ".json", validPath(6), mutations, validate);
    std::vector<std::pair<std::string, std::function<void(Json&)>>> forExport(mutations.begin(), mutations.end());
    for (auto& m : forExport) m.first = "export-" + m.first;
    jsonMutations(c, "path", ".json", validPath(6), forExport, exportCsv);
    jsonMutations(c, "path", ".json", validPath(6),
                  {{"other-joints", [](Json& j) { j["joint_names"][5] = "arm/other"; }},
                   {"fewer-joints", [](Json& j) { j = validPath(5); }}},
                  validate);
}

void partitionCases(Corpus& c)
{
    const std::vector<std::string> args = {"humanlike", c.singleArm(), "{corpus}/partition-valid.path.json", "--partition", "{file}"};
    const size_t first = c.count();
    jsonTextCases(c, "partition", ".json", args);
    const Json valid = {{"joint_names", {"a"}}, {"min_samples", 1}, {"cells", Json::array()}};
    jsonMutations(c, "partition", ".json", valid,
                  {{"no-cells", [](Json&) {}},
                   {"cells-object", [](Json& j) { j["cells"] = Json::object(); }},
                   {"names-numbers", [](Json& j) { j["joint_names"] = {1}; }},
                   {"cell-missing-fields", [](Json& j) { j["cells"] = {{{"lower", {0}}}}; }},
                   {"cell-text", [](Json& j) { j["cells"] = {"cell"}; }}},
                  args);
    c.at(first).extras.emplace_back("partition-valid.path.json", validPath(6).dump());
}

Json validTrajectory(double period, int samples)
{
    Json names = Json::array(), times = Json::array(), rows = Json::array();
    const char* ur5[] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"};
    for (const char* n : ur5) names.push_back(std::string("arm/") + n);
    for (int i = 0; i < samples; ++i) {
        times.push_back(period * i);
        rows.push_back({0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0});
    }
    return {{"joint_names", names}, {"time_from_start", times}, {"positions", rows}, {"velocities", rows}, {"accelerations", rows}};
}

void trajectoryCases(Corpus& c)
{
    const std::vector<std::string> args = {"simulate", c.singleArm(), "{file}"};
    jsonTextCases(c, "trajectory", ".json", args);
    jsonMutations(c, "trajectory", ".json", validTrajectory(0.008, 3),
                  {{"period-8e-12", [](Json& j) { j = validTrajectory(8e-12, 3); }},
                   {"times-decreasing", [](Json& j) { j["time_from_start"] = {0.0, 0.2, 0.1}; }},
                   {"times-equal", [](Json& j) { j["time_from_start"] = {0.0, 0.1, 0.1}; }},
                   {"times-negative", [](Json& j) { j["time_from_start"] = {-1.0, 0.1, 0.2}; }},
                   {"times-text", [](Json& j) { j["time_from_start"] = {"a", "b", "c"}; }},
                   {"row-short", [](Json& j) { j["positions"][1] = {0.0}; }},
                   {"rows-missing", [](Json& j) { j.erase("velocities"); }},
                   {"rows-fewer", [](Json& j) { j["positions"].erase(2); }},
                   {"names-numbers", [](Json& j) { j["joint_names"] = {1, 2, 3, 4, 5, 6}; }},
                   {"names-duplicate", [](Json& j) { j["joint_names"][1] = j["joint_names"][0]; }},
                   {"one-sample", [](Json& j) { j = validTrajectory(0.008, 1); }},
                   {"value-huge", [](Json& j) { j["positions"][1][0] = 1e300; }}},
                  args);
}

// --- command-line arguments ------------------------------------------------------------------


void argumentCases(Corpus& c)
{
    c.add("args/name-not-utf8", "args-table.csv", "time,a,b\n0,1,2\n0.02,2,1\n0.04,3,3\n",
          {"synergies", "compute", "{file}", "--name", "\xff\xfe", "--out", "{dir}/b.json"}, "--name");
    c.add("args/out-is-folder", "args-out-table.csv", "time,a,b\n0,1,2\n0.02,2,1\n0.04,3,3\n",
          {"synergies", "compute", "{file}", "--out", "{dir}"}, "{dir}");
    c.add("args/resolution-tiny", "args-path.json", validPath(6).dump(), {"validate", c.singleArm(), "{file}", "--resolution", "1e-9"},
          "--resolution");
}

}  // namespace

void jsonFormatCases(Corpus& c)
{
    basisCases(c);
    likenessCases(c);
    pathCases(c);
    partitionCases(c);
    trajectoryCases(c);
    argumentCases(c);
}

}  // namespace sinergia::corpus
