#include "core/interop/kautham_synergy_tree.h"

#include "core/common/atomic_file.h"

#include <functional>
#include <sstream>

namespace sinergia::interop {

void writeKauthamSynergyTree(const std::string& path, const synergy::VelocityPartition& partition, const Eigen::VectorXd& positionMean,
                             const Eigen::MatrixXd& positionVectors, const Eigen::VectorXd& positionSigma)
{
    std::ostringstream xml;
    xml << "<?xml version=\"1.0\"?>\n<!-- Sinergia: position synergies and the velocity k-d tree of control sets -->\n";
    xml << "<SynergyTree>\n";
    auto controlSet = [&](const std::string& indent, const Eigen::VectorXd& offset, const Eigen::MatrixXd& vectors,
                          const Eigen::VectorXd& sigma) {
        xml << indent << "<ControlSet>\n" << indent << "  <Offset>\n";
        for (size_t j = 0; j < partition.jointNames.size(); ++j)
            xml << indent << "    <DOF name=\"" << partition.jointNames[j] << "\" value=\"" << offset[Eigen::Index(j)] << "\"/>\n";
        xml << indent << "  </Offset>\n";
        for (Eigen::Index k = 0; k < vectors.cols(); ++k) {
            xml << indent << "  <Control name=\"PMD" << k << "\" eigValue=\"" << sigma[k] << "\">\n";
            for (size_t j = 0; j < partition.jointNames.size(); ++j)
                xml << indent << "    <DOF name=\"" << partition.jointNames[j] << "\" value=\"" << vectors(Eigen::Index(j), k) << "\"/>\n";
            xml << indent << "  </Control>\n";
        }
        xml << indent << "</ControlSet>\n";
    };
    xml << "  <Position>\n";
    controlSet("    ", positionMean, positionVectors, positionSigma);
    xml << "  </Position>\n  <Velocity>\n";
    std::function<void(int, const std::string&)> node = [&](int i, const std::string& indent) {
        const auto& c = partition.nodes[size_t(i)];
        if (c.axis < 0) {
            xml << indent << "<Leaf samples=\"" << c.samples << "\">\n";
            controlSet(indent + "  ", c.mean, c.vectors, c.sigma);
            xml << indent << "</Leaf>\n";
            return;
        }
        xml << indent << "<Node dof=\"" << partition.jointNames[size_t(c.axis)] << "\" split=\"" << c.split << "\">\n";
        node(c.left, indent + "  ");
        node(c.right, indent + "  ");
        xml << indent << "</Node>\n";
    };
    node(0, "    ");
    xml << "  </Velocity>\n</SynergyTree>\n";
    writeFileAtomically(path, xml.str());
}

}  // namespace sinergia::interop
