#include "core/planning/planning_space.h"

#include "core/scene/scene.h"

namespace sinergia::planning {

JointSpace::JointSpace(const scene::Scene& scene) : m_lower(scene.lowerLimits()), m_upper(scene.upperLimits()) {}

}  // namespace sinergia::planning
