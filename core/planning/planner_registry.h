#pragma once

#include <Eigen/Core>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ompl::base {
class Planner;
class SpaceInformation;
class State;
}  // namespace ompl::base

namespace sinergia::planning {

enum class ParamType { Real, Integer, Bool };
const char* paramTypeName(ParamType type);

/// A planner parameter, declared once so that every front end (CLI, GUI editor) sets it the
/// same way. The name is the planner's own parameter name (OMPL's ParamSet key).
struct ParamDecl {
    std::string name;
    ParamType type = ParamType::Real;
    double minimum = 0.0;
    double maximum = 1.0;
    double defaultValue = 0.0;
    std::string help;
    /// What the minimum means when it is not a value but a choice left to the planner ("auto":
    /// OMPL picks the value itself); empty when the minimum is an ordinary value.
    std::string minimumMeans = {};
    /// Taken by the factory when it builds the planner (PlannerContext::params), not set through
    /// OMPL's ParamSet (a value the OMPL planner has only as a constructor argument).
    bool atConstruction = false;
};

/// What a factory builds a planner with besides the space: the velocity-synergy vector field
/// over the space's coordinates (empty unless the planner follows one) and the resolved
/// parameters (for those a planner takes only at construction).
struct PlannerContext {
    std::function<Eigen::VectorXd(const ompl::base::State*)> field;
    const std::map<std::string, double>* params = nullptr;
};

/// A planner that the registry can build.
struct PlannerInfo {
    using Factory = std::function<std::shared_ptr<ompl::base::Planner>(
        const std::shared_ptr<ompl::base::SpaceInformation>&, const PlannerContext&)>;
    /// How the planner uses a velocity-synergy vector field (PlanRequest::synergyField):
    /// not at all, as the objective it minimises (the upstream criterion), or to steer its growth.
    enum class Field { None, Objective, Steering };
    std::string name;
    std::string description;
    std::vector<ParamDecl> params;
    Factory factory;
    Field field = Field::None;
};

/// A planner and its parameters checked against its declarations: what a run builds its
/// instances from (resolved once per run, however many instances it has).
struct ResolvedPlanner {
    const PlannerInfo* info = nullptr;
    std::map<std::string, double> params;  ///< every declared parameter, defaults filled in
};

/// Planners by name. Built in main() and passed to whoever plans; no global instance.
class PlannerRegistry {
public:
    /// A registry with the OMPL geometric planners Sinergia supports (RRTConnect, RRT,
    /// RRTstar, PRM, KPIECE1, BiTRRT, ...).
    static PlannerRegistry withOmplPlanners();

    /// @throws std::logic_error when the name is taken.
    void add(PlannerInfo info);
    const PlannerInfo* find(const std::string& name) const;
    std::vector<std::string> names() const;
    const std::vector<PlannerInfo>& planners() const { return m_planners; }

    /// Checks user-given parameter values (text, as from a command line) against the
    /// declarations of `planner` and returns them as numbers, defaults filled in.
    /// @throws InputError naming the parameter: unknown name, not a number of its type,
    ///         or outside its range.
    std::map<std::string, double> resolveParams(const std::string& planner,
                                                const std::map<std::string, std::string>& given) const;
    /// The planner and its resolved parameters. @throws InputError as resolveParams.
    ResolvedPlanner resolve(const std::string& planner, const std::map<std::string, std::string>& given) const;

private:
    std::vector<PlannerInfo> m_planners;
};

}  // namespace sinergia::planning
