#include "core/synergy/synergy_basis.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/json_file.h"

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sinergia::synergy {
namespace {

/// erf^-1 by Newton's method on std::erf, from a rational first guess (Giles 2010 style).
double inverseErf(double y)
{
    if (y <= -1.0) return -INFINITY;
    if (y >= 1.0) return INFINITY;
    double w = -std::log((1.0 - y) * (1.0 + y));
    double x = w < 5.0 ? y * (0.886226899 + 0.2 * w) : std::copysign(std::sqrt(w - std::log(w)), y);
    for (int i = 0; i < 60; ++i) {
        const double error = std::erf(x) - y;
        const double step = error / (2.0 / std::sqrt(M_PI) * std::exp(-x * x));
        x -= step;
        if (std::abs(step) < 1e-15 * std::max(1.0, std::abs(x))) break;
    }
    return x;
}

}  // namespace

Eigen::MatrixXd SynergyBasis::covariance() const
{
    return vectors * sigma.cwiseAbs2().asDiagonal() * vectors.transpose();
}

double boxLambda(double alpha, int m)
{
    return std::sqrt(2.0) * inverseErf(std::pow(1.0 - alpha, 1.0 / m));
}

int pmdCount(const Eigen::VectorXd& varianceFraction, double beta)
{
    double accumulated = 0.0;
    for (Eigen::Index j = 0; j < varianceFraction.size(); ++j) {
        accumulated += varianceFraction[j];
        if (accumulated >= 1.0 - beta - 1e-12) return static_cast<int>(j) + 1;
    }
    return std::max<int>(1, static_cast<int>(varianceFraction.size()));
}

SynergyBasis computeSynergyBasis(const Eigen::MatrixXd& samples, const std::vector<std::string>& names,
                                 double alpha, double beta, const std::string& dataHash)
{
    if (!(alpha > 0.0 && alpha < 1.0)) throw InputError("", 0, "alpha", "must be in (0, 1)");
    if (!(beta >= 0.0 && beta < 1.0)) throw InputError("", 0, "beta", "must be in [0, 1)");
    if (samples.rows() < 2) throw InputError("", 0, "samples", "a synergy basis needs at least 2 samples");
    if (samples.cols() < 1) throw InputError("", 0, "samples", "a synergy basis needs at least 1 joint");
    const Eigen::VectorXd mean = samples.colwise().mean().transpose();
    const Eigen::MatrixXd centred = samples.rowwise() - mean.transpose();
    const Eigen::MatrixXd covariance = centred.transpose() * centred / double(samples.rows() - 1);
    return basisFromMoments(mean, covariance, samples.rows(), names, alpha, beta, dataHash);
}

SynergyBasis basisFromMoments(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance, long long samples,
                              const std::vector<std::string>& names, double alpha, double beta, const std::string& dataHash)
{
    if (!(alpha > 0.0 && alpha < 1.0)) throw InputError("", 0, "alpha", "must be in (0, 1)");
    if (!(beta >= 0.0 && beta < 1.0)) throw InputError("", 0, "beta", "must be in [0, 1)");
    const Eigen::Index m = mean.size();
    if (covariance.rows() != m || covariance.cols() != m || Eigen::Index(names.size()) != m)
        throw InputError("", 0, "covariance", "sizes of the mean, the covariance and the names differ");
    SynergyBasis basis;
    basis.jointNames = names;
    basis.samples = samples;
    basis.alpha = alpha;
    basis.beta = beta;
    basis.dataHash = dataHash;
    basis.mean = mean;

    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(covariance);
    // descending variances; tiny negative eigenvalues from round-off are zero variance
    std::vector<Eigen::Index> order(static_cast<size_t>(m));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
        return solver.eigenvalues()[a] > solver.eigenvalues()[b];
    });
    basis.sigma.resize(m);
    basis.vectors.resize(m, m);
    for (Eigen::Index j = 0; j < m; ++j) {
        basis.sigma[j] = std::sqrt(std::max(0.0, solver.eigenvalues()[order[j]]));
        Eigen::VectorXd u = solver.eigenvectors().col(order[j]);
        Eigen::Index largest = 0;
        for (Eigen::Index i = 1; i < m; ++i)
            if (std::abs(u[i]) > std::abs(u[largest]) + 1e-12) largest = i;
        if (u[largest] < 0) u = -u;
        basis.vectors.col(j) = u;
    }
    if (!basis.mean.allFinite() || !basis.sigma.allFinite() || !basis.vectors.allFinite())
        throw InputError("", 0, "samples", "the samples are too large for a covariance (it overflows)");
    const double total = basis.sigma.squaredNorm();
    basis.varianceFraction = total > 0 ? Eigen::VectorXd(basis.sigma.cwiseAbs2() / total) : Eigen::VectorXd::Zero(m);
    basis.q = total > 0 ? pmdCount(basis.varianceFraction, beta) : 1;
    basis.lambda = boxLambda(alpha, static_cast<int>(m));
    return basis;
}

SynergyBasis computeSynergyBasis(const JointTable& table, double alpha, double beta)
{
    return computeSynergyBasis(table.samples, table.jointNames, alpha, beta, hashTable(table));
}

