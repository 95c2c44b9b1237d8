#include "core/trajectory/exporters.h"

#include "core/common/atomic_file.h"
#include "core/common/csv.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/json_file.h"
#include "core/scene/yaml_reader.h"

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace sinergia::trajectory {
namespace {

std::vector<double> vec(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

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
        for (const auto* rows : {&t.positions, &t.velocities, &t.accelerations}) {
            const Eigen::VectorXd& row = (*rows)[i];
            if (row.size() != Eigen::Index(t.jointNames.size())) throw InputError(file, 0, at, "a row of the wrong size");
            for (Eigen::Index j = 0; j < row.size(); ++j)
                if (!finiteWithin(row[j], limits::kMaxCoordinate))
                    throw InputError(file, 0, at, "a value is not finite or outside +-1e6");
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

void writeTrajectoryJson(const std::string& file, const Trajectory& t, const ExportInfo& info)
{
    nlohmann::json json;
    json["joint_names"] = t.jointNames;
    json["time_from_start"] = t.times;
    for (const char* key : {"positions", "velocities", "accelerations"}) json[key] = nlohmann::json::array();
    for (size_t i = 0; i < t.times.size(); ++i) {
        json["positions"].push_back(vec(t.positions[i]));
        json["velocities"].push_back(vec(t.velocities[i]));
        json["accelerations"].push_back(vec(t.accelerations[i]));
    }
    json["units"] = {{"time", "s"}, {"position", "rad"}, {"velocity", "rad/s"}, {"acceleration", "rad/s^2"}};
    json["method"] = t.method;
    json["source"] = {{"path", info.source}, {"planner", info.planner}, {"seed", info.seed}, {"limits", info.limits}};
    writeFileAtomically(file, dumpJson(json, 1) + "\n");
}

Trajectory readTrajectoryJson(const std::string& file)
{
    Trajectory t;
    try {
        const auto json = readJsonFile(file);
        t.jointNames = json.at("joint_names").get<std::vector<std::string>>();
        t.times = json.at("time_from_start").get<std::vector<double>>();
        t.method = json.value("method", "");
        auto rows = [&](const char* key, std::vector<Eigen::VectorXd>& out) {
            for (const auto& row : json.at(key)) {
                const auto v = row.get<std::vector<double>>();
                if (v.size() != t.jointNames.size()) throw InputError(file, 0, key, "a row of the wrong size");
                out.push_back(Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size())));
            }
            if (out.size() != t.times.size()) throw InputError(file, 0, key, "one row per time is needed");
        };
        rows("positions", t.positions);
        rows("velocities", t.velocities);
        rows("accelerations", t.accelerations);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(file, 0, "", std::string("not a trajectory file: ") + e.what());
    }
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

void writeUrScript(const std::string& file, const Trajectory& t, const std::string& robot, const ExportInfo& info,
                   const UrScriptOptions& options)
{
    const std::vector<int> joints = jointsOf(t, robot);
    if (joints.size() != 6) throw InputError("", 0, "--arm", "a UR arm has 6 joints; '" + robot + "' has " + std::to_string(joints.size()));
    if (options.lookahead < 0.03 || options.lookahead > 0.2) throw InputError("", 0, "--lookahead", "must be in [0.03, 0.2] s");
    if (options.gain < 100 || options.gain > 2000) throw InputError("", 0, "--gain", "must be in [100, 2000]");
    const double period = t.times.size() > 1 ? t.times[1] - t.times[0] : 0.008;
    std::ostringstream out;
    out << std::setprecision(10);
    out << "# Sinergia " << (options.servo ? "servoj" : "movej") << " program for arm '" << robot << "'\n"
        << "# source: " << info.source << "\n# planner: " << info.planner << ", seed " << info.seed << "\n# limits: " << info.limits
        << "\n# timing: " << t.method << "; " << t.times.size() << " samples, " << t.duration() << " s\n";
    out << "def sinergia_" << robot << "():\n";
    auto q = [&](size_t i) {
        std::ostringstream l;
        l << std::setprecision(10) << '[';
        for (size_t k = 0; k < joints.size(); ++k) l << (k ? ", " : "") << t.positions[i][joints[k]];
        return l.str() + "]";
    };
    out << "  # move to the start first, slowly\n  movej(" << q(0) << ", a=0.5, v=0.3)\n";
    if (options.servo) {
        for (size_t i = 1; i < t.times.size(); ++i)
            out << "  servoj(" << q(i) << ", 0, 0, " << period << ", " << options.lookahead << ", " << options.gain << ")\n";
        out << "  stopj(2.0)\n";
    } else {
        for (size_t i = 1; i < t.times.size(); ++i)
            out << "  movej(" << q(i) << ", a=1.0, v=0.5, r=" << (i + 1 == t.times.size() ? 0.0 : options.blend) << ")\n";
    }
    out << "end\nsinergia_" << robot << "()\n";
    writeFileAtomically(file, out.str());
}

}  // namespace sinergia::trajectory
