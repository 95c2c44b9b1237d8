#include "core/interop/kautham_controls.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace sinergia::interop {

void writeKauthamControls(const std::string& file, const synergy::SynergyBasis& basis, const scene::Scene& scene)
{
    if (basis.jointNames != scene.jointNames())
        throw InputError("", 0, "basis", "the basis's joints are not the scene's (" + std::to_string(basis.dimension()) + " vs " +
                                             std::to_string(scene.dofCount()) + ", or another order)");
    // DOF names as Kautham's: the URDF's robot name / the joint's child link, or a base axis
    // (X, Y, Z) for the scene's base joints; in the scene's order
    // Kautham finds a robot by its URDF's name; robots of one URDF keep the scene's names
    auto robotName = [&](const scene::SceneRobot& robot) {
        const auto& urdfName = robot.model->name();
        const auto same = std::count_if(scene.robots().begin(), scene.robots().end(),
                                        [&](const scene::SceneRobot& r) { return r.model->name() == urdfName; });
        return urdfName.empty() || same > 1 ? robot.name : urdfName;
    };
    auto dofName = [&](const scene::SceneRobot& robot, const model::Joint& joint) {
        for (const auto& axis : robot.edits.baseJoints)
            if (axis.name == joint.name) return robotName(robot) + "/" + axis.name;
        return robotName(robot) + "/" + robot.model->links()[size_t(joint.childLink)].name;
    };
    std::vector<std::string> dofs;
    for (const auto& robot : scene.robots())
        for (int i = 0; i < robot.model->dofCount(); ++i) dofs.push_back(dofName(robot, robot.model->joints()[size_t(robot.model->dofJoint(i))]));
    const Eigen::VectorXd range = scene.upperLimits() - scene.lowerLimits();
    std::ostringstream xml;
    xml << std::setprecision(12);
    xml << "<?xml version=\"1.0\"?>\n<!-- Sinergia synergy basis '" << basis.name << "' (" << basis.samples << " samples, q = " << basis.q
        << ", lambda = " << basis.lambda << "): controls in [0, 1] span the box B_q -->\n<ControlSet>\n  <Offset>\n";
    for (size_t i = 0; i < dofs.size(); ++i)
        xml << "    <DOF name=\"" << dofs[i] << "\" value=\"" << (basis.mean[Eigen::Index(i)] - scene.lowerLimits()[Eigen::Index(i)]) / range[Eigen::Index(i)]
            << "\"/>\n";
    // the joints the scene locks: held at their values, as Kautham holds a DOF no control moves
    for (const auto& robot : scene.robots())
        for (const auto& [name, value] : robot.edits.locked) {
            const int j = robot.model->jointIndex(name);
            if (j < 0) continue;
            const auto& joint = robot.model->joints()[size_t(j)];
            const double span = joint.limits.upper - joint.limits.lower;
            xml << "    <DOF name=\"" << dofName(robot, joint) << "\" value=\"" << (span > 0.0 ? (value - joint.limits.lower) / span : 0.5)
                << "\"/>  <!-- locked at " << value << " -->\n";
        }
    xml << "  </Offset>\n";
    for (int j = 0; j < basis.q; ++j) {
        xml << "  <Control name=\"PMD" << j << "\" eigValue=\"" << 2.0 * basis.lambda * basis.sigma[j] << "\">\n";
        for (size_t i = 0; i < dofs.size(); ++i)
            xml << "    <DOF name=\"" << dofs[i] << "\" value=\"" << basis.vectors(Eigen::Index(i), j) / range[Eigen::Index(i)] << "\"/>\n";
        xml << "  </Control>\n";
    }
    xml << "</ControlSet>\n";
    writeFileAtomically(file, xml.str());
}

}  // namespace sinergia::interop
