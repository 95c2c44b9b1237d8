#include "core/scene/kautham_problem.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/model/kinematics.h"
#include "core/model/urdf_loader.h"

#include <tinyxml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

namespace sinergia::scene {
namespace fs = std::filesystem;
namespace {

constexpr const char* kBaseDofs[6] = {"X", "Y", "Z", "X1", "X2", "X3"};

/// An XML file read whole and parsed, after the checks every reader makes (size, special
/// files, UTF-8, nesting: TinyXML recurses).
struct XmlFile {
    std::string path;
    TiXmlDocument document;

    explicit XmlFile(const std::string& file) : path(file)
    {
        const std::string text = readXmlText(file, limits::kMaxUrdfBytes);
        document.Parse(text.c_str());
        if (document.Error())
            throw InputError(file, document.ErrorRow(), "", std::string("not valid XML: ") + document.ErrorDesc());
    }

    [[noreturn]] void fail(const TiXmlElement* at, const std::string& field, const std::string& message) const
    {
        throw InputError(path, at ? at->Row() : 0, field, message);
    }
    void warn(std::vector<std::string>& warnings, const TiXmlElement* at, const std::string& field,
              const std::string& message) const
    {
        warnings.push_back(path + ":" + std::to_string(at ? at->Row() : 0) + ": " + field + ": " + message);
    }

    /// Warns about attributes and child elements not in the lists: what is not understood is named.
    void checkKnown(std::vector<std::string>& warnings, const TiXmlElement* element, std::initializer_list<const char*> attributes,
                    std::initializer_list<const char*> children) const
    {
        auto known = [](std::initializer_list<const char*> list, const std::string& name) {
            return std::any_of(list.begin(), list.end(), [&](const char* k) { return name == k; });
        };
        for (const TiXmlAttribute* a = element->FirstAttribute(); a; a = a->Next())
            if (!known(attributes, a->Name()))
                warn(warnings, element, std::string(element->Value()) + "@" + a->Name(), "attribute not understood, ignored");
        for (const TiXmlElement* c = element->FirstChildElement(); c; c = c->NextSiblingElement())
            if (!known(children, c->Value()))
                warn(warnings, c, std::string(element->Value()) + "/" + c->Value(), "element not understood, ignored");
    }

    std::string text(const TiXmlElement* element, const char* attribute, bool required) const
    {
        const char* value = element->Attribute(attribute);
        if (!value) {
            if (required) fail(element, std::string(element->Value()) + "@" + attribute, "missing");
            return {};
        }
        return value;
    }

