#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/json_file.h"
#include "core/synergy/sector_partition.h"
#include "core/synergy/subspace.h"

#include <algorithm>
#include <cmath>

namespace sinergia::synergy {
namespace {

using nlohmann::json;

constexpr size_t kMaxNodes = 200001;  ///< bound on a file's nodes (rules.maxSectors <= 100000)
constexpr size_t kMaxPointsRead = 100000;  ///< bound on a leaf's coupled_points read (written: kCoupledPoints)

double finite(const json& j, const std::string& key, const std::string& path, const std::string& field)
{
    if (!j.contains(key) || !j[key].is_number()) throw InputError(path, 0, field + key, "missing or not a number");
    const double v = j[key].get<double>();
    if (!std::isfinite(v)) throw InputError(path, 0, field + key, "not a finite number");
    return v;
}

/// A whole number of j[key] in [lo, hi], checked before it is converted.
long long whole(const json& j, const std::string& key, const std::string& path, const std::string& field, double lo, double hi)
{
    const double v = finite(j, key, path, field);
    if (v != std::floor(v) || v < lo || v > hi)
        throw InputError(path, 0, field + key, "must be a whole number in [" + std::to_string((long long)lo) + ", " + std::to_string((long long)hi) + "]");
    return static_cast<long long>(v);
}

std::pair<double, double> range(const json& j, const std::string& key, const std::string& path, const std::string& field)
{
    if (!j.contains(key) || !j[key].is_array() || j[key].size() != 2 || !j[key][0].is_number() || !j[key][1].is_number())
        throw InputError(path, 0, field + key, "expected [low, high]");
    const double a = j[key][0].get<double>(), b = j[key][1].get<double>();
    if (!std::isfinite(a) || !std::isfinite(b) || !(a < b)) throw InputError(path, 0, field + key, "expected finite low < high");
    return {a, b};
}

/// A leaf's demonstrated points in its coupled box: rows of p_c finite coordinates within +-lambda.
Eigen::MatrixXd coupledPointsFromJson(const json& j, const SynergyBasis& coupled, const std::string& path, const std::string& field)
{
    if (!j.is_array() || j.empty() || j.size() > kMaxPointsRead)
        throw InputError(path, 0, field, "expected 1 to " + std::to_string(kMaxPointsRead) + " rows");
    const SubspaceBox box(coupled);
    const double bound = box.lambda() + 1e-3;  // written rounded to 1e-4
    Eigen::MatrixXd points(Eigen::Index(j.size()), box.dimension());
    for (size_t r = 0; r < j.size(); ++r) {
        const std::string at = field + "[" + std::to_string(r) + "]";
        if (!j[r].is_array() || j[r].size() != size_t(box.dimension()))
            throw InputError(path, 0, at, "expected " + std::to_string(box.dimension()) + " coordinates (the coupled basis's p)");
        for (size_t c = 0; c < j[r].size(); ++c) {
            if (!j[r][c].is_number() || !std::isfinite(j[r][c].get<double>()) || std::abs(j[r][c].get<double>()) > bound)
                throw InputError(path, 0, at, "coordinates must be finite numbers within the box (|z| <= lambda)");
            points(Eigen::Index(r), Eigen::Index(c)) = j[r][c].get<double>();
        }
    }
    return points;
}

/// The tree a partition is: the root the rules' sector, every split's cut inside its node and its
/// two children (distinct, naming it as their parent) its halves, each node's samples its
/// children's, within the rules' depth and sector count.
void checkSectorTree(const SectorPartition& p, const std::string& path)
{
    const auto fail = [&](int node, const std::string& key, const std::string& why) {
        throw InputError(path, 0, "nodes[" + std::to_string(node) + "]." + key, why);
    };
    const Sector& root = p.nodes.front();
    if (root.rho0 != p.rules.rhoMin || root.rho1 != p.rules.rhoMax || root.phi0 != p.rules.phiMin || root.phi1 != p.rules.phiMax)
        fail(0, "rho", "the root is the rules' sector (rules.rho and rules.phi)");
    if (root.samples != p.samples) fail(0, "samples", "the root holds the partition's samples (" + std::to_string(p.samples) + ")");
    std::vector<int> depth(p.nodes.size(), 0);
    std::vector<int> reached(p.nodes.size(), 0);
    for (size_t i = 0; i < p.nodes.size(); ++i) {
        const Sector& s = p.nodes[i];
        const int n = int(i);
        if (i > 0 && reached[i] != 1) fail(n, "parent", "is not the child of one split of its parent");
        if (depth[i] > p.rules.maxDepth) fail(n, "parent", "deeper than rules.max_depth (" + std::to_string(p.rules.maxDepth) + ")");
        if (s.axis < 0) continue;
        const double lo = s.axis == 0 ? s.rho0 : s.phi0, hi = s.axis == 0 ? s.rho1 : s.phi1;
        if (!(s.cut > lo && s.cut < hi)) fail(n, "split.cut", "must be inside the node's " + std::string(s.axis == 0 ? "rho" : "phi") + " range");
        if (s.lower == s.upper) fail(n, "split", "lower and upper are the same node");
        const Sector &a = p.nodes[size_t(s.lower)], &b = p.nodes[size_t(s.upper)];
        if (a.parent != n || b.parent != n) fail(n, "split", "its children must name it as their parent");
        const bool halves = s.axis == 0 ? (a.rho0 == s.rho0 && a.rho1 == s.cut && b.rho0 == s.cut && b.rho1 == s.rho1 && a.phi0 == s.phi0 &&
                                           a.phi1 == s.phi1 && b.phi0 == s.phi0 && b.phi1 == s.phi1)
                                        : (a.phi0 == s.phi0 && a.phi1 == s.cut && b.phi0 == s.cut && b.phi1 == s.phi1 && a.rho0 == s.rho0 &&
                                           a.rho1 == s.rho1 && b.rho0 == s.rho0 && b.rho1 == s.rho1);
        if (!halves) fail(n, "split", "its children must be its two halves at the cut");
        if (a.samples + b.samples != s.samples) fail(n, "samples", "must be its children's (" + std::to_string(a.samples + b.samples) + ")");
        ++reached[size_t(s.lower)];
        ++reached[size_t(s.upper)];
        depth[size_t(s.lower)] = depth[size_t(s.upper)] = depth[i] + 1;
    }
    if (p.leaves().size() > size_t(p.rules.maxSectors))
        throw InputError(path, 0, "nodes", "more sectors than rules.max_sectors (" + std::to_string(p.rules.maxSectors) + ")");
}

}  // namespace

json sectorPartitionToJson(const SectorPartition& p)
{
    json rules = {{"rho", {p.rules.rhoMin, p.rules.rhoMax}},
                  {"phi", {p.rules.phiMin, p.rules.phiMax}},
                  {"min_samples", p.rules.minSamples},
                  {"aspect_ratio", {p.rules.aspectMin, p.rules.aspectMax}},
                  {"cuts", p.rules.cuts},
                  {"regulariser", p.rules.regulariser},
                  {"likeness_stop", p.rules.likenessStop},
                  {"f", p.rules.siblingLikeness ? "siblings" : "parent"},
                  {"alpha", p.rules.alpha},
                  {"beta", p.rules.beta},
                  {"max_depth", p.rules.maxDepth},
                  {"max_sectors", p.rules.maxSectors}};
    json nodes = json::array();
    for (const Sector& s : p.nodes) {
        json node = {{"rho", {s.rho0, s.rho1}}, {"phi", {s.phi0, s.phi1}}, {"samples", s.samples}, {"parent", s.parent},
                     {"aspect_ratio", s.aspectRatio()}, {"p", s.basis.q}, {"basis", basisToJson(s.basis)}};
        if (s.coupled.dimension() > 0) node["coupled_basis"] = basisToJson(s.coupled);
        if (s.coupledPoints.rows() > 0) {
            // in units of sigma: 1e-4 is well below any kernel's width
            json points = json::array();
            for (Eigen::Index r = 0; r < s.coupledPoints.rows(); ++r) {
                json row = json::array();
                for (Eigen::Index c = 0; c < s.coupledPoints.cols(); ++c) row.push_back(std::round(s.coupledPoints(r, c) * 1e4) / 1e4);
                points.push_back(std::move(row));
            }
            node["coupled_points"] = std::move(points);
        }
        if (s.axis >= 0)
            node["split"] = {{"axis", s.axis == 0 ? "rho" : "phi"}, {"cut", s.cut}, {"f", s.f}, {"log_f", s.logF},
                             {"lower", s.lower}, {"upper", s.upper}};
        nodes.push_back(node);
    }
    json neighbours = json::array();
    for (const auto& n : p.neighbours()) neighbours.push_back({{"a", n.a}, {"b", n.b}, {"likeness", n.likeness}});
    return {{"format", "sinergia annular-sector partition"},
            {"frame", {{"centre", {p.frame.centreX, p.frame.centreY}}, {"azimuth", p.frame.azimuth}}},
            {"joint_names", p.jointNames},
            {"base_joints", p.baseJoints},
            {"rules", rules},
            {"samples", p.samples},
            {"outside", p.outside},
            {"build_seconds", p.buildSeconds},
            {"sectors", p.leaves().size()},
            {"leaves", p.leaves()},
            {"nodes", nodes},
            {"neighbours", neighbours}};
}

void writeSectorPartitionJson(const std::string& path, const SectorPartition& partition)
{
    writeFileAtomically(path, sectorPartitionToJson(partition).dump(1) + "\n");
}

SectorPartition readSectorPartitionJson(const std::string& path)
{
    const json j = readJsonFile(path);
    SectorPartition p;
    if (!j.is_object()) throw InputError(path, 0, "", "expected a JSON object");
    if (!j.contains("joint_names") || !j["joint_names"].is_array() || j["joint_names"].empty())
        throw InputError(path, 0, "joint_names", "missing or empty");
    for (const auto& n : j["joint_names"]) {
        if (!n.is_string()) throw InputError(path, 0, "joint_names", "names must be strings");
        p.jointNames.push_back(n.get<std::string>());
    }
    if (j.contains("base_joints")) {
        if (!j["base_joints"].is_array() || (j["base_joints"].size() != 3 && !j["base_joints"].empty()))
            throw InputError(path, 0, "base_joints", "expected the base's x, y and yaw joints");
        for (const auto& n : j["base_joints"]) {
            if (!n.is_string()) throw InputError(path, 0, "base_joints", "names must be strings");
            const std::string name = n.get<std::string>();
            if (std::find(p.baseJoints.begin(), p.baseJoints.end(), name) != p.baseJoints.end() ||
                std::find(p.jointNames.begin(), p.jointNames.end(), name) != p.jointNames.end())
                throw InputError(path, 0, "base_joints", "'" + name + "' is named twice, or is one of the arms' joint_names");
            p.baseJoints.push_back(name);
        }
    }
    if (!j.contains("frame") || !j["frame"].is_object()) throw InputError(path, 0, "frame", "missing");
    const auto centre = j["frame"].value("centre", json());
    if (!centre.is_array() || centre.size() != 2 || !centre[0].is_number() || !centre[1].is_number())
        throw InputError(path, 0, "frame.centre", "expected [x, y]");
    p.frame.centreX = centre[0].get<double>();
    p.frame.centreY = centre[1].get<double>();
    if (!finiteWithin(p.frame.centreX, limits::kMaxCoordinate) || !finiteWithin(p.frame.centreY, limits::kMaxCoordinate))
        throw InputError(path, 0, "frame.centre", "must be within +-1e6 m");
    p.frame.azimuth = finite(j["frame"], "azimuth", path, "frame.");
    if (std::abs(p.frame.azimuth) > 2.0 * M_PI) throw InputError(path, 0, "frame.azimuth", "must be within [-2 pi, 2 pi] rad");
    if (!j.contains("rules") || !j["rules"].is_object()) throw InputError(path, 0, "rules", "missing");
    const json& r = j["rules"];
    std::tie(p.rules.rhoMin, p.rules.rhoMax) = range(r, "rho", path, "rules.");
    std::tie(p.rules.phiMin, p.rules.phiMax) = range(r, "phi", path, "rules.");
    std::tie(p.rules.aspectMin, p.rules.aspectMax) = range(r, "aspect_ratio", path, "rules.");
    p.rules.minSamples = int(whole(r, "min_samples", path, "rules.", 0, 1e9));
    p.rules.cuts = int(whole(r, "cuts", path, "rules.", 0, 1e6));
    p.rules.regulariser = finite(r, "regulariser", path, "rules.");
    p.rules.likenessStop = finite(r, "likeness_stop", path, "rules.");
    // written since the siblings' f (SEED_SPECS S5.5's other reading); older files: the parent's
    if (r.contains("f")) {
        if (!r["f"].is_string() || (r["f"] != "parent" && r["f"] != "siblings"))
            throw InputError(path, 0, "rules.f", "must be \"parent\" or \"siblings\"");
        p.rules.siblingLikeness = r["f"] == "siblings";
    }
    p.rules.alpha = finite(r, "alpha", path, "rules.");
    p.rules.beta = finite(r, "beta", path, "rules.");
    p.rules.maxDepth = int(whole(r, "max_depth", path, "rules.", 0, 1e6));
    p.rules.maxSectors = int(whole(r, "max_sectors", path, "rules.", 0, 1e9));
    try {
        p.rules.check();
    } catch (const InputError& e) {
        throw InputError(path, 0, "rules." + e.field(), e.message());
    }
    p.samples = whole(j, "samples", path, "", 0, 1e12);
    p.outside = j.contains("outside") ? whole(j, "outside", path, "", 0, 1e12) : 0;
    p.buildSeconds = j.contains("build_seconds") ? finite(j, "build_seconds", path, "") : 0.0;
    if (!j.contains("nodes") || !j["nodes"].is_array() || j["nodes"].empty() || j["nodes"].size() > kMaxNodes)
        throw InputError(path, 0, "nodes", "missing, empty or more than " + std::to_string(kMaxNodes));
    const int count = static_cast<int>(j["nodes"].size());
    for (int i = 0; i < count; ++i) {
        const json& n = j["nodes"][size_t(i)];
        const std::string field = "nodes[" + std::to_string(i) + "].";
        Sector s;
        std::tie(s.rho0, s.rho1) = range(n, "rho", path, field);
        std::tie(s.phi0, s.phi1) = range(n, "phi", path, field);
        s.samples = whole(n, "samples", path, field, 0, 1e12);
        s.parent = int(whole(n, "parent", path, field, -1, double(kMaxNodes)));
        if (!n.contains("basis")) throw InputError(path, 0, field + "basis", "missing");
        s.basis = basisFromJson(n["basis"], path);
        if (s.basis.jointNames != p.jointNames) throw InputError(path, 0, field + "basis.joint_names", "not the partition's joints");
        if (n.contains("coupled_basis")) {
            s.coupled = basisFromJson(n["coupled_basis"], path);
            std::vector<std::string> names = {kFrameX, kFrameY};
            if (s.coupled.jointNames.size() > 2 && s.coupled.jointNames[2] == kFrameYaw) names.push_back(kFrameYaw);
            names.insert(names.end(), p.jointNames.begin(), p.jointNames.end());
            if (s.coupled.jointNames != names)
                throw InputError(path, 0, field + "coupled_basis.joint_names", "must be frame_x, frame_y, optionally frame_yaw, and the partition's joints");
            if (n.contains("coupled_points")) s.coupledPoints = coupledPointsFromJson(n["coupled_points"], s.coupled, path, field + "coupled_points");
        } else if (n.contains("coupled_points")) {
            throw InputError(path, 0, field + "coupled_points", "given without a coupled_basis");
        }
        if (n.contains("split") && !n["split"].is_null()) {
            const json& sp = n["split"];
            const std::string axis = sp.value("axis", "");
            if (axis != "rho" && axis != "phi") throw InputError(path, 0, field + "split.axis", "must be 'rho' or 'phi'");
            s.axis = axis == "rho" ? 0 : 1;
            s.cut = finite(sp, "cut", path, field + "split.");
            s.f = finite(sp, "f", path, field + "split.");
            s.logF = sp.contains("log_f") ? finite(sp, "log_f", path, field + "split.") : std::log(std::max(s.f, 1e-300));
            s.lower = int(whole(sp, "lower", path, field + "split.", 0, double(kMaxNodes)));
            s.upper = int(whole(sp, "upper", path, field + "split.", 0, double(kMaxNodes)));
            // children come after their parent: the tree has no cycles
            if (s.lower <= i || s.upper <= i || s.lower >= count || s.upper >= count)
                throw InputError(path, 0, field + "split", "children must be later nodes of the file");
        }
        if ((i == 0) != (s.parent < 0) || s.parent >= i) throw InputError(path, 0, field + "parent", "must be an earlier node (-1 for the root)");
        p.nodes.push_back(std::move(s));
    }
    checkSectorTree(p, path);
    // base-and-arms bases: on every leaf or on none
    const std::vector<int> leafList = p.leaves();
    const auto withBase = std::count_if(leafList.begin(), leafList.end(), [&](int leaf) { return p.nodes[size_t(leaf)].coupled.dimension() > 0; });
    for (int leaf : leafList) {
        const SynergyBasis& c = p.nodes[size_t(leaf)].coupled;
        if (withBase > 0 && c.dimension() == 0)
            throw InputError(path, 0, "nodes[" + std::to_string(leaf) + "].coupled_basis", "missing where other leaves have one");
        // their demonstrated points on every leaf or on none (files written before them: none)
        const auto withPoints = std::count_if(leafList.begin(), leafList.end(), [&](int l) { return p.nodes[size_t(l)].coupledPoints.rows() > 0; });
        if (withPoints > 0 && p.nodes[size_t(leaf)].coupledPoints.rows() == 0)
            throw InputError(path, 0, "nodes[" + std::to_string(leaf) + "].coupled_points", "missing where other leaves have them");
        // with the base's yaw on every leaf or on none
        if (withBase > 0 && c.jointNames != p.nodes[size_t(leafList.front())].coupled.jointNames)
            throw InputError(path, 0, "nodes[" + std::to_string(leaf) + "].coupled_basis.joint_names", "frame_yaw on some leaves only");
    }
    return p;
}

}  // namespace sinergia::synergy
