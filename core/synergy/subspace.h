#pragma once

#include "core/synergy/synergy_basis.h"

#include <Eigen/Core>

namespace sinergia::synergy {

/// The closest point of B_q to a configuration c.
struct SubspaceProjection {
    Eigen::VectorXd z;      ///< subspace coordinates, |z_j| <= lambda, size q
    Eigen::VectorXd point;  ///< c' = mu + sum z_j sigma_j u_j
    double distance = 0.0;  ///< |c - c'| [rad, Euclidean]
};

/// B_q = { mu + sum_{j<=q} z_j sigma_j u_j : |z_j| <= lambda } (seed 001, Section III-B).
class SubspaceBox {
public:
    /// @param q PMDs to span (default: the basis's q); 1 <= q <= m.
    explicit SubspaceBox(const SynergyBasis& basis, int q = 0);

    int dimension() const { return m_q; }
    double lambda() const { return m_lambda; }
    /// c = mu + sum z_j sigma_j u_j (z need not be inside the box).
    Eigen::VectorXd lift(const Eigen::VectorXd& z) const;
    /// z_j = clip(u_j . (c - mu) / sigma_j, -lambda, lambda); z_j = 0 where sigma_j = 0.
    SubspaceProjection project(const Eigen::VectorXd& c) const;
    /// True when every |z_j| <= lambda and c lies in the span (within `tolerance` rad).
    bool contains(const Eigen::VectorXd& c, double tolerance = 1e-9) const;

private:
    Eigen::VectorXd m_mean;
    Eigen::MatrixXd m_axes;  ///< columns sigma_j u_j, j < q
    Eigen::MatrixXd m_units; ///< columns u_j, j < q
    Eigen::VectorXd m_sigma;
    double m_lambda;
    int m_q;
};

}  // namespace sinergia::synergy
