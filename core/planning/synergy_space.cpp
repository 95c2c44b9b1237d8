#include "core/planning/synergy_space.h"

#include "core/common/error.h"
#include "core/scene/scene.h"

namespace sinergia::planning {

SynergySpace::SynergySpace(const scene::Scene& scene, const synergy::SynergyBasis& basis, int q) : m_box(basis, q)
{
    if (basis.jointNames != scene.jointNames())
        throw InputError("", 0, "basis", "the basis's joints are not the scene's (" + std::to_string(basis.dimension()) +
                                             " vs " + std::to_string(scene.dofCount()) + ", or another order)");
    m_lower = Eigen::VectorXd::Constant(m_box.dimension(), -m_box.lambda());
    m_upper = Eigen::VectorXd::Constant(m_box.dimension(), m_box.lambda());
}

}  // namespace sinergia::planning
