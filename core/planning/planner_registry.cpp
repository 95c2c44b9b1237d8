#include "core/planning/planner_registry.h"

#include "core/common/error.h"
#include "core/planning/synergy_rrt_connect.h"
#include "core/planning/vector_field_rrt.h"

#include <ompl/base/spaces/RealVectorStateProjections.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/sbl/SBL.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace sinergia::planning {
namespace og = ompl::geometric;

const char* paramTypeName(ParamType type)
{
    switch (type) {
    case ParamType::Real: return "real";
    case ParamType::Integer: return "integer";
    case ParamType::Bool: return "bool";
    }
    return "unknown";
}

namespace {

// The extension range is in joint-space distance [rad]; 0 lets OMPL choose from the
// space's extent (20% of the maximum extent).
ParamDecl rangeParam()
{
    return {"range", ParamType::Real, 0.0, 100.0, 0.0,
            "longest tree extension [rad, Euclidean in joint space]; 0 = OMPL's default from the space extent", "auto"};
}

ParamDecl goalBiasParam(double value)
{
    return {"goal_bias", ParamType::Real, 0.0, 1.0, value, "probability of sampling the goal"};
}

/// RRT*'s parameters (RRTstar, FOSRRTstar).
std::vector<ParamDecl> rrtStarParams()
{
    return {rangeParam(), goalBiasParam(0.05),
            {"rewire_factor", ParamType::Real, 1.0, 10.0, 1.1, "scales the rewiring radius"},
            {"delay_collision_checking", ParamType::Bool, 0, 1, 1, "check collisions only for the best neighbour"}};
}

/// The transition test's parameters after `first` (TRRT, BiTRRT).
std::vector<ParamDecl> transitionParams(std::vector<ParamDecl> first)
{
    for (ParamDecl p : std::vector<ParamDecl>{
             {"temp_change_factor", ParamType::Real, 0.0, 1.0, 0.1, "how fast the temperature changes"},
             {"init_temperature", ParamType::Real, 1e-6, 1e6, 100.0, "initial temperature"},
             {"frontier_threshold", ParamType::Real, 0.0, 100.0, 0.0, "distance separating frontier and refinement nodes; 0 = default"},
             {"frontier_node_ratio", ParamType::Real, 0.0, 1.0, 0.1, "ratio of frontier to refinement nodes"},
             {"cost_threshold", ParamType::Real, 0.0, 1e300, 1e300, "cost above which states are rejected"}})
        first.push_back(std::move(p));
    return first;
}

template <typename P>
PlannerInfo::Factory make()
{
    return [](const std::shared_ptr<ompl::base::SpaceInformation>& si, const PlannerContext&) { return std::make_shared<P>(si); };
}

/// Planners that grid a projection of the space (KPIECE1, BKPIECE1, SBL). In 1- and 2-D
/// spaces OMPL 1.5's default projection (RealVectorIdentityProjectionEvaluator) copies its
/// size in bytes as a count of values and aborts; those spaces get an orthogonal projection on
/// every coordinate instead, which is the identity done right.
template <typename P>
PlannerInfo::Factory makeProjected()
{
    return [](const std::shared_ptr<ompl::base::SpaceInformation>& si, const PlannerContext&) {
        auto planner = std::make_shared<P>(si);
        const unsigned dimension = si->getStateDimension();
        if (dimension <= 2) {
            std::vector<unsigned> components(dimension);
            for (unsigned i = 0; i < dimension; ++i) components[i] = i;
            planner->setProjectionEvaluator(
                std::make_shared<ompl::base::RealVectorOrthogonalProjectionEvaluator>(si->getStateSpace(), components));
        }
        return planner;
    };
}

}  // namespace

