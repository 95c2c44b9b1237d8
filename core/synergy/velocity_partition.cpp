#include "core/synergy/velocity_partition.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/json_file.h"
#include "core/synergy/likeness.h"

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace sinergia::synergy {
namespace {

/// Mean, covariance and PCA of some rows of a velocity matrix.
void describe(const Eigen::MatrixXd& velocities, const std::vector<int>& rows, PartitionCell& cell)
{
    const Eigen::Index m = velocities.cols();
    cell.samples = static_cast<long long>(rows.size());
    cell.mean = Eigen::VectorXd::Zero(m);
    for (int r : rows) cell.mean += velocities.row(r).transpose();
    cell.mean /= double(std::max<size_t>(1, rows.size()));
    cell.covariance = Eigen::MatrixXd::Zero(m, m);
    for (int r : rows) {
        const Eigen::VectorXd d = velocities.row(r).transpose() - cell.mean;
        cell.covariance += d * d.transpose();
    }
    cell.covariance /= double(std::max<size_t>(2, rows.size()) - 1);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(cell.covariance);
    cell.sigma.resize(m);
    cell.vectors.resize(m, m);
    for (Eigen::Index j = 0; j < m; ++j) {
        const Eigen::Index k = m - 1 - j;  // ascending -> descending
        cell.sigma[j] = std::sqrt(std::max(0.0, solver.eigenvalues()[k]));
        Eigen::VectorXd u = solver.eigenvectors().col(k);
        Eigen::Index largest = 0;
        u.cwiseAbs().maxCoeff(&largest);
        if (u[largest] < 0) u = -u;
        cell.vectors.col(j) = u;
    }
}

SynergyBasis asBasis(const PartitionCell& cell, const std::vector<std::string>& names)
{
    SynergyBasis b;
    b.jointNames = names;
    b.mean = cell.mean;
    b.sigma = cell.sigma;
    b.vectors = cell.vectors;
    return b;
}

}  // namespace

VelocitySamples jointVelocities(const JointTable& table, double rate, int window)
{
    if (!(rate > 0)) throw InputError("", 0, "rate", "must be positive");
    if (window < 1) throw InputError("", 0, "window", "must be at least 1");
    const Eigen::Index n = table.samples.rows(), m = table.samples.cols();
    const double period = 1.0 / rate;
    auto timeOf = [&](Eigen::Index i) { return table.times.empty() ? double(i) * period : table.times[size_t(i)]; };
    VelocitySamples out;
    out.jointNames = table.jointNames;
    out.positions.resize(n, m);
    out.velocities.resize(n, m);
    // smoothing and differences stay within a run
    std::vector<Eigen::Index> kept;
    for (const RowRange& run : tableRuns(table)) {
        const Eigen::Index a = run.begin, b = run.end;
        if (b - a < 2) {
            out.isolatedSamples += b - a;
            continue;
        }
        for (Eigen::Index i = a; i < b; ++i) kept.push_back(i);
        const int half = window / 2;
        for (Eigen::Index i = a; i < b; ++i) {
            const Eigen::Index lo = std::max(a, i - half), hi = std::min(b - 1, i + half);
            out.positions.row(i) = table.samples.middleRows(lo, hi - lo + 1).colwise().mean();
        }
        for (Eigen::Index i = a; i < b; ++i) {
            const Eigen::Index lo = std::max(a, i - 1), hi = std::min(b - 1, i + 1);
            const double dt = timeOf(hi) - timeOf(lo);
            out.velocities.row(i) = (out.positions.row(hi) - out.positions.row(lo)) / (dt > 0 ? dt : period);
        }
    }
    if (kept.empty()) throw InputError("", 0, "samples", "no run of 2 or more samples: no velocity");
    if (Eigen::Index(kept.size()) < n) {
        Eigen::MatrixXd positions(Eigen::Index(kept.size()), m), velocities(Eigen::Index(kept.size()), m);
        for (size_t k = 0; k < kept.size(); ++k) {
            positions.row(Eigen::Index(k)) = out.positions.row(kept[k]);
            velocities.row(Eigen::Index(k)) = out.velocities.row(kept[k]);
        }
        out.positions = std::move(positions);
        out.velocities = std::move(velocities);
    }
    return out;
}

int VelocityPartition::locate(const Eigen::VectorXd& q) const
{
    int node = 0;
    while (nodes[size_t(node)].axis >= 0) {
        const auto& cell = nodes[size_t(node)];
        node = q[cell.axis] < cell.split ? cell.left : cell.right;
    }
    return node;
}

std::vector<int> VelocityPartition::leaves() const
{
    std::vector<int> out;
    for (size_t i = 0; i < nodes.size(); ++i)
        if (nodes[i].axis < 0) out.push_back(int(i));
    return out;
}

VelocityPartition buildVelocityPartition(const VelocitySamples& samples, int minSamples, int maxDepth)
{
    if (minSamples < 2) throw InputError("", 0, "--min-samples", "must be at least 2");
    const Eigen::Index n = samples.positions.rows(), m = samples.positions.cols();
    if (n < minSamples) throw InputError("", 0, "samples", std::to_string(n) + " samples, fewer than --min-samples " + std::to_string(minSamples));
    VelocityPartition partition;
    partition.jointNames = samples.jointNames;
    partition.minSamples = minSamples;
    std::vector<int> all(static_cast<size_t>(n));
    std::iota(all.begin(), all.end(), 0);
    PartitionCell root;
    root.lower = samples.positions.colwise().minCoeff().transpose();
    root.upper = samples.positions.colwise().maxCoeff().transpose();
    describe(samples.velocities, all, root);
    partition.nodes.push_back(root);

    std::function<void(int, std::vector<int>, int)> grow = [&](int node, std::vector<int> rows, int depth) {
        if (depth >= maxDepth || int(rows.size()) < 2 * minSamples) return;
        double best = 2.0;
        int bestAxis = -1;
        double bestSplit = 0.0;
        for (Eigen::Index axis = 0; axis < m; ++axis) {
            std::vector<double> values;
            for (int r : rows) values.push_back(samples.positions(r, axis));
            std::sort(values.begin(), values.end());
            for (double quantile : {0.25, 0.5, 0.75}) {
                const double split = values[size_t(quantile * double(values.size() - 1))];
                std::vector<int> left, right;
                for (int r : rows) (samples.positions(r, axis) < split ? left : right).push_back(r);
                if (int(left.size()) < minSamples || int(right.size()) < minSamples) continue;
                PartitionCell a, b;
                describe(samples.velocities, left, a);
                describe(samples.velocities, right, b);
                const double l = likeness(asBasis(a, samples.jointNames), asBasis(b, samples.jointNames));
                if (l < best) {
                    best = l;
                    bestAxis = int(axis);
                    bestSplit = split;
                }
            }
        }
        if (bestAxis < 0) return;
        std::vector<int> left, right;
        for (int r : rows) (samples.positions(r, bestAxis) < bestSplit ? left : right).push_back(r);
        PartitionCell l, r;
        l.lower = r.lower = partition.nodes[size_t(node)].lower;
        l.upper = r.upper = partition.nodes[size_t(node)].upper;
        l.upper[bestAxis] = bestSplit;
        r.lower[bestAxis] = bestSplit;
        describe(samples.velocities, left, l);
        describe(samples.velocities, right, r);
        const int li = int(partition.nodes.size());
        partition.nodes.push_back(l);
        partition.nodes.push_back(r);
        auto& cell = partition.nodes[size_t(node)];
        cell.axis = bestAxis;
        cell.split = bestSplit;
        cell.left = li;
        cell.right = li + 1;
        cell.splitLikeness = best;
        grow(li, std::move(left), depth + 1);
        grow(li + 1, std::move(right), depth + 1);
    };
    grow(0, all, 0);
    return partition;
}

namespace {

nlohmann::json vec(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

nlohmann::json mat(const Eigen::MatrixXd& a)
{
    nlohmann::json rows = nlohmann::json::array();
    for (Eigen::Index i = 0; i < a.rows(); ++i) rows.push_back(vec(a.row(i).transpose()));
    return rows;
}

Eigen::VectorXd readVec(const nlohmann::json& j, size_t size, const std::string& file, const std::string& field)
{
    if (!j.is_array() || j.size() != size) throw InputError(file, 0, field, "expected " + std::to_string(size) + " numbers");
    Eigen::VectorXd v(static_cast<Eigen::Index>(size));
    for (size_t i = 0; i < size; ++i) {
        if (!j[i].is_number()) throw InputError(file, 0, field, "not a number");
        v[Eigen::Index(i)] = j[i].get<double>();
    }
    return v;
}

}  // namespace

VelocityPartition uniformPartition(const std::vector<std::string>& jointNames, const Eigen::VectorXd& lower,
                                   const Eigen::VectorXd& upper, const Eigen::VectorXd& mean)
{
    const Eigen::Index n = Eigen::Index(jointNames.size());
    VelocityPartition p;
    p.jointNames = jointNames;
    PartitionCell cell;
    cell.lower = lower;
    cell.upper = upper;
    cell.mean = mean;
    cell.covariance = Eigen::MatrixXd::Zero(n, n);
    cell.sigma = Eigen::VectorXd::Zero(n);
    cell.vectors = Eigen::MatrixXd::Identity(n, n);
    p.nodes = {cell};
    return p;
}

bool partitionMatches(const VelocityPartition& partition, const std::vector<std::string>& jointNames)
{
    if (partition.jointNames == jointNames) return true;
    bool positional = partition.jointNames.size() == jointNames.size();
    for (size_t j = 0; positional && j < jointNames.size(); ++j) positional = partition.jointNames[j] == "dof" + std::to_string(j);
    return positional;
}

nlohmann::json partitionToJson(const VelocityPartition& p)
{
    nlohmann::json json;
    json["joint_names"] = p.jointNames;
    json["min_samples"] = p.minSamples;
    json["cells"] = nlohmann::json::array();
    for (const auto& c : p.nodes)
        json["cells"].push_back({{"lower", vec(c.lower)}, {"upper", vec(c.upper)}, {"samples", c.samples}, {"mean", vec(c.mean)},
                                 {"covariance", mat(c.covariance)}, {"sigma", vec(c.sigma)}, {"vectors", mat(c.vectors.transpose())},
                                 {"axis", c.axis}, {"split", c.split}, {"left", c.left}, {"right", c.right},
                                 {"split_likeness", c.splitLikeness}});
    return json;
}

void writePartitionJson(const std::string& path, const VelocityPartition& p)
{
    writeFileAtomically(path, dumpJson(partitionToJson(p), 1) + "\n");
}

VelocityPartition readPartitionJson(const std::string& path) { return partitionFromJson(readJsonFile(path), path); }

VelocityPartition partitionFromJson(const nlohmann::json& json, const std::string& path)
{
    VelocityPartition p;
    try {
        const JsonFields fields(path);
        p.jointNames = fields.names(fields.require(json, "joint_names", ""), "joint_names", size_t(limits::kMaxJoints));
        p.minSamples = json.at("min_samples");
        const size_t m = p.jointNames.size();
        const auto& cells = fields.array(fields.require(json, "cells", ""), "cells", 1'000'000);
        for (size_t i = 0; i < cells.size(); ++i) {
            const auto& c = cells[i];
            const std::string field = "cells[" + std::to_string(i) + "]";
            PartitionCell cell;
            cell.lower = readVec(c.at("lower"), m, path, field + ".lower");
            cell.upper = readVec(c.at("upper"), m, path, field + ".upper");
            cell.samples = c.at("samples");
            cell.mean = readVec(c.at("mean"), m, path, field + ".mean");
            cell.sigma = readVec(c.at("sigma"), m, path, field + ".sigma");
            cell.covariance.resize(Eigen::Index(m), Eigen::Index(m));
            cell.vectors.resize(Eigen::Index(m), Eigen::Index(m));
            for (size_t r = 0; r < m; ++r) {
                cell.covariance.row(Eigen::Index(r)) = readVec(c.at("covariance").at(r), m, path, field + ".covariance").transpose();
                cell.vectors.col(Eigen::Index(r)) = readVec(c.at("vectors").at(r), m, path, field + ".vectors");
            }
            cell.axis = c.at("axis");
            cell.split = c.at("split");
            cell.left = c.at("left");
            cell.right = c.at("right");
            cell.splitLikeness = c.value("split_likeness", 1.0);
            if (cell.axis >= int(m) || (cell.axis >= 0 && (cell.left <= int(i) || cell.right <= int(i) ||
                                                           cell.left >= int(cells.size()) || cell.right >= int(cells.size()))))
                throw InputError(path, 0, field, "inconsistent split");
            p.nodes.push_back(cell);
        }
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path, 0, "", std::string("malformed partition: ") + e.what());
    }
    if (p.nodes.empty()) throw InputError(path, 0, "cells", "no cells");
    return p;
}

}  // namespace sinergia::synergy