    /// A finite number within +-limits::kMaxCoordinate, as C's strtod reads it (Kautham: atof).
    double parse(const TiXmlElement* at, const std::string& field, const std::string& value) const
    {
        const char* begin = value.c_str();
        char* end = nullptr;
        errno = 0;
        const double number = std::strtod(begin, &end);
        while (end && *end && std::isspace(static_cast<unsigned char>(*end))) ++end;
        if (end == begin || (end && *end) || errno == ERANGE)
            fail(at, field, "expected a number, got '" + value + "'");
        if (!finiteWithin(number, limits::kMaxCoordinate)) fail(at, field, "must be finite, within [-1e6, 1e6]");
        return number;
    }
    double number(const TiXmlElement* element, const char* attribute, double fallback) const
    {
        const char* value = element->Attribute(attribute);
        return value ? parse(element, std::string(element->Value()) + "@" + attribute, value) : fallback;
    }
    std::vector<double> numbers(const TiXmlElement* element) const
    {
        std::vector<double> values;
        const char* text = element->GetText();
        std::string all = text ? text : "";
        size_t i = 0;
        while (i < all.size()) {
            while (i < all.size() && std::isspace(static_cast<unsigned char>(all[i]))) ++i;
            size_t j = i;
            while (j < all.size() && !std::isspace(static_cast<unsigned char>(all[j]))) ++j;
            if (j > i) values.push_back(parse(element, element->Value(), all.substr(i, j - i)));
            if (values.size() > size_t(limits::kMaxJoints))
                fail(element, element->Value(), "more than " + std::to_string(limits::kMaxJoints) + " values (the limit)");
            i = j;
        }
        return values;
    }
};

/// Where Kautham's demos keep what a problem names: the problem's folder, the given folders,
/// then a models/ folder in the nearest ancestor that has one.
std::vector<fs::path> searchFolders(const std::string& problemPath, const std::vector<std::string>& modelDirs)
{
    const fs::path folder = fs::absolute(fs::path(problemPath)).parent_path().lexically_normal();
    std::vector<fs::path> folders{folder};
    for (const auto& d : modelDirs) folders.emplace_back(d);
    for (fs::path a = folder; !a.empty(); a = a.parent_path()) {
        std::error_code ec;
        if (fs::is_directory(a / "models", ec)) {
            folders.push_back(a / "models");
            break;
        }
        if (a == a.parent_path()) break;
    }
    return folders;
}

std::string resolve(const XmlFile& xml, const TiXmlElement* at, const std::string& field, const std::string& name,
                    const std::vector<fs::path>& folders)
{
    if (name.empty()) xml.fail(at, field, "is empty");
    if (fs::path(name).is_absolute()) {
        if (!fs::exists(name)) xml.fail(at, field, "no such file: " + name);
        return name;
    }
    std::string tried;
    for (const auto& f : folders) {
        const fs::path candidate = (f / name).lexically_normal();
        std::error_code ec;
        if (fs::exists(candidate, ec)) return candidate.string();
        tried += (tried.empty() ? "" : ", ") + candidate.string();
    }
    xml.fail(at, field, "'" + name + "' not found (tried " + tried + "; add folders with --models DIR)");
}

/// Kautham's Home: the quaternion normalize(WX s, WY s, WZ s, c), s = sin(TH/2), c = cos(TH/2);
/// an axis of zeros is no rotation whatever TH (Problem::addRobot2WSpace, SE3Conf::fromAxisToQuaternion).
Eigen::Isometry3d readHome(const XmlFile& xml, const TiXmlElement* home, std::vector<std::string>& warnings)
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    if (!home) return pose;
    xml.checkKnown(warnings, home, {"X", "Y", "Z", "WX", "WY", "WZ", "TH"}, {});
    pose.translation() = Eigen::Vector3d(xml.number(home, "X", 0), xml.number(home, "Y", 0), xml.number(home, "Z", 0));
    const double th = xml.number(home, "TH", 0);
    const double s = std::sin(th / 2.0), c = std::cos(th / 2.0);
    Eigen::Quaterniond q(c, xml.number(home, "WX", 0) * s, xml.number(home, "WY", 0) * s, xml.number(home, "WZ", 0) * s);
    if (q.norm() < 1e-12) xml.fail(home, "Home", "the rotation is undefined (axis and angle give a zero quaternion)");
    pose.linear() = q.normalized().toRotationMatrix();
    return pose;
}

KauthamBody readBody(const XmlFile& xml, const TiXmlElement* element, const char* fileAttribute, bool robot,
                     const std::vector<fs::path>& folders, std::vector<std::string>& warnings)
{
    KauthamBody body;
    body.line = element->Row();
    const std::string field = std::string(element->Value()) + "@" + fileAttribute;
    body.urdfPath = resolve(xml, element, field, xml.text(element, fileAttribute, true), folders);
    const std::string extension = fs::path(body.urdfPath).extension().string();
    if (extension != ".urdf")
        xml.fail(element, field, "Kautham reads robots and obstacles from URDF files (wrap an .iv or .wrl model in a URDF)");
    body.scale = xml.number(element, "scale", 1.0);
    if (!(body.scale >= 1e-6)) xml.fail(element, std::string(element->Value()) + "@scale", "must be positive");
    if (robot)
        xml.checkKnown(warnings, element, {"robot", "scale"},
                       {"Home", "Limits", "WeightSE3", "ViewLink", "InvKinematic", "ConstrainedKinematic"});
    else
        xml.checkKnown(warnings, element, {"obstacle", "scale"}, {"Home", "Limits", "Collision"});
    body.home = readHome(xml, element->FirstChildElement("Home"), warnings);
    for (const TiXmlElement* l = element->FirstChildElement("Limits"); l; l = l->NextSiblingElement("Limits")) {
        xml.checkKnown(warnings, l, {"name", "min", "max"}, {});
        const std::string name = xml.text(l, "name", true);
        const int axis = name == "X" ? 0 : name == "Y" ? 1 : name == "Z" ? 2 : -1;
        if (axis < 0) {
            xml.warn(warnings, l, "Limits@name", "'" + name + "' is not a base axis (X, Y, Z), ignored as Kautham does");
            continue;
        }
        const double lo = xml.number(l, "min", 0.0), hi = xml.number(l, "max", 0.0);
        if (lo > hi) {
            xml.warn(warnings, l, "Limits", "min > max, ignored as Kautham does");
            continue;
        }
        body.hasLimits[axis] = true;
        body.limits[axis][0] = lo;
        body.limits[axis][1] = hi;
    }
    if (!robot && element->FirstChildElement("Limits"))
        xml.warn(warnings, element->FirstChildElement("Limits"), "Obstacle/Limits", "obstacles stay at their Home pose");
    for (const char* ignored : {"WeightSE3", "ViewLink", "InvKinematic", "ConstrainedKinematic"})
        if (const TiXmlElement* e = element->FirstChildElement(ignored))
            xml.warn(warnings, e, std::string("Robot/") + ignored, "has no effect on planning here, ignored");
    if (const TiXmlElement* c = element->FirstChildElement("Collision")) {
        xml.checkKnown(warnings, c, {"enabled"}, {});
        const std::string enabled = xml.text(c, "enabled", false);
        body.collides = !(enabled == "false" || enabled == "0");
    }
    return body;
}

/// Which URDF link a joint row of a control file names, per Kautham: the child link of a joint.
struct RobotRows {
    std::string name;                ///< the URDF's robot name, the DOF prefix
    std::shared_ptr<const model::RobotModel> model;
    std::map<std::string, int> linkJoint;  ///< child link -> joint index of the URDF model
};

/// Kautham's limits of a joint: continuous joints are revolute over [-2 pi, 2 pi].
std::pair<double, double> kauthamLimits(const model::Joint& joint)
{
    if (joint.type == model::JointType::Continuous) return {-2.0 * M_PI, 2.0 * M_PI};
    return {joint.limits.lower, joint.limits.upper};
}

bool kauthamMovable(const model::Joint& joint)
{
    const auto [lo, hi] = kauthamLimits(joint);
    return joint.type != model::JointType::Fixed && lo != hi;
}

}  // namespace