nlohmann::json basisToJson(const SynergyBasis& b)
{
    auto vec = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
    nlohmann::json json;
    if (!b.name.empty()) json["name"] = b.name;
    json["joint_names"] = b.jointNames;
    json["mean"] = vec(b.mean);
    json["sigma"] = vec(b.sigma);
    json["vectors"] = nlohmann::json::array();
    for (Eigen::Index j = 0; j < b.vectors.cols(); ++j) json["vectors"].push_back(vec(b.vectors.col(j)));
    json["variance_fraction"] = vec(b.varianceFraction);
    json["samples"] = b.samples;
    json["alpha"] = b.alpha;
    json["beta"] = b.beta;
    json["q"] = b.q;
    json["lambda"] = b.lambda;
    json["data_hash"] = b.dataHash;
    return json;
}

void writeBasisJson(const std::string& path, const SynergyBasis& basis)
{
    writeFileAtomically(path, dumpJson(basisToJson(basis), 2) + "\n");
}

SynergyBasis readBasisJson(const std::string& path)
{
    return basisFromJson(readJsonFile(path), path);
}

SynergyBasis basisFromJson(const nlohmann::json& json, const std::string& path)
{
    const JsonFields fields(path);
    SynergyBasis b;
    if (!json.is_object()) fields.fail("", "a basis file is a JSON object");
    b.jointNames = fields.names(fields.require(json, "joint_names", ""), "joint_names", size_t(limits::kMaxJoints));
    const size_t m = b.jointNames.size();
    if (m == 0) fields.fail("joint_names", "is empty");
    const auto n = static_cast<Eigen::Index>(m);
    b.mean = fields.vector(fields.require(json, "mean", ""), "mean", m);
    b.sigma = fields.vector(fields.require(json, "sigma", ""), "sigma", m);
    const auto& vectors = fields.require(json, "vectors", "");
    if (!vectors.is_array() || vectors.size() != m) fields.fail("vectors", "expected " + std::to_string(m) + " vectors");
    b.vectors.resize(n, n);
    for (size_t j = 0; j < m; ++j) b.vectors.col(Eigen::Index(j)) = fields.vector(vectors[j], "vectors[" + std::to_string(j) + "]", m);
    b.varianceFraction = fields.vector(fields.require(json, "variance_fraction", ""), "variance_fraction", m);
    b.samples = fields.integer(fields.require(json, "samples", ""), "samples", 0, 1'000'000'000'000LL);
    b.alpha = fields.number(fields.require(json, "alpha", ""), "alpha");
    b.beta = fields.number(fields.require(json, "beta", ""), "beta");
    b.q = static_cast<int>(fields.integer(fields.require(json, "q", ""), "q", 1, static_cast<long long>(m)));
    b.lambda = fields.number(fields.require(json, "lambda", ""), "lambda");
    if (json.contains("data_hash")) b.dataHash = fields.text(json["data_hash"], "data_hash");
    if (json.contains("name")) b.name = fields.text(json["name"], "name");

    // what a basis is: the checks a PCA result passes
    if (!(b.alpha > 0.0 && b.alpha < 1.0)) fields.fail("alpha", "must be in (0, 1)");
    if (!(b.beta >= 0.0 && b.beta < 1.0)) fields.fail("beta", "must be in [0, 1)");
    if (!(b.lambda > 0.0 && b.lambda <= 100.0)) fields.fail("lambda", "must be in (0, 100]");
    for (Eigen::Index j = 0; j < n; ++j) {
        if (std::abs(b.mean[j]) > limits::kMaxCoordinate) fields.fail("mean[" + std::to_string(j) + "]", "is outside +-1e6");
        if (b.sigma[j] < 0.0) fields.fail("sigma[" + std::to_string(j) + "]", "a standard deviation is not negative");
        if (b.sigma[j] > limits::kMaxCoordinate) fields.fail("sigma[" + std::to_string(j) + "]", "is larger than 1e6");
        if (j > 0 && b.sigma[j] > b.sigma[j - 1] * (1.0 + 1e-9) + 1e-300)
            fields.fail("sigma[" + std::to_string(j) + "]", "sigma must be sorted in descending order");
    }
    const Eigen::MatrixXd gram = b.vectors.transpose() * b.vectors;
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) {
            const double expected = i == j ? 1.0 : 0.0;
            if (std::abs(gram(i, j) - expected) > 1e-6)
                fields.fail(i == j ? "vectors[" + std::to_string(i) + "]" : "vectors",
                            i == j ? "is not a unit vector (norm " + std::to_string(std::sqrt(gram(i, i))) + ")"
                                   : "vectors " + std::to_string(i) + " and " + std::to_string(j) +
                                         " are not orthogonal (dot product " + std::to_string(gram(i, j)) + ")");
        }
    const double total = b.sigma.squaredNorm();
    for (Eigen::Index j = 0; j < n; ++j) {
        const double expected = total > 0 ? b.sigma[j] * b.sigma[j] / total : 0.0;
        if (std::abs(b.varianceFraction[j] - expected) > 1e-6)
            fields.fail("variance_fraction[" + std::to_string(j) + "]",
                        "is " + std::to_string(b.varianceFraction[j]) + ", sigma gives " + std::to_string(expected) +
                            " (fractions are sigma_j^2 / sum sigma_k^2 and sum to 1)");
    }
    return b;
}

std::vector<int> basisColumns(const SynergyBasis& basis, const std::vector<std::string>& names)
{
    std::vector<int> columns;
    columns.reserve(basis.jointNames.size());
    for (const std::string& joint : basis.jointNames) {
        const auto it = std::find(names.begin(), names.end(), joint);
        if (it == names.end())
            throw InputError(basis.name, 0, "joint_names", "the basis's joint '" + joint + "' is not one of the configuration's");
        columns.push_back(int(it - names.begin()));
    }
    return columns;
}

}  // namespace sinergia::synergy
