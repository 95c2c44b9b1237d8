#include "core/trajectory/exporters.h"

#include "core/common/atomic_file.h"
#include "core/common/csv.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/json_file.h"
#include "core/scene/yaml_reader.h"

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace sinergia::trajectory {
namespace {


Eigen::VectorXd pick(const Eigen::VectorXd& v, const std::vector<int>& joints)
{
    Eigen::VectorXd out(Eigen::Index(joints.size()));
    for (size_t k = 0; k < joints.size(); ++k) out[Eigen::Index(k)] = v[joints[k]];
    return out;
}

/// What every trajectory read must be: named joints, rows of their size, finite values,
/// times from >= 0 that increase by at least limits::kMinTrajectoryPeriod.
void checkTrajectory(const Trajectory& t, const std::string& file)
{
    if (t.jointNames.empty()) throw InputError(file, 0, "joint_names", "no joints");
    if (t.jointNames.size() > size_t(limits::kMaxJoints)) throw InputError(file, 0, "joint_names", "more joints than the limit");
    for (size_t j = 0; j < t.jointNames.size(); ++j) {
        requireUtf8(t.jointNames[j], file, 0, "joint_names");
        if (t.jointNames[j].empty()) throw InputError(file, 0, "joint_names", "a joint name is empty");
        for (size_t k = 0; k < j; ++k)
            if (t.jointNames[k] == t.jointNames[j]) throw InputError(file, 0, "joint_names", "'" + t.jointNames[j] + "' is given twice");
    }
    if (t.times.empty()) throw InputError(file, 0, "time_from_start", "no samples");
    if (t.times.size() > size_t(limits::kMaxTrajectorySamples)) throw InputError(file, 0, "time_from_start", "more samples than the limit");
    if (t.positions.size() != t.times.size() || t.velocities.size() != t.times.size() || t.accelerations.size() != t.times.size())
        throw InputError(file, 0, "positions", "one row of positions, velocities and accelerations per time is needed");
    for (size_t i = 0; i < t.times.size(); ++i) {
        const std::string at = "time_from_start[" + std::to_string(i) + "]";
        if (!finiteWithin(t.times[i], 1e9)) throw InputError(file, 0, at, "is not a finite time within 1e9 s");
        if (i == 0 && t.times[i] < 0.0) throw InputError(file, 0, at, "a trajectory starts at time 0 or later");
        if (i > 0 && !(t.times[i] - t.times[i - 1] >= limits::kMinTrajectoryPeriod * (1.0 - 1e-6)))
            throw InputError(file, 0, at, "times must increase by at least 1e-4 s (the shortest period)");
        const std::pair<const char*, const std::vector<Eigen::VectorXd>*> rowsOf[] = {
            {"positions", &t.positions}, {"velocities", &t.velocities}, {"accelerations", &t.accelerations}};
        for (const auto& [key, rows] : rowsOf) {
            const Eigen::VectorXd& row = (*rows)[i];
            const std::string field = std::string(key) + "[" + std::to_string(i) + "]";
            if (row.size() != Eigen::Index(t.jointNames.size())) throw InputError(file, 0, field, "a row of the wrong size");
            for (Eigen::Index j = 0; j < row.size(); ++j)
                if (!finiteWithin(row[j], limits::kMaxCoordinate))
                    throw InputError(file, 0, field, "a value is not finite or outside +-1e6");
        }
    }
}

}  // namespace

std::vector<int> jointsOf(const Trajectory& trajectory, const std::string& robot)
{
    std::vector<int> joints;
    for (size_t j = 0; j < trajectory.jointNames.size(); ++j)
        if (robot.empty() || trajectory.jointNames[j].rfind(robot + "/", 0) == 0) joints.push_back(int(j));
    if (joints.empty()) throw InputError("", 0, "--arm", "no joint of robot '" + robot + "' in the trajectory");
    return joints;
}

namespace {

/// The shortest text that reads back as `v` (as nlohmann's dump writes numbers).
void putNumber(std::string& out, double v)
{
    char buffer[32];
    const auto written = std::to_chars(buffer, buffer + sizeof buffer, v);
    out.append(buffer, written.ptr);
}

void putRows(std::string& out, const char* key, const std::vector<Eigen::VectorXd>& rows)
{
    out += ",\n \"";
    out += key;
    out += "\": [";
    for (size_t i = 0; i < rows.size(); ++i) {
        out += i ? ",\n  [" : "\n  [";
        for (Eigen::Index j = 0; j < rows[i].size(); ++j) {
            if (j) out += ',';
            putNumber(out, rows[i][j]);
        }
        out += ']';
    }
    out += "\n ]";
}

}  // namespace

void writeTrajectoryJson(const std::string& file, const Trajectory& t, const ExportInfo& info)
{
    // written as text, row by row: a DOM of a long trajectory took ten times the file's size
    std::string out = "{\n \"joint_names\": " + dumpJson(t.jointNames) + ",\n \"time_from_start\": [";
    for (size_t i = 0; i < t.times.size(); ++i) {
        if (i) out += ',';
        putNumber(out, t.times[i]);
    }
    out += ']';
    putRows(out, "positions", t.positions);
    putRows(out, "velocities", t.velocities);
    putRows(out, "accelerations", t.accelerations);
    const nlohmann::json units = {{"time", "s"}, {"position", "rad"}, {"velocity", "rad/s"}, {"acceleration", "rad/s^2"}};
    const nlohmann::json source = {{"path", info.source}, {"planner", info.planner}, {"seed", info.seed}, {"limits", info.limits}};
    out += ",\n \"units\": " + dumpJson(units) + ",\n \"method\": " + dumpJson(t.method) + ",\n \"source\": " + dumpJson(source) + "\n}\n";
    writeFileAtomically(file, out);
}

Trajectory readTrajectoryJson(const std::string& file)
{
    Trajectory t;
    const auto json = readJsonFile(file);
    const JsonFields fields(file);
    if (!json.is_object()) fields.fail("", "a trajectory file is a JSON object (joint_names, time_from_start, positions, ...)");
    t.jointNames = fields.names(fields.require(json, "joint_names", ""), "joint_names", size_t(limits::kMaxJoints));
    if (t.jointNames.empty()) fields.fail("joint_names", "no joints");
    const nlohmann::json& times = fields.array(fields.require(json, "time_from_start", ""), "time_from_start", size_t(limits::kMaxTrajectorySamples));
    t.times.reserve(times.size());
    for (size_t i = 0; i < times.size(); ++i) t.times.push_back(fields.number(times[i], "time_from_start[" + std::to_string(i) + "]"));
    if (json.contains("method")) t.method = fields.text(json["method"], "method");
    auto rows = [&](const char* key, std::vector<Eigen::VectorXd>& out) {
        const nlohmann::json& list = fields.array(fields.require(json, key, ""), key, times.size());
        if (list.size() != times.size()) fields.fail(key, "one row per time is needed (" + std::to_string(times.size()) + ")");
        out.reserve(list.size());
        for (size_t i = 0; i < list.size(); ++i)
            out.push_back(fields.vector(list[i], std::string(key) + "[" + std::to_string(i) + "]", t.jointNames.size()));
    };
    rows("positions", t.positions);
    rows("velocities", t.velocities);
    rows("accelerations", t.accelerations);
    checkTrajectory(t, file);
    return t;
}


void writeTrajectoryCsv(const std::string& file, const Trajectory& t, bool derivatives)
{
    std::ostringstream out;
    out << std::setprecision(12) << "# units: time_from_start s, positions rad" << (derivatives ? ", _vel rad/s, _acc rad/s^2" : "")
        << "\ntime_from_start";
    for (const auto& n : t.jointNames) out << ',' << n;
    if (derivatives) {
        for (const auto& n : t.jointNames) out << ',' << n << "_vel";
        for (const auto& n : t.jointNames) out << ',' << n << "_acc";
    }
    out << '\n';
    for (size_t i = 0; i < t.times.size(); ++i) {
        out << t.times[i];
        for (Eigen::Index j = 0; j < t.positions[i].size(); ++j) out << ',' << t.positions[i][j];
        if (derivatives) {
            for (Eigen::Index j = 0; j < t.velocities[i].size(); ++j) out << ',' << t.velocities[i][j];
            for (Eigen::Index j = 0; j < t.accelerations[i].size(); ++j) out << ',' << t.accelerations[i][j];
        }
        out << '\n';
    }
    writeFileAtomically(file, out.str());
}

Trajectory readTrajectoryCsv(const std::string& file)
{
    const CsvFile csv = readCsv(file);
    if (csv.column("time_from_start") != 0) throw InputError(file, csv.headerLine, "time_from_start", "expected as the first column");
    Trajectory t;
    std::vector<int> position, velocity, acceleration;
    for (size_t c = 1; c < csv.header.size(); ++c) {
        const std::string& h = csv.header[c];
        if (h.size() > 4 && h.compare(h.size() - 4, 4, "_vel") == 0) velocity.push_back(int(c));
        else if (h.size() > 4 && h.compare(h.size() - 4, 4, "_acc") == 0) acceleration.push_back(int(c));
        else {
            position.push_back(int(c));
            t.jointNames.push_back(h);
        }
    }
    const auto n = Eigen::Index(t.jointNames.size());
    for (size_t r = 0; r < csv.rows.size(); ++r) {
        t.times.push_back(csv.number(r, 0));
        Eigen::VectorXd q(n), v = Eigen::VectorXd::Zero(n), a = Eigen::VectorXd::Zero(n);
        for (Eigen::Index j = 0; j < n; ++j) q[j] = csv.number(r, position[size_t(j)]);
        if (velocity.size() == size_t(n))
            for (Eigen::Index j = 0; j < n; ++j) v[j] = csv.number(r, velocity[size_t(j)]);
        if (acceleration.size() == size_t(n))
            for (Eigen::Index j = 0; j < n; ++j) a[j] = csv.number(r, acceleration[size_t(j)]);
        t.positions.push_back(q);
        t.velocities.push_back(v);
        t.accelerations.push_back(a);
    }
    checkTrajectory(t, file);
    return t;
}

void writeRosJointTrajectoryYaml(const std::string& file, const Trajectory& t, const std::string& robot)
{
    const std::vector<int> joints = jointsOf(t, robot);
    std::ostringstream out;
    out << std::setprecision(12) << "# trajectory_msgs/JointTrajectory (Sinergia; SI units)\nheader:\n  frame_id: ''\njoint_names:\n";
    for (int j : joints) out << "  - " << t.jointNames[size_t(j)].substr(robot.empty() ? 0 : robot.size() + 1) << "\n";
    out << "points:\n";
    auto list = [&](const Eigen::VectorXd& v) {
        std::ostringstream l;
        l << std::setprecision(12) << '[';
        for (Eigen::Index k = 0; k < v.size(); ++k) l << (k ? ", " : "") << v[k];
        return l.str() + "]";
    };
    for (size_t i = 0; i < t.times.size(); ++i) {
        const double time = t.times[i];
        long long sec = static_cast<long long>(std::floor(time));
        long long nanosec = std::llround((time - double(sec)) * 1e9);
        if (nanosec >= 1000000000LL) {
            ++sec;
            nanosec -= 1000000000LL;
        }
        out << "  - positions: " << list(pick(t.positions[i], joints)) << "\n    velocities: " << list(pick(t.velocities[i], joints))
            << "\n    accelerations: " << list(pick(t.accelerations[i], joints)) << "\n    effort: []\n    time_from_start: {sec: "
            << sec << ", nanosec: " << nanosec << "}\n";
    }
    writeFileAtomically(file, out.str());
}

Trajectory readRosJointTrajectoryYaml(const std::string& file)
{
    Trajectory t;
    try {
        const YAML::Node root = scene::loadYamlFile(file);
        for (const auto& n : root["joint_names"]) t.jointNames.push_back(n.as<std::string>());
        for (const auto& p : root["points"]) {
            auto read = [&](const char* key) {
                const auto v = p[key].as<std::vector<double>>();
                if (v.size() != t.jointNames.size()) throw InputError(file, p.Mark().line + 1, key, "wrong number of values");
                return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size())));
            };
            t.positions.push_back(read("positions"));
            t.velocities.push_back(read("velocities"));
            t.accelerations.push_back(read("accelerations"));
            t.times.push_back(p["time_from_start"]["sec"].as<double>() + 1e-9 * p["time_from_start"]["nanosec"].as<double>());
        }
    } catch (const YAML::Exception& e) {
        throw InputError(file, e.mark.line + 1, "", std::string("not a JointTrajectory YAML: ") + e.what());
    }
    checkTrajectory(t, file);
    return t;
}

