#include "python/py_scene.h"

#include "core/common/error.h"
#include "core/scene/scene_links.h"
#include "core/scene/scene_loader.h"
#include "python/py_convert.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <chrono>
#include <memory>

namespace sinergia::python {

PyScene::PyScene(const std::string& path)
    : m_scene(scene::loadScene(path)),
      m_world(m_scene),
      m_context(m_world),
      m_planners(planning::PlannerRegistry::withOmplPlanners())
{
}

void PyScene::checkRows(const double* q, long long n, bool* out)
{
    const int dof = m_scene->dofCount();
    Eigen::VectorXd row(dof);
    std::lock_guard<std::mutex> lock(m_mutex);
    for (long long i = 0; i < n; ++i) {
        row = Eigen::Map<const Eigen::VectorXd>(q + i * dof, dof);
        out[i] = m_context.inCollision(row);
    }
}

collision::DistanceReport PyScene::distance(const Eigen::VectorXd& q)
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_context.minimumDistance(q);
}

collision::CollisionReport PyScene::check(const Eigen::VectorXd& q)
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_context.check(q);
}

const synergy::VelocityPartition* PyScene::freePartition()
{
    std::call_once(m_partitionRead, [this] {
        if (!m_scene->velocityPartitionPath().empty()) m_partition = synergy::readVelocityPartition(m_scene->velocityPartitionPath());
    });
    return m_partition ? &*m_partition : nullptr;
}

namespace {

/// in_collision: one bool for a (dof,) vector, a bool array for (n, dof) rows.
py::object inCollision(PyScene& self, const py::handle& q)
{
    const RowArray rows = configurationRows(q, self.scene().dofCount(), "q");
    const long long n = rows.ndim() == 1 ? 1 : rows.shape(0);
    py::array_t<bool> out(static_cast<py::ssize_t>(n));
    bool* result = out.mutable_data();
    {
        py::gil_scoped_release release;
        self.checkRows(rows.data(), n, result);
    }
    if (rows.ndim() == 1) return py::bool_(result[0]);
    return std::move(out);
}

/// The same checks as in_collision, timed in C++ around the loop alone [s].
double checkBatchSeconds(PyScene& self, const py::handle& q)
{
    const RowArray rows = configurationRows(q, self.scene().dofCount(), "q");
    const long long n = rows.ndim() == 1 ? 1 : rows.shape(0);
    auto out = std::make_unique<bool[]>(static_cast<size_t>(n));
    py::gil_scoped_release release;
    const auto begin = std::chrono::steady_clock::now();
    self.checkRows(rows.data(), n, out.get());
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
}

py::dict configurationsDict(const scene::Scene& scene)
{
    py::dict dict;
    for (const auto& [name, q] : scene.namedConfigurations()) dict[py::str(name)] = py::array_t<double>(q.size(), q.data());
    return dict;
}

Eigen::Isometry3d poseArg(const py::handle& value)
{
    const RowArray array = realArray(value, "pose");
    if (!array || array.ndim() != 2 || array.shape(0) != 4 || array.shape(1) != 4)
        throw InputError("", 0, "pose", "expected a 4x4 homogeneous matrix");
    Eigen::Matrix4d m = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(array.data());
    if (!m.allFinite()) throw InputError("", 0, "pose", "values must be finite");
    if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9)
        throw InputError("", 0, "pose", "the last row of a homogeneous matrix is [0, 0, 0, 1] (a transposed pose?)");
    const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
    if (!(r.transpose() * r).isApprox(Eigen::Matrix3d::Identity(), 1e-6) || r.determinant() < 0)
        throw InputError("", 0, "pose", "the rotation is not orthonormal");
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = r;
    pose.translation() = m.topRightCorner<3, 1>();
    return pose;
}

}  // namespace

