#include "core/synergy/task_map.h"

#include "core/common/atomic_file.h"
#include "core/common/json_file.h"
#include "core/common/error.h"

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sinergia::synergy {
namespace {

Eigen::MatrixXd pairwise(const Eigen::MatrixXd& points)
{
    const Eigen::Index n = points.rows();
    Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = i + 1; j < n; ++j) d(i, j) = d(j, i) = (points.row(i) - points.row(j)).norm();
    return d;
}

Eigen::MatrixXd classicalMds(const Eigen::MatrixXd& distances, int dims)
{
    const Eigen::Index n = distances.rows();
    const Eigen::MatrixXd centring = Eigen::MatrixXd::Identity(n, n) - Eigen::MatrixXd::Constant(n, n, 1.0 / double(n));
    const Eigen::MatrixXd gram = -0.5 * centring * distances.cwiseAbs2() * centring;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(gram);
    Eigen::MatrixXd points = Eigen::MatrixXd::Zero(n, dims);
    for (int k = 0; k < dims && k < n; ++k) {
        const Eigen::Index idx = n - 1 - k;  // eigenvalues ascending
        const double value = std::max(0.0, solver.eigenvalues()[idx]);
        Eigen::VectorXd v = solver.eigenvectors().col(idx);
        // sign: largest component positive, for a deterministic map
        Eigen::Index largest = 0;
        v.cwiseAbs().maxCoeff(&largest);
        if (v[largest] < 0) v = -v;
        points.col(k) = std::sqrt(value) * v;
    }
    return points;
}

/// Smooth surrogate of eq. (7): (1/s) ln sum exp(s r_ij^2), and its gradient.
double surrogate(const Eigen::MatrixXd& points, const Eigen::MatrixXd& target, double s, Eigen::MatrixXd* gradient)
{
    const Eigen::Index n = points.rows();
    std::vector<double> r2;
    double top = -std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = i + 1; j < n; ++j) {
            if (target(i, j) < 1e-12) continue;
            const double r = ((points.row(i) - points.row(j)).norm() - target(i, j)) / target(i, j);
            r2.push_back(r * r);
            top = std::max(top, r * r);
        }
    if (r2.empty()) return 0.0;
    double sum = 0.0;
    for (double v : r2) sum += std::exp(s * (v - top));
    const double value = top + std::log(sum) / s;
    if (gradient) {
        gradient->setZero(points.rows(), points.cols());
        for (Eigen::Index i = 0; i < n; ++i)
            for (Eigen::Index j = i + 1; j < n; ++j) {
                if (target(i, j) < 1e-12) continue;
                const Eigen::RowVectorXd diff = points.row(i) - points.row(j);
                const double d = std::max(diff.norm(), 1e-12);
                const double r = (d - target(i, j)) / target(i, j);
                const double weight = std::exp(s * (r * r - top)) / sum;
                const Eigen::RowVectorXd g = weight * 2.0 * r / target(i, j) * diff / d;
                gradient->row(i) += g;
                gradient->row(j) -= g;
            }
    }
    return value;
}

std::vector<std::vector<std::string>> families(const LikenessMatrix& likeness, double threshold)
{
    const Eigen::MatrixXd d = likeness.distances();
    std::vector<std::vector<int>> clusters;
    for (int i = 0; i < int(likeness.tasks.size()); ++i) clusters.push_back({i});
    while (clusters.size() > 1) {
        double best = std::numeric_limits<double>::infinity();
        size_t ba = 0, bb = 0;
        for (size_t a = 0; a < clusters.size(); ++a)
            for (size_t b = a + 1; b < clusters.size(); ++b) {
                double mean = 0.0;
                for (int i : clusters[a])
                    for (int j : clusters[b]) mean += d(i, j);
                mean /= double(clusters[a].size() * clusters[b].size());
                if (mean < best) {
                    best = mean;
                    ba = a;
                    bb = b;
                }
            }
        if (best >= threshold) break;
        clusters[ba].insert(clusters[ba].end(), clusters[bb].begin(), clusters[bb].end());
        clusters.erase(clusters.begin() + long(bb));
    }
    std::vector<std::vector<std::string>> named;
    for (auto& c : clusters) {
        std::sort(c.begin(), c.end());
        std::vector<std::string> names;
        for (int i : c) names.push_back(likeness.tasks[size_t(i)]);
        named.push_back(names);
    }
    return named;
}

}  // namespace