std::vector<int> urArmJoints(const Trajectory& t, const std::string& arm)
{
    static const char* const kUrJoints[] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                            "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
    const size_t slash = arm.find('/');
    const std::string robot = arm.substr(0, slash), prefix = slash == std::string::npos ? std::string() : arm.substr(slash + 1);
    if (slash == std::string::npos && std::none_of(t.jointNames.begin(), t.jointNames.end(), [&](const std::string& n) { return n.rfind(robot + "/", 0) == 0; }))
        for (const std::string& name : t.jointNames)  // an arm's prefix given as a robot: say which robot holds it
            for (const std::string& armPrefix : {robot + "_", robot}) {
                const std::string wanted = "/" + armPrefix + "shoulder_pan_joint";
                if (name.size() > wanted.size() && name.compare(name.size() - wanted.size(), wanted.size(), wanted) == 0)
                    throw InputError("", 0, "--arm", "no robot '" + robot + "'; its arm is --arm " + name.substr(0, name.find('/')) + "/" + armPrefix);
            }
    const std::vector<int> all = jointsOf(t, robot);
    // the arms: a prefix before shoulder_pan_joint whose five other joints follow
    std::vector<std::pair<std::string, std::vector<int>>> arms;
    for (int j : all) {
        const std::string local = t.jointNames[size_t(j)].substr(robot.size() + 1);
        const std::string end = kUrJoints[0];
        if (local.size() < end.size() || local.compare(local.size() - end.size(), end.size(), end) != 0) continue;
        const std::string armPrefix = local.substr(0, local.size() - end.size());
        std::vector<int> joints;
        for (const char* name : kUrJoints)
            for (int k : all)
                if (t.jointNames[size_t(k)] == robot + "/" + armPrefix + name) joints.push_back(k);
        if (joints.size() == 6) arms.emplace_back(armPrefix, joints);
    }
    std::string choices;
    for (const auto& [p, joints] : arms) choices += (choices.empty() ? "" : ", ") + (p.empty() ? robot : robot + "/" + p);
    for (const auto& [p, joints] : arms)
        if (slash != std::string::npos ? p == prefix : arms.size() == 1) return joints;
    if (arms.empty())
        throw InputError("", 0, "--arm", "robot '" + robot + "' has no UR arm (joints shoulder_pan_joint ... wrist_3_joint)");
    throw InputError("", 0, "--arm", "'" + arm + "' names " + (slash == std::string::npos ? "a robot with " + std::to_string(arms.size()) + " UR arms" : "no UR arm") +
                                         ": --arm " + choices);
}