py::class_<PyScene> bindScene(py::module_& m)
{
    py::class_<PyScene> cls(m, "Scene", "A scene (YAML, a bare URDF or a Kautham problem) with its collision world; see load_scene.");
    m.def("load_scene", [](const py::handle& path) { return std::make_unique<PyScene>(pathArg(path, "path")); }, py::arg("path"),
          "Loads a YAML scene, a bare URDF (that robot at the origin, its zero configuration named 'zero') or a Kautham\n"
          "problem (.xml; its robots, obstacles, controls and queries, as sinergia-cli reads it).\n"
          "Raises InputError naming the file, line and field.");
    cls.def_property_readonly("name", [](const PyScene& s) { return s.scene().name(); }, "The scene's name.")
        .def_property_readonly("path", [](const PyScene& s) { return s.scene().sourcePath(); }, "The file it was loaded from.")
        .def_property_readonly("dof", [](const PyScene& s) { return s.scene().dofCount(); }, "The number of joints planned (all robots').")
        .def_property_readonly("joint_names", [](const PyScene& s) { return s.scene().jointNames(); },
                               "Joint names qualified by robot ('left/shoulder_pan_joint').")
        .def_property_readonly("lower", [](const PyScene& s) { return Eigen::VectorXd(s.scene().lowerLimits()); }, "[rad or m]")
        .def_property_readonly("upper", [](const PyScene& s) { return Eigen::VectorXd(s.scene().upperLimits()); }, "[rad or m]")
        .def_property_readonly("velocity_limits", [](const PyScene& s) { return Eigen::VectorXd(s.scene().velocityLimits()); },
                               "[rad/s or m/s] per joint")
        .def_property_readonly("motion_resolution", [](const PyScene& s) { return s.scene().motionResolution(); }, "[rad]")
        .def_property_readonly("configurations", [](const PyScene& s) { return configurationsDict(s.scene()); },
                               "Named configurations: name -> (dof,) array, in file order.")
        .def_property_readonly("robots", [](const PyScene& s) {
            std::vector<std::string> names;
            for (const auto& r : s.scene().robots()) names.push_back(r.name);
            return names;
        }, "The robots' names, in joint order.")
        .def_property_readonly("tasks", [](const PyScene& s) {
            std::vector<std::string> names;
            for (const auto& t : s.scene().tasks()) names.push_back(t.name);
            return names;
        }, "The scene's tasks (plan_task, demonstrate).")
        .def("configuration", [](const PyScene& s, const py::handle& q) { return configurationArg(s.scene(), q, "q"); },
             py::arg("q"), "A configuration from a name, 'v1,...,vn' text or an array.")
        .def("within_limits", [](const PyScene& s, const py::handle& q) { return s.scene().withinLimits(configurationArg(s.scene(), q, "q")); },
             py::arg("q"), "True when every joint of q is within its limits.")
        .def("in_collision", &inCollision, py::arg("q"),
             "Collision (limits not checked) of one (dof,) configuration -> bool, or of (n, dof) rows -> bool array.\n"
             "One collision context, the GIL released.")
        .def("_check_batch_cpp_seconds", &checkBatchSeconds, py::arg("q"),
             "The checks of in_collision(q), timed in C++ around the loop alone [s] (for bench/bench_python_batch.py).")
        .def("collisions", [](PyScene& s, const py::handle& q) {
            const Eigen::VectorXd v = configurationArg(s.scene(), q, "q");
            py::gil_scoped_release release;
            return s.check(v).pairs;
        }, py::arg("q"), "Every colliding pair of bodies at q, as (name, name).")
        .def("distance", [](PyScene& s, const py::handle& q) {
            const Eigen::VectorXd v = configurationArg(s.scene(), q, "q");
            py::gil_scoped_release release;
            return s.distance(v).distance;
        }, py::arg("q"), "Minimum distance over the checked pairs [m]; 0 in collision.")
        .def("closest_pair", [](PyScene& s, const py::handle& q) {
            const Eigen::VectorXd v = configurationArg(s.scene(), q, "q");
            const collision::DistanceReport r = s.distance(v);
            return std::make_pair(r.first, r.second);
        }, py::arg("q"), "The pair of bodies (name, name) at the minimum distance at q.")
        .def("fk", [](const PyScene& s, const py::handle& q, const std::string& link) {
            const scene::LinkRef ref = scene::findLink(s.scene(), link, "link");
            return Eigen::Matrix4d(scene::linkPose(s.scene(), configurationArg(s.scene(), q, "q"), ref).matrix());
        }, py::arg("q"), py::arg("link"), "World <- link (4x4) of 'robot/link' at q.")
        .def("ik", [](const PyScene& s, const std::string& link, const py::handle& pose, const py::object& reference) {
            const scene::LinkRef ref = scene::findLink(s.scene(), link, "link");
            const Eigen::VectorXd start =
                reference.is_none() ? scene::defaultIkReference(s.scene()) : configurationArg(s.scene(), reference, "reference");
            const scene::LinkIkSolutions ik = scene::solveLinkIk(s.scene(), ref, poseArg(pose), start);
            return py::make_tuple(rowsToArray(ik.configs, s.scene().dofCount()), ik.method);
        }, py::arg("link"), py::arg("pose"), py::arg("reference") = py::none(),
             "IK of 'robot/link' to a 4x4 world pose: (solutions as (k, dof), method). Every UR5 analytic solution\n"
             "('ur5-analytic'), else one damped-least-squares solution. The other joints keep `reference`\n"
             "(default: the first named configuration). Collisions are not checked: use in_collision.")
        .def("__repr__", [](const PyScene& s) {
            return "<sinergia.Scene '" + s.scene().name() + "' dof=" + std::to_string(s.scene().dofCount()) + ">";
        });
    return cls;
}

}  // namespace sinergia::python
