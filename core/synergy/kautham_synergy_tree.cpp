#include "core/synergy/kautham_synergy_tree.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"

#include <tinyxml.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <sstream>

namespace sinergia::synergy {
namespace {

/// One of Kautham's control sets (xml2synergy): offset b, eigenvalues a, controls U as columns.
struct ControlSet {
    Eigen::VectorXd b, a;
    Eigen::MatrixXd U;
    std::vector<std::string> names;
};

void writeControlSet(std::ostringstream& xml, const std::string& indent, const std::vector<std::string>& names,
                     const Eigen::VectorXd& offset, const Eigen::VectorXd& eigen, const Eigen::MatrixXd& vectors)
{
    xml << indent << "<ControlSet>\n" << indent << "  <Offset>\n";
    for (size_t j = 0; j < names.size(); ++j)
        xml << indent << "    <DOF name=\"" << names[j] << "\" value=\"" << offset[Eigen::Index(j)] << "\"/>\n";
    xml << indent << "  </Offset>\n";
    for (Eigen::Index k = 0; k < vectors.cols(); ++k) {
        xml << indent << "  <Control name=\"PMD" << k << "\" eigValue=\"" << eigen[k] << "\">\n";
        for (size_t j = 0; j < names.size(); ++j)
            xml << indent << "    <DOF name=\"" << names[j] << "\" value=\"" << vectors(Eigen::Index(j), k) << "\"/>\n";
        xml << indent << "  </Control>\n";
    }
    xml << indent << "</ControlSet>\n";
}

/// PMDs of a covariance, standard deviations descending (clamped at zero).
void principal(const Eigen::MatrixXd& covariance, Eigen::VectorXd& sigma, Eigen::MatrixXd& vectors)
{
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(0.5 * (covariance + covariance.transpose()));
    const Eigen::Index m = covariance.rows();
    sigma.resize(m);
    vectors.resize(m, m);
    for (Eigen::Index k = 0; k < m; ++k) {
        sigma[k] = std::sqrt(std::max(0.0, solver.eigenvalues()[m - 1 - k]));
        vectors.col(k) = solver.eigenvectors().col(m - 1 - k);
    }
}

class Reader {
public:
    explicit Reader(const std::string& path) : m_path(path)
    {
        const std::string text = readXmlText(path, limits::kMaxJsonBytes);
        m_doc.Parse(text.c_str());
        if (m_doc.Error()) throw InputError(path, m_doc.ErrorRow(), "", std::string("not valid XML: ") + m_doc.ErrorDesc());
    }

    [[noreturn]] void fail(const TiXmlElement* at, const std::string& field, const std::string& message) const
    {
        throw InputError(m_path, at ? at->Row() : 0, field, message);
    }

    /// The element named `name` at the top (Kautham's files have two roots) or under a
    /// <SynergyTree> root.
    const TiXmlElement* top(const char* name) const
    {
        for (const TiXmlElement* e = m_doc.FirstChildElement(); e; e = e->NextSiblingElement()) {
            if (std::string(e->Value()) == name) return e;
            if (std::string(e->Value()) == "SynergyTree")
                if (const TiXmlElement* inner = e->FirstChildElement(name)) return inner;
        }
        return nullptr;
    }

    double number(const TiXmlElement* e, const char* attribute, bool required, double fallback = 0.0) const
    {
        const char* text = e->Attribute(attribute);
        const std::string field = std::string(e->Value()) + "@" + attribute;
        if (!text) {
            if (required) fail(e, field, "missing");
            return fallback;
        }
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(text, &end);
        if (end == text || *end || errno == ERANGE || !finiteWithin(v, limits::kMaxCoordinate))
            fail(e, field, std::string("expected a finite number, got '") + text + "'");
        return v;
    }

