// The corpus's cases for seed 000's hand-arm and mobile-base systems: glove recordings and
// grasp family tables, walker marker recordings and annular-sector partitions.

#include "tests/corpus/corpus_builder.h"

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
    c.addSpecials("sectors", ".json", plan);
}

}  // namespace sinergia::corpus
