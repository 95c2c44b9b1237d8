#include "core/motion/arm_csv.h"

#include "core/common/atomic_file.h"
#include "core/common/csv.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"

#include <cmath>
#include <iomanip>
#include <string>
#include <sstream>

namespace sinergia::motion {

std::vector<ArmTarget> readArmTargets(const std::string& path)
{
    const CsvFile csv = readCsv(path);
    auto need = [&](const char* name) {
        const int c = csv.column(name);
        if (c < 0) throw InputError(path, csv.headerLine, name, std::string("no '") + name + "' column");
        return c;
    };
    const int cx = need("x"), cy = need("y"), cz = need("z");
    const int ct = csv.column("time");
    const int cr = csv.column("roll"), cp = csv.column("pitch"), cw = csv.column("yaw");
    const int qw = csv.column("qw"), qx = csv.column("qx"), qy = csv.column("qy"), qz = csv.column("qz");
    const int rpyCount = (cr >= 0) + (cp >= 0) + (cw >= 0), quatCount = (qw >= 0) + (qx >= 0) + (qy >= 0) + (qz >= 0);
    if (rpyCount != 0 && rpyCount != 3)
        throw InputError(path, csv.headerLine, "roll", "an orientation needs all of roll, pitch and yaw");
    if (quatCount != 0 && quatCount != 4)
        throw InputError(path, csv.headerLine, "qw", "a quaternion needs all of qw, qx, qy and qz");
    if (rpyCount && quatCount)
        throw InputError(path, csv.headerLine, "qw", "give the orientation as roll/pitch/yaw or as a quaternion, not both");
    if (csv.rows.empty()) throw InputError(path, csv.headerLine, "", "no targets");
    std::vector<ArmTarget> targets;
    for (size_t r = 0; r < csv.rows.size(); ++r) {
        ArmTarget t;
        t.time = ct >= 0 ? csv.number(r, ct) : 0.01 * double(r);
        t.pose.translation() << csv.number(r, cx), csv.number(r, cy), csv.number(r, cz);
        for (int k = 0; k < 3; ++k)
            if (!finiteWithin(t.pose.translation()[k], limits::kMaxCoordinate))
                throw InputError(path, csv.lines[r], csv.header[size_t(k == 0 ? cx : k == 1 ? cy : cz)], "beyond +-1e6 m");
        if (rpyCount)
            for (const int c : {cr, cp, cw})
                if (std::abs(csv.number(r, c)) > 1e3) throw InputError(path, csv.lines[r], csv.header[size_t(c)], "an angle beyond +-1000 rad");
        t.hasOrientation = rpyCount || quatCount;
        if (rpyCount) t.pose.linear() = rotationFromRpy({csv.number(r, cr), csv.number(r, cp), csv.number(r, cw)});
        if (quatCount) {
            const Eigen::Quaterniond q(csv.number(r, qw), csv.number(r, qx), csv.number(r, qy), csv.number(r, qz));
            if (std::abs(q.norm() - 1.0) > 1e-3) throw InputError(path, csv.lines[r], "qw", "the quaternion is not of unit norm");
            t.pose.linear() = q.normalized().toRotationMatrix();
        }
        if (std::abs(t.time) > limits::kMaxRecordingSeconds)
            throw InputError(path, csv.lines[r], "time", "beyond a day (" + std::to_string(limits::kMaxRecordingSeconds) + " s)");
        if (!targets.empty() && t.time < targets.back().time) throw InputError(path, csv.lines[r], "time", "time goes backwards");
        targets.push_back(t);
    }
    return targets;
}

void writeArmTargets(const std::string& path, const std::vector<ArmTarget>& targets)
{
    std::ostringstream out;
    out << std::setprecision(10) << "time,x,y,z,roll,pitch,yaw\n";
    for (const auto& t : targets) {
        const Eigen::Vector3d p = t.pose.translation(), r = rpyFromRotation(t.pose.linear());
        out << t.time << "," << p.x() << "," << p.y() << "," << p.z() << "," << r.x() << "," << r.y() << "," << r.z() << "\n";
    }
    writeFileAtomically(path, out.str());
}

void writeArmIkResult(const std::string& path, const std::vector<std::string>& jointNames,
                      const std::vector<ArmTarget>& targets, const ArmIkResult& result)
{
    std::ostringstream out;
    out << std::setprecision(10) << "time";
    for (const auto& n : jointNames) out << "," << n;
    out << ",reached,position_error_m,orientation_error_rad,level,primitive\n";
    for (size_t k = 0; k < result.frames.size(); ++k) {
        const ArmIkFrame& f = result.frames[k];
        out << (k < targets.size() ? targets[k].time : 0.0);
        for (int j = 0; j < kArmDof; ++j) out << "," << f.q[j];
        out << "," << (f.reached ? 1 : 0) << "," << f.positionError << "," << f.orientationError << "," << f.level << ","
            << (f.primitive >= 0 ? primitiveName(Primitive(f.primitive)) : "") << "\n";
    }
    writeFileAtomically(path, out.str());
}

void writeArmJoints(const std::string& path, const std::vector<std::string>& jointNames, const std::vector<double>& times,
                    const std::vector<ArmVector>& joints)
{
    std::ostringstream out;
    out << std::setprecision(10) << "time";
    for (const auto& n : jointNames) out << "," << n;
    out << "\n";
    for (size_t k = 0; k < joints.size(); ++k) {
        out << (k < times.size() ? times[k] : 0.0);
        for (int j = 0; j < kArmDof; ++j) out << "," << joints[k][j];
        out << "\n";
    }
    writeFileAtomically(path, out.str());
}

}  // namespace sinergia::motion
