#include "app/controllers/grasp_set.h"

#include "core/common/error.h"
#include "core/experiments/hand_arm_study.h"
#include "core/hands/grasp_taxonomy.h"
#include "core/planning/synergy_guidance.h"
#include "core/synergy/subspace.h"
#include "core/synergy/velocity_partition.h"

#include <algorithm>
#include <cmath>

namespace sinergia::app {

const GoalCandidate* GraspSet::goal(const std::string& name) const
{
    for (const auto& g : goals)
        if (g.name == name) return &g;
    return nullptr;
}

std::string graspBasisName(const std::string& family) { return "grasp " + family; }

GraspSet graspSetOf(const experiments::HandArmSetup& setup, const std::string& object)
{
    const hands::GraspSynergies& s = setup.synergies;
    GraspSet set;
    set.object = object;
    set.startBasis = kPreGraspBasis;
    for (const experiments::GraspGoal& g : setup.goals) {
        GoalCandidate c;
        c.family = s.grouping.names[size_t(g.family)];
        c.name = "grasp " + c.family;
        c.valid = g.valid;
        c.why = g.why;
        if (g.valid) c.q = g.q;
        c.basis = graspBasisName(c.family);
        set.goals.push_back(std::move(c));
    }
    nlohmann::json types = nlohmann::json::array();
    for (size_t i = 0; i < s.splits.size(); ++i) {
        const hands::PhaseSplit& split = s.splits[i];
        const hands::GraspType& type = hands::graspTypes()[size_t(split.graspType)];
        types.push_back({{"type", type.name},
                         {"label", type.label},
                         {"family", s.grouping.names[size_t(s.grouping.familyOf[size_t(split.graspType)])]},
                         {"tau", split.tau},
                         {"log_likeness", split.logLikeness},
                         {"samples", split.samples},
                         {"q", i < s.types.size() ? s.types[i].q : 0}});
    }
    nlohmann::json families = nlohmann::json::array();
    for (size_t f = 0; f < s.families.size(); ++f)
        families.push_back({{"name", s.grouping.names[f]}, {"types", s.grouping.members(int(f)).size()}, {"q", s.families[f].q}});
    set.phases = {{"types", types},
                  {"families", families},
                  {"pre_grasp_q", s.preGrasp.q},
                  {"hand_joints", s.preGrasp.jointNames.size()},
                  {"clustering_agreement", s.clustering.agreement},
                  {"samples", setup.mapping.mapped}};
    set.partition = std::make_shared<const synergy::VelocityPartition>(setup.partition);
    return set;
}

std::vector<synergy::SynergyBasis> graspBasesOf(const experiments::HandArmSetup& setup)
{
    std::vector<synergy::SynergyBasis> bases = {setup.synergies.preGrasp};
    bases.front().name = kPreGraspBasis;
    for (size_t f = 0; f < setup.synergies.families.size(); ++f) {
        bases.push_back(setup.synergies.families[f]);
        bases.back().name = graspBasisName(setup.synergies.grouping.names[f]);
    }
    return bases;
}

nlohmann::json graspSetToJson(const GraspSet& set)
{
    nlohmann::json goals = nlohmann::json::array();
    for (const auto& g : set.goals)
        goals.push_back({{"name", g.name}, {"family", g.family}, {"valid", g.valid}, {"why", g.why}, {"basis", g.basis},
                         {"q", std::vector<double>(g.q.data(), g.q.data() + g.q.size())}});
    nlohmann::json j = {{"object", set.object}, {"start_basis", set.startBasis}, {"goals", goals}, {"phases", set.phases}};
    if (set.partition) j["partition"] = synergy::partitionToJson(*set.partition);
    return j;
}

GraspSet graspSetFromJson(const nlohmann::json& j, const std::string& source, int dof)
{
    auto fail = [&](const std::string& field, const std::string& why) {
        throw InputError(source, 0, field.empty() ? "grasps" : "grasps." + field, why);
    };
    // the table is shown as it is: every field of the type the panel reads
    auto checkTable = [&](const nlohmann::json& phases) {
        auto expect = [&](const nlohmann::json& o, const char* key, bool text, const std::string& field) {
            if (!o.contains(key)) return;
            const nlohmann::json& v = o[key];
            if (text ? !v.is_string() : !(v.is_number() && std::isfinite(v.get<double>())))
                fail(field + "." + key, text ? "must be text" : "must be a finite number");
        };
        for (const char* list : {"types", "families"}) {
            if (!phases.contains(list)) continue;
            if (!phases[list].is_array()) fail(std::string("phases.") + list, "must be a list");
            for (const auto& row : phases[list]) {
                const std::string field = std::string("phases.") + list;
                if (!row.is_object()) fail(field, "each entry must be an object");
                for (const char* key : {"type", "label", "family", "name"}) expect(row, key, true, field);
                for (const char* key : {"tau", "log_likeness", "samples", "q", "types"}) expect(row, key, false, field);
            }
        }
        for (const char* key : {"pre_grasp_q", "hand_joints", "clustering_agreement", "samples"}) expect(phases, key, false, "phases");
    };
    if (!j.is_object()) fail("", "must be an object");
    GraspSet set;
    try {
        set.object = j.value("object", std::string());
        set.startBasis = j.value("start_basis", std::string(kPreGraspBasis));
        set.phases = j.value("phases", nlohmann::json::object());
        if (!set.phases.is_object()) fail("phases", "must be an object");
        checkTable(set.phases);
        const nlohmann::json goals = j.value("goals", nlohmann::json::array());
        if (!goals.is_array()) fail("goals", "must be a list");
        for (const auto& g : goals) {
            if (!g.is_object()) fail("goals", "each goal must be an object");
            GoalCandidate c;
            c.name = g.at("name").get<std::string>();
            c.family = g.value("family", std::string());
            c.valid = g.value("valid", false);
            c.why = g.value("why", std::string());
            c.basis = g.value("basis", std::string());
            const auto q = g.value("q", std::vector<double>());
            if (c.valid && int(q.size()) != dof) fail("goals.q", "goal '" + c.name + "' needs " + std::to_string(dof) + " values");
            if (!std::all_of(q.begin(), q.end(), [](double v) { return std::isfinite(v); })) fail("goals.q", "values must be finite");
            if (c.valid) c.q = Eigen::Map<const Eigen::VectorXd>(q.data(), Eigen::Index(q.size()));
            if (set.goal(c.name)) fail("goals.name", "goal '" + c.name + "' is named twice");
            set.goals.push_back(std::move(c));
        }
        if (j.contains("partition")) {
            try {
                set.partition = std::make_shared<const synergy::VelocityPartition>(synergy::partitionFromJson(j["partition"], source));
            } catch (const InputError& e) {
                fail("partition." + e.field(), e.message());
            }
        }
    } catch (const nlohmann::json::exception& e) {
        fail("", std::string("malformed: ") + e.what());
    }
    return set;
}

std::shared_ptr<const planning::SynergyGuidance> graspGuidance(const GraspSet& set, const std::vector<std::string>& chosen,
                                                               bool mismatched, const std::vector<synergy::SynergyBasis>& bases,
                                                               const std::vector<std::string>& jointNames)
{
    auto find = [&](const std::string& name) -> const synergy::SynergyBasis& {
        for (const auto& b : bases)
            if (b.name == name) return b;
        throw InputError("", 0, "guidance", "the session has no basis '" + name + "' (demonstrate the grasps again)");
    };
    auto guidance = std::make_shared<planning::SynergyGuidance>();
    const synergy::SynergyBasis& start = find(set.startBasis);
    guidance->handCoordinates = synergy::basisColumns(start, jointNames);
    guidance->start = std::make_shared<synergy::SubspaceBox>(start);
    for (const std::string& name : chosen) {
        const auto at = std::find_if(set.goals.begin(), set.goals.end(), [&](const GoalCandidate& g) { return g.name == name; });
        if (at == set.goals.end()) throw InputError("", 0, "goals", "no grasp goal '" + name + "'");
        const size_t i = size_t(at - set.goals.begin());
        const synergy::SynergyBasis& b = find(set.goals[mismatched ? (i + 1) % set.goals.size() : i].basis);
        if (b.jointNames != start.jointNames)
            throw InputError("", 0, "guidance", "basis '" + b.name + "' covers other joints than '" + start.name + "'");
        guidance->goals.push_back(std::make_shared<synergy::SubspaceBox>(b));
    }
    return guidance;
}

}  // namespace sinergia::app
