#include "core/interop/kautham_import.h"

#include "core/synergy/velocity_partition.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/interop/kautham_controls.h"
#include "core/scene/scene_writer.h"
#include "core/synergy/velocity_partition.h"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <numeric>
#include <sstream>

namespace sinergia::interop {
namespace fs = std::filesystem;
namespace {

struct PlannerMapping {
    const char* kautham;
    const char* sinergia;
    const char* note;  ///< what does not carry over, or nullptr
};

// Problem::createPlanner's OMPL geometric planners
constexpr PlannerMapping kPlanners[] = {
    {"omplRRT", "RRT", nullptr},
    {"omplRRTConnect", "RRTConnect", nullptr},
    {"omplRRTStar", "RRTstar", nullptr},
    {"omplPRM", "PRM", "Kautham's PRM has its own samplers and connection filter (DistanceThreshold)"},
    {"omplLazyPRM", "LazyPRM", nullptr},
    {"omplKPIECE", "KPIECE1", nullptr},
    {"omplBKPIECE", "BKPIECE1", nullptr},
    {"omplSBL", "SBL", nullptr},
    {"omplEST", "EST", nullptr},
    {"omplLazyRRT", "LazyRRT", nullptr},
    {"omplTRRT", "TRRT", "T-RRT runs on a uniform cost (Kautham's cost map is not reproduced)"},
    {"omplTRRTConnect", "BiTRRT", "T-RRT-Connect runs as BiTRRT, on a uniform cost"},
    {"omplFOSRRTStar", "FOSRRTstar", nullptr},
    {"omplFOSRRT", "RRT", "the synergy tree's guidance is not reproduced"},
    {"omplFOSRRTConnect", "RRTConnect", "the synergy tree's guidance is not reproduced"},
    {"omplFOSVFRRT", "VFRRT", nullptr},
    {"omplMyFOSVFRRT", "VFRRT", "Kautham's own variant of VF-RRT runs as OMPL's VFRRT"},
    {"omplDefault", "RRTConnect", "OMPL's default planner for the space is RRTConnect here"},
};

}  // namespace

KauthamPlanSettings kauthamPlanSettings(const scene::KauthamProblem& problem, const planning::PlannerRegistry& registry)
{
    KauthamPlanSettings s;
    s.plan.timeLimit = 10.0;  // omplPlanner's defaults
    s.plan.simplify = true;
    const std::string where = problem.path + ": Planner: ";
    const PlannerMapping* mapping = nullptr;
    for (const auto& m : kPlanners)
        if (problem.plannerName == m.kautham) mapping = &m;
    if (!mapping) {
        s.plan.planner = "RRTConnect";
        s.mapping = (problem.plannerName.empty() ? std::string("no planner") : "'" + problem.plannerName + "'") + " -> RRTConnect";
        s.warnings.push_back(where + "planner '" + problem.plannerName + "' not understood; RRTConnect plans instead");
    } else {
        s.plan.planner = mapping->sinergia;
        s.mapping = problem.plannerName + " -> " + mapping->sinergia;
        if (mapping->note) s.warnings.push_back(where + problem.plannerName + ": " + mapping->note);
    }
    const planning::PlannerInfo* info = registry.find(s.plan.planner);
    auto declares = [&](const std::string& name) {
        return info && std::any_of(info->params.begin(), info->params.end(), [&](const auto& p) { return p.name == name; });
    };
    // Kautham's RRT and RRT-Connect wrappers extend by 0.05 unless told otherwise
    if ((s.plan.planner == "RRT" || s.plan.planner == "RRTConnect") && declares("range")) s.plan.params["range"] = "0.05";
    std::map<std::string, std::pair<std::string, int>> sourceOf;  // a registry parameter: Kautham's name, its line
    for (size_t k = 0; k < problem.parameters.size(); ++k) {
        auto [name, value] = problem.parameters[k];
        const int line = k < problem.parameterLines.size() ? problem.parameterLines[k] : 0;
        if (!name.empty() && name[0] == '_') name = name.substr(1);
        auto number = [&, line]() {
            char* end = nullptr;
            const double v = std::strtod(value.c_str(), &end);
            if (end == value.c_str() || !std::isfinite(v))
                throw InputError(problem.path, line, "Parameter " + name, "expected a number, got '" + value + "'");
            return v;
        };
        auto set = [&, line](const std::string& registryName, const std::string& text) {
            s.plan.params[registryName] = text;
            sourceOf[registryName] = {name, line};
        };
        auto trimmed = [&]() {
            std::ostringstream t;
            t << number();
            return t.str();
        };
        if (name == "Max Planning Time") {
            s.plan.timeLimit = number();
            if (!(s.plan.timeLimit > 0.0 && s.plan.timeLimit <= 1e6))
                throw InputError(problem.path, line, "Parameter " + name, "must be in (0, 1e6] s");
        } else if (name == "Simplify Solution") {
            const double v = number();
            s.plan.simplify = v >= 1.0;
            if (v >= 1.0 && v < 2.0)
                s.warnings.push_back(where + "Simplify Solution 1 (B-spline smoothing) runs as a shortcut simplification");
        } else if (name == "Range" && declares("range")) {
            set("range", trimmed());
        } else if (name == "Goal Bias" && declares("goal_bias")) {
            set("goal_bias", trimmed());
        } else if (name == "Exploration" && declares("exploration")) {
            set("exploration", trimmed());
        } else if (name == "Initial Lambda" && declares("initial_lambda")) {
            set("initial_lambda", trimmed());
        } else if (name == "Update Frequency" && declares("update_freq")) {
            set("update_freq", trimmed());
        } else if (name == "Use Original Extend (0/1)" && declares("original_extend")) {
            set("original_extend", number() != 0.0 ? "1" : "0");
        } else if (name == "Speed Factor" || name == "Cspace Drawn" || name == "Path Drawn") {
            s.warnings.push_back(where + "parameter '" + name + "' is Kautham's display setting, no effect on planning");
        } else if (name == "Incremental (0/1)") {
            if (number() != 0.0) s.warnings.push_back(where + "Incremental planning is not reproduced: each run starts afresh");
        } else {
            s.warnings.push_back(where + "parameter '" + name + "' = " + value + " not understood for " + s.plan.planner + ", ignored");
        }
    }
    try {
        registry.resolveParams(s.plan.planner, s.plan.params);  // in range, or an InputError
    } catch (const InputError& e) {
        // the problem's <Parameter> line, under Kautham's name
        const std::string field = e.field().rfind("param ", 0) == 0 ? e.field().substr(6) : e.field();
        const auto it = sourceOf.find(field);
        if (it == sourceOf.end()) throw;
        throw InputError(problem.path, it->second.second, "Parameter " + it->second.first, e.message());
    }
    return s;
}

std::optional<synergy::SynergyBasis> kauthamControlBasis(const scene::KauthamControlMap& controls,
                                                         const scene::Scene& scene, std::string* why)
{
    if (controls.spansJointLimits(scene.lowerLimits(), scene.upperLimits())) {
        if (why) *why = "the controls span the joint limits: planning in them is planning in the joint space";
        return std::nullopt;
    }
    const Eigen::MatrixXd& W = controls.columns;
    const Eigen::Index n = W.rows(), k = W.cols();
    Eigen::VectorXd lengths = W.colwise().norm().transpose();
    for (Eigen::Index a = 0; a < k; ++a) {
        if (lengths[a] < 1e-12) {
            if (why) *why = "control '" + controls.names[size_t(a)] + "' moves nothing";
            return std::nullopt;
        }
        for (Eigen::Index b = a + 1; b < k; ++b)
            if (std::abs(W.col(a).dot(W.col(b))) > 1e-9 * lengths[a] * lengths[b]) {
                if (why)
                    *why = "controls '" + controls.names[size_t(a)] + "' and '" + controls.names[size_t(b)] +
                           "' are not orthogonal in joint space: their box is no synergy subspace B_q";
                return std::nullopt;
            }
    }
    if (k > n) {
        if (why) *why = "more controls than joints";
        return std::nullopt;
    }
    std::vector<Eigen::Index> order(static_cast<size_t>(k));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return lengths[a] > lengths[b]; });

    synergy::SynergyBasis basis;
    basis.jointNames = scene.jointNames();
    basis.name = "kautham controls";
    basis.mean = controls.mean;
    basis.lambda = 1.0;
    basis.q = int(k);
    basis.sigma = Eigen::VectorXd::Zero(n);
    basis.vectors.resize(n, n);
    for (Eigen::Index j = 0; j < k; ++j) {
        basis.sigma[j] = lengths[order[size_t(j)]] / (2.0 * basis.lambda);
        basis.vectors.col(j) = W.col(order[size_t(j)]) / lengths[order[size_t(j)]];
    }
    // the rest of the space: an orthonormal complement, zero sigma
    if (k < n) {
        Eigen::HouseholderQR<Eigen::MatrixXd> qr(basis.vectors.leftCols(k));
        const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
        basis.vectors.rightCols(n - k) = Q.rightCols(n - k);
    }
    basis.varianceFraction = basis.sigma.array().square() / basis.sigma.squaredNorm();
    basis.samples = 0;
    basis.dataHash = "kautham:" + scene.sourcePath();
    return basis;
}

