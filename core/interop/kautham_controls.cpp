#include "core/interop/kautham_controls.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"

#include <iomanip>
#include <sstream>

namespace sinergia::interop {

void writeKauthamControls(const std::string& file, const synergy::SynergyBasis& basis, const scene::Scene& scene)
{
    if (basis.jointNames != scene.jointNames())
        throw InputError("", 0, "basis", "the basis's joints are not the scene's (" + std::to_string(basis.dimension()) + " vs " +
                                             std::to_string(scene.dofCount()) + ", or another order)");
    // DOF names: robot/child-link of each joint, in the scene's order
    std::vector<std::string> dofs;
    for (const auto& robot : scene.robots())
        for (int i = 0; i < robot.model->dofCount(); ++i) {
            const auto& joint = robot.model->joints()[size_t(robot.model->dofJoint(i))];
            dofs.push_back(robot.name + "/" + robot.model->links()[size_t(joint.childLink)].name);
        }
    const Eigen::VectorXd range = scene.upperLimits() - scene.lowerLimits();
    std::ostringstream xml;
    xml << std::setprecision(12);
    xml << "<?xml version=\"1.0\"?>\n<!-- Sinergia synergy basis '" << basis.name << "' (" << basis.samples << " samples, q = " << basis.q
        << ", lambda = " << basis.lambda << "): controls in [0, 1] span the box B_q -->\n<ControlSet>\n  <Offset>\n";
    for (size_t i = 0; i < dofs.size(); ++i)
        xml << "    <DOF name=\"" << dofs[i] << "\" value=\"" << (basis.mean[Eigen::Index(i)] - scene.lowerLimits()[Eigen::Index(i)]) / range[Eigen::Index(i)]
            << "\"/>\n";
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
