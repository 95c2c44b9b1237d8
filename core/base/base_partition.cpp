#include "core/base/base_partition.h"

#include "core/common/error.h"

#include <algorithm>

namespace sinergia::base {

synergy::SectorPartition partitionJointTable(const MobileDualArm& robot, const TargetLayout& layout, const synergy::JointTable& table,
                                             const synergy::SectorRules& rules, const std::set<int>& leftOut, const std::string& source,
                                             synergy::SectorPca pca)
{
    auto column = [&](const std::string& name) {
        const auto it = std::find(table.jointNames.begin(), table.jointNames.end(), name);
        if (it == table.jointNames.end())
            throw InputError(source, 1, name, "the joint table has no column for the mobile robot's joint '" + name + "'");
        return Eigen::Index(it - table.jointNames.begin());
    };
    const std::vector<std::string> baseNames = robot.baseJointNames(), armNames = robot.armJointNames();
    const Eigen::Index cx = column(baseNames[0]), cy = column(baseNames[1]), cyaw = column(baseNames[2]);
    std::vector<Eigen::Index> arms;
    for (const auto& name : armNames) arms.push_back(column(name));
    if (!leftOut.empty() && table.runs.size() != size_t(table.samples.rows()))
        throw InputError(source, 1, "execution", "held-out executions need the table's run columns");
    std::vector<Eigen::Index> rows;
    for (Eigen::Index i = 0; i < table.samples.rows(); ++i)
        if (leftOut.empty() || !leftOut.count(table.runs[size_t(i)].execution)) rows.push_back(i);
    const synergy::PolarFrame frame = layout.frame(0.0);
    const Eigen::Index n = Eigen::Index(rows.size());
    Eigen::VectorXd rho(n), phi(n), yaw(n);
    Eigen::MatrixXd armSamples(n, Eigen::Index(arms.size()));
    // every arm angle a configuration of the robot: within its joint's limits (a table of another
    // robot, or corrupted, would give the sectors nonsense synergies)
    const Eigen::VectorXd& lower = robot.scene().lowerLimits();
    const Eigen::VectorXd& upper = robot.scene().upperLimits();
    for (Eigen::Index r = 0; r < n; ++r) {
        const auto row = table.samples.row(rows[size_t(r)]);
        for (size_t j = 0; j < arms.size(); ++j) {
            const int dof = robot.armDofs()[j];
            const double v = row[arms[j]];
            if (!(v >= lower[dof] - 1e-6 && v <= upper[dof] + 1e-6))
                throw InputError(source, 0, armNames[j],
                                 "sample " + std::to_string(rows[size_t(r)] + 1) + ": " + formatNumber(v) + " rad is outside the joint's limits [" +
                                     formatNumber(lower[dof]) + ", " + formatNumber(upper[dof]) + "]");
        }
        frame.polar(row[cx], row[cy], rho[r], phi[r]);
        yaw[r] = row[cyaw];
        for (size_t j = 0; j < arms.size(); ++j) armSamples(r, Eigen::Index(j)) = row[arms[j]];
    }
    synergy::SectorPartition partition = synergy::buildSectorPartition(rho, phi, armSamples, armNames, rules, frame);
    partition.baseJoints = baseNames;
    if (pca != synergy::SectorPca::Arms)
        synergy::addBaseAndArmBases(partition, rho, phi, armSamples, pca == synergy::SectorPca::BaseAndArms ? yaw : Eigen::VectorXd());
    return partition;
}

}  // namespace sinergia::base
