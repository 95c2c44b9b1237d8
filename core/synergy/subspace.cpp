#include "core/synergy/subspace.h"

#include "core/common/error.h"

#include <algorithm>

namespace sinergia::synergy {

SubspaceBox::SubspaceBox(const SynergyBasis& basis, int q)
    : m_mean(basis.mean), m_lambda(basis.lambda), m_q(q > 0 ? q : basis.q)
{
    if (m_q < 1 || m_q > basis.dimension())
        throw InputError("", 0, "q", "must be in [1, " + std::to_string(basis.dimension()) + "]");
    m_units = basis.vectors.leftCols(m_q);
    m_sigma = basis.sigma.head(m_q);
    m_axes = m_units * m_sigma.asDiagonal();
}

Eigen::VectorXd SubspaceBox::lift(const Eigen::VectorXd& z) const
{
    return m_mean + m_axes * z;
}

SubspaceProjection SubspaceBox::project(const Eigen::VectorXd& c) const
{
    SubspaceProjection p;
    const Eigen::VectorXd offset = c - m_mean;
    p.z.resize(m_q);
    for (int j = 0; j < m_q; ++j)
        p.z[j] = m_sigma[j] > 0 ? std::clamp(m_units.col(j).dot(offset) / m_sigma[j], -m_lambda, m_lambda) : 0.0;
    p.point = lift(p.z);
    p.distance = (c - p.point).norm();
    return p;
}

bool SubspaceBox::contains(const Eigen::VectorXd& c, double tolerance) const
{
    return project(c).distance <= tolerance;
}

}  // namespace sinergia::synergy