KauthamPlan prepareKauthamPlan(const scene::KauthamProblem& problem, const planning::PlannerRegistry& registry)
{
    KauthamPlan plan;
    scene::KauthamScene imported = scene::buildKauthamScene(problem);
    plan.settings = kauthamPlanSettings(problem, registry);
    plan.warnings = imported.description.warnings;
    plan.warnings.insert(plan.warnings.end(), plan.settings.warnings.begin(), plan.settings.warnings.end());
    plan.kauthamMotionStep = imported.kauthamMotionStep;
    plan.queryCount = imported.queryCount;
    plan.controlNames = imported.controls.names;
    plan.scene = std::make_shared<const scene::Scene>(std::move(imported.description));
    plan.basis = kauthamControlBasis(imported.controls, *plan.scene, &plan.controlsNote);
    // the FOS planners follow the problem's synergy tree, and Q_P is measured against it
    std::string without;  // why the tree cannot be followed
    if (!problem.synergyTreePath.empty()) {
        try {
            auto tree = std::make_shared<const synergy::VelocityPartition>(synergy::readVelocityPartition(problem.synergyTreePath));
            if (!synergy::partitionMatches(*tree, plan.scene->jointNames()))
                throw InputError(problem.synergyTreePath, 0, "Position", "the tree has " + std::to_string(tree->jointNames.size()) +
                                                                           " DOFs, the problem's robot moves " + std::to_string(plan.scene->dofCount()));
            plan.synergyTree = tree;
            plan.settings.plan.synergyField = tree;
        } catch (const InputError& e) {
            without = e.what();
        }
    } else {
        without = "the problem names no SynergyTree";
    }
    const planning::PlannerInfo* info = registry.find(plan.settings.plan.planner);
    if (!plan.synergyTree && info && info->field != planning::PlannerInfo::Field::None) {
        // the base planner, as Kautham would need the tree for the synergy variant
        const std::string base = info->field == planning::PlannerInfo::Field::Objective ? "RRTstar" : "RRT";
        const planning::PlannerInfo* baseInfo = registry.find(base);
        for (auto it = plan.settings.plan.params.begin(); it != plan.settings.plan.params.end();) {
            const bool declared = std::any_of(baseInfo->params.begin(), baseInfo->params.end(), [&](const auto& d) { return d.name == it->first; });
            it = declared ? std::next(it) : plan.settings.plan.params.erase(it);
        }
        const std::string note = problem.path + ": Planner: " + problem.plannerName + " runs as " + base + " without its synergy tree: " + without;
        plan.warnings.push_back(note);
        plan.settings.warnings.push_back(note);
        plan.settings.plan.planner = base;
        plan.settings.mapping = problem.plannerName + " -> " + base + " (without its synergy tree)";
    } else if (!plan.synergyTree && !problem.synergyTreePath.empty()) {
        plan.warnings.push_back(problem.path + ": Planner: SynergyTree not used (no Q_P against it): " + without);
    }
    return plan;
}

