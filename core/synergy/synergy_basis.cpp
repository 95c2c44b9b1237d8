#include "core/synergy/synergy_basis.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"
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
    writeFileAtomically(path, basisToJson(basis).dump(2) + "\n");
}

SynergyBasis readBasisJson(const std::string& path)
{
    return basisFromJson(readJsonFile(path), path);
}

SynergyBasis basisFromJson(const nlohmann::json& json, const std::string& path)
{
    auto need = [&](const char* key) -> const nlohmann::json& {
        if (!json.contains(key)) throw InputError(path, 0, key, "missing field");
        return json[key];
    };
    auto vector = [&](const nlohmann::json& node, const std::string& field, size_t size) {
        if (!node.is_array() || node.size() != size)
            throw InputError(path, 0, field, "expected " + std::to_string(size) + " numbers");
        Eigen::VectorXd v(static_cast<Eigen::Index>(size));
        for (size_t i = 0; i < size; ++i) {
            if (!node[i].is_number() || !std::isfinite(node[i].get<double>()))
                throw InputError(path, 0, field, "value " + std::to_string(i) + " is not a finite number");
            v[static_cast<Eigen::Index>(i)] = node[i].get<double>();
        }
        return v;
    };
    SynergyBasis b;
    if (!json.is_object()) throw InputError(path, 0, "", "a basis file is a JSON object");
    if (!need("joint_names").is_array()) throw InputError(path, 0, "joint_names", "expected a list of names");
    for (const auto& n : json["joint_names"]) b.jointNames.push_back(n.get<std::string>());
    const size_t m = b.jointNames.size();
    if (m == 0) throw InputError(path, 0, "joint_names", "is empty");
    b.mean = vector(need("mean"), "mean", m);
    b.sigma = vector(need("sigma"), "sigma", m);
    const auto& vectors = need("vectors");
    if (!vectors.is_array() || vectors.size() != m) throw InputError(path, 0, "vectors", "expected " + std::to_string(m) + " vectors");
    b.vectors.resize(Eigen::Index(m), Eigen::Index(m));
    for (size_t j = 0; j < m; ++j) b.vectors.col(Eigen::Index(j)) = vector(vectors[j], "vectors[" + std::to_string(j) + "]", m);
    b.varianceFraction = vector(need("variance_fraction"), "variance_fraction", m);
    b.samples = need("samples").get<long long>();
    b.alpha = need("alpha").get<double>();
    b.beta = need("beta").get<double>();
    b.q = need("q").get<int>();
    b.lambda = need("lambda").get<double>();
    b.dataHash = json.value("data_hash", std::string());
    b.name = json.value("name", std::string());
    if (b.q < 1 || b.q > int(m)) throw InputError(path, 0, "q", "must be in [1, " + std::to_string(m) + "]");
    return b;
}

}  // namespace sinergia::synergy