KauthamControlSet readKauthamControls(const std::string& path, std::vector<std::string>& warnings)
{
    checkInputFile(path, limits::kMaxUrdfBytes);
    XmlFile xml(path);
    const TiXmlElement* root = xml.document.RootElement();
    if (!root || std::string(root->Value()) != "ControlSet")
        xml.fail(root, "", "a Kautham control file has a <ControlSet> root element");
    KauthamControlSet set;
    set.path = path;
    xml.checkKnown(warnings, root, {}, {"Offset", "Control"});
    auto weight = [&](const TiXmlElement* dof) {
        xml.checkKnown(warnings, dof, {"name", "value"}, {});
        KauthamControlSet::Weight w;
        w.dof = xml.text(dof, "name", true);
        w.value = xml.number(dof, "value", 0.0);
        w.line = dof->Row();
        if (!dof->Attribute("value")) xml.fail(dof, "DOF@value", "missing");
        return w;
    };
    for (const TiXmlElement* offset = root->FirstChildElement("Offset"); offset; offset = offset->NextSiblingElement("Offset")) {
        xml.checkKnown(warnings, offset, {}, {"DOF"});
        for (const TiXmlElement* dof = offset->FirstChildElement("DOF"); dof; dof = dof->NextSiblingElement("DOF"))
            set.offsets.push_back(weight(dof));
    }
    for (const TiXmlElement* c = root->FirstChildElement("Control"); c; c = c->NextSiblingElement("Control")) {
        xml.checkKnown(warnings, c, {"name", "eigValue"}, {"DOF"});
        KauthamControlSet::Control control;
        control.name = xml.text(c, "name", false);
        if (control.name.empty()) control.name = "control" + std::to_string(set.controls.size() + 1);
        control.eigValue = xml.number(c, "eigValue", 1.0);
        control.line = c->Row();
        for (const TiXmlElement* dof = c->FirstChildElement("DOF"); dof; dof = dof->NextSiblingElement("DOF"))
            control.dofs.push_back(weight(dof));
        set.controls.push_back(std::move(control));
        if (set.controls.size() > size_t(limits::kMaxJoints))
            xml.fail(c, "Control", "more than " + std::to_string(limits::kMaxJoints) + " controls (the limit)");
    }
    return set;
}

bool isKauthamProblem(const std::string& path)
{
    std::string extension = fs::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension == ".xml";
}

