#include "core/hands/grasp_synergies.h"

#include "core/common/error.h"
#include "core/synergy/likeness.h"

#include <algorithm>
#include <numeric>

namespace sinergia::hands {
namespace {

std::vector<std::string> handNames(const GraspMapping& mapping)
{
    std::vector<std::string> names;
    for (int c : mapping.handColumns) names.push_back(mapping.joints.jointNames[size_t(c)]);
    return names;
}

double tauOf(const std::vector<PhaseSplit>& splits, int type)
{
    for (const auto& s : splits)
        if (s.graspType == type) return s.tau;
    return 0.5;
}

/// Average-linkage agglomeration on a distance matrix down to `k` clusters; labels 0..k-1 by first member.
std::vector<int> averageLinkage(const Eigen::MatrixXd& d, int k)
{
    const int n = int(d.rows());
    std::vector<std::vector<int>> clusters(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) clusters[size_t(i)] = {i};
    auto linkage = [&](const std::vector<int>& a, const std::vector<int>& b) {
        double sum = 0.0;
        for (int i : a)
            for (int j : b) sum += d(i, j);
        return sum / double(a.size() * b.size());
    };
    while (int(clusters.size()) > k) {
        size_t bi = 0, bj = 1;
        double best = 1e300;
        for (size_t i = 0; i < clusters.size(); ++i)
            for (size_t j = i + 1; j < clusters.size(); ++j)
                if (const double l = linkage(clusters[i], clusters[j]); l < best) best = l, bi = i, bj = j;
        clusters[bi].insert(clusters[bi].end(), clusters[bj].begin(), clusters[bj].end());
        clusters.erase(clusters.begin() + long(bj));
    }
    std::vector<int> label(size_t(n), -1);
    for (size_t c = 0; c < clusters.size(); ++c)
        for (int i : clusters[c]) label[size_t(i)] = int(c);
    return label;
}

}  // namespace

Eigen::MatrixXd phaseHandSamples(const GraspMapping& mapping, const std::vector<PhaseSplit>& splits, bool preGrasp,
                                 const std::vector<int>& types)
{
    std::vector<Eigen::Index> rows;
    for (Eigen::Index r = 0; r < mapping.joints.samples.rows(); ++r) {
        const int type = mapping.graspType[size_t(r)];
        if (!types.empty() && std::find(types.begin(), types.end(), type) == types.end()) continue;
        const bool pre = mapping.phaseTime[size_t(r)] < tauOf(splits, type);
        if (pre == preGrasp) rows.push_back(r);
    }
    Eigen::MatrixXd out(Eigen::Index(rows.size()), Eigen::Index(mapping.handColumns.size()));
    for (size_t i = 0; i < rows.size(); ++i)
        for (size_t j = 0; j < mapping.handColumns.size(); ++j)
            out(Eigen::Index(i), Eigen::Index(j)) = mapping.joints.samples(rows[i], mapping.handColumns[j]);
    return out;
}

int bestOneToOneMatch(const std::vector<int>& cluster, const std::vector<int>& family, int clusters, int families)
{
    if (cluster.size() != family.size()) throw InputError("", 0, "families", "one family per clustered item");
    if (families > kMaxMatchedFamilies)
        throw InputError("", 0, "families", std::to_string(families) + " families is more than " + std::to_string(kMaxMatchedFamilies));
    if (clusters > families) throw InputError("", 0, "families", "more clusters than families");
    // count[c][f]: the items of cluster c in family f
    std::vector<std::vector<int>> count(size_t(clusters), std::vector<int>(size_t(families), 0));
    for (size_t i = 0; i < cluster.size(); ++i) ++count[size_t(cluster[i])][size_t(family[i])];
    // best[mask]: the most items matched when the first popcount(mask) clusters took the families in mask
    // (exact, 2^families x families steps, where trying every permutation took families!)
    std::vector<int> best(size_t(1) << families, -1);
    best[0] = 0;
    int most = 0;
    for (size_t mask = 0; mask < best.size(); ++mask) {
        if (best[mask] < 0) continue;
        const int c = __builtin_popcountll(mask);
        if (c == clusters) {
            most = std::max(most, best[mask]);
            continue;
        }
        for (int f = 0; f < families; ++f)
            if (!(mask & (size_t(1) << f))) {
                int& next = best[mask | (size_t(1) << f)];
                next = std::max(next, best[mask] + count[size_t(c)][size_t(f)]);
            }
    }
    return most;
}

FamilyClustering clusterGraspBases(const std::vector<synergy::SynergyBasis>& bases, const std::vector<int>& types,
                                   const GraspFamilies& families)
{
    FamilyClustering out;
    out.types = types;
    const int n = int(bases.size());
    out.likeness = synergy::likenessMatrix(bases, std::vector<std::string>(size_t(n), "")).values;
    const int k = std::min<int>(n, int(families.names.size()));
    const std::vector<int> label = averageLinkage(Eigen::MatrixXd::Ones(n, n) - out.likeness, std::max(1, k));
    out.cluster.assign(families.familyOf.size(), -1);
    for (int i = 0; i < n; ++i) out.cluster[size_t(types[size_t(i)])] = label[size_t(i)];
    std::vector<int> family(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) family[size_t(i)] = families.familyOf[size_t(types[size_t(i)])];
    const int bestMatch = n > 0 ? bestOneToOneMatch(label, family, std::max(1, k), int(families.names.size())) : 0;
    out.agreement = n > 0 ? double(bestMatch) / n : 0.0;
    int agree = 0, pairs = 0;
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j, ++pairs)
            agree += (label[size_t(i)] == label[size_t(j)]) ==
                     (families.familyOf[size_t(types[size_t(i)])] == families.familyOf[size_t(types[size_t(j)])]);
    out.randIndex = pairs > 0 ? double(agree) / pairs : 1.0;
    return out;
}