PlannerRegistry PlannerRegistry::withOmplPlanners()
{
    PlannerRegistry registry;
    registry.add({"RRTConnect", "bidirectional RRT with greedy connection (Kuffner & LaValle); the seeds' planner",
                  {rangeParam(), {"intermediate_states", ParamType::Bool, 0, 1, 0, "add intermediate states to the trees"}},
                  make<og::RRTConnect>()});
    registry.add({"SynergyRRTConnect",
                  "seed 000's hand-arm planner: RRT-Connect steered along synergies, one tree per goal, trees that "
                  "alternately extend towards each other (without synergies: a multi-goal alternating RRT-Connect)",
                  {{"range", ParamType::Real, 0.01, 10.0, 0.2, "longest tree extension [rad, Euclidean in joint space] (epsilon)"},
                   {"steer", ParamType::Real, 0.0, 1.0, 0.5,
                    "share of the way an extension's hand is pulled to its projection on the tree's B_q (gamma; 0: plain)"},
                   {"alternations", ParamType::Integer, 1, 10000, 100, "alternate extensions of a connection attempt (N_alt)"},
                   {"synergy_sampling", ParamType::Bool, 0, 1, 1, "draw the hand of a sample inside the tree's B_q"},
                   {"nearest_goal_tree", ParamType::Bool, 0, 1, 1,
                    "the goal tree nearest the sample extends (0: the goal trees in turn, SEED_SPECS S4.7)"},
                   {"alone_when_trapped", ParamType::Bool, 0, 1, 1,
                    "in a connection, a trapped tree stops and the other goes on alone (0: the connection fails, SEED_SPECS S4.7)"}},
                  make<SynergyRRTConnect>()});
    registry.add({"RRT", "rapidly-exploring random tree",
                  {rangeParam(), goalBiasParam(0.05), {"intermediate_states", ParamType::Bool, 0, 1, 0, "add intermediate states to the tree"}},
                  make<og::RRT>()});
    registry.add({"RRTstar", "asymptotically optimal RRT (path length); uses the whole time limit",
                  rrtStarParams(),
                  make<og::RRTstar>()});
    registry.add({"FOSRRTstar",
                  "RRT* minimising the upstream criterion of a velocity-synergy field: the path follows the demonstrated "
                  "velocities (Kautham's omplFOSRRTStar); needs a velocity partition; uses the whole time limit",
                  rrtStarParams(),
                  make<og::RRTstar>(), PlannerInfo::Field::Objective});
    registry.add({"VFRRT",
                  "vector-field RRT (Ko et al. 2014) along a velocity-synergy field (Kautham's omplFOSVFRRT); needs a velocity partition",
                  {rangeParam(), goalBiasParam(0.05),
                   {"exploration", ParamType::Real, 0.0, 1.0, 0.5, "share of inefficient (upstream) extensions aimed at (omega)", "", true},
                   {"initial_lambda", ParamType::Real, 1e-6, 1e6, 1.0, "initial gain of the field's pull", "", true},
                   {"update_freq", ParamType::Integer, 1, 1000000, 100, "extensions between updates of the gain", "", true},
                   {"original_extend", ParamType::Bool, 0, 1, 1,
                    "1: OMPL's extension, always along the field-bent direction; 0: a goal sample within the range is stepped to (Kautham's 'Use Original Extend' 0)",
                    "", true}},
                  [](const std::shared_ptr<ompl::base::SpaceInformation>& si, const PlannerContext& context) {
                      const auto& p = *context.params;
                      return std::make_shared<VectorFieldRRT>(si, context.field, p.at("exploration"), p.at("initial_lambda"),
                                                              unsigned(p.at("update_freq")), p.at("original_extend") != 0.0);
                  },
                  PlannerInfo::Field::Steering});
    registry.add({"PRM", "probabilistic roadmap; grows until a solution or the time limit",
                  {{"max_nearest_neighbors", ParamType::Integer, 1, 1000, 10, "neighbours tried per new milestone"}},
                  make<og::PRM>()});
    registry.add({"LazyPRM", "roadmap whose edges are checked only on candidate solutions",
                  {{"range", ParamType::Real, 0.0, 100.0, 0.0, "longest roadmap edge [rad]; 0 = OMPL's default"}},
                  make<og::LazyPRM>()});
    registry.add({"KPIECE1", "kinematic planning by interior-exterior cell exploration",
                  {rangeParam(), goalBiasParam(0.05),
                   {"border_fraction", ParamType::Real, 0.0, 1.0, 0.9, "share of expansions at the border of the explored region"},
                   {"failed_expansion_score_factor", ParamType::Real, 0.0, 1.0, 0.5, "score factor of a cell after a failed expansion"},
                   {"min_valid_path_fraction", ParamType::Real, 0.0, 1.0, 0.5, "shortest valid part of a motion kept"}},
                  makeProjected<og::KPIECE1>()});
    registry.add({"BKPIECE1", "bidirectional KPIECE",
                  {rangeParam(),
                   {"border_fraction", ParamType::Real, 0.0, 1.0, 0.9, "share of expansions at the border"},
                   {"failed_expansion_score_factor", ParamType::Real, 0.0, 1.0, 0.5, "score factor after a failed expansion"},
                   {"min_valid_path_fraction", ParamType::Real, 0.0, 1.0, 0.5, "shortest valid part of a motion kept"}},
                  makeProjected<og::BKPIECE1>()});
    registry.add({"BiTRRT", "bidirectional transition-based RRT (uniform cost here)",
                  transitionParams({rangeParam()}),
                  make<og::BiTRRT>()});
    registry.add({"TRRT", "transition-based RRT (Jaillet et al. 2010; uniform cost here: every state costs the same)",
                  transitionParams({rangeParam(), goalBiasParam(0.05)}),
                  make<og::TRRT>()});
    registry.add({"EST", "expansive space trees",
                  {rangeParam(), goalBiasParam(0.05)},
                  make<og::EST>()});
    registry.add({"SBL", "single-query bidirectional lazy planner",
                  {rangeParam()},
                  makeProjected<og::SBL>()});
    registry.add({"LazyRRT", "RRT that checks edges only on candidate solutions",
                  {rangeParam(), goalBiasParam(0.05)},
                  make<og::LazyRRT>()});
    return registry;
}

