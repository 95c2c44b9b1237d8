#pragma once

#include <ompl/geometric/planners/rrt/VFRRT.h>

namespace sinergia::planning {

/// OMPL's vector-field RRT (Ko et al. 2014) with the choice Kautham's FOSVFRRT adds ("Use
/// Original Extend (0/1)"). OMPL's extension always steps along the field-bent direction, so a
/// goal sample within reach is passed by and the goal is met only by chance (the tree ends
/// approximate on Kautham's artificialVFRRT demo in 14 of 20 seeds). With originalExtend
/// false, as Kautham's demos set it, a goal sample closer than the range is stepped to
/// exactly (its motion checked) and every other sample extends as OMPL does.
class VectorFieldRRT final : public ompl::geometric::VFRRT {
public:
    VectorFieldRRT(const ompl::base::SpaceInformationPtr& si, VectorField field, double exploration, double initialLambda,
                   unsigned int updateFrequency, bool originalExtend);

    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;

private:
    bool m_originalExtend;
};

}  // namespace sinergia::planning