KauthamProblem readKauthamProblem(const std::string& path, const std::vector<std::string>& modelDirs)
{
    checkInputFile(path, limits::kMaxUrdfBytes);
    XmlFile xml(path);
    KauthamProblem problem;
    problem.path = path;
    auto& warnings = problem.warnings;
    const TiXmlElement* root = xml.document.RootElement();
    if (!root || std::string(root->Value()) != "Problem")
        xml.fail(root, "", "a Kautham problem has a <Problem> root element");
    xml.checkKnown(warnings, root, {"name"}, {"Robot", "Obstacle", "Controls", "Planner"});
    const auto folders = searchFolders(path, modelDirs);

    for (const TiXmlElement* r = root->FirstChildElement("Robot"); r; r = r->NextSiblingElement("Robot"))
        problem.robots.push_back(readBody(xml, r, "robot", true, folders, warnings));
    if (problem.robots.empty()) xml.fail(root, "Robot", "a problem needs at least one <Robot>");
    if (problem.robots.size() > 64) xml.fail(root, "Robot", "more than 64 robots (the limit)");
    for (const TiXmlElement* o = root->FirstChildElement("Obstacle"); o; o = o->NextSiblingElement("Obstacle")) {
        problem.obstacles.push_back(readBody(xml, o, "obstacle", false, folders, warnings));
        if (problem.obstacles.size() > 1000) xml.fail(o, "Obstacle", "more than 1000 obstacles (the limit)");
    }

    if (const TiXmlElement* controls = root->FirstChildElement("Controls")) {
        xml.checkKnown(warnings, controls, {"robot", "obstacle"}, {});
        const std::string robotControls = xml.text(controls, "robot", false);
        if (!robotControls.empty())
            problem.robotControls = readKauthamControls(resolve(xml, controls, "Controls@robot", robotControls, folders), warnings);
        if (!xml.text(controls, "obstacle", false).empty())
            xml.warn(warnings, controls, "Controls@obstacle", "obstacle controls are not read: obstacles stay at their Home pose");
    }

    if (const TiXmlElement* planner = root->FirstChildElement("Planner")) {
        xml.checkKnown(warnings, planner, {}, {"Parameters", "Queries"});
        if (const TiXmlElement* parameters = planner->FirstChildElement("Parameters")) {
            xml.checkKnown(warnings, parameters, {}, {"Name", "Parameter", "SynergyTree", "Potential"});
            if (const TiXmlElement* name = parameters->FirstChildElement("Name"))
                problem.plannerName = name->GetText() ? name->GetText() : "";
            for (const TiXmlElement* p = parameters->FirstChildElement("Parameter"); p; p = p->NextSiblingElement("Parameter")) {
                xml.checkKnown(warnings, p, {"name"}, {});
                problem.parameters.emplace_back(xml.text(p, "name", true), p->GetText() ? p->GetText() : "");
                problem.parameterLines.push_back(p->Row());
            }
            if (const TiXmlElement* tree = parameters->FirstChildElement("SynergyTree")) {
                xml.checkKnown(warnings, tree, {"synergyTree"}, {});
                problem.synergyTreePath = resolve(xml, tree, "SynergyTree@synergyTree", xml.text(tree, "synergyTree", true), folders);
            }
            if (const TiXmlElement* potential = parameters->FirstChildElement("Potential"))
                xml.warn(warnings, potential, "Parameters/Potential", "cost potentials (T-RRT) are not read");
        }
        if (const TiXmlElement* queries = planner->FirstChildElement("Queries")) {
            xml.checkKnown(warnings, queries, {}, {"Query"});
            for (const TiXmlElement* q = queries->FirstChildElement("Query"); q; q = q->NextSiblingElement("Query")) {
                xml.checkKnown(warnings, q, {}, {"Init", "Goal", "InitObs"});
                const TiXmlElement* init = q->FirstChildElement("Init");
                const TiXmlElement* goal = q->FirstChildElement("Goal");
                if (!init || !goal) xml.fail(q, "Query", "a query needs <Init> and <Goal>");
                if (const TiXmlElement* obs = q->FirstChildElement("InitObs"))
                    xml.warn(warnings, obs, "Query/InitObs", "obstacle controls are not read: obstacles stay at their Home pose");
                problem.queries.push_back({xml.numbers(init), xml.numbers(goal), q->Row()});
                if (problem.queries.size() > 10000) xml.fail(q, "Query", "more than 10000 queries (the limit)");
            }
        }
    }
    return problem;
}

Eigen::VectorXd KauthamControlMap::configuration(const Eigen::VectorXd& c) const
{
    Eigen::VectorXd q = mean + columns * (c.array() - 0.5).matrix();
    for (Eigen::Index j = 0; j < q.size(); ++j)
        if (clamped[size_t(j)]) q[j] = std::clamp(q[j], std::min(low[j], high[j]), std::max(low[j], high[j]));
    return q;
}

