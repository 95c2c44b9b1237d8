#include "core/common/error.h"
#include "core/synergy/human_likeness.h"
#include "core/synergy/likeness.h"
#include "core/synergy/sector_partition.h"
#include "core/synergy/synergy_basis.h"
#include "core/synergy/task_map.h"
#include "core/synergy/velocity_partition.h"
#include "python/py_convert.h"
#include "python/py_scene.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace sinergia::python {
namespace {

using synergy::SynergyBasis;

/// Rows of a path as waypoints, each of `cols` values.
std::vector<Eigen::VectorXd> waypointsArg(const py::handle& path, int cols)
{
    const RowArray rows = configurationRows(path, cols, "path");
    if (rows.ndim() != 2) throw InputError("", 0, "path", "expected (k, " + std::to_string(cols) + ") waypoints");
    std::vector<Eigen::VectorXd> waypoints;
    for (py::ssize_t i = 0; i < rows.shape(0); ++i) waypoints.emplace_back(Eigen::Map<const Eigen::VectorXd>(rows.data(i, 0), cols));
    return waypoints;
}

/// The bases' names, or task0, task1, ... for those without.
std::vector<std::string> basisNames(const std::vector<SynergyBasis>& bases)
{
    std::vector<std::string> names;
    for (size_t i = 0; i < bases.size(); ++i) names.push_back(bases[i].name.empty() ? "task" + std::to_string(i) : bases[i].name);
    return names;
}

py::dict taskMapDict(const synergy::TaskMap& map)
{
    py::dict d;
    d["tasks"] = map.tasks;
    d["points"] = map.points;
    d["points2d"] = map.points2d;
    d["origin"] = map.origin;
    d["max_relative_error"] = map.maxRelativeError;
    d["mds_max_relative_error"] = map.mdsMaxRelativeError;
    d["plane_distances"] = map.planeDistances;
    d["families"] = map.families;
    d["family_threshold"] = map.familyThreshold;
    return d;
}

}  // namespace

py::dict humanLikenessDict(const synergy::HumanLikeness& h)
{
    py::dict d;
    d["index"] = h.index;
    d["length"] = h.length;
    d["zero_length_steps"] = h.zeroLengthSteps;
    Eigen::MatrixXd segments(static_cast<Eigen::Index>(h.segments.size()), 3);
    for (size_t i = 0; i < h.segments.size(); ++i)
        segments.row(static_cast<Eigen::Index>(i)) << h.segments[i].segment, h.segments[i].length, h.segments[i].eta;
    d["segments"] = segments;
    return d;
}