void PlannerRegistry::add(PlannerInfo info)
{
    if (find(info.name)) throw std::logic_error("planner registered twice: " + info.name);
    m_planners.push_back(std::move(info));
}

const PlannerInfo* PlannerRegistry::find(const std::string& name) const
{
    for (const auto& p : m_planners)
        if (p.name == name) return &p;
    return nullptr;
}

std::vector<std::string> PlannerRegistry::names() const
{
    std::vector<std::string> names;
    for (const auto& p : m_planners) names.push_back(p.name);
    return names;
}

std::map<std::string, double> PlannerRegistry::resolveParams(const std::string& planner,
                                                              const std::map<std::string, std::string>& given) const
{
    const PlannerInfo* info = find(planner);
    if (!info) {
        std::string known;
        for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
        throw InputError("", 0, "planner", "unknown planner '" + planner + "' (known: " + known + ")");
    }
    std::map<std::string, double> values;
    for (const auto& decl : info->params) values[decl.name] = decl.defaultValue;
    for (const auto& [name, text] : given) {
        const ParamDecl* decl = nullptr;
        for (const auto& d : info->params)
            if (d.name == name) decl = &d;
        if (!decl) {
            std::string known;
            for (const auto& d : info->params) known += (known.empty() ? "" : ", ") + d.name;
            throw InputError("", 0, "param " + name,
                             "unknown parameter of " + planner + " (known: " + (known.empty() ? "none" : known) + ")");
        }
        double value = 0.0;
        if (decl->type == ParamType::Bool) {
            if (text == "1" || text == "true") value = 1.0;
            else if (text == "0" || text == "false") value = 0.0;
            else throw InputError("", 0, "param " + name, "expected true/false or 1/0, got '" + text + "'");
        } else {
            char* end = nullptr;
            errno = 0;
            value = std::strtod(text.c_str(), &end);
            if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(value))
                throw InputError("", 0, "param " + name, "expected a number, got '" + text + "'");
            if (decl->type == ParamType::Integer && value != std::floor(value))
                throw InputError("", 0, "param " + name, "expected an integer, got '" + text + "'");
            if (value < decl->minimum || value > decl->maximum)
                throw InputError("", 0, "param " + name,
                                 text + " is outside [" + std::to_string(decl->minimum) + ", " +
                                     std::to_string(decl->maximum) + "]");
        }
        values[name] = value;
    }
    return values;
}

ResolvedPlanner PlannerRegistry::resolve(const std::string& planner, const std::map<std::string, std::string>& given) const
{
    ResolvedPlanner out;
    out.params = resolveParams(planner, given);
    out.info = find(planner);
    return out;
}

}  // namespace sinergia::planning