bool KauthamControlMap::spansJointLimits(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) const
{
    if (columns.cols() != columns.rows()) return false;
    const double tolerance = 1e-9;
    for (Eigen::Index k = 0; k < columns.cols(); ++k) {
        Eigen::Index row = -1;
        for (Eigen::Index j = 0; j < columns.rows(); ++j)
            if (std::abs(columns(j, k)) > tolerance) {
                if (row >= 0) return false;  // one control moves several joints
                row = j;
            }
        if (row < 0) return false;
        const double a = mean[row] - 0.5 * std::abs(columns(row, k)), b = mean[row] + 0.5 * std::abs(columns(row, k));
        if (std::abs(a - lower[row]) > 1e-9 || std::abs(b - upper[row]) > 1e-9) return false;
    }
    // every joint moved by exactly one control
    for (Eigen::Index j = 0; j < columns.rows(); ++j)
        if ((columns.row(j).array().abs() > tolerance).count() != 1) return false;
    return true;
}

KauthamScene buildKauthamScene(const KauthamProblem& problem)
{
    KauthamScene out;
    auto& d = out.description;
    d.sourcePath = problem.path;
    d.name = fs::path(problem.path).stem().string();
    d.warnings = problem.warnings;

    // the robots' URDFs and the rows of Kautham's control matrices
    std::vector<RobotRows> rows;
    std::set<std::string> used;
    for (const auto& body : problem.robots) {
        RobotRows r;
        try {
            // scaled as Kautham scales it (prismatic limits too): the rows' limits are these
            r.model = model::scaled(*model::loadUrdf(body.urdfPath), body.scale);
        } catch (const InputError& e) {
            throw InputError(problem.path, body.line, "Robot@robot", e.what());
        } catch (const std::invalid_argument& e) {
            throw InputError(problem.path, body.line, "Robot@scale", e.what());
        }
        r.name = r.model->name().empty() ? fs::path(body.urdfPath).stem().string() : r.model->name();
        for (size_t j = 0; j < r.model->joints().size(); ++j) r.linkJoint[r.model->links()[r.model->joints()[j].childLink].name] = int(j);
        rows.push_back(std::move(r));
    }

    // the controls: a column per control over (robot, row); rows are base DOFs 0..5 or joints (6 + joint index)
    using Row = std::pair<int, int>;
    std::map<Row, double> offsets;
    std::vector<std::map<Row, double>> columns;
    std::vector<std::string> controlNames;
    std::vector<bool> se3(rows.size(), false);
    auto rowOf = [&](const KauthamControlSet& set, const KauthamControlSet::Weight& w) -> Row {
        const size_t slash = w.dof.find_last_of('/');
        if (slash == std::string::npos)
            throw InputError(set.path, w.line, "DOF@name", "'" + w.dof + "' is not 'robot/DOF'");
        const std::string robot = w.dof.substr(0, slash), dof = w.dof.substr(slash + 1);
        for (size_t r = 0; r < rows.size(); ++r) {
            if (rows[r].name != robot) continue;
            for (int b = 0; b < 6; ++b)
                if (dof == kBaseDofs[b]) {
                    se3[r] = true;
                    return {int(r), b};
                }
            const auto it = rows[r].linkJoint.find(dof);
            if (it == rows[r].linkJoint.end())
                throw InputError(set.path, w.line, "DOF@name",
                                 "robot '" + robot + "' has no link '" + dof + "' (a DOF is X, Y, Z, X1, X2, X3 or a joint's child link)");
            return {int(r), 6 + it->second};
        }
        throw InputError(set.path, w.line, "DOF@name", "no robot named '" + robot + "' (the URDFs' <robot name>)");
    };
    if (problem.robotControls) {
        const auto& set = *problem.robotControls;
        for (const auto& w : set.offsets) offsets[rowOf(set, w)] = w.value;
        for (const auto& c : set.controls) {
            std::map<Row, double> column;
            for (const auto& w : c.dofs) column[rowOf(set, w)] += c.eigValue * w.value;
            columns.push_back(std::move(column));
            controlNames.push_back(c.name);
        }
    } else {
        // Kautham's default controls: the base axes its Limits open, the base's rotation, every movable joint
        d.warnings.push_back(problem.path + ": Controls: none given; Kautham's default controls move every joint and the base, "
                                            "which Sinergia plans without turning the base (X1, X2, X3 held at 0.5)");
        for (size_t r = 0; r < rows.size(); ++r) {
            se3[r] = true;
            for (int b = 0; b < 3; ++b)
                if (problem.robots[r].hasLimits[b] && problem.robots[r].limits[b][0] != problem.robots[r].limits[b][1]) {
                    columns.push_back({{{int(r), b}, 1.0}});
                    controlNames.push_back(rows[r].name + "/" + kBaseDofs[b]);
                }
            for (size_t j = 0; j < rows[r].model->joints().size(); ++j)
                if (kauthamMovable(rows[r].model->joints()[j])) {
                    columns.push_back({{{int(r), 6 + int(j)}, 1.0}});
                    controlNames.push_back(rows[r].name + "/" + rows[r].model->links()[rows[r].model->joints()[j].childLink].name);
                }
        }
    }
    auto offsetOf = [&](Row row) {
        const auto it = offsets.find(row);
        return it == offsets.end() ? 0.5 : it->second;
    };
    auto moved = [&](Row row) {
        return std::any_of(columns.begin(), columns.end(), [&](const auto& c) {
            const auto it = c.find(row);
            return it != c.end() && it->second != 0.0;
        });
    };

    // scene robots; the map's rows in scene joint order
    struct SceneRow {
        Row row;
        double low, high;
        bool clamped;
    };
    std::vector<SceneRow> sceneRows;
    for (size_t r = 0; r < rows.size(); ++r) {
        const KauthamBody& body = problem.robots[r];
        SceneRobot robot;
        robot.urdfPath = body.urdfPath;
        robot.name = rows[r].name;
        for (int n = 2; used.count(robot.name); ++n) robot.name = rows[r].name + "_" + std::to_string(n);
        if (robot.name.find('/') != std::string::npos)
            throw InputError(body.urdfPath, 0, "robot@name", "a robot name must not contain '/'");
        used.insert(robot.name);
        robot.edits.scale = body.scale;
        robot.base = body.home;
        std::vector<SceneRow> baseRows;
        if (se3[r]) {
            for (int b = 3; b < 6; ++b)
                if (moved({int(r), b}))
                    throw InputError(problem.robotControls ? problem.robotControls->path : problem.path, 0, kBaseDofs[b],
                                     "controls that turn the base (X1, X2, X3) cannot be planned here; Sinergia moves a "
                                     "base along X, Y, Z only (give them offsets instead)");
            // the base's rotation from X1..X3 (Kuffner's uniform quaternion), relative to Home
            const double x1 = offsetOf({int(r), 3}), x2 = offsetOf({int(r), 4}), x3 = offsetOf({int(r), 5});
            if (x1 < 0.0 || x1 > 1.0)
                throw InputError(problem.robotControls->path, 0, "X1", "offset outside [0, 1]: no rotation");
            const double t1 = 2.0 * M_PI * x2, t2 = M_PI * x3, r1 = std::sqrt(x1), r2 = std::sqrt(1.0 - x1);
            const Eigen::Quaterniond turn(std::cos(t2) * r2, std::sin(t1) * r1, std::cos(t1) * r1, std::sin(t2) * r2);
            // the Limits in the Home frame (Robot::recalculateHomeLimits)
            Eigen::Vector3d pmin = Eigen::Vector3d::Zero(), pmax = Eigen::Vector3d::Zero();
            for (int b = 0; b < 3; ++b)
                if (body.hasLimits[b]) {
                    pmin[b] = body.limits[b][0];
                    pmax[b] = body.limits[b][1];
                }
            const Eigen::Vector3d lo = body.home.inverse() * pmin, hi = body.home.inverse() * pmax;
            const Eigen::Matrix3d rotation = turn.normalized().toRotationMatrix();
            Eigen::Vector3d held = Eigen::Vector3d::Zero();
            for (int b = 0; b < 3; ++b) {
                if (lo[b] == hi[b]) continue;  // Kautham keeps the axis at Home
                const Row row{int(r), b};
                if (!moved(row)) {
                    held[b] = lo[b] + offsetOf(row) * (hi[b] - lo[b]);
                    continue;
                }
                model::BaseAxis axis;
                axis.name = kBaseDofs[b];
                axis.type = model::JointType::Prismatic;
                axis.axis = rotation.transpose().col(b);
                axis.lower = std::min(lo[b], hi[b]);
                axis.upper = std::max(lo[b], hi[b]);
                robot.edits.baseJoints.push_back(axis);
                baseRows.push_back({row, lo[b], hi[b], false});
            }
            robot.base = body.home * Eigen::Translation3d(held) * Eigen::Isometry3d(rotation);
        }
        // joints: the ones no control moves are locked at their offsets
        std::vector<SceneRow> jointRows;
        const auto& joints = rows[r].model->joints();
        for (size_t j = 0; j < joints.size(); ++j) {
            const model::Joint& joint = joints[j];
            if (joint.type == model::JointType::Fixed) continue;
            const Row row{int(r), 6 + int(j)};
            const auto [lo, hi] = kauthamLimits(joint);
            if (joint.type == model::JointType::Continuous)
                d.warnings.push_back(body.urdfPath + ": joint " + joint.name +
                                     ": continuous; Kautham maps its controls over [-2 pi, 2 pi] as here, Sinergia plans it in [-pi, pi]");
            if (!kauthamMovable(joint)) {
                robot.edits.locked.emplace_back(joint.name, std::clamp(0.0, joint.limits.lower, joint.limits.upper));
            } else if (!moved(row)) {
                const double value = lo + std::clamp(offsetOf(row), 0.0, 1.0) * (hi - lo);
                robot.edits.locked.emplace_back(joint.name, joint.type == model::JointType::Continuous
                                                                ? std::remainder(value, 2.0 * M_PI) : value);
            } else {
                jointRows.push_back({row, lo, hi, true});
            }
        }
        try {
            model::RobotEdits unscaled = robot.edits;  // rows[r].model is scaled already
            unscaled.scale = 1.0;
            robot.model = model::applyEdits(*rows[r].model, unscaled);
        } catch (const std::invalid_argument& e) {
            throw InputError(problem.path, body.line, "Robot", e.what());
        }
        // scene order: base joints first, then the model's own in model order (applyEdits keeps it)
        sceneRows.insert(sceneRows.end(), baseRows.begin(), baseRows.end());
        std::vector<SceneRow> ordered;
        for (int dof = int(baseRows.size()); dof < robot.model->dofCount(); ++dof) {
            const std::string& name = robot.model->joints()[robot.model->dofJoint(dof)].name;
            for (const auto& jr : jointRows)
                if (joints[jr.row.second - 6].name == name) ordered.push_back(jr);
        }
        sceneRows.insert(sceneRows.end(), ordered.begin(), ordered.end());
        d.robots.push_back(std::move(robot));
    }
    if (sceneRows.empty())
        throw InputError(problem.robotControls ? problem.robotControls->path : problem.path, 0, "Controls",
                         "no control moves any joint or base axis: nothing to plan");

    // the control map over the scene's joints
    auto& map = out.controls;
    const Eigen::Index n = Eigen::Index(sceneRows.size()), k = Eigen::Index(columns.size());
    map.names = controlNames;
    map.mean.resize(n);
    map.columns = Eigen::MatrixXd::Zero(n, k);
    map.low.resize(n);
    map.high.resize(n);
    for (Eigen::Index j = 0; j < n; ++j) {
        const SceneRow& s = sceneRows[size_t(j)];
        map.low[j] = s.low;
        map.high[j] = s.high;
        map.clamped.push_back(s.clamped);
        const double p = offsetOf(s.row);
        map.mean[j] = s.low + (s.clamped ? std::clamp(p, 0.0, 1.0) : p) * (s.high - s.low);
        for (Eigen::Index c = 0; c < k; ++c) {
            const auto it = columns[size_t(c)].find(s.row);
            if (it != columns[size_t(c)].end()) map.columns(j, c) = it->second * (s.high - s.low);
        }
    }
    // an offset outside [0, 1] with controls on the joint: the mean above is Kautham's only
    // within the clamp; configuration() clamps as Kautham does

    // obstacles: each shape a body, joints at their offsets (0.5: mid-range)
    std::set<std::string> bodyNames;
    for (const auto& body : problem.obstacles) {
        std::shared_ptr<const model::RobotModel> m;
        try {
            model::RobotEdits edits;
            edits.scale = body.scale;
            m = model::applyEdits(*model::loadUrdf(body.urdfPath), edits);
        } catch (const InputError& e) {
            throw InputError(problem.path, body.line, "Obstacle@obstacle", e.what());
        } catch (const std::invalid_argument& e) {
            throw InputError(problem.path, body.line, "Obstacle", e.what());
        }
        Eigen::VectorXd q(m->dofCount());
        for (int i = 0; i < m->dofCount(); ++i) {
            const auto [lo, hi] = kauthamLimits(m->joints()[m->dofJoint(i)]);
            q[i] = kauthamMovable(m->joints()[m->dofJoint(i)]) ? 0.5 * (lo + hi) : 0.0;
        }
        std::vector<Eigen::Isometry3d> poses;
        model::computeLinkPoses(*m, body.home, q.data(), poses);
        std::string base = m->name().empty() ? fs::path(body.urdfPath).stem().string() : m->name();
        std::string name = base;
        for (int i = 2; bodyNames.count(name) || used.count(name); ++i) name = base + "_" + std::to_string(i);
        bodyNames.insert(name);
        int shapes = 0;
        for (const auto& link : m->links()) shapes += int(link.collisions.size());
        for (size_t l = 0; l < m->links().size(); ++l) {
            const auto& link = m->links()[l];
            for (size_t s = 0; s < link.collisions.size(); ++s) {
                SceneBody b;
                b.name = shapes == 1 ? name : name + "/" + link.name + (s ? "#" + std::to_string(s + 1) : "");
                b.shape = link.collisions[s];
                b.shape.origin = poses[l] * link.collisions[s].origin;
                if (!body.collides)
                    for (const auto& r : d.robots) d.allowedCollisions.emplace_back(b.name, r.name);
                d.obstacles.push_back(std::move(b));
            }
        }
        if (shapes == 0) d.warnings.push_back(body.urdfPath + ": obstacle with no geometry, left out");
    }

    // queries: control values to configurations
    for (size_t i = 0; i < problem.queries.size(); ++i) {
        const auto& query = problem.queries[i];
        const std::string name = "query" + std::to_string(i + 1);
        for (const auto& [values, which] : {std::pair{&query.init, "Init"}, std::pair{&query.goal, "Goal"}}) {
            if (Eigen::Index(values->size()) != k)
                throw InputError(problem.path, query.line, which,
                                 "has " + std::to_string(values->size()) + " values; the controls are " + std::to_string(k));
            // Kautham's controls are in [0, 1]: 0.5 is the offset, the ends the joints' ranges
            for (Eigen::Index c = 0; c < k; ++c)
                if (!((*values)[size_t(c)] >= 0.0 && (*values)[size_t(c)] <= 1.0))
                    throw InputError(problem.path, query.line, which,
                                     "control " + std::to_string(c + 1) + " is " + formatNumber((*values)[size_t(c)]) +
                                         ": Kautham's controls are in [0, 1]");
            const Eigen::VectorXd q = map.configuration(Eigen::Map<const Eigen::VectorXd>(values->data(), k));
            d.configurations.emplace_back(name + (std::string(which) == "Init" ? "_init" : "_goal"), q);
        }
    }
    out.queryCount = int(problem.queries.size());

    // Kautham's motion-check step: OMPL's longest valid segment, 1% of the C-space's extent
    // (a compound space: the sum of its parts' extents), Range / 5 for omplRRT at a small range
    double extent = 0.0;
    for (size_t r = 0; r < rows.size(); ++r) {
        if (se3[r]) {
            double squares = 0.0;
            for (int b = 0; b < 3; ++b) {
                const double range = problem.robots[r].limits[b][1] - problem.robots[r].limits[b][0];
                squares += std::pow(std::max(range, 0.001), 2);
            }
            extent += std::sqrt(squares) + 0.5 * M_PI;
        }
        double squares = 0.0;
        for (const auto& joint : rows[r].model->joints()) {
            if (joint.type == model::JointType::Fixed) {
                squares += 0.001 * 0.001;
                continue;
            }
            const auto [lo, hi] = kauthamLimits(joint);
            squares += std::pow(std::max(hi - lo, 0.001), 2);
        }
        extent += std::sqrt(squares);
    }
    double step = 0.01 * extent;
    for (size_t p = 0; p < problem.parameters.size(); ++p) {
        const auto& [name, value] = problem.parameters[p];
        if (name != "Range") continue;
        // OMPL's extension range: a positive length (a bad one would set the motion-check step)
        char* end = nullptr;
        const double range = std::strtod(value.c_str(), &end);
        while (end && std::isspace(static_cast<unsigned char>(*end))) ++end;
        if (end == value.c_str() || *end != '\0' || !std::isfinite(range) || range <= 0.0)
            throw InputError(problem.path, problem.parameterLines[p], "Parameter Range",
                             "'" + value + "' is not a positive number (the planner's extension range)");
        if (problem.plannerName == "omplRRT" && range <= 4.0 * step) step = range / 5.0;
    }
    out.kauthamMotionStep = step;
    d.motionResolution = std::clamp(step, limits::kMinMotionResolution, 10.0);
    return out;
}

std::shared_ptr<const Scene> loadKauthamScene(const std::string& path, const std::vector<std::string>& modelDirs)
{
    KauthamScene imported = buildKauthamScene(readKauthamProblem(path, modelDirs));
    try {
        return std::make_shared<const Scene>(std::move(imported.description));
    } catch (const InputError& e) {
        throw InputError(path, 0, e.field(), e.message());
    }
}

}  // namespace sinergia::scene