double maxRelativeError(const Eigen::MatrixXd& points, const Eigen::MatrixXd& distances)
{
    const Eigen::MatrixXd d = pairwise(points);
    double worst = 0.0;
    for (Eigen::Index i = 0; i < d.rows(); ++i)
        for (Eigen::Index j = 0; j < d.cols(); ++j)
            if (i != j && distances(i, j) >= 1e-12)
                worst = std::max(worst, std::abs(d(i, j) - distances(i, j)) / distances(i, j));
    return worst;
}

TaskMap computeTaskMap(const LikenessMatrix& likeness, int dims, const std::string& origin, double familyThreshold)
{
    const auto n = static_cast<Eigen::Index>(likeness.tasks.size());
    if (n < 2) throw InputError("", 0, "tasks", "a task map needs at least 2 tasks");
    if (dims < 1 || dims > 3) throw InputError("", 0, "dims", "must be 1, 2 or 3");
    TaskMap map;
    map.tasks = likeness.tasks;
    map.familyThreshold = familyThreshold;
    const Eigen::MatrixXd target = likeness.distances();

    // classical MDS, then minimax refinement
    Eigen::MatrixXd points = classicalMds(target, dims);
    map.mdsMaxRelativeError = maxRelativeError(points, target);
    Eigen::MatrixXd best = points;
    double bestError = map.mdsMaxRelativeError;
    for (double s = 10.0; s <= 1e6; s *= 4.0) {
        double step = 0.1;
        Eigen::MatrixXd gradient;
        double value = surrogate(points, target, s, &gradient);
        for (int iteration = 0; iteration < 400 && step > 1e-12; ++iteration) {
            const Eigen::MatrixXd trial = points - step * gradient;
            Eigen::MatrixXd trialGradient;
            const double trialValue = surrogate(trial, target, s, &trialGradient);
            if (trialValue < value) {
                points = trial;
                value = trialValue;
                gradient = trialGradient;
                step *= 1.2;
                const double error = maxRelativeError(points, target);
                if (error < bestError) {
                    bestError = error;
                    best = points;
                }
            } else {
                step *= 0.5;
            }
        }
    }
    map.points = best;
    map.maxRelativeError = bestError;

    // best-fit plane: the two main axes of the centred points
    const Eigen::RowVectorXd centre = best.colwise().mean();
    Eigen::MatrixXd padded = Eigen::MatrixXd::Zero(n, 3);
    padded.leftCols(dims) = best.rowwise() - centre;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> plane(padded.transpose() * padded);
    const Eigen::Vector3d normal = plane.eigenvectors().col(0);
    Eigen::Vector3d a1 = plane.eigenvectors().col(2), a2 = plane.eigenvectors().col(1);
    map.planeDistances = (padded * normal).cwiseAbs();
    int originIndex = 0;
    if (!origin.empty()) {
        auto found = std::find(map.tasks.begin(), map.tasks.end(), origin);
        if (found == map.tasks.end()) throw InputError("", 0, "origin", "no task named '" + origin + "'");
        originIndex = int(found - map.tasks.begin());
    }
    map.origin = map.tasks[size_t(originIndex)];
    map.points2d.resize(n, 2);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::Vector3d p = (padded.row(i) - padded.row(originIndex)).transpose();
        map.points2d(i, 0) = p.dot(a1);
        map.points2d(i, 1) = p.dot(a2);
    }
    map.families = families(likeness, familyThreshold);
    return map;
}

void writeTaskMapJson(const std::string& path, const TaskMap& map)
{
    auto rows = [](const Eigen::MatrixXd& m) {
        nlohmann::json out = nlohmann::json::array();
        for (Eigen::Index i = 0; i < m.rows(); ++i) {
            std::vector<double> row(size_t(m.cols()));
            for (Eigen::Index j = 0; j < m.cols(); ++j) row[size_t(j)] = m(i, j);
            out.push_back(row);
        }
        return out;
    };
    nlohmann::json json;
    json["tasks"] = map.tasks;
    json["points"] = rows(map.points);
    json["points_2d"] = rows(map.points2d);
    json["origin"] = map.origin;
    json["max_relative_error"] = map.maxRelativeError;
    json["mds_max_relative_error"] = map.mdsMaxRelativeError;
    json["plane_distances"] = std::vector<double>(map.planeDistances.data(), map.planeDistances.data() + map.planeDistances.size());
    json["families"] = map.families;
    json["family_threshold"] = map.familyThreshold;
    writeFileAtomically(path, dumpJson(json, 2) + "\n");
}

}  // namespace sinergia::synergy