std::pair<Eigen::VectorXd, Eigen::VectorXd> KauthamPlan::query(int n) const
{
    if (n < 1 || n > queryCount)
        throw InputError(scene->sourcePath(), 0, "--query", "the problem has " + std::to_string(queryCount) + " queries");
    return {*scene->namedConfiguration("query" + std::to_string(n) + "_init"),
            *scene->namedConfiguration("query" + std::to_string(n) + "_goal")};
}

KauthamImportFiles writeKauthamImport(const std::string& folder, const scene::KauthamProblem& problem,
                                      const planning::PlannerRegistry& registry)
{
    const KauthamPlan plan = prepareKauthamPlan(problem, registry);
    const auto& scene = plan.scene;
    const auto& settings = plan.settings;
    const auto& basis = plan.basis;
    createOutputFolder(folder);
    std::vector<std::string> written;
    const std::string stem = fs::path(problem.path).filename().string();
    const std::string scenePath = (fs::path(folder) / "scene.yaml").string();
    scene::Scene::Description description = scene->description();
    if (plan.synergyTree) description.velocityPartitionPath = fs::absolute(problem.synergyTreePath).string();  // its FOS planner follows it
    scene::writeSceneYaml(scenePath, description,
                          "Imported from the Kautham problem " + fs::absolute(problem.path).string() +
                              " by sinergia-cli kautham import.\nThe queries are the configurations queryN_init and queryN_goal; see IMPORT.md.");
    written.push_back(scenePath);
    if (basis) {
        const std::string path = (fs::path(folder) / "controls.basis.json").string();
        synergy::writeBasisJson(path, *basis);
        written.push_back(path);
        const std::string cntr = (fs::path(folder) / "controls.cntr").string();
        writeKauthamControls(cntr, *basis, *scene);
        written.push_back(cntr);
    }

    // the planner settings: what plan and bench take
    std::ostringstream planner;
    planner << "# Kautham's planner settings of " << stem << " (" << settings.mapping << ")\n";
    planner << "planner: " << settings.plan.planner << "\nparams:";
    if (settings.plan.params.empty()) planner << " {}";
    planner << "\n";
    for (const auto& [k, v] : settings.plan.params) planner << "  " << k << ": " << v << "\n";
    planner << "time_limit: " << settings.plan.timeLimit << "\nsimplify: " << (settings.plan.simplify ? "true" : "false") << "\n";
    planner << "kautham_motion_step: " << plan.kauthamMotionStep << "   # OMPL's longest valid segment in Kautham's C-space\n";
    planner << "queries:\n";
    for (int i = 1; i <= plan.queryCount; ++i)
        planner << "  - {start: query" << i << "_init, goal: query" << i << "_goal}\n";
    const std::string plannerPath = (fs::path(folder) / "planner.yaml").string();
    writeFileAtomically(plannerPath, planner.str());
    written.push_back(plannerPath);

    std::ostringstream md;
    md << "# Kautham problem " << stem << "\n\nSource: `" << fs::absolute(problem.path).string() << "`\n\n";
    md << "- Scene `scene.yaml`: " << scene->robots().size() << " robot(s), " << scene->obstacles().size() << " obstacle body(ies), "
       << scene->dofCount() << " planned joints (" ;
    for (size_t i = 0; i < scene->jointNames().size(); ++i) md << (i ? ", " : "") << scene->jointNames()[i];
    md << ").\n";
    for (const auto& r : scene->robots())
        for (const auto& [joint, value] : r.edits.locked)
            md << "- Locked (no control moves it): `" << r.name << "/" << joint << "` = " << value << "\n";
    md << "- Controls: " << plan.controlNames.size() << " (";
    for (size_t i = 0; i < plan.controlNames.size(); ++i) md << (i ? ", " : "") << plan.controlNames[i];
    md << "); " << (basis ? "a synergy subspace: `controls.basis.json` (plan with `--basis`), `controls.cntr`" : plan.controlsNote)
       << ".\n";
    md << "- Queries: " << plan.queryCount << ", as `queryN_init` -> `queryN_goal`"
       << " (control values mapped as Kautham maps them).\n";
    md << "- Planner: " << settings.mapping << ", time limit " << settings.plan.timeLimit << " s, simplify "
       << (settings.plan.simplify ? "on" : "off");
    for (const auto& [k, v] : settings.plan.params) md << ", " << k << " " << v;
    md << " (`planner.yaml`).\n";
    md << "- Motion checks: Kautham (OMPL) checks every " << plan.kauthamMotionStep
       << " along a segment (Euclidean in its C-space); the scene checks every " << scene->motionResolution()
       << " of the largest joint change (at the same step, at most as many states per segment as Kautham: the largest "
          "change is at most the segment's length).\n";
    md << "\n## Warnings\n\n";
    const auto& warnings = plan.warnings;
    if (warnings.empty()) md << "None: every element was understood.\n";
    for (const auto& w : warnings) md << "- " << w << "\n";
    const std::string mdPath = (fs::path(folder) / "IMPORT.md").string();
    writeFileAtomically(mdPath, md.str());
    written.push_back(mdPath);
    return {written, warnings};
}

}  // namespace sinergia::interop
