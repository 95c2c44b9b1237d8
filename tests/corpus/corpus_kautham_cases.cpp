// The corpus's cases for Kautham's formats: problem files, control files (.cntr), synergy trees
// and the Open Inventor / VRML models a URDF names.

#include "tests/corpus/corpus_builder.h"
#include "tests/corpus/kautham_arm.h"

namespace sinergia::corpus {
namespace {

const char* const kArm = kKauthamArmUrdf;

std::string problem(const std::string& robot = "<Robot robot=\"kautham-arm.urdf\"/>", const std::string& controls = "",
                    const std::string& queries = "<Query><Init>0.2</Init><Goal>0.8</Goal></Query>")
{
    return "<?xml version=\"1.0\"?>\n<Problem>\n" + robot + "\n" + controls +
           "\n<Planner><Parameters><Name>omplRRTConnect</Name></Parameters>\n<Queries>" + queries + "</Queries></Planner>\n</Problem>\n";
}

const char* const kTreeHead = R"(<Position><Limits min="-1" max="1"/>
<ControlSet><Offset><DOF value="0.5"/></Offset><Control eigValue="1"><DOF value="1"/></Control></ControlSet></Position>
<Velocity><Limits max="1"/>
)";

std::string tree(const std::string& treeBody, const std::string& sets)
{
    return std::string(kTreeHead) + "<Tree>" + treeBody + "</Tree>\n" + sets + "</Velocity>\n";
}

const char* const kLeafSet = R"(<ControlSet><Offset><DOF value="0"/></Offset><Control eigValue="0.1"><DOF value="1"/></Control></ControlSet>
)";

}  // namespace

