#include "core/common/error.h"
#include "core/common/input_limits.h"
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

#include <limits>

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
    // the arrays are read-only: a basis is what its PCA gave (or its file held), so that every
    // use of it (likeness, planning, save) can rely on its sizes; q and lam are set with checks
    py::class_<SynergyBasis>(m, "Basis",
                             "A synergy basis S = (mu, [sigma_1 u_1 ... sigma_m u_m]) (seed 001, §III-A), from synergy_basis or\n"
                             "load_basis. Its arrays are read-only; q, lam and name may be set.")
        .def_readonly("joint_names", &SynergyBasis::jointNames, "The m joints, in the order of mean and vectors' rows.")
        .def_readonly("mean", &SynergyBasis::mean, "mu (m,) [rad]")
        .def_readonly("sigma", &SynergyBasis::sigma, "standard deviations along the PMDs, descending (m,) [rad]")
        .def_readonly("vectors", &SynergyBasis::vectors, "(m, m): column j is the unit PMD u_j")
        .def_readonly("variance_fraction", &SynergyBasis::varianceFraction, "sigma_j^2 / sum sigma_k^2 (m,)")
        .def_readonly("samples", &SynergyBasis::samples, "The number of samples of the PCA.")
        .def_readonly("alpha", &SynergyBasis::alpha, "1 - alpha: the confidence of the box lambda")
        .def_readonly("beta", &SynergyBasis::beta, "1 - beta: the variance share that sets q")
        .def_property("q", [](const SynergyBasis& b) { return b.q; },
                      [](SynergyBasis& b, const py::handle& q) { b.q = int(integerArg(q, 1, b.dimension(), "q")); },
                      "PMDs kept, in [1, m]")
        .def_property("lam", [](const SynergyBasis& b) { return b.lambda; },
                      [](SynergyBasis& b, const py::handle& lam) { b.lambda = numberArg(realArg(lam, "lam"), 1e-9, 100.0, "lam"); },
                      "The box half-side in units of sigma (lambda), in (0, 100]")
        .def_readonly("data_hash", &SynergyBasis::dataHash, "A hash of the samples (empty when unknown).")
        .def_readwrite("name", &SynergyBasis::name, "The basis's name (its task's).")
        .def_property_readonly("dimension", &SynergyBasis::dimension, "m, the number of joints")
        .def_property_readonly("covariance", &SynergyBasis::covariance, "The (m, m) covariance the basis spans.")
        .def_property_readonly("total_variance", &SynergyBasis::totalVariance, "sum sigma_j^2 [rad^2]")
        .def("save", [](const SynergyBasis& b, const py::handle& path) { synergy::writeBasisJson(pathArg(path, "path"), b); }, py::arg("path"),
             "Writes the basis file (JSON, atomically), as sinergia-cli synergies compute does.")
        .def("__repr__", [](const SynergyBasis& b) {
            return "<sinergia.Basis '" + b.name + "' m=" + std::to_string(b.dimension()) + " q=" + std::to_string(b.q) +
                   " samples=" + std::to_string(b.samples) + ">";
        });

    m.def("synergy_basis", [](const py::handle& samples, const py::object& jointNames, const py::handle& alphaArg, const py::handle& betaArg,
                              const std::string& name) {
        const double alpha = realArg(alphaArg, "alpha"), beta = realArg(betaArg, "beta");
        const RowArray rows = realArray(samples, "samples");
        if (!rows || rows.ndim() != 2) throw InputError("", 0, "samples", "expected an (n, m) array");
        if (rows.shape(0) < 2) throw InputError("", 0, "samples", "a synergy basis needs at least 2 samples, got " + std::to_string(rows.shape(0)));
        if (rows.shape(1) < 1 || rows.shape(1) > limits::kMaxJoints)
            throw InputError("", 0, "samples", "expected 1 to " + std::to_string(limits::kMaxJoints) + " columns (joints), got " +
                                                   std::to_string(rows.shape(1)));
        synergy::JointTable table;
        table.samples = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            rows.data(), rows.shape(0), rows.shape(1));
        if (!table.samples.allFinite() || table.samples.cwiseAbs().maxCoeff() > limits::kMaxCoordinate)
            throw InputError("", 0, "samples", "values must be finite and within +-1e6");
        if (jointNames.is_none())
            for (py::ssize_t j = 0; j < rows.shape(1); ++j) table.jointNames.push_back("q" + std::to_string(j));
        else if (py::isinstance<py::str>(jointNames) || !py::isinstance<py::sequence>(jointNames))
            throw typeError("joint_names", "a list of names", jointNames);
        else
            for (const auto& item : jointNames) table.jointNames.push_back(textArg(item, "joint_names"));
        if (static_cast<py::ssize_t>(table.jointNames.size()) != rows.shape(1))
            throw InputError("", 0, "joint_names", "expected " + std::to_string(rows.shape(1)) + " names");
        // as the basis file's reader will ask of them
        for (size_t j = 0; j < table.jointNames.size(); ++j) {
            if (table.jointNames[j].empty()) throw InputError("", 0, "joint_names", "name " + std::to_string(j) + " is empty");
            for (size_t k = 0; k < j; ++k)
                if (table.jointNames[k] == table.jointNames[j])
                    throw InputError("", 0, "joint_names", "'" + table.jointNames[j] + "' is given twice");
        }
        SynergyBasis basis;
        {
            py::gil_scoped_release release;
            basis = synergy::computeSynergyBasis(table, alpha, beta);
        }
        basis.name = name;
        return basis;
    }, py::arg("samples"), py::arg("joint_names") = py::none(), py::arg("alpha") = 0.05, py::arg("beta") = 0.05,
          py::arg("name") = "",
          "PCA of (n, m) joint samples [rad] (seed 001, §III-A): sample covariance, PMDs by descending sigma,\n"
          "q PMDs until 1 - beta of the variance, box lambda for confidence 1 - alpha. joint_names: m names\n"
          "(default q0, q1, ...).");
    m.def("load_basis", [](const py::handle& path) { return synergy::readBasisJson(pathArg(path, "path")); }, py::arg("path"), "Reads a basis file (sinergia-cli synergies compute).");

    auto likenessOptions = [](const py::handle& floor) {
        synergy::LikenessOptions options;
        options.varianceFloor = numberArg(realArg(floor, "variance_floor"), 0.0, 1.0, "variance_floor");
        return options;
    };
    m.def("likeness", [likenessOptions](const std::vector<SynergyBasis>& bases, const py::handle& floor) {
        return synergy::likenessMatrix(bases, basisNames(bases), likenessOptions(floor)).values;
    }, py::arg("bases"), py::arg("variance_floor") = 1e-8,
          "Likeness L of every pair of bases (seed 001, eqs. (2)-(5)): symmetric, ones on the diagonal.\n"
          "variance_floor [rad^2] in [0, 1]: every variance raised to at least it (as sinergia-cli likeness --variance-floor).");
    m.def("likeness", [likenessOptions](const SynergyBasis& a, const SynergyBasis& b, const py::handle& floor) {
        return synergy::likeness(a, b, likenessOptions(floor));
    }, py::arg("a"), py::arg("b"), py::arg("variance_floor") = 1e-8, "L(a, b) in (0, 1].");

    auto taskMap = [](const synergy::LikenessMatrix& matrix, const py::handle& dims, const std::string& origin, const py::handle& threshold) {
        return taskMapDict(synergy::computeTaskMap(matrix, int(integerArg(dims, 1, 3, "dims")), origin,
                                                   numberArg(realArg(threshold, "family_threshold"), 0.0, 1.0, "family_threshold")));
    };
    auto matrixMap = [taskMap](const py::handle& likeness, const std::vector<std::string>& tasks, const py::handle& dims,
                               const std::string& origin, const py::handle& threshold) {
        const RowArray rows = realArray(likeness, "likeness");
        if (!rows || rows.ndim() != 2) throw InputError("", 0, "likeness", "expected an (n, n) array");
        synergy::LikenessMatrix matrix;
        matrix.tasks = tasks;
        matrix.values = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(rows.data(), rows.shape(0),
                                                                                                                rows.shape(1));
        synergy::checkLikenessMatrix(matrix, "");
        return taskMap(matrix, dims, origin, threshold);
    };
    const char* const matrixHelp =
        "The task map of a likeness matrix (n, n) of the n tasks named, as sinergia-cli taskmap reads it: values in\n"
        "[0, 1], ones on the diagonal, symmetric.";
    // a numpy array is a likeness matrix, whatever its size (an empty one is not an empty list of bases)
    m.def("task_map", [matrixMap](const py::array& likeness, const std::vector<std::string>& tasks, const py::handle& dims,
                                  const std::string& origin, const py::handle& threshold) { return matrixMap(likeness, tasks, dims, origin, threshold); },
          py::arg("likeness"), py::arg("tasks"), py::arg("dims") = 3, py::arg("origin") = "", py::arg("family_threshold") = 0.5, matrixHelp);
    m.def("task_map", [taskMap](const std::vector<SynergyBasis>& bases, const py::handle& dims, const std::string& origin, const py::handle& threshold) {
        return taskMap(synergy::likenessMatrix(bases, basisNames(bases)), dims, origin, threshold);
    }, py::arg("bases"), py::arg("dims") = 3, py::arg("origin") = "", py::arg("family_threshold") = 0.5,
          "The task map of bases (seed 001, §VI-A): points whose distances approximate D = 1 - L, families.\n"
          "dims 1 to 3; origin: the task at the map's origin (default the first); family_threshold in [0, 1].");
    m.def("task_map", matrixMap, py::arg("likeness"), py::arg("tasks"), py::arg("dims") = 3, py::arg("origin") = "",
          py::arg("family_threshold") = 0.5, matrixHelp);

    py::class_<synergy::VelocityPartition>(m, "VelocityPartition", "Velocity synergies in a k-d partition (seed 000).")
        .def_readonly("joint_names", &synergy::VelocityPartition::jointNames, "The joints the partition's cells split.")
        .def_readonly("min_samples", &synergy::VelocityPartition::minSamples, "The fewest samples a cell was split to.")
        .def_property_readonly("cells", [](const synergy::VelocityPartition& p) { return p.leaves().size(); }, "The number of leaves.")
        .def("locate", [](const synergy::VelocityPartition& p, const py::handle& q) {
            return p.locate(vectorArg(q, Eigen::Index(p.jointNames.size()), "q"));
        }, py::arg("q"), "The leaf (node index) whose box holds q, a configuration of the partition's joints.");
    m.def("load_partition", [](const py::handle& path) { return synergy::readVelocityPartition(pathArg(path, "path")); }, py::arg("path"),
          "Reads a velocity partition (sinergia-cli synergies velocity).");
    m.def("human_likeness", [](const synergy::VelocityPartition& partition, const py::handle& path) {
        const auto waypoints = waypointsArg(path, static_cast<int>(partition.jointNames.size()));
        if (waypoints.size() < 2) throw InputError("", 0, "path", "a human-likeness index needs at least 2 waypoints");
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
            throw InputError("", 0, "node", "no node " + std::to_string(node) + " (the partition has " + std::to_string(p.nodes.size()) + ")");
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
        .def("polar", [](const SectorPartition& p, const py::handle& xArg, const py::handle& yArg) {
            const double x = numberArg(realArg(xArg, "x"), -limits::kMaxCoordinate, limits::kMaxCoordinate, "x");
            const double y = numberArg(realArg(yArg, "y"), -limits::kMaxCoordinate, limits::kMaxCoordinate, "y");
            double rho = 0.0, phi = 0.0;
            p.frame.polar(x, y, rho, phi);
            return py::make_tuple(rho, phi);
        }, py::arg("x"), py::arg("y"), "(rho [m], phi [rad]) of a floor point in the partition's frame.")
        .def("locate", [](const SectorPartition& p, const py::handle& rho, const py::handle& phi) {
            return p.locate(numberArg(realArg(rho, "rho"), 0.0, limits::kMaxCoordinate, "rho"),
                            numberArg(realArg(phi, "phi"), -limits::kMaxCoordinate, limits::kMaxCoordinate, "phi"));
        }, py::arg("rho"), py::arg("phi"),
             "The sector (node index) holding (rho, phi); outside the root, the nearest.")
        .def("sector", [nodeOf](const SectorPartition& p, const py::handle& node) {
            const synergy::Sector& s = nodeOf(p, int(integerArg(node, 0, std::numeric_limits<int>::max(), "node")));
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
    m.def("load_sectors", [](const py::handle& path) { return synergy::readSectorPartitionJson(pathArg(path, "path")); }, py::arg("path"),
          "Reads an annular-sector partition (sinergia-cli base partition, or reproduce --study mobile-base).");
}

}  // namespace sinergia::python
