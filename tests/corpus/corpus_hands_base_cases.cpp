// The corpus's cases for seed 000's hand-arm and mobile-base systems: glove recordings and
// grasp family tables, walker marker recordings and annular-sector partitions.

#include "tests/corpus/corpus_builder.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <functional>

namespace sinergia::corpus {
namespace {

const char* const kGloveHeader =
    "sample,time,operator,repetition,grasp_type,object,x,y,z,qw,qx,qy,qz,thumb_rotation,thumb_mcp,thumb_ip,index_mcp,"
    "index_pip,index_dip,middle_mcp,middle_pip,middle_dip,ring_mcp,ring_pip,ring_dip,little_mcp,little_pip,little_dip,"
    "thumb_index_abduction,index_middle_abduction,middle_ring_abduction,ring_little_abduction,palm_arch,wrist_flexion,"
    "wrist_abduction\n";

/// One glove sample: the sample number, time, grasp type, a wrist coordinate, qw and a sensor value.
std::string gloveRow(const std::string& sample, const std::string& time, const std::string& type = "tripod",
                     const std::string& x = "0.19", const std::string& qw = "1", const std::string& sensor = "0.3")
{
    std::string row = sample + "," + time + ",0,0," + type + ",sphere_40," + x + ",0.35,0.44," + qw + ",0,0,0," + sensor;
    for (int i = 1; i < 22; ++i) row += ",0.2";
    return row + "\n";
}

/// A basis of `names` with descending sigma along the coordinate axes, q = 2.
nlohmann::json axisBasis(const std::vector<std::string>& names)
{
    const size_t m = names.size();
    std::vector<double> sigma(m), fraction(m);
    std::vector<std::vector<double>> vectors(m, std::vector<double>(m, 0.0));
    double total = 0;
    for (size_t i = 0; i < m; ++i) {
        sigma[i] = 1.0 / double(i + 1);
        total += sigma[i] * sigma[i];
        vectors[i][i] = 1.0;
    }
    for (size_t i = 0; i < m; ++i) fraction[i] = sigma[i] * sigma[i] / total;
    return {{"joint_names", names}, {"mean", std::vector<double>(m, 0.0)}, {"sigma", sigma}, {"vectors", vectors},
            {"variance_fraction", fraction}, {"samples", 1000}, {"alpha", 0.05}, {"beta", 0.05}, {"q", 2}, {"lambda", 2.5},
            {"data_hash", "0"}};
}

/// A partition of the mobile scene with one sector (the root), its base-and-arms basis and two
/// demonstrated points in that basis's box: what the mutations below break.
nlohmann::json validSectors()
{
    std::vector<std::string> arms;
    for (const char* side : {"left", "right"})
        for (const char* joint : {"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"})
            arms.push_back(std::string("mobile/") + side + "_" + joint + "_joint");
    std::vector<std::string> coupled = {"frame_x", "frame_y", "frame_yaw"};
    coupled.insert(coupled.end(), arms.begin(), arms.end());
    const nlohmann::json rules = {{"rho", {0.4, 3.3}},      {"phi", {-M_PI / 2, M_PI / 2}}, {"min_samples", 500},
                                  {"aspect_ratio", {1.0 / 3.0, 3.0}}, {"cuts", 9},          {"regulariser", 1e-6},
                                  {"likeness_stop", 0.0},   {"f", "parent"},              {"alpha", 0.05},
                                  {"beta", 0.05},           {"max_depth", 20},            {"max_sectors", 512}};
    const nlohmann::json node = {{"rho", {0.4, 3.3}}, {"phi", {-M_PI / 2, M_PI / 2}}, {"samples", 1000}, {"parent", -1},
                                 {"p", 2}, {"basis", axisBasis(arms)}, {"coupled_basis", axisBasis(coupled)},
                                 {"coupled_points", {{0.0, 0.0}, {0.5, -0.5}}}};
    return {{"format", "sinergia annular-sector partition"},
            {"frame", {{"centre", {0.0, 0.0}}, {"azimuth", M_PI}}},
            {"joint_names", arms},
            {"base_joints", {"mobile/base_x", "mobile/base_y", "mobile/base_yaw"}},
            {"rules", rules},
            {"samples", 1000},
            {"nodes", {node}}};
}

std::string gloveRows(int n)
{
    std::string rows;
    for (int i = 0; i < n; ++i) rows += gloveRow(std::to_string(i), std::to_string(0.02 * i));
    return rows;
}

std::string markerHeader()
{
    std::string h = "sample,time,operator,execution,theta_t";
    for (const char* side : {"left", "right"}) {
        for (const char* point : {"shoulder", "elbow", "wrist"})
            for (const char* axis : {"x", "y", "z"}) h += std::string(",") + side + "_" + point + "_" + axis;
        for (const char* q : {"qw", "qx", "qy", "qz"}) h += std::string(",") + side + "_palm_" + q;
    }
    return h + "\n";
}

/// One marker sample: shoulders 0.2 m either side at 1.3 m, elbows below, wrists ahead.
std::string markerRow(const std::string& sample, const std::string& time, const std::string& first = "-1.2",
                      const std::string& qw = "1")
{
    std::string row = sample + "," + time + ",0,0,0";
    for (const char* y : {"0.2", "-0.2"})
        row += "," + first + "," + y + ",1.3,-1.2," + y + ",1.0,-0.9," + y + ",0.95," + qw + ",0,0,0";
    return row + "\n";
}

}  // namespace

void handsAndBaseCases(Corpus& c)
{
    // glove recordings through grasp analyse
    const std::vector<std::string> analyse = {"grasp", "analyse", "{file}", "--out", "{dir}/grasp"};
    auto glove = [&](const std::string& name, const std::string& text) {
        c.add("glove/" + name, "glove-" + name + ".csv", text, analyse);
    };
    const std::string h = kGloveHeader;
    glove("empty", "");
    glove("header-only", h);
    glove("missing-sensor", "sample,time,operator,repetition,grasp_type,object,x,y,z,qw,qx,qy,qz\n0,0,0,0,tripod,sphere_40,0,0,0,1,0,0,0\n");
    glove("nan-sensor", h + gloveRow("0", "0", "tripod", "0.19", "1", "nan") + gloveRows(3));
    glove("overflow-wrist", h + gloveRow("0", "0", "tripod", "1e400") + gloveRows(3));
    glove("huge-wrist", h + gloveRow("0", "0", "tripod", "1e300") + gloveRows(3));
    glove("text-sensor", h + gloveRow("0", "0", "tripod", "0.19", "1", "bent") + gloveRows(3));
    glove("unknown-type", h + gloveRow("0", "0", "fist") + gloveRows(3));
    glove("quaternion", h + gloveRow("0", "0", "tripod", "0.19", "2") + gloveRows(3));
    glove("time-backwards", h + gloveRow("0", "1") + gloveRow("1", "0.5"));
    glove("cells", h + "0,0,0\n");
    glove("type-not-utf8", h + gloveRow("0", "0", "tri\xff\xfe") + gloveRows(3));
    glove("few-samples", h + gloveRows(3));
    glove("sensor-beyond-a-turn", h + gloveRow("0", "0", "tripod", "0.19", "1", "100000") + gloveRows(3));
    glove("gap", h + gloveRow("0", "0") + gloveRow("1", "5"));
    glove("sample-fraction", h + gloveRow("-3.5", "0") + gloveRows(3));
    glove("column-twice", std::string(kGloveHeader).substr(0, std::string(kGloveHeader).size() - 1) + ",index_pip\n");
    c.addSpecials("glove", ".csv", analyse);

    // grasp family tables, beside a glove recording
    auto families = [&](const std::string& name, const std::string& text) {
        c.add("families/" + name, "families-" + name + ".csv", text,
              {"grasp", "analyse", "{corpus}/families-glove.csv", "--families", "{file}", "--out", "{dir}/grasp"});
        c.last().extras.emplace_back("families-glove.csv", h + gloveRows(20));
    };
    families("empty", "");
    families("header-only", "grasp_type,family\n");
    families("no-family-column", "grasp_type\ntripod\n");
    families("unknown-type", "grasp_type,family\nfist,power_prismatic\n");
    families("type-twice", "grasp_type,family\ntripod,circular\ntripod,lateral_pinch\n");
    families("empty-family", "grasp_type,family\ntripod,\n");
    families("not-utf8", "grasp_type,family\ntripod,circ\xff\n");
    families("family-a-path", "grasp_type,family\ntripod,../../escaped\n");
    families("family-pre-grasp", "grasp_type,family\ntripod,pre_grasp\n");
    families("column-twice", "grasp_type,family,family\ntripod,circular,power\n");

    // walker marker recordings through base map
    const std::vector<std::string> map = {"base", "map", "{file}", "--out", "{dir}/joints.csv"};
    auto markers = [&](const std::string& name, const std::string& text) {
        c.add("markers/" + name, "markers-" + name + ".csv", text, map);
    };
    const std::string m = "# rate_hz: 50\n" + markerHeader();
    markers("empty", "");
    markers("header-only", m);
    markers("missing-column", "# rate_hz: 50\nsample,time,operator,execution,theta_t\n0,0,0,0,0\n");
    markers("nan", m + markerRow("0", "0", "nan") + markerRow("1", "0.02"));
    markers("overflow", m + markerRow("0", "0", "1e400") + markerRow("1", "0.02"));
    markers("huge", m + markerRow("0", "0", "1e300") + markerRow("1", "0.02"));
    markers("text", m + markerRow("0", "0", "far") + markerRow("1", "0.02"));
    markers("quaternion", m + markerRow("0", "0", "-1.2", "3") + markerRow("1", "0.02"));
    markers("time-backwards", m + markerRow("0", "1") + markerRow("1", "0.5"));
    markers("cells", m + "0,0,0\n");
    markers("rate-zero", "# rate_hz: 0\n" + markerHeader() + markerRow("0", "0") + markerRow("1", "0.02"));
    markers("rate-huge", "# rate_hz: 1e12\n" + markerHeader() + markerRow("0", "0") + markerRow("1", "0.02"));
    markers("column-not-utf8", "# rate_hz: 50\nsample,time,\xff\xfe\n0,0,0\n");
    markers("gap", "# rate_hz: 49\n" + markerHeader() + markerRow("0", "0") + markerRow("1", "1e7"));
    markers("beyond-a-day", m + markerRow("0", "1e7") + markerRow("1", "1e7"));
    markers("column-twice", "# rate_hz: 50\n" + markerHeader().substr(0, markerHeader().size() - 1) + ",time\n");
    c.addSpecials("markers", ".csv", map);

    // annular-sector partitions given to plan --sectors
    std::string zeros = "0";
    for (int i = 1; i < 15; ++i) zeros += ",0";
    const std::vector<std::string> plan = {"plan", c.source() + "/scenes/mobile_base/scene.yaml", "--start", zeros, "--goal", zeros,
                                           "--sectors", "{file}", "--time-limit", "1"};
    auto sectors = [&](const std::string& name, const std::string& text) {
        c.add("sectors/" + name, "sectors-" + name + ".json", text, plan);
    };
    sectors("empty", "");
    sectors("not-json", "{\"sectors\": [");
    sectors("array", "[]");
    sectors("no-sectors", "{}");
    sectors("sectors-text", "{\"sectors\": \"many\"}");
    sectors("sector-empty", "{\"sectors\": [{}]}");
    sectors("deep", std::string(200, '[') + std::string(200, ']'));
    sectors("overflow", "{\"sectors\": [{\"rho\": [0, 1e400]}]}");
    // a readable partition, broken in one place each
    const std::vector<std::pair<std::string, std::function<void(nlohmann::json&)>>> broken = {
        {"points-wide", [](nlohmann::json& j) { j["nodes"][0]["coupled_points"][1].push_back(0.0); }},
        {"points-outside-the-box", [](nlohmann::json& j) { j["nodes"][0]["coupled_points"][1][0] = 40.0; }},
        {"points-text", [](nlohmann::json& j) { j["nodes"][0]["coupled_points"][0][1] = "near"; }},
        {"points-null", [](nlohmann::json& j) { j["nodes"][0]["coupled_points"][0][0] = nullptr; }},
        {"points-none", [](nlohmann::json& j) { j["nodes"][0]["coupled_points"] = nlohmann::json::array(); }},
        {"points-object", [](nlohmann::json& j) { j["nodes"][0]["coupled_points"] = {{"a", 1}}; }},
        {"points-without-basis", [](nlohmann::json& j) { j["nodes"][0].erase("coupled_basis"); }},
        {"coupled-names", [](nlohmann::json& j) { j["nodes"][0]["coupled_basis"]["joint_names"][0] = "frame_z"; }},
        {"basis-names", [](nlohmann::json& j) { j["nodes"][0]["basis"]["joint_names"][0] = "mobile/elsewhere"; }},
        {"split-backwards", [](nlohmann::json& j) {
             j["nodes"][0]["split"] = {{"axis", "rho"}, {"cut", 1.0}, {"f", 0.5}, {"lower", 0}, {"upper", 0}};
         }},
        {"split-axis", [](nlohmann::json& j) {
             j["nodes"][0]["split"] = {{"axis", "theta"}, {"cut", 1.0}, {"f", 0.5}, {"lower", 1}, {"upper", 2}};
         }},
        {"parent", [](nlohmann::json& j) { j["nodes"][0]["parent"] = 3; }},
        {"rules-cuts", [](nlohmann::json& j) { j["rules"]["cuts"] = 0; }},
        {"frame-missing", [](nlohmann::json& j) { j.erase("frame"); }},
        {"base-joints-unknown", [](nlohmann::json& j) { j["base_joints"][2] = "mobile/base_roll"; }},
        {"nodes-none", [](nlohmann::json& j) { j["nodes"] = nlohmann::json::array(); }},
        {"samples-negative", [](nlohmann::json& j) { j["nodes"][0]["samples"] = -5; }},
        {"samples-huge", [](nlohmann::json& j) { j["nodes"][0]["samples"] = 1e300; }},
        {"root-not-the-rules", [](nlohmann::json& j) { j["nodes"][0]["rho"] = {0.5, 3.3}; }},
        {"centre-far", [](nlohmann::json& j) { j["frame"]["centre"] = {1e308, 0.0}; }},
        {"azimuth-huge", [](nlohmann::json& j) { j["frame"]["azimuth"] = 1e300; }},
        {"base-joint-an-arm", [](nlohmann::json& j) { j["base_joints"][0] = "mobile/left_elbow_joint"; }},
        {"split-outside", [](nlohmann::json& j) {
             nlohmann::json child = j["nodes"][0];
             child["parent"] = 0;
             j["nodes"][0]["split"] = {{"axis", "rho"}, {"cut", 1e300}, {"f", 0.5}, {"lower", 1}, {"upper", 2}};
             j["nodes"].push_back(child);
             j["nodes"].push_back(child);
         }},
    };
    for (const auto& [name, mutate] : broken) {
        nlohmann::json j = validSectors();
        mutate(j);
        sectors(name, j.dump(1));
    }
    c.addSpecials("sectors", ".json", plan);
}

}  // namespace sinergia::corpus