    ControlSet controlSet(const TiXmlElement* set, bool firstOrder) const
    {
        ControlSet out;
        const TiXmlElement* offset = set->FirstChildElement("Offset");
        if (!offset) fail(set, "ControlSet/Offset", "missing");
        std::vector<double> b;
        for (const TiXmlElement* d = offset->FirstChildElement("DOF"); d; d = d->NextSiblingElement("DOF")) {
            b.push_back(number(d, "value", true));
            out.names.push_back(d->Attribute("name") ? d->Attribute("name") : "");
            if (b.size() > size_t(limits::kMaxJoints)) fail(d, "DOF", "more than " + std::to_string(limits::kMaxJoints) + " DOFs");
        }
        const Eigen::Index m = Eigen::Index(b.size());
        if (m == 0) fail(offset, "Offset", "no DOF");
        out.b = Eigen::Map<Eigen::VectorXd>(b.data(), m);
        std::vector<double> a;
        std::vector<Eigen::VectorXd> columns;
        for (const TiXmlElement* c = set->FirstChildElement("Control"); c; c = c->NextSiblingElement("Control")) {
            a.push_back(number(c, "eigValue", true));
            Eigen::VectorXd u(m);
            Eigen::Index i = 0;
            for (const TiXmlElement* d = c->FirstChildElement("DOF"); d; d = d->NextSiblingElement("DOF")) {
                if (i >= m) fail(d, "Control/DOF", "more DOFs than the offset's " + std::to_string(m));
                u[i++] = number(d, "value", true);
            }
            if (i != m) fail(c, "Control", "has " + std::to_string(i) + " DOFs, the offset " + std::to_string(m));
            // the Synergy constructor's checks
            if (a.back() < 0.0) fail(c, "Control@eigValue", "is negative");
            if (a.size() > 1 && a.back() > a[a.size() - 2] + 1e-12) fail(c, "Control@eigValue", "eigenvalues must not increase");
            if (std::abs(u.norm() - 1.0) > 1e-6) fail(c, "Control", "is not a unit vector");
            for (const auto& other : columns)
                if (std::abs(other.dot(u)) > 2e-6) fail(c, "Control", "is not orthogonal to the controls before it");
            columns.push_back(u);
            if (columns.size() > size_t(m)) fail(c, "Control", "more controls than DOFs");
        }
        out.a = Eigen::Map<Eigen::VectorXd>(a.data(), Eigen::Index(a.size()));
        out.U.resize(m, Eigen::Index(columns.size()));
        for (size_t k = 0; k < columns.size(); ++k) out.U.col(Eigen::Index(k)) = columns[k];
        for (Eigen::Index i = 0; i < m; ++i) {
            const double lo = firstOrder ? -1.0 : 0.0;
            if (out.b[i] < lo - 1e-12 || out.b[i] > 1.0 + 1e-12)
                fail(offset, "Offset", firstOrder ? "a velocity offset is outside [-1, 1]" : "a position offset is outside [0, 1]");
        }
        return out;
    }

private:
    std::string m_path;
    TiXmlDocument m_doc;
};

}  // namespace

void writeKauthamSynergyTree(const std::string& path, const VelocityPartition& partition)
{
    const auto& names = partition.jointNames;
    const Eigen::Index m = Eigen::Index(names.size());
    const PartitionCell& root = partition.nodes.front();
    const Eigen::VectorXd range = (root.upper - root.lower).cwiseMax(1e-12);
    // L_v: every leaf's offset within [-1, 1]
    Eigen::VectorXd lv = Eigen::VectorXd::Constant(m, 1e-9);
    for (int leaf : partition.leaves()) {
        const auto& c = partition.nodes[size_t(leaf)];
        lv = lv.cwiseMax(c.mean.cwiseAbs() + 3.0 * c.covariance.diagonal().cwiseMax(0.0).cwiseSqrt());
    }
    std::ostringstream xml;
    xml << std::setprecision(12);
    xml << "<?xml version=\"1.0\"?>\n<!-- Sinergia: a velocity partition as Kautham's synergy tree (SynergyTree::load) -->\n";
    xml << "<Position>\n";
    for (Eigen::Index j = 0; j < m; ++j)
        xml << "  <Limits name=\"" << names[size_t(j)] << "\" min=\"" << root.lower[j] << "\" max=\"" << root.upper[j] << "\"/>\n";
    // axis-aligned position controls: control value j = normalised joint j
    writeControlSet(xml, "  ", names, Eigen::VectorXd::Constant(m, 0.5), Eigen::VectorXd::Constant(m, 0.5), Eigen::MatrixXd::Identity(m, m));
    xml << "</Position>\n<Velocity>\n";
    for (Eigen::Index j = 0; j < m; ++j) xml << "  <Limits name=\"" << names[size_t(j)] << "\" max=\"" << lv[j] << "\"/>\n";
    xml << "  <Tree>\n";
    std::vector<int> leafIndex(partition.nodes.size(), -1);
    int leaves = 0;
    for (int leaf : partition.leaves()) leafIndex[size_t(leaf)] = leaves++;
    // the tree is at most maxDepth (12) deep as built; explicit stack of (node, tag, indent, closing)
    struct Item {
        int node;
        std::string tag, indent;
        bool close;
    };
    std::vector<Item> stack{{0, "Root", "    ", false}};
    while (!stack.empty()) {
        Item item = stack.back();
        stack.pop_back();
        if (item.close) {
            xml << item.indent << "</" << item.tag << ">\n";
            continue;
        }
        const auto& c = partition.nodes[size_t(item.node)];
        if (c.axis < 0) {
            xml << item.indent << "<" << item.tag << " synergy=\"" << leafIndex[size_t(item.node)] << "\"/>\n";
            continue;
        }
        const double location = (c.split - root.lower[c.axis]) / range[c.axis];
        xml << item.indent << "<" << item.tag << " axis=\"" << c.axis << "\" location=\"" << location << "\">\n";
        stack.push_back({item.node, item.tag, item.indent, true});
        stack.push_back({c.right, "Right", item.indent + "  ", false});
        stack.push_back({c.left, "Left", item.indent + "  ", false});
    }
    xml << "  </Tree>\n";
    for (int leaf : partition.leaves()) {
        const auto& c = partition.nodes[size_t(leaf)];
        const Eigen::MatrixXd normalised = lv.cwiseInverse().asDiagonal() * c.covariance * lv.cwiseInverse().asDiagonal();
        Eigen::VectorXd sigma;
        Eigen::MatrixXd vectors;
        principal(normalised, sigma, vectors);
        writeControlSet(xml, "  ", names, c.mean.cwiseQuotient(lv), sigma, vectors);
    }
    xml << "</Velocity>\n";
    writeFileAtomically(path, xml.str());
}

VelocityPartition readKauthamSynergyTree(const std::string& path)
{
    checkInputFile(path, limits::kMaxJsonBytes);
    const Reader r(path);
    const TiXmlElement* position = r.top("Position");
    const TiXmlElement* velocity = r.top("Velocity");
    if (!position || !velocity) r.fail(nullptr, "", "a Kautham synergy tree has <Position> and <Velocity>");

    std::vector<double> lo, hi;
    for (const TiXmlElement* l = position->FirstChildElement("Limits"); l; l = l->NextSiblingElement("Limits")) {
        lo.push_back(r.number(l, "min", false));
        hi.push_back(r.number(l, "max", false));
        if (!(hi.back() > lo.back())) r.fail(l, "Position/Limits", "needs min < max");
        if (lo.size() > size_t(limits::kMaxJoints)) r.fail(l, "Limits", "more than " + std::to_string(limits::kMaxJoints));
    }
    const Eigen::Index m = Eigen::Index(lo.size());
    if (m == 0) r.fail(position, "Position/Limits", "none");
    const TiXmlElement* zosElement = position->FirstChildElement("ControlSet");
    if (!zosElement) r.fail(position, "Position/ControlSet", "missing");
    const ControlSet zos = r.controlSet(zosElement, false);
    if (zos.b.size() != m) r.fail(zosElement, "Position/ControlSet", "has " + std::to_string(zos.b.size()) + " DOFs, the limits " + std::to_string(m));

    std::vector<double> lv;
    for (const TiXmlElement* l = velocity->FirstChildElement("Limits"); l; l = l->NextSiblingElement("Limits")) {
        lv.push_back(r.number(l, "max", false));
        if (!(lv.back() > 0.0)) r.fail(l, "Velocity/Limits@max", "must be positive");
    }
    if (Eigen::Index(lv.size()) != m) r.fail(velocity, "Velocity/Limits", "expected " + std::to_string(m) + " (one per DOF)");
    const Eigen::Map<Eigen::VectorXd> Lv(lv.data(), m);
    std::vector<ControlSet> fos;
    for (const TiXmlElement* s = velocity->FirstChildElement("ControlSet"); s; s = s->NextSiblingElement("ControlSet")) {
        fos.push_back(r.controlSet(s, true));
        if (fos.back().b.size() != m) r.fail(s, "Velocity/ControlSet", "expected " + std::to_string(m) + " DOFs");
    }

    VelocityPartition p;
    for (Eigen::Index j = 0; j < m; ++j) {
        const std::string& name = zos.names[size_t(j)];
        p.jointNames.push_back(name.empty() ? "dof" + std::to_string(j) : name);
    }
    const TiXmlElement* tree = velocity->FirstChildElement("Tree");
    const TiXmlElement* rootElement = tree ? tree->FirstChildElement("Root") : nullptr;
    if (!rootElement) r.fail(velocity, "Velocity/Tree/Root", "missing");

    // the tree: depth bounded by the nesting check above
    std::function<int(const TiXmlElement*, const Eigen::VectorXd&, const Eigen::VectorXd&)> node =
        [&](const TiXmlElement* e, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) -> int {
        const int index = int(p.nodes.size());
        p.nodes.emplace_back();
        p.nodes.back().lower = lower;
        p.nodes.back().upper = upper;
        if (e->Attribute("synergy")) {
            const double k = r.number(e, "synergy", true);
            if (k < 0 || k >= double(fos.size()) || k != std::floor(k))
                r.fail(e, std::string(e->Value()) + "@synergy", "names no velocity control set (there are " + std::to_string(fos.size()) + ")");
            const ControlSet& s = fos[size_t(k)];
            PartitionCell& cell = p.nodes[size_t(index)];
            cell.mean = Lv.cwiseProduct(s.b);
            const Eigen::MatrixXd normalised = s.U * s.a.array().square().matrix().asDiagonal() * s.U.transpose();
            cell.covariance = Lv.asDiagonal() * normalised * Lv.asDiagonal();
            principal(cell.covariance, cell.sigma, cell.vectors);
            return index;
        }
        const double axisValue = r.number(e, "axis", true);
        const double location = r.number(e, "location", true);
        if (axisValue < 0 || axisValue >= double(zos.U.cols()) || axisValue != std::floor(axisValue))
            r.fail(e, std::string(e->Value()) + "@axis", "names no position control (there are " + std::to_string(zos.U.cols()) + ")");
        const Eigen::Index control = Eigen::Index(axisValue);
        // an axis-aligned control: one joint, sign s: c = s (xn - b) / (2 a) + 0.5
        Eigen::Index joint = -1;
        for (Eigen::Index j = 0; j < m; ++j)
            if (std::abs(zos.U(j, control)) > 1e-9) {
                if (joint >= 0) r.fail(e, "axis", "the position control moves several joints: no joint split (Sinergia's partitions split joints)");
                joint = j;
            }
        const double a = zos.a[control];
        if (joint < 0 || a <= 0.0) r.fail(e, "axis", "the position control moves nothing");
        const double s = zos.U(joint, control) > 0 ? 1.0 : -1.0;
        const double normalised = zos.b[joint] + s * 2.0 * a * (location - 0.5);
        const double split = lo[size_t(joint)] + normalised * (hi[size_t(joint)] - lo[size_t(joint)]);
        const TiXmlElement* left = e->FirstChildElement("Left");
        const TiXmlElement* right = e->FirstChildElement("Right");
        if (!left || !right) r.fail(e, e->Value(), "a split needs <Left> and <Right>");
        if (p.nodes.size() > 100000) r.fail(e, e->Value(), "more than 100000 cells (the limit)");
        // Kautham: c < location goes left; with s < 0 that is the joint above the split
        const TiXmlElement* below = s > 0 ? left : right;
        const TiXmlElement* above = s > 0 ? right : left;
        Eigen::VectorXd upperBelow = upper, lowerAbove = lower;
        upperBelow[joint] = std::clamp(split, lower[joint], upper[joint]);
        lowerAbove[joint] = upperBelow[joint];
        const int l = node(below, lower, upperBelow);
        const int rr = node(above, lowerAbove, upper);
        PartitionCell& cell = p.nodes[size_t(index)];
        cell.axis = int(joint);
        cell.split = split;
        cell.left = l;
        cell.right = rr;
        return index;
    };
    node(rootElement, Eigen::Map<Eigen::VectorXd>(lo.data(), m), Eigen::Map<Eigen::VectorXd>(hi.data(), m));
    for (auto& cell : p.nodes)
        if (cell.axis >= 0) {  // inner cells: Kautham keeps no synergy there
            cell.mean = Eigen::VectorXd::Zero(m);
            cell.covariance = Eigen::MatrixXd::Zero(m, m);
            cell.sigma = Eigen::VectorXd::Zero(m);
            cell.vectors = Eigen::MatrixXd::Identity(m, m);
        }
    return p;
}

VelocityPartition readVelocityPartition(const std::string& path)
{
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension == ".xml" ? readKauthamSynergyTree(path) : readPartitionJson(path);
}

}  // namespace sinergia::synergy
