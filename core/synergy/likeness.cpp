#include "core/synergy/likeness.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/json_file.h"

#include <Eigen/Cholesky>
#include <nlohmann/json.hpp>

#include <cmath>

namespace sinergia::synergy {
namespace {

double wrapToPi(double angle)
{
    // to [-pi, pi)
    double wrapped = std::fmod(angle + M_PI, 2.0 * M_PI);
    if (wrapped < 0) wrapped += 2.0 * M_PI;
    return wrapped - M_PI;
}

Eigen::VectorXd flooredSigma(const SynergyBasis& basis, double floor)
{
    return basis.sigma.cwiseAbs2().cwiseMax(floor).cwiseSqrt();
}

}  // namespace

double logLikeness(const SynergyBasis& a, const SynergyBasis& b, const LikenessOptions& options)
{
    if (a.jointNames != b.jointNames)
        throw InputError("", 0, "joint_names", "the bases describe different joints (" + std::to_string(a.dimension()) +
                                                   " vs " + std::to_string(b.dimension()) + ", or another order)");
    // the same basis: L = 1 exactly (the general formula leaves round-off of ~1e-15)
    if (a.mean == b.mean && a.sigma == b.sigma && a.vectors == b.vectors) return 0.0;
    const int m = a.dimension();
    const Eigen::VectorXd sa = flooredSigma(a, options.varianceFloor);
    const Eigen::VectorXd sb = flooredSigma(b, options.varianceFloor);
    const Eigen::MatrixXd sum = a.vectors * sa.cwiseAbs2().asDiagonal() * a.vectors.transpose() +
                                b.vectors * sb.cwiseAbs2().asDiagonal() * b.vectors.transpose();
    Eigen::VectorXd d(m);
    for (int j = 0; j < m; ++j) d[j] = wrapToPi(a.mean[j] - b.mean[j]);

    // eq. (4): ln Phi_AB = -1/2 d^T S^-1 d - 1/2 (m ln 2pi + ln |S|)
    const Eigen::LLT<Eigen::MatrixXd> cholesky(0.5 * (sum + sum.transpose()));
    if (cholesky.info() != Eigen::Success)
        throw InputError("", 0, "variance_floor",
                         "the bases' summed covariance is singular (a joint that moved in neither): give a positive variance floor");
    const Eigen::MatrixXd l = cholesky.matrixL();
    double logDet = 0.0;
    for (int j = 0; j < m; ++j) logDet += 2.0 * std::log(l(j, j));
    const double mahalanobis = d.dot(cholesky.solve(d));
    const double logPhi = -0.5 * mahalanobis - 0.5 * (m * std::log(2.0 * M_PI) + logDet);
    // eq. (5): ln Phi_ABmax = -(m/2) ln pi - sum ln(sigma_Aj + sigma_Bj)
    const double logPhiMax = -0.5 * m * std::log(M_PI) - (sa + sb).array().log().sum();
    return std::min(0.0, logPhi - logPhiMax);
}

double likeness(const SynergyBasis& a, const SynergyBasis& b, const LikenessOptions& options)
{
    return std::exp(logLikeness(a, b, options));
}

LikenessMatrix likenessMatrix(const std::vector<SynergyBasis>& bases, const std::vector<std::string>& names,
                              const LikenessOptions& options)
{
    LikenessMatrix matrix;
    matrix.tasks = names;
    const auto n = static_cast<Eigen::Index>(bases.size());
    matrix.values = Eigen::MatrixXd::Ones(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = i + 1; j < n; ++j)
            matrix.values(i, j) = matrix.values(j, i) = likeness(bases[size_t(i)], bases[size_t(j)], options);
    return matrix;
}

void writeLikenessJson(const std::string& path, const LikenessMatrix& matrix)
{
    nlohmann::json json;
    json["tasks"] = matrix.tasks;
    json["likeness"] = nlohmann::json::array();
    for (Eigen::Index i = 0; i < matrix.values.rows(); ++i) {
        std::vector<double> row(size_t(matrix.values.cols()));
        for (Eigen::Index j = 0; j < matrix.values.cols(); ++j) row[size_t(j)] = matrix.values(i, j);
        json["likeness"].push_back(row);
    }
    writeFileAtomically(path, dumpJson(json, 2) + "\n");
}

LikenessMatrix readLikenessJson(const std::string& path)
{
    const nlohmann::json json = readJsonFile(path);
    const JsonFields fields(path);
    LikenessMatrix matrix;
    if (!json.is_object()) fields.fail("", "a likeness file is a JSON object");
    matrix.tasks = fields.names(fields.require(json, "tasks", ""), "tasks", size_t(limits::kMaxJoints));
    const auto n = static_cast<Eigen::Index>(matrix.tasks.size());
    const auto& rows = fields.require(json, "likeness", "");
    if (!rows.is_array() || Eigen::Index(rows.size()) != n) fields.fail("likeness", "expected an n x n matrix");
    matrix.values.resize(n, n);
    for (Eigen::Index i = 0; i < n; ++i) matrix.values.row(i) = fields.vector(rows[size_t(i)], "likeness[" + std::to_string(i) + "]", size_t(n)).transpose();
    checkLikenessMatrix(matrix, path);
    return matrix;
}

void checkLikenessMatrix(const LikenessMatrix& matrix, const std::string& source)
{
    const auto n = static_cast<Eigen::Index>(matrix.tasks.size());
    if (n < 2) throw InputError(source, 0, "tasks", "needs at least 2 tasks");
    if (matrix.values.rows() != n || matrix.values.cols() != n)
        throw InputError(source, 0, "likeness", "expected a " + std::to_string(n) + " x " + std::to_string(n) + " matrix, one row and column per task");
    const auto at = [](Eigen::Index i, Eigen::Index j) { return "likeness[" + std::to_string(i) + "][" + std::to_string(j) + "]"; };
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) {
            const double v = matrix.values(i, j);
            if (!(v >= 0.0 && v <= 1.0 + 1e-12)) throw InputError(source, 0, at(i, j), "must be in [0, 1]: a likeness is a share of its maximum");
        }
    // L(S, S) = 1 and L(A, B) = L(B, A)
    for (Eigen::Index i = 0; i < n; ++i) {
        if (std::abs(matrix.values(i, i) - 1.0) > 1e-9) throw InputError(source, 0, at(i, i), "the diagonal is 1 (L(S, S) = 1)");
        for (Eigen::Index j = i + 1; j < n; ++j)
            if (std::abs(matrix.values(i, j) - matrix.values(j, i)) > 1e-9 * std::max(1e-300, std::abs(matrix.values(i, j))) &&
                std::abs(matrix.values(i, j) - matrix.values(j, i)) > 1e-12)
                throw InputError(source, 0, at(i, j),
                                 "differs from " + at(j, i) + ": the matrix is symmetric");
    }
}

}  // namespace sinergia::synergy