void kauthamCases(Corpus& c)
{
    // problem files through info
    auto problemCase = [&](const std::string& name, const std::string& text) {
        c.add("kautham-problem/" + name, "kautham-problem-" + name + ".xml", text, {"info", "{file}"});
        c.last().extras.emplace_back("kautham-arm.urdf", kArm);
    };
    problemCase("empty", "");
    problemCase("not-xml", "<Problem><Robot robot=\"kautham-arm.urdf\">\n</Problem\n");
    problemCase("wrong-root", "<?xml version=\"1.0\"?>\n<Scene/>\n");
    problemCase("no-robot", "<Problem><Planner/></Problem>\n");
    problemCase("robot-missing-file", problem("<Robot robot=\"nowhere.urdf\"/>"));
    problemCase("robot-no-attribute", problem("<Robot/>"));
    problemCase("robot-not-urdf", problem("<Robot robot=\"kautham-arm.iv\"/>"));
    problemCase("scale-zero", problem("<Robot robot=\"kautham-arm.urdf\" scale=\"0\"/>"));
    problemCase("scale-nan", problem("<Robot robot=\"kautham-arm.urdf\" scale=\"nan\"/>"));
    problemCase("scale-overflow", problem("<Robot robot=\"kautham-arm.urdf\" scale=\"1e400\"/>"));
    problemCase("home-text", problem("<Robot robot=\"kautham-arm.urdf\"><Home X=\"one\"/></Robot>"));
    problemCase("home-inf", problem("<Robot robot=\"kautham-arm.urdf\"><Home TH=\"inf\"/></Robot>"));
    problemCase("home-zero-quaternion", problem("<Robot robot=\"kautham-arm.urdf\"><Home WX=\"0\" WY=\"0\" WZ=\"0\" TH=\"3.14159265358979\"/></Robot>"));
    problemCase("limits-huge", problem("<Robot robot=\"kautham-arm.urdf\"><Limits name=\"X\" min=\"-1e300\" max=\"1\"/></Robot>"));
    problemCase("init-too-long", problem("<Robot robot=\"kautham-arm.urdf\"/>", "", "<Query><Init>0.2 0.3</Init><Goal>0.8</Goal></Query>"));
    problemCase("init-text", problem("<Robot robot=\"kautham-arm.urdf\"/>", "", "<Query><Init>half</Init><Goal>0.8</Goal></Query>"));
    problemCase("init-nan", problem("<Robot robot=\"kautham-arm.urdf\"/>", "", "<Query><Init>nan</Init><Goal>0.8</Goal></Query>"));
    problemCase("query-no-goal", problem("<Robot robot=\"kautham-arm.urdf\"/>", "", "<Query><Init>0.2</Init></Query>"));
    problemCase("controls-missing", problem("<Robot robot=\"kautham-arm.urdf\"/>", "<Controls robot=\"nowhere.cntr\"/>"));
    problemCase("deep", "<Problem>" + repeat("<a>", 100) + repeat("</a>", 100) + "</Problem>\n");
    problemCase("not-utf8", "<Problem name=\"\xff\xfe\"/>\n");
    problemCase("binary", std::string("<\x00\x01\x02", 4));
    problemCase("robot-cyclic-urdf", problem("<Robot robot=\"kautham-cyclic.urdf\"/>"));
    c.last().extras.emplace_back("kautham-cyclic.urdf",
                                 "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>"
                                 "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>"
                                 "<joint name=\"k\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint></robot>");
    c.addSpecials("kautham-problem", ".xml", {"info", "{file}"});

    // control files, through the problem that names them: the message names the .cntr
    auto controls = [&](const std::string& name, const std::string& text) {
        const std::string file = "kautham-controls-" + name + ".cntr";
        c.add("kautham-controls/" + name, "kautham-controls-" + name + "-problem.xml",
              problem("<Robot robot=\"kautham-arm.urdf\"/>", "<Controls robot=\"" + file + "\"/>"), {"info", "{file}"}, file);
        c.last().extras.emplace_back("kautham-arm.urdf", kArm);
        c.last().extras.emplace_back(file, text);
    };
    controls("empty", "");
    controls("wrong-root", "<Controls/>");
    controls("unknown-robot", "<ControlSet><Control><DOF name=\"other/b\" value=\"1\"/></Control></ControlSet>");
    controls("unknown-dof", "<ControlSet><Control><DOF name=\"arm/zz\" value=\"1\"/></Control></ControlSet>");
    controls("no-slash", "<ControlSet><Control><DOF name=\"b\" value=\"1\"/></Control></ControlSet>");
    controls("value-missing", "<ControlSet><Control><DOF name=\"arm/b\"/></Control></ControlSet>");
    controls("value-nan", "<ControlSet><Control><DOF name=\"arm/b\" value=\"nan\"/></Control></ControlSet>");
    controls("eigvalue-text", "<ControlSet><Control eigValue=\"big\"><DOF name=\"arm/b\" value=\"1\"/></Control></ControlSet>");
    controls("turns-the-base", "<ControlSet><Control><DOF name=\"arm/X3\" value=\"1\"/></Control></ControlSet>");
    controls("moves-nothing", "<ControlSet><Offset><DOF name=\"arm/b\" value=\"0.3\"/></Offset></ControlSet>");
    controls("deep", "<ControlSet>" + repeat("<Control>", 100) + repeat("</Control>", 100) + "</ControlSet>");
    c.add("kautham-controls/fifo", "kautham-controls-fifo-problem.xml",
          problem("<Robot robot=\"kautham-arm.urdf\"/>", "<Controls robot=\"/dev/zero\"/>"), {"info", "{file}"}, "/dev/zero");
    c.last().extras.emplace_back("kautham-arm.urdf", kArm);

    // synergy trees through humanlike --partition
    auto treeCase = [&](const std::string& name, const std::string& text) {
        c.add("kautham-tree/" + name, "kautham-tree-" + name + ".xml", text,
              {"humanlike", c.singleArm(), "{corpus}/kautham-tree-path.csv", "--partition", "{file}"});
        c.last().extras.emplace_back("kautham-tree-path.csv", "j\n0\n0.1\n");
    };
    treeCase("empty", "");
    treeCase("no-velocity", std::string(kTreeHead).substr(0, std::string(kTreeHead).find("<Velocity>")));
    treeCase("no-tree", std::string(kTreeHead) + kLeafSet + "</Velocity>");
    treeCase("leaf-out-of-range", tree("<Root synergy=\"3\"/>", kLeafSet));
    treeCase("leaf-negative", tree("<Root synergy=\"-1\"/>", kLeafSet));
    treeCase("split-no-children", tree("<Root axis=\"0\" location=\"0.5\"/>", kLeafSet));
    treeCase("axis-out-of-range", tree("<Root axis=\"4\" location=\"0.5\"><Left synergy=\"0\"/><Right synergy=\"0\"/></Root>", kLeafSet));
    treeCase("location-nan", tree("<Root axis=\"0\" location=\"nan\"><Left synergy=\"0\"/><Right synergy=\"0\"/></Root>", kLeafSet));
    treeCase("eigvalues-increase",
             tree("<Root synergy=\"0\"/>", "<ControlSet><Offset><DOF value=\"0\"/><DOF value=\"0\"/></Offset>"
                                           "<Control eigValue=\"0.1\"><DOF value=\"1\"/><DOF value=\"0\"/></Control>"
                                           "<Control eigValue=\"0.2\"><DOF value=\"0\"/><DOF value=\"1\"/></Control></ControlSet>"));
    treeCase("not-unit", tree("<Root synergy=\"0\"/>",
                              "<ControlSet><Offset><DOF value=\"0\"/></Offset><Control eigValue=\"0.1\"><DOF value=\"2\"/></Control></ControlSet>"));
    treeCase("offset-outside", tree("<Root synergy=\"0\"/>",
                                    "<ControlSet><Offset><DOF value=\"3\"/></Offset><Control eigValue=\"0.1\"><DOF value=\"1\"/></Control></ControlSet>"));
    std::string zeroLimit = kTreeHead;
    zeroLimit.replace(zeroLimit.find("<Velocity><Limits max=\"1\"/>"), 27, "<Velocity><Limits max=\"0\"/>");
    treeCase("velocity-limit-zero", zeroLimit + "<Tree><Root synergy=\"0\"/></Tree>" + kLeafSet + "</Velocity>");
    treeCase("deep", tree(repeat("<Root axis=\"0\" location=\"0.5\"><Left synergy=\"0\"/><Right>", 40) + repeat("</Right></Root>", 40), kLeafSet));
    c.addSpecials("kautham-tree", ".xml", {"humanlike", c.singleArm(), "{corpus}/kautham-tree-path.csv", "--partition", "{file}"});

    // Inventor and VRML models through a URDF mesh
    auto model = [&](const std::string& name, const std::string& extension, const std::string& text) {
        const std::string file = "kautham-model-" + name + extension;
        const std::string urdf = "<robot name=\"m\"><link name=\"a\"><visual><geometry><mesh filename=\"" + file +
                                 "\"/></geometry></visual></link></robot>";
        c.add("inventor/" + name, "kautham-model-" + name + ".urdf", urdf, {"info", "{file}"}, file);
        c.last().extras.emplace_back(file, text);
    };
    model("empty", ".iv", "");
    model("garbage", ".iv", "#Inventor V2.1 ascii\nSeparator { Cube { width one } }\n");
    model("not-inventor", ".wrl", "hello world\n");
    model("no-triangles", ".iv", "#Inventor V2.1 ascii\nSeparator { }\n");
    model("file-node", ".iv", "#Inventor V2.1 ascii\nFile { name \"/dev/zero\" }\n");
    model("texture-file", ".iv", "#Inventor V2.1 ascii\nSeparator { Texture2 { filename \"/dev/zero\" } Cube { } }\n");
    model("inline", ".wrl", "#VRML V2.0 utf8\nInline { url \"other.wrl\" }\n");
    model("deep", ".iv", "#Inventor V2.1 ascii\n" + repeat("Separator { ", 200) + repeat("} ", 200));
    model("huge-vertex", ".wrl", "#VRML V1.0 ascii\nSeparator { Coordinate3 { point [ 1e30 0 0, 1 0 0, 0 1 0 ] } IndexedFaceSet { coordIndex [ 0, 1, 2, -1 ] } }\n");
    model("nan-vertex", ".wrl", "#VRML V1.0 ascii\nSeparator { Coordinate3 { point [ nan 0 0, 1 0 0, 0 1 0 ] } IndexedFaceSet { coordIndex [ 0, 1, 2, -1 ] } }\n");
    // shapes Coin would read past the end of (fuzz_inventor found the first)
    model("vrml2-no-coord", ".wrl", "#VRML V2.0 utf8#VRML V1.0 ascii\nSeparator { Coordinate3 { point [ 0 0 0, 1 0 0, 0 1 0 ] } "
                                    "IndexedFaceSet { coordIndex [ 0, 6, 2, -1 ] } }\n");
    model("index-past-points", ".iv", "#Inventor V2.1 ascii\nSeparator { Coordinate3 { point [ 0 0 0, 1 0 0, 0 1 0 ] } "
                                      "IndexedFaceSet { coordIndex [ 0, 600000, 2, -1 ] } }\n");
    model("faceset-past-points", ".iv", "#Inventor V2.1 ascii\nSeparator { Coordinate3 { point [ 0 0 0, 1 0 0, 0 1 0 ] } "
                                        "FaceSet { numVertices [ 300 ] } }\n");
    model("normal-index-past-normals", ".iv", "#Inventor V2.1 ascii\nSeparator { Normal { vector [ 0 0 1 ] } "
                                              "NormalBinding { value PER_VERTEX_INDEXED } Coordinate3 { point [ 0 0 0, 1 0 0, 0 1 0 ] } "
                                              "IndexedFaceSet { coordIndex [ 0, 1, 2, -1 ] normalIndex [ 0, 9, 0, -1 ] } }\n");
    model("faceset-rest-too-short", ".iv", "#Inventor V2.1 ascii\nSeparator { Coordinate3 { point [ 0 0 0, 1 0 0 ] } FaceSet { } }\n");
    model("elevation-grid-short", ".wrl", "#VRML V2.0 utf8\nShape { geometry ElevationGrid { xDimension 100 zDimension 100 height [ 1 2 3 ] } }\n");
}

}  // namespace sinergia::corpus
