// The corpus's cases for the 5-DOF arm of seed 002: the arm scene and arm model YAML, the
// hand targets CSV, the trained model JSON and OpenSim motion files.

#include "tests/corpus/corpus_builder.h"

namespace sinergia::corpus {
namespace {

const char* const kTargets = "x,y,z\n0.26,-0.05,0.05\n";

std::string armFile(const Corpus& c) { return c.source() + "/scenes/pepper_arm/pepper_right_arm.yaml"; }
std::string armScene(const Corpus& c) { return c.source() + "/scenes/pepper_arm/scene.yaml"; }

std::string sceneText(const std::string& arm, const std::string& circle = "{centre: [0.26715, -0.05, 0.0], radius: 0.08905, period: 4.0, rate: 100}",
                      const std::string& extra = "")
{
    return "scene: pepper_arm\narm: " + arm + "\nhanging: [1.55, -0.10, 0.0, 0.10, 0.0]\n"
           "wall: {distance: 0.26715, size: [0.01, 1.0, 1.0]}\ncircle: " + circle + "\n" + extra;
}

const char* const kFirstRow = "{joint: RShoulderPitch, alpha: 0.0, a: 0.0, d: 0.0, offset: 0.0, lower: -2.08567, upper: 2.08567}";

std::string armText(const std::string& firstRow = kFirstRow,
                    const std::string& tail = "masses: [0.30, 0.20, 0.15]\n")
{
    return "arm: pepper_right_arm\nbase: {position: [0.0, 0.0, 0.0], rpy: [1.5707963267948966, 0.0, 3.141592653589793]}\ndh:\n"
           "  - " + firstRow + "\n"
           "  - {joint: RShoulderRoll, alpha: -1.5707963267948966, a: 0.0, d: 0.0, offset: -1.5707963267948966, lower: -1.56207, upper: -0.00872665}\n"
           "  - {joint: RElbowYaw, alpha: 1.5707963267948966, a: 0.0, d: 0.1812, offset: 3.141592653589793, lower: -2.08567, upper: 2.08567}\n"
           "  - {joint: RElbowRoll, alpha: 1.5707963267948966, a: 0.0, d: 0.0, offset: 0.0, lower: 0.00872665, upper: 1.56207}\n"
           "  - {joint: RWristYaw, alpha: -1.5707963267948966, a: 0.0, d: 0.15, offset: 0.0, lower: -1.82387, upper: 1.82387}\n"
           "tool: {alpha: 0.0, a: 0.0, d: 0.025}\n" + tail;
}

std::string motHeader() { return "trial\nversion=1\nnRows=1\nnColumns=6\ninDegrees=yes\nendheader\n"; }
const char* const kMotColumns = "time\tarm_flex_r\tarm_add_r\tarm_rot_r\telbow_flex_r\tpro_sup_r\n";

}  // namespace

void armFormatCases(Corpus& c)
{
    const std::vector<std::string> ikOut = {"--method", "TPE", "--targets", "{corpus}/arm-targets-ok.csv", "--out", "{dir}/joints.csv"};
    auto withIk = [&](std::vector<std::string> head) {
        head.insert(head.end(), ikOut.begin(), ikOut.end());
        return head;
    };
    auto targetsOk = [&] { c.last().extras.emplace_back("arm-targets-ok.csv", kTargets); };

    // the arm scene
    auto scene = [&](const std::string& name, const std::string& text) {
        c.add("arm-scene/" + name, "arm-scene-" + name + ".yaml", text, withIk({"arm", "ik", "{file}"}));
        targetsOk();
    };
    scene("empty", "");
    scene("not-a-map", "- 1\n- 2\n");
    scene("no-arm", "scene: x\n");
    scene("missing-arm-file", sceneText("no-such-arm.yaml"));
    scene("duplicate-key", sceneText(armFile(c)) + "scene: again\n");
    scene("unknown-key", sceneText(armFile(c), "{centre: [0.26715, -0.05, 0.0], radius: 0.08905, period: 4.0, rate: 100, speed: 3}"));
    scene("radius-nan", sceneText(armFile(c), "{centre: [0.26715, -0.05, 0.0], radius: .nan, period: 4.0, rate: 100}"));
    scene("rate-zero", sceneText(armFile(c), "{centre: [0.26715, -0.05, 0.0], radius: 0.08905, period: 4.0, rate: 0}"));
    scene("rate-huge", sceneText(armFile(c), "{centre: [0.26715, -0.05, 0.0], radius: 0.08905, period: 4.0, rate: 1e9}"));
    scene("period-huge", sceneText(armFile(c), "{centre: [0.26715, -0.05, 0.0], radius: 0.08905, period: 1e12, rate: 100}"));
    scene("samples-huge", sceneText(armFile(c), "{centre: [0.26715, -0.05, 0.0], radius: 0.08905, period: 80000, rate: 9000}"));
    scene("centre-short", sceneText(armFile(c), "{centre: [0.26715, -0.05], radius: 0.08905, period: 4.0, rate: 100}"));
    scene("wall-overflow", "scene: pepper_arm\narm: " + armFile(c) + "\nwall: {distance: 1e400, size: [0.01, 1.0, 1.0]}\n");
    scene("hanging-short", "scene: pepper_arm\narm: " + armFile(c) + "\nhanging: [1.55]\n");
    scene("name-not-utf8", "scene: pepper\xff\xfe\narm: " + armFile(c) + "\nhanging: [1.55, -0.10, 0.0, 0.10, 0.0]\n");
    c.addSpecials("arm-scene", ".yaml", withIk({"arm", "ik", "{file}"}));
    for (size_t i = c.count() - 3; i < c.count(); ++i) c.at(i).extras.emplace_back("arm-targets-ok.csv", kTargets);

    // the arm model (DH table) a scene names
    auto arm = [&](const std::string& name, const std::string& text) {
        const std::string file = "arm-model-" + name + ".yaml";
        c.add("arm-model/" + name, file, text, withIk({"arm", "ik", "{corpus}/arm-model-" + name + "-scene.yaml"}));
        c.last().extras.emplace_back("arm-model-" + name + "-scene.yaml", sceneText(file));
        targetsOk();
    };
    arm("empty", "");
    arm("d-overflow", armText("{joint: RShoulderPitch, alpha: 0.0, a: 0.0, d: 1e400, offset: 0.0, lower: -2.08567, upper: 2.08567}"));
    arm("limits-swapped", armText("{joint: RShoulderPitch, alpha: 0.0, a: 0.0, d: 0.0, offset: 0.0, lower: 3, upper: -3}"));
    arm("joint-missing", armText("{alpha: 0.0, a: 0.0, d: 0.0, offset: 0.0, lower: -2.08567, upper: 2.08567}"));
    arm("alpha-text", armText("{joint: RShoulderPitch, alpha: x, a: 0.0, d: 0.0, offset: 0.0, lower: -2.08567, upper: 2.08567}"));
    arm("masses-short", armText(kFirstRow, "masses: [0.3]\n"));
    arm("masses-negative", armText(kFirstRow, "masses: [-0.3, 0.2, 0.15]\n"));
    arm("duplicate-key", armText() + "arm: again\n");

    // the hand targets
    auto targets = [&](const std::string& name, const std::string& text) {
        c.add("arm-targets/" + name, "arm-targets-" + name + ".csv", text,
              {"arm", "ik", armScene(c), "--method", "TPE", "--targets", "{file}", "--out", "{dir}/joints.csv"});
    };
    targets("empty", "");
    targets("header-only", "x,y,z\n");
    targets("no-z", "x,y\n0,0\n");
    targets("nan", "x,y,z\nnan,0,0\n");
    targets("overflow", "x,y,z\n1e400,0,0\n");
    targets("cells", "x,y,z\n0.26,0\n");
    targets("text", "x,y,z\nzero,0,0\n");
    targets("time-backwards", "time,x,y,z\n1,0.26,0,0\n0.5,0.26,0,0\n");
    targets("time-huge", "time,x,y,z\n0,0.26,0,0\n1e300,0.26,0,0\n");
    targets("half-orientation", "x,y,z,roll\n0.26,0,0,0\n");
    targets("quaternion-not-unit", "x,y,z,qw,qx,qy,qz\n0.26,0,0,2,0,0,0\n");
    targets("not-utf8", "x,y,z\n\xff,0,0\n");
    c.addSpecials("arm-targets", ".csv", {"arm", "ik", armScene(c), "--method", "TPE", "--targets", "{file}", "--out", "{dir}/joints.csv"});

    // a trained model given to arm ik
    auto model = [&](const std::string& name, const std::string& text) {
        c.add("arm-ihmp-model/" + name, "arm-ihmp-model-" + name + ".json", text,
              {"arm", "ik", armScene(c), "--method", "IHMP", "--model", "{file}", "--targets", "{corpus}/arm-targets-ok.csv", "--out",
               "{dir}/joints.csv"});
        targetsOk();
    };
    model("empty", "");
    model("not-json", "{\"format\": ");
    model("array", "[]");
    model("null", "null");
    model("no-format", "{}");
    model("wrong-format", "{\"format\": \"sinergia-basis\"}");
    model("format-number", "{\"format\": 3}");
    model("deep", std::string(200, '[') + std::string(200, ']'));
    c.addSpecials("arm-ihmp-model", ".json",
                  {"arm", "ik", armScene(c), "--method", "IHMP", "--model", "{file}", "--targets", "{corpus}/arm-targets-ok.csv", "--out",
                   "{dir}/joints.csv"});
    for (size_t i = c.count() - 3; i < c.count(); ++i) c.at(i).extras.emplace_back("arm-targets-ok.csv", kTargets);

    // OpenSim motion files
    auto mot = [&](const std::string& name, const std::string& text) {
        c.add("arm-mot/" + name, "arm-mot-" + name + ".mot", text, {"arm", "import-mot", "{file}", "--out", "{dir}/joints.csv"});
    };
    mot("empty", "");
    mot("no-endheader", "trial\nversion=1\n");
    mot("no-columns", motHeader());
    mot("no-time", motHeader() + "a\tb\n1\t2\n");
    mot("no-rows", motHeader() + kMotColumns);
    mot("cells", motHeader() + kMotColumns + "0\t1\t2\n");
    mot("nan", motHeader() + kMotColumns + "0\tnan\t0\t0\t0\t0\n");
    mot("overflow", motHeader() + kMotColumns + "0\t1e400\t0\t0\t0\t0\n");
    mot("time-backwards", motHeader() + kMotColumns + "1\t0\t0\t0\t0\t0\n0.5\t0\t0\t0\t0\t0\n");
    mot("time-huge", motHeader() + kMotColumns + "0\t0\t0\t0\t0\t0\n1e300\t0\t0\t0\t0\t0\n");
    mot("in-degrees-maybe", "trial\ninDegrees=maybe\nendheader\n" + std::string(kMotColumns) + "0\t0\t0\t0\t0\t0\n");
    mot("column-not-utf8", motHeader() + "time\t\xff\xfe\n0\t0\n");
    mot("header-not-utf8", "trial \xff\ninDegrees=yes\nendheader\n" + std::string(kMotColumns) + "0\t0\t0\t0\t0\t0\n");
    c.addSpecials("arm-mot", ".mot", {"arm", "import-mot", "{file}", "--out", "{dir}/joints.csv"});
}

}  // namespace sinergia::corpus
