#include "core/planning/synergy_field.h"

#include "core/common/error.h"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>

namespace sinergia::planning {

SynergyField::SynergyField(const synergy::VelocityPartition& partition, const PlanningSpace& space,
                           const std::vector<std::string>& jointNames)
    : m_partition(partition), m_space(space)
{
    if (!synergy::partitionMatches(partition, jointNames))
        throw InputError("", 0, "partition", "the velocity partition is not over the scene's joints (another robot or another order)");
    const int dim = space.dimension(), n = int(jointNames.size());
    // the lift's Jacobian, by differences (the spaces' lifts are affine)
    Eigen::VectorXd q0, qj;
    space.lift(Eigen::VectorXd::Zero(dim), q0);
    Eigen::MatrixXd jacobian(n, dim);
    for (int j = 0; j < dim; ++j) {
        space.lift(Eigen::VectorXd::Unit(dim, j), qj);
        jacobian.col(j) = qj - q0;
    }
    m_identity = dim == n && jacobian.isIdentity(1e-12);
    if (!m_identity) m_pseudoInverse = jacobian.completeOrthogonalDecomposition().pseudoInverse();
}

Eigen::VectorXd SynergyField::operator()(const Eigen::VectorXd& z) const
{
    thread_local Eigen::VectorXd q;
    m_space.lift(z, q);
    const Eigen::VectorXd& mean = m_partition.nodes[size_t(m_partition.locate(q))].mean;
    Eigen::VectorXd f = m_identity ? mean : Eigen::VectorXd(m_pseudoInverse * mean);
    const double norm = f.norm();
    if (!(norm > 1e-12)) return Eigen::VectorXd::Zero(z.size());
    return f / norm;
}

double upstreamCriterion(const SynergyField& field, const std::vector<Eigen::VectorXd>& waypoints, double step)
{
    double cost = 0.0;
    for (size_t i = 0; i + 1 < waypoints.size(); ++i) {
        const Eigen::VectorXd d = waypoints[i + 1] - waypoints[i];
        const double length = d.norm();
        if (!(length > 0.0)) continue;
        const Eigen::VectorXd u = d / length;
        const long long pieces = std::max<long long>(1, (long long)std::ceil(length / step));
        for (long long k = 0; k < pieces; ++k) {
            const Eigen::VectorXd f = field(waypoints[i] + (double(k) / double(pieces)) * d);
            cost += length / double(pieces) * (f.norm() - f.dot(u));
        }
    }
    return cost;
}

}  // namespace sinergia::planning
