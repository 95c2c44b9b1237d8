#include "tests/corpus/corpus_cases.h"

#include "tests/corpus/corpus_builder.h"

namespace sinergia::corpus {
namespace {

// --- scenes ------------------------------------------------------------------------------

void sceneCases(Corpus& c)
{
    const std::vector<std::string> info = {"info", "{file}"};
    auto scene = [&](const std::string& name, const std::string& text) { c.add("scene/" + name, "scene-" + name + ".yaml", text, info); };
    auto obstacle = [&](const std::string& name, const std::string& body) {
        scene(name, sceneWith(c, "", "  - {name: o, " + body + "}\n"));
    };
    scene("empty", "");
    scene("syntax", "scene: [unclosed\n");
    scene("not-a-map", "- a\n- b\n");
    scene("binary", std::string("\x00\x01\x02\xff\xfe", 5));
    // the project's other files where a scene is read: say what they are
    c.add("scene/a-session", "scene-a-session.json",
          "{\"format\": \"sinergia-session\", \"version\": 1, \"scene\": \"" + c.dualArm() + "\", \"runs\": []}", info,
          "scene-a-session.json:1: 'format': this is a Sinergia session, not a scene");
    c.add("scene/a-path", "scene-a-path.json", "{\"joint_names\": [\"a\"], \"waypoints\": [[0], [1]]}", info,
          "scene-a-path.json:1: 'waypoints': this is a path file, not a scene");
    scene("unknown-field", sceneWith(c, "colour: red\n"));
    scene("duplicate-key", sceneWith(c, "", "", "scene: a\nscene: b\n"));
    scene("duplicate-configuration", sceneWith(c, "configurations:\n  home: [0, 0, 0, 0, 0, 0]\n  home: [0, 0, 0, 0, 0, 0]\n"));
    scene("duplicate-obstacle", sceneWith(c, "", "  - {name: o, shape: sphere, radius: 0.1}\n  - {name: o, shape: sphere, radius: 0.2}\n"));
    scene("duplicate-key-in-body", sceneWith(c, "", "  - {name: o, shape: sphere, radius: 0.1, radius: 0.2}\n"));
    scene("key-is-list", sceneWith(c, "[a, b]: 1\n"));
    scene("missing-robots", "scene: x\n");
    scene("robots-not-list", "scene: x\nrobots: 3\n");
    scene("robots-empty", "scene: x\nrobots: []\n");
    scene("robot-slash", "scene: x\nrobots:\n  - {name: a/b, urdf: " + c.urdf() + "}\n");
    scene("robot-missing-urdf", "scene: x\nrobots:\n  - {name: a}\n");
    scene("robot-urdf-missing-file", "scene: x\nrobots:\n  - {name: a, urdf: nowhere.urdf}\n");
    scene("robot-urdf-dev-zero", "scene: x\nrobots:\n  - {name: a, urdf: /dev/zero}\n");
    scene("robot-urdf-folder", "scene: x\nrobots:\n  - {name: a, urdf: /tmp}\n");
    scene("two-robots-same-name", "scene: x\nrobots:\n  - {name: a, urdf: " + c.urdf() + "}\n  - {name: a, urdf: " + c.urdf() + "}\n");
    scene("resolution-1e-9", sceneWith(c, "", "", "scene: x\nmotion_resolution: 1e-9\n"));
    scene("resolution-1e-10", sceneWith(c, "", "", "scene: x\nmotion_resolution: 1e-10\n"));
    scene("resolution-zero", sceneWith(c, "", "", "scene: x\nmotion_resolution: 0\n"));
    scene("resolution-negative", sceneWith(c, "", "", "scene: x\nmotion_resolution: -0.1\n"));
    scene("resolution-text", sceneWith(c, "", "", "scene: x\nmotion_resolution: fine\n"));
    scene("resolution-nan", sceneWith(c, "", "", "scene: x\nmotion_resolution: .nan\n"));
    obstacle("box-negative", "shape: box, size: [-1, 1, 1]");
    obstacle("box-nan", "shape: box, size: [.nan, 1, 1]");
    obstacle("box-inf", "shape: box, size: [.inf, 1, 1]");
    obstacle("box-overflow", "shape: box, size: [1e400, 1, 1]");
    obstacle("box-1e154", "shape: box, size: [1.4e154, 1, 1]");
    obstacle("box-two-sides", "shape: box, size: [1, 1]");
    obstacle("box-text-side", "shape: box, size: [a, 1, 1]");
    obstacle("sphere-zero", "shape: sphere, radius: 0");
    obstacle("sphere-nan", "shape: sphere, radius: .nan");
    obstacle("sphere-huge", "shape: sphere, radius: 1e200");
    obstacle("cylinder-negative-length", "shape: cylinder, radius: 0.1, length: -1");
    obstacle("capsule-huge", "shape: capsule, radius: 0.1, length: 1e300");
    obstacle("position-1e154", "shape: sphere, radius: 0.1, pose: {position: [1.4e154, 0, 0]}");
    obstacle("position-inf", "shape: sphere, radius: 0.1, pose: {position: [.inf, 0, 0]}");
    obstacle("position-two", "shape: sphere, radius: 0.1, pose: {position: [0, 0]}");
    obstacle("quaternion-not-unit", "shape: sphere, radius: 0.1, pose: {quaternion: [2, 0, 0, 0]}");
    obstacle("axis-zero", "shape: sphere, radius: 0.1, pose: {axis_angle: [0, 0, 0, 1]}");
    obstacle("two-rotations", "shape: sphere, radius: 0.1, pose: {rpy: [0, 0, 0], quaternion: [1, 0, 0, 0]}");
    obstacle("rpy-huge", "shape: sphere, radius: 0.1, pose: {rpy: [1e300, 0, 0]}");
    obstacle("unknown-shape", "shape: torus, radius: 0.1");
    obstacle("color-range", "shape: sphere, radius: 0.1, color: [2, 0, 0, 1]");
    obstacle("mesh-missing", "shape: mesh, file: nowhere.stl");
    obstacle("mesh-scale-zero", "shape: mesh, file: " + c.source() + "/scenes/robots/ur5_hand.urdf, scale: [0, 1, 1]");
    obstacle("name-empty", "name: '', shape: sphere, radius: 0.1");
    scene("name-not-utf8", sceneWith(c, "", "  - {name: \"\xff\xfe\", shape: sphere, radius: 0.1}\n"));
    scene("scene-name-not-utf8", sceneWith(c, "", "", "scene: \"caf\xe9\"\n"));
    scene("configuration-size", sceneWith(c, "configurations:\n  home: [0, 0, 0]\n"));
    scene("configuration-limits", sceneWith(c, "configurations:\n  home: [9, 0, 0, 0, 0, 0]\n"));
    scene("configuration-text", sceneWith(c, "configurations:\n  home: [a, 0, 0, 0, 0, 0]\n"));
    scene("configuration-unknown-robot", sceneWith(c, "configurations:\n  home: {other: [0, 0, 0, 0, 0, 0]}\n"));
    scene("allowed-not-pair", sceneWith(c, "allowed_collisions: [[a]]\n"));
    scene("allowed-unknown", sceneWith(c, "allowed_collisions: [[nobody, nothing]]\n"));
    scene("task-no-start", sceneWith(c, "configurations:\n  home: [0, 0, 0, 0, 0, 0]\ntasks:\n  - {name: t, goal: home}\n"));
    scene("task-unknown-configuration", sceneWith(c, "configurations:\n  home: [0, 0, 0, 0, 0, 0]\ntasks:\n  - {name: t, start: home, goal: away}\n"));
    scene("task-twice", sceneWith(c, "configurations:\n  home: [0, 0, 0, 0, 0, 0]\ntasks:\n  - {name: t, start: home, goal: home}\n  - {name: t, start: home, goal: home}\n"));
    scene("task-duration-huge", sceneWith(c, "configurations:\n  home: [0, 0, 0, 0, 0, 0]\ntasks:\n  - {name: t, start: home, goal: home, duration: [1, 1e9]}\n"));
    scene("task-unknown-object", sceneWith(c, "configurations:\n  home: [0, 0, 0, 0, 0, 0]\ntasks:\n  - {name: t, start: home, goal: home, objects: [ghost]}\n"));
    scene("partition-missing", sceneWith(c, "velocity_partition: nowhere.json\n"));
    scene("deep-nesting", "scene: x\nextra: " + repeat("[", 5000) + repeat("]", 5000) + "\n");
    scene("deep-block-nesting", [] {
        std::string text = "scene: x\n";
        for (int i = 0; i < 300; ++i) text += std::string(size_t(i), ' ') + "k" + std::to_string(i) + ":\n";
        return text;
    }());
    scene("alias-bomb", [] {
        std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
        for (int i = 1; i < 12; ++i)
            text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [" + repeat("*a" + std::to_string(i - 1) + ", ", 9) +
                    "*a" + std::to_string(i - 1) + "]\n";
        return text + "scene: x\n";
    }());
    // found by fuzz_scene: aliases of aliases walked as if expanded took minutes
    scene("alias-bomb-known-key", sceneWith(c, [] {
        std::string text = "configurations:\n  a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
        for (int i = 1; i < 16; ++i)
            text += "  a" + std::to_string(i) + ": &a" + std::to_string(i) + " [" + repeat("*a" + std::to_string(i - 1) + ", ", 9) +
                    "*a" + std::to_string(i - 1) + "]\n";
        return text;
    }()));
    scene("too-large", "scene: x\n# " + repeat("padding ", 1200000) + "\n");
    c.addSpecials("scene", ".yaml", info);
}

// --- URDF --------------------------------------------------------------------------------

std::string link(const std::string& name, const std::string& geometry = "<box size=\"0.1 0.1 0.1\"/>")
{
    return "<link name=\"" + name + "\"><collision><origin xyz=\"0 0 0\"/><geometry>" + geometry + "</geometry></collision></link>";
}

std::string joint(const std::string& name, const std::string& parent, const std::string& child,
                  const std::string& extra = "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/>",
                  const std::string& type = "revolute", const std::string& origin = "<origin xyz=\"0 0 0.1\"/>")
{
    return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" + child + "\"/>" +
           origin + extra + "</joint>";
}

std::string robot(const std::string& body) { return "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n" + body + "\n</robot>\n"; }

void urdfCases(Corpus& c)
{
    auto urdf = [&](const std::string& name, const std::string& text) {
        c.add("urdf/" + name, "robot-" + name + ".urdf", text, {"info", "{file}"});
    };
    const std::string two = link("a") + link("b");
    urdf("empty", "");
    urdf("not-xml", "this is not xml <<<");
    urdf("no-robot", "<?xml version=\"1.0\"?><nothing/>");
    urdf("no-links", robot(""));
    urdf("deep-nesting", "<robot name=\"r\">" + repeat("<a>", 200000) + repeat("</a>", 200000) + "</robot>");
    urdf("nesting-100", "<robot name=\"r\">" + repeat("<a>", 100) + repeat("</a>", 100) + link("a") + "</robot>");
    urdf("chain-5000", [] {
        std::string body = link("l0");
        for (int i = 1; i < 5000; ++i)
            body += link("l" + std::to_string(i)) +
                    joint("j" + std::to_string(i), "l" + std::to_string(i - 1), "l" + std::to_string(i), "", "fixed");
        return robot(body);
    }());
    urdf("chain-100000", [] {
        std::string body = link("l0");
        for (int i = 1; i < 100000; ++i)
            body += link("l" + std::to_string(i)) +
                    joint("j" + std::to_string(i), "l" + std::to_string(i - 1), "l" + std::to_string(i), "", "fixed");
        return robot(body);
    }());
    urdf("two-parents", robot(link("root") + two + joint("j1", "root", "a") + joint("j2", "root", "b") + joint("j3", "a", "b")));
    urdf("cycle", robot(link("root") + two + joint("j1", "root", "a") + joint("j2", "a", "b") + joint("j3", "b", "a")));
    urdf("self-joint", robot(link("a") + joint("j", "a", "a")));
    urdf("missing-child", robot(link("a") + joint("j", "a", "ghost")));
    urdf("duplicate-link", robot(link("a") + link("a")));
    urdf("two-roots", robot(link("a") + link("b")));
    urdf("origin-nan", robot(two + joint("j", "a", "b", "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\"/>", "revolute", "<origin xyz=\"nan 0 0\"/>")));
    urdf("origin-1e154", robot(two + joint("j", "a", "b", "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\"/>", "revolute", "<origin xyz=\"1.4e154 0 0\"/>")));
    urdf("origin-overflow", robot(two + joint("j", "a", "b", "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\"/>", "revolute", "<origin xyz=\"1e400 0 0\"/>")));
    urdf("box-negative", robot(link("a", "<box size=\"-1 1 1\"/>")));
    urdf("box-nan", robot(link("a", "<box size=\"nan 1 1\"/>")));
    urdf("box-huge", robot(link("a", "<box size=\"1e200 1 1\"/>")));
    urdf("sphere-zero", robot(link("a", "<sphere radius=\"0\"/>")));
    urdf("cylinder-nan", robot(link("a", "<cylinder radius=\"nan\" length=\"1\"/>")));
    urdf("cylinder-negative", robot(link("a", "<cylinder radius=\"0.1\" length=\"-1\"/>")));
    urdf("mesh-missing", robot(link("a", "<mesh filename=\"package://nowhere/mesh.stl\"/>")));
    urdf("mesh-scale-zero", robot(link("a", "<mesh filename=\"" + c.urdf() + "\" scale=\"0 1 1\"/>")));
    urdf("mesh-not-a-mesh", robot(link("a", "<mesh filename=\"" + c.urdf() + "\"/>")));
    urdf("mesh-dev-zero", robot(link("a", "<mesh filename=\"/dev/zero\"/>")));
    urdf("mesh-folder", robot(link("a", "<mesh filename=\"/tmp\"/>")));
    urdf("axis-zero", robot(two + joint("j", "a", "b", "<axis xyz=\"0 0 0\"/><limit lower=\"-1\" upper=\"1\"/>")));
    urdf("limits-reversed", robot(two + joint("j", "a", "b", "<axis xyz=\"0 0 1\"/><limit lower=\"1\" upper=\"-1\"/>")));
    urdf("limits-huge", robot(two + joint("j", "a", "b", "<axis xyz=\"0 0 1\"/><limit lower=\"-1e300\" upper=\"1e300\"/>")));
    urdf("limits-missing", robot(two + joint("j", "a", "b", "<axis xyz=\"0 0 1\"/>")));
    urdf("velocity-negative", robot(two + joint("j", "a", "b", "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" velocity=\"-3\"/>")));
    urdf("floating-joint", robot(two + joint("j", "a", "b", "", "floating")));
    urdf("unknown-joint-type", robot(two + joint("j", "a", "b", "", "spinning")));
    urdf("name-not-utf8", robot(link("\xff\xfe")));
    urdf("binary", std::string("\x00\x01\x02", 3));
    c.addSpecials("urdf", ".urdf", {"info", "{file}"});
}

// --- meshes (through a scene obstacle) ------------------------------------------------------

void meshCases(Corpus& c)
{
    auto mesh = [&](const std::string& name, const std::string& extension, const std::string& text) {
        const std::string file = "mesh-" + name + extension;
        c.add("mesh/" + name, "mesh-" + name + "-scene.yaml", sceneWith(c, "", "  - {name: m, shape: mesh, file: " + file + "}\n"),
              {"info", "{file}"}, file);
        c.last().extras.emplace_back(file, text);
    };
    mesh("empty", ".stl", "");
    mesh("garbage", ".stl", "solid x\n garbage garbage\nendsolid\n");
    mesh("nan-vertex", ".stl",
         "solid x\nfacet normal 0 0 1\nouter loop\nvertex nan 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid x\n");
    mesh("huge-vertex", ".stl",
         "solid x\nfacet normal 0 0 1\nouter loop\nvertex 1e30 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid x\n");
    mesh("no-triangles", ".obj", "v 0 0 0\nv 1 0 0\n");
    c.add("mesh/dev-zero", "mesh-dev-zero-scene.yaml", sceneWith(c, "", "  - {name: m, shape: mesh, file: /dev/zero}\n"),
          {"info", "{file}"}, "/dev/zero");
}

// --- recordings, joint tables, time tables ---------------------------------------------------

std::string recordingHeader()
{
    std::string h = "sample,time,operator,execution";
    for (const char* hand : {"left", "right"})
        for (const char* f : {"x", "y", "z", "qw", "qx", "qy", "qz", "flexion", "abduction"}) h += std::string(",") + hand + "_" + f;
    return h + "\n";
}

std::string recordingRow(const std::string& sample, const std::string& time, const std::string& op = "0",
                         const std::string& leftX = "0.3", const std::string& qw = "1")
{
    return sample + "," + time + "," + op + ",0," + leftX + ",0.4,0.2," + qw + ",0,0,0,0,0,-0.3,0.4,0.2,1,0,0,0,0,0\n";
}

void recordingCases(Corpus& c)
{
    auto rec = [&](const std::string& name, const std::string& text) {
        c.add("recording/" + name, "rec-" + name + ".csv", text, {"demo", "map", c.dualArm(), "{file}", "--out", "{dir}/joints.csv"});
    };
    const std::string h = recordingHeader();
    rec("empty", "");
    rec("header-only", h);
    rec("missing-column", "sample,time\n0,0\n");
    rec("nan", h + recordingRow("0", "nan"));
    rec("inf", h + recordingRow("0", "0", "0", "inf"));
    rec("overflow", h + recordingRow("0", "0", "0", "1e400"));
    rec("huge-position", h + recordingRow("0", "0", "0", "1e300"));
    rec("quaternion", h + recordingRow("0", "0", "0", "0.3", "2"));
    rec("time-backwards", h + recordingRow("0", "1") + recordingRow("1", "0.5"));
    rec("cells", h + "0,0,0\n");
    rec("operator-fraction", h + recordingRow("0", "0", "1.5"));
    rec("operator-huge", h + recordingRow("0", "0", "1e300"));
    rec("sample-huge", h + recordingRow("1e300", "0"));
    rec("text-value", h + recordingRow("zero", "0"));
    rec("not-utf8", "# task: \xff\xfe\n" + h + recordingRow("0", "0"));
    rec("not-utf8-cell", h + recordingRow("\xff", "0"));
    c.addSpecials("recording", ".csv", {"demo", "map", c.dualArm(), "{file}", "--out", "{dir}/joints.csv"});

    auto table = [&](const std::string& name, const std::string& text) {
        c.add("joints/" + name, "joints-" + name + ".csv", text, {"synergies", "compute", "{file}", "--out", "{dir}/basis.json"});
    };
    table("empty", "");
    table("no-joints", "time,operator\n0,0\n");
    table("empty-column-name", "time,,b\n0,1,2\n");
    table("duplicate-column", "time,a,a\n0,1,2\n0.02,1,2\n");
    table("nan", "time,a,b\n0,nan,1\n0.02,1,1\n");
    table("overflow", "time,a,b\n0,1e400,1\n0.02,1,1\n");
    table("huge", "time,a,b\n0,1e300,1\n0.02,-1e300,1\n");
    table("one-sample", "time,a,b\n0,1,1\n");
    table("header-only", "time,a,b\n");
    table("time-not-increasing", "time,operator,execution,run,a\n0,0,0,0,1\n0,0,0,0,2\n");
    table("run-fraction", "time,run,a\n0,0.5,1\n0.02,0.5,2\n");
    table("cells", "time,a,b\n0,1\n");
    table("name-not-utf8", "time,\xff\xfe,b\n0,1,2\n0.02,2,3\n");
    table("text", "time,a\n0,x\n0.02,y\n");
    c.addSpecials("joints", ".csv", {"synergies", "compute", "{file}", "--out", "{dir}/basis.json"});

    auto times = [&](const std::string& name, const std::string& text) {
        c.add("times/" + name, "times-" + name + ".csv", text, {"fit-time", "{file}", "--out", "{dir}/fit.json"});
    };
    times("empty", "");
    times("missing-column", "task,basis,q\na,b,1\n");
    times("no-likeness", "task,basis,q,time\na,b,1,1\n");
    times("likeness-above-1", "task,basis,q,time,likeness\na,b,1,1,1.5\na,c,2,2,0.5\nb,a,1,3,0.2\n");
    times("likeness-negative", "task,basis,q,time,likeness\na,b,1,1,-0.5\na,c,2,2,0.5\nb,a,1,3,0.2\n");
    times("q-fraction", "task,basis,q,time,likeness\na,b,1.5,1,0.5\n");
    times("time-negative", "task,basis,q,time,likeness\na,b,1,-1,0.5\n");
    times("time-nan", "task,basis,q,time,likeness\na,b,1,nan,0.5\n");
    times("task-not-utf8", "task,basis,q,time,likeness\n\xff,b,1,1,0.5\n");
    c.addSpecials("times", ".csv", {"fit-time", "{file}", "--out", "{dir}/fit.json"});
}

// --- BVH ----------------------------------------------------------------------------------

std::string bvhArm(const std::string& side, const std::string& offset)
{
    return "JOINT " + side + "Shoulder\n{\nOFFSET " + offset + "\nCHANNELS 3 Zrotation Xrotation Yrotation\nJOINT " + side +
           "Elbow\n{\nOFFSET " + offset + "\nCHANNELS 3 Zrotation Xrotation Yrotation\nJOINT " + side + "Hand\n{\nOFFSET " + offset +
           "\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 -5 0\n}\n}\n}\n}\n";
}

std::string bvh(const std::string& offset = "10 0 0", const std::string& frames = "2", const std::string& frameTime = "0.02",
                const std::string& values = "")
{
    std::string text = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n" +
                       bvhArm("Left", offset) + bvhArm("Right", offset) + "}\nMOTION\nFrames: " + frames + "\nFrame Time: " + frameTime + "\n";
    if (!values.empty()) return text + values;
    return text + repeat(repeat("0 ", 24) + "\n", 2);
}

void bvhCases(Corpus& c)
{
    auto file = [&](const std::string& name, const std::string& text) {
        c.add("bvh/" + name, "motion-" + name + ".bvh", text, {"demo", "import-bvh", c.dualArm(), "{file}", "--out", "{dir}/rec.csv"});
    };
    file("empty", "");
    file("no-hierarchy", "ROOT x\n");
    file("bad-channel", "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Wrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0\n");
    file("seven-channels", "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 7\n}\n");
    file("frames-1e12", bvh("10 0 0", "1e12"));
    file("frames-zero", bvh("10 0 0", "0"));
    file("frames-fraction", bvh("10 0 0", "1.5"));
    file("frames-more-than-given", bvh("10 0 0", "1000"));
    file("frame-time-1e6", bvh("10 0 0", "2", "1e6"));
    file("frame-time-zero", bvh("10 0 0", "2", "0"));
    file("frame-time-nan", bvh("10 0 0", "2", "nan"));
    file("value-nan", bvh("10 0 0", "2", "0.02", repeat("nan ", 48)));
    file("value-huge", bvh("10 0 0", "2", "0.02", repeat("1e300 ", 48)));
    file("offset-overflow", bvh("1e400 0 0"));
    file("zero-offsets", bvh("0 0 0"));
    file("no-hands", "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0\n");
    file("unclosed", "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\n");
    file("nested-50000", [] {
        std::string text = "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\n";
        for (int i = 0; i < 50000; ++i) text += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
        text += repeat("}\n", 50001);
        return text + "MOTION\nFrames: 1\nFrame Time: 0.1\n\n";
    }());
    file("name-not-utf8", "HIERARCHY\nROOT \xff\xfe\n{\nOFFSET 0 0 0\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n\n");
    c.addSpecials("bvh", ".bvh", {"demo", "import-bvh", c.dualArm(), "{file}", "--out", "{dir}/rec.csv"});
}

// --- experiments ---------------------------------------------------------------------------

void experimentCases(Corpus& c)
{
    const std::string head = "name: corpus\nscene: " + c.dualArm() + "\ntime_limit: 1\nqueries: 5\nselect: 1\n";
    auto experiment = [&](const std::string& name, const std::string& text) {
        c.add("experiment/" + name, "experiment-" + name + ".yaml", text, {"bench", "{file}", "--out", "{dir}/results", "--quiet"});
    };
    experiment("executions-1e7", head + "bases: {box: demonstrate}\ndemonstrations: {operators: 1, executions: 1e7}\ntasks: [box]\n");
    experiment("operators-fraction", head + "bases: {box: demonstrate}\ndemonstrations: {operators: 1.7}\ntasks: [box]\n");
    experiment("operators-times-executions", head + "bases: {box: demonstrate}\ndemonstrations: {operators: 100, executions: 1000}\ntasks: [box]\n");
    experiment("runs-1e9", head + "runs: 1e9\ntasks: [box]\n");
    experiment("runs-zero", head + "runs: 0\ntasks: [box]\n");
    experiment("time-limit-negative", "scene: " + c.dualArm() + "\ntime_limit: -1\ntasks: [box]\n");
    experiment("unknown-field", head + "tasks: [box]\ncolour: red\n");
    experiment("duplicate-key", head + "tasks: [box]\ntasks: [box]\n");
    experiment("duplicate-task", head + "tasks: [box, box]\n");
    experiment("unknown-task", head + "tasks: [juggling]\n");
    experiment("no-tasks", head);
    experiment("unknown-planner", head + "planners: [{name: Teleport}]\ntasks: [box]\n");
    experiment("params-list", head + "planners: [{name: RRT, params: [1, 2]}]\ntasks: [box]\n");
    experiment("unknown-param", head + "planners: [{name: RRT, params: {speed: 3}}]\ntasks: [box]\n");
    experiment("param-out-of-range", head + "planners: [{name: RRT, params: {goal_bias: 7}}]\ntasks: [box]\n");
    experiment("bases-none", head + "bases: {none: demonstrate}\ntasks: [box]\n");
    experiment("name-not-utf8", "name: \"\xff\xfe\"\nscene: " + c.dualArm() + "\ntasks: [box]\n");
    experiment("task-not-utf8", head + "tasks: [\"b\xffox\"]\n");
    experiment("scene-missing", "name: x\ntasks: [box]\n");
    experiment("not-a-map", "[1, 2]\n");
    experiment("select-huge", "scene: " + c.dualArm() + "\nselect: 100000\ntasks: [box]\n");
    c.addSpecials("experiment", ".yaml", {"bench", "{file}", "--out", "{dir}/results", "--quiet"});
    // a basis file that is malformed, named from a valid experiment
    experiment("basis-file-malformed", head + "bases: {box: experiment-basis-malformed.json}\ntasks: [box]\n");
    c.last().extras.emplace_back("experiment-basis-malformed.json", "{\"joint_names\": 3}");
    c.last().mustName = "experiment-basis-malformed.json";
}

}  // namespace

void textFormatCases(Corpus& c)
{
    sceneCases(c);
    urdfCases(c);
    meshCases(c);
    recordingCases(c);
    bvhCases(c);
    experimentCases(c);
}

std::vector<Case> corpusCases(const std::string& sourceDir)
{
    Corpus c(sourceDir);
    textFormatCases(c);
    jsonFormatCases(c);
    armFormatCases(c);
    handsAndBaseCases(c);
    kauthamCases(c);
    return c.take();
}

}  // namespace sinergia::corpus