namespace {

/// Text from a path file made safe for a URScript comment: one line, printable.
std::string commentText(const std::string& text)
{
    std::string out = text;
    for (char& c : out)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
    return out;
}

/// A URScript identifier from a robot or arm name: letters, digits and underscores.
std::string identifier(const std::string& name)
{
    std::string out = name;
    for (char& c : out)
        if (!std::isalnum(static_cast<unsigned char>(c)) || static_cast<unsigned char>(c) > 0x7f) c = '_';
    return out;
}

}  // namespace

void writeUrScript(const std::string& file, const Trajectory& t, const std::string& robot, const ExportInfo& info,
                   const UrScriptOptions& options)
{
    const std::vector<int> joints = urArmJoints(t, robot);
    if (options.lookahead < 0.03 || options.lookahead > 0.2) throw InputError("", 0, "--lookahead", "must be in [0.03, 0.2] s");
    if (options.gain < 100 || options.gain > 2000) throw InputError("", 0, "--gain", "must be in [100, 2000]");
    if (!(options.speed > 0) || !(options.acceleration > 0)) throw InputError("", 0, "--vel-scale", "movej needs a positive speed and acceleration");
    const double period = t.times.size() > 1 ? t.times[1] - t.times[0] : 0.008;
    const std::vector<Eigen::VectorXd>& moves = options.servo || options.targets.empty() ? t.positions : options.targets;
    std::ostringstream out;
    out << std::setprecision(10);
    out << "# Sinergia " << (options.servo ? "servoj" : "movej") << " program for arm '" << commentText(robot) << "'\n"
        << "# source: " << commentText(info.source) << "\n# planner: " << commentText(info.planner) << ", seed " << commentText(info.seed)
        << "\n# limits: " << commentText(info.limits) << "\n# timing: " << commentText(t.method) << "; " << t.times.size() << " samples, "
        << t.duration() << " s\n";
    const std::string name = "sinergia_" + identifier(robot);
    out << "def " << name << "():\n";
    auto q = [&](const Eigen::VectorXd& row) {
        std::ostringstream l;
        l << std::setprecision(10) << '[';
        for (size_t k = 0; k < joints.size(); ++k) l << (k ? ", " : "") << row[joints[k]];
        return l.str() + "]";
    };
    out << "  # move to the start first, slowly\n  movej(" << q(moves.front()) << ", a=0.5, v=0.3)\n";
    if (options.servo) {
        for (size_t i = 1; i < t.times.size(); ++i)
            out << "  servoj(" << q(t.positions[i]) << ", 0, 0, " << period << ", " << options.lookahead << ", " << options.gain << ")\n";
        out << "  stopj(2.0)\n";
    } else {
        // one move per target at the arm's limits, blended except at the end
        for (size_t i = 1; i < moves.size(); ++i)
            out << "  movej(" << q(moves[i]) << ", a=" << options.acceleration << ", v=" << options.speed
                << ", r=" << (i + 1 == moves.size() ? 0.0 : options.blend) << ")\n";
    }
    out << "end\n" << name << "()\n";
    writeFileAtomically(file, out.str());
}

}  // namespace sinergia::trajectory