void bindSynergy(py::module_& m)
{
    py::class_<SynergyBasis>(m, "Basis", "A synergy basis S = (mu, [sigma_1 u_1 ... sigma_m u_m]) (seed 001, §III-A).")
        .def(py::init<>())
        .def_readwrite("joint_names", &SynergyBasis::jointNames)
        .def_readwrite("mean", &SynergyBasis::mean, "mu [rad]")
        .def_readwrite("sigma", &SynergyBasis::sigma, "standard deviations along the PMDs, descending [rad]")
        .def_readwrite("vectors", &SynergyBasis::vectors, "column j is the unit PMD u_j")
        .def_readwrite("variance_fraction", &SynergyBasis::varianceFraction)
        .def_readwrite("samples", &SynergyBasis::samples)
        .def_readwrite("alpha", &SynergyBasis::alpha)
        .def_readwrite("beta", &SynergyBasis::beta)
        .def_readwrite("q", &SynergyBasis::q, "PMDs kept")
        .def_readwrite("lam", &SynergyBasis::lambda, "box half-side in units of sigma (lambda)")
        .def_readwrite("data_hash", &SynergyBasis::dataHash)
        .def_readwrite("name", &SynergyBasis::name)
        .def_property_readonly("dimension", &SynergyBasis::dimension)
        .def_property_readonly("covariance", &SynergyBasis::covariance)
        .def_property_readonly("total_variance", &SynergyBasis::totalVariance)
        .def("save", [](const SynergyBasis& b, const std::string& path) { synergy::writeBasisJson(path, b); }, py::arg("path"),
             "Writes the basis file (JSON, atomically), as sinergia-cli synergies compute does.")
        .def("__repr__", [](const SynergyBasis& b) {
            return "<sinergia.Basis '" + b.name + "' m=" + std::to_string(b.dimension()) + " q=" + std::to_string(b.q) +
                   " samples=" + std::to_string(b.samples) + ">";
        });

    m.def("synergy_basis", [](const py::handle& samples, const py::object& jointNames, double alpha, double beta, const std::string& name) {
        const RowArray rows = RowArray::ensure(samples);
        if (!rows || rows.ndim() != 2) throw InputError("", 0, "samples", "expected an (n, m) array");
        synergy::JointTable table;
        table.samples = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            rows.data(), rows.shape(0), rows.shape(1));
        if (!table.samples.allFinite()) throw InputError("", 0, "samples", "values must be finite");
        if (jointNames.is_none())
            for (py::ssize_t j = 0; j < rows.shape(1); ++j) table.jointNames.push_back("q" + std::to_string(j));
        else table.jointNames = jointNames.cast<std::vector<std::string>>();
        if (static_cast<py::ssize_t>(table.jointNames.size()) != rows.shape(1))
            throw InputError("", 0, "joint_names", "expected " + std::to_string(rows.shape(1)) + " names");
        SynergyBasis basis = synergy::computeSynergyBasis(table, alpha, beta);
        basis.name = name;
        return basis;
    }, py::arg("samples"), py::arg("joint_names") = py::none(), py::arg("alpha") = 0.05, py::arg("beta") = 0.05,
          py::arg("name") = "",
          "PCA of (n, m) joint samples [rad] (seed 001, §III-A): sample covariance, PMDs by descending sigma,\n"
          "q PMDs until 1 - beta of the variance, box lambda for confidence 1 - alpha.");
    m.def("load_basis", &synergy::readBasisJson, py::arg("path"), "Reads a basis file (sinergia-cli synergies compute).");

    m.def("likeness", [](const std::vector<SynergyBasis>& bases, double floor) {
        synergy::LikenessOptions options;
        options.varianceFloor = floor;
        return synergy::likenessMatrix(bases, basisNames(bases), options).values;
    }, py::arg("bases"), py::arg("variance_floor") = 1e-8,
          "Likeness L of every pair of bases (seed 001, eqs. (2)-(5)): symmetric, ones on the diagonal.");
    m.def("likeness", [](const SynergyBasis& a, const SynergyBasis& b, double floor) {
        synergy::LikenessOptions options;
        options.varianceFloor = floor;
        return synergy::likeness(a, b, options);
    }, py::arg("a"), py::arg("b"), py::arg("variance_floor") = 1e-8, "L(a, b) in (0, 1].");

    m.def("task_map", [](const std::vector<SynergyBasis>& bases, int dims, const std::string& origin, double threshold) {
        return taskMapDict(synergy::computeTaskMap(synergy::likenessMatrix(bases, basisNames(bases)), dims, origin, threshold));
    }, py::arg("bases"), py::arg("dims") = 3, py::arg("origin") = "", py::arg("family_threshold") = 0.5,
          "The task map of bases (seed 001, §VI-A): points whose distances approximate D = 1 - L, families.");
    m.def("task_map", [](const Eigen::MatrixXd& likeness, const std::vector<std::string>& tasks, int dims, const std::string& origin,
                         double threshold) {
        synergy::LikenessMatrix matrix;
        matrix.tasks = tasks;
        matrix.values = likeness;
        if (likeness.rows() != likeness.cols() || static_cast<size_t>(likeness.rows()) != tasks.size())
            throw InputError("", 0, "likeness", "expected a square matrix with one row per task");
        return taskMapDict(synergy::computeTaskMap(matrix, dims, origin, threshold));
    }, py::arg("likeness"), py::arg("tasks"), py::arg("dims") = 3, py::arg("origin") = "", py::arg("family_threshold") = 0.5);

    py::class_<synergy::VelocityPartition>(m, "VelocityPartition", "Velocity synergies in a k-d partition (seed 000).")
        .def_readonly("joint_names", &synergy::VelocityPartition::jointNames)
        .def_readonly("min_samples", &synergy::VelocityPartition::minSamples)
        .def_property_readonly("cells", [](const synergy::VelocityPartition& p) { return p.leaves().size(); })
        .def("locate", &synergy::VelocityPartition::locate, py::arg("q"), "The leaf (node index) whose box holds q.");
    m.def("load_partition", &synergy::readVelocityPartition, py::arg("path"),
          "Reads a velocity partition (sinergia-cli synergies velocity).");
    m.def("human_likeness", [](const synergy::VelocityPartition& partition, const py::handle& path) {
        const auto waypoints = waypointsArg(path, static_cast<int>(partition.jointNames.size()));
        synergy::HumanLikeness h;
        {
            py::gil_scoped_release release;
            h = synergy::humanLikeness(partition, waypoints, partition.jointNames);
        }
        return humanLikenessDict(h);
    }, py::arg("partition"), py::arg("path"),
          "Q_P of a (k, m) path in the partition's joints (seed 000): index, length, per-segment (segment, length, eta).");

    using synergy::SectorPartition;
    auto nodeOf = [](const SectorPartition& p, int node) -> const synergy::Sector& {
        if (node < 0 || node >= int(p.nodes.size()))
            throw InputError("", 0, "sector", "no node " + std::to_string(node) + " (the partition has " + std::to_string(p.nodes.size()) + ")");
        return p.nodes[size_t(node)];
    };
    py::class_<SectorPartition>(m, "SectorPartition",
                                "A mobile base's annular-sector partition (seed 000): each sector's arm synergies (sinergia-cli base partition).")
        .def_readonly("joint_names", &SectorPartition::jointNames, "The arm joints of the sectors' bases.")
        .def_readonly("base_joints", &SectorPartition::baseJoints, "The base's x, y and yaw joints.")
        .def_readonly("samples", &SectorPartition::samples, "Samples in the root sector.")
        .def_property_readonly("leaves", &SectorPartition::leaves, "The sectors' node indices.")
        .def_property_readonly("pca", [](const SectorPartition& p) { return std::string(synergy::sectorPcaName(p.pca())); },
                               "What the base-and-arms bases hold: 'arms', 'position+arms' or 'base+arms'.")
        .def_property_readonly("has_points", &SectorPartition::hasCoupledPoints,
                               "True when the sectors keep their demonstrated points (the 'demonstrations' draw).")
        .def("polar", [](const SectorPartition& p, double x, double y) {
            double rho = 0.0, phi = 0.0;
            p.frame.polar(x, y, rho, phi);
            return py::make_tuple(rho, phi);
        }, py::arg("x"), py::arg("y"), "(rho [m], phi [rad]) of a floor point in the partition's frame.")
        .def("locate", &SectorPartition::locate, py::arg("rho"), py::arg("phi"),
             "The sector (node index) holding (rho, phi); outside the root, the nearest.")
        .def("sector", [nodeOf](const SectorPartition& p, int node) {
            const synergy::Sector& s = nodeOf(p, node);
            py::dict d;
            d["rho"] = py::make_tuple(s.rho0, s.rho1);
            d["phi"] = py::make_tuple(s.phi0, s.phi1);
            d["samples"] = s.samples;
            d["leaf"] = s.axis < 0;
            d["p"] = s.basis.q;
            d["basis"] = s.basis;
            d["coupled_basis"] = s.coupled.dimension() > 0 ? py::cast(s.coupled) : py::object(py::none());
            d["points"] = Eigen::MatrixXd(s.coupledPoints);
            return d;
        }, py::arg("node"),
             "One node: rho and phi bounds, samples, leaf, p and its basis (the arms' B_p), the base-and-arms basis (or\n"
             "None) and its demonstrated points (rows, units of sigma).")
        .def("neighbours", [](const SectorPartition& p) {
            py::list out;
            for (const auto& n : p.neighbours()) out.append(py::make_tuple(n.a, n.b, n.likeness));
            return out;
        }, "(a, b, L) for every two sectors that share boundary.")
        .def("__repr__", [](const SectorPartition& p) {
            return "<sinergia.SectorPartition " + std::to_string(p.leaves().size()) + " sectors, " + std::to_string(p.samples) + " samples>";
        });
    m.def("load_sectors", &synergy::readSectorPartitionJson, py::arg("path"),
          "Reads an annular-sector partition (sinergia-cli base partition, or reproduce --study mobile-base).");
}

}  // namespace sinergia::python