GraspSynergies computeGraspSynergies(const GraspMapping& mapping, const GraspFamilies& families, const PhaseSplitOptions& phases,
                                     double alpha, double beta)
{
    GraspSynergies out;
    out.grouping = families;
    out.splits = splitGraspPhases(mapping, phases);
    const std::vector<std::string> names = handNames(mapping);
    const std::string hash = synergy::hashTable(mapping.joints);
    out.preGrasp = synergy::computeSynergyBasis(phaseHandSamples(mapping, out.splits, true), names, alpha, beta, hash);
    out.preGrasp.name = "pre-grasp";
    for (size_t f = 0; f < families.names.size(); ++f) {
        std::vector<int> members;
        for (const auto& s : out.splits)
            if (families.familyOf[size_t(s.graspType)] == int(f)) members.push_back(s.graspType);
        if (members.empty()) throw InputError("", 0, "families", "family '" + families.names[f] + "' has no demonstrated grasp type");
        const Eigen::MatrixXd samples = phaseHandSamples(mapping, out.splits, false, members);
        if (samples.rows() < 2) throw InputError("", 0, "families", "family '" + families.names[f] + "' has too few grasp samples");
        out.families.push_back(synergy::computeSynergyBasis(samples, names, alpha, beta, hash));
        out.families.back().name = families.names[f];
    }
    std::vector<int> types;
    for (const auto& s : out.splits) {
        out.types.push_back(synergy::computeSynergyBasis(phaseHandSamples(mapping, out.splits, false, {s.graspType}), names, alpha, beta, hash));
        out.types.back().name = graspTypes()[size_t(s.graspType)].name;
        types.push_back(s.graspType);
    }
    out.clustering = clusterGraspBases(out.types, types, families);
    // seed 000's table: accumulated variance per k, one column per phase or family
    const int m = out.preGrasp.dimension();
    out.accumulatedVariance.resize(m, 1 + Eigen::Index(out.families.size()));
    auto column = [&](const synergy::SynergyBasis& b, Eigen::Index c) {
        double sum = 0.0;
        for (int k = 0; k < m; ++k) out.accumulatedVariance(k, c) = (sum += b.varianceFraction[k]);
        out.q.push_back(b.q);
    };
    column(out.preGrasp, 0);
    for (size_t f = 0; f < out.families.size(); ++f) column(out.families[f], Eigen::Index(1 + f));
    return out;
}

}  // namespace sinergia::hands
