#pragma once

#include <ompl/geometric/planners/rrt/VFRRT.h>

namespace sinergia::planning {

/// OMPL's vector-field RRT (Ko et al. 2014) with the choice Kautham's FOSVFRRT adds ("Use
/// Original Extend (0/1)"). OMPL's extension always steps along the field-bent direction, so a
/// goal sample within reach is passed by and the goal is met only by chance (the tree ends
/// approximate on Kautham's artificialVFRRT demo in 14 of 20 seeds). With originalExtend
/// false, as Kautham's demos set it, a goal sample closer than the range is stepped to
/// exactly (its motion checked); every other sample extends as OMPL's does.
///
/// Two departures from OMPL's class, both for the registry's contract: the range left at 0
/// is chosen from the space's extent at setup, as for every RRT (OMPL's VFRRT starts from the
/// validity-checking resolution, 0.01); and the 1000 samples that estimate the field's mean
/// norm at each solve are not counted as iterations (a caller that runs the planner in slices
/// of iterations would otherwise never see it search).
class VectorFieldRRT final : public ompl::geometric::VFRRT {
public:
    VectorFieldRRT(const ompl::base::SpaceInformationPtr& si, VectorField field, double exploration, double initialLambda,
                   unsigned int updateFrequency, bool originalExtend);

    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;

private:
    bool m_originalExtend;
};

}  // namespace sinergia::planning
