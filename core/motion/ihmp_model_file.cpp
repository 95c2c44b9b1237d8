#include "core/motion/ihmp_model_file.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json_file.h"

#include <cmath>
#include <limits>

namespace sinergia::motion {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "sinergia-ihmp-model";
constexpr int kFormatVersion = 1;

const char* readingName(DecisionOptions::Reading r)
{
    return r == DecisionOptions::Reading::LevelPriors ? "level_priors" : "primitive_only";
}

json densityJson(const ExponentialDensity& d)
{
    return {{"rate", d.rate}, {"samples", d.samples}, {"loo_mean_log_likelihood", d.looMeanLogLikelihood},
            {"loo_rate_spread", d.looRateSpread}};
}

json densitiesJson(const std::vector<ExponentialDensity>& ds)
{
    json a = json::array();
    for (const auto& d : ds) a.push_back(densityJson(d));
    return a;
}

json networkJson(const PrimitiveNetwork& n)
{
    json marginals = json::array();
    for (const auto& m : n.marginals) marginals.push_back(densityJson(m));
    json pairs = json::array();
    for (const auto& [key, c] : n.pairs)
        pairs.push_back({{"parent", key.first}, {"child", key.second}, {"edges", c.edges()}, {"bins", densitiesJson(c.bins())}});
    json triples = json::array();
    for (const auto& [key, c] : n.triples)
        triples.push_back({{"key", key}, {"bins", c.binCount()}, {"x_edges", c.xEdges()}, {"y_edges", c.yEdges()},
                           {"cells", densitiesJson(c.cells())}});
    return {{"primitive", primitiveName(n.primitive)}, {"frames", n.frames}, {"marginals", marginals}, {"pairs", pairs},
            {"triples", triples}};
}

json decisionJson(const DecisionModel& model)
{
    const DecisionModel::Parts p = model.parts();
    json priors = json::array(), levels = json::array(), fallback = json::array();
    for (int g = 0; g < kLevelCount; ++g) {
        priors.push_back(networkJson(p.priors[size_t(g)]));
        json level = json::array();
        for (const auto& n : p.levels[size_t(g)]) level.push_back(networkJson(n));
        levels.push_back(level);
        fallback.push_back(primitiveName(p.fallback[size_t(g)]));
    }
    return {{"pooled", p.pooled}, {"reading", readingName(p.reading)}, {"scale", p.scale}, {"fallback", fallback},
            {"priors", priors}, {"levels", levels}};
}

json armJson(const ArmModel& arm)
{
    json joints = json::array(), dh = json::array();
    for (const auto& j : arm.joints()) joints.push_back({{"name", j.name}, {"lower", j.lower}, {"upper", j.upper}});
    for (const auto& r : arm.rows()) dh.push_back({r.alpha, r.a, r.d, r.offset});
    const DhRow& t = arm.toolRow();
    return {{"name", arm.name()}, {"joints", joints}, {"dh", dh}, {"tool", {t.alpha, t.a, t.d, t.offset}}};
}

// typed reading with the field's path in every error
class Reader {
public:
    explicit Reader(std::string path) : m_path(std::move(path)) {}

    [[noreturn]] void fail(const std::string& field, const std::string& message) const
    {
        throw InputError(m_path, 0, field, message);
    }
    static std::string join(const std::string& parent, const std::string& key) { return parent.empty() ? key : parent + "." + key; }
    static std::string index(const std::string& parent, size_t i) { return parent + "[" + std::to_string(i) + "]"; }

    const json& member(const json& object, const std::string& parent, const char* key) const
    {
        if (!object.is_object()) fail(parent, "expected an object");
        const auto it = object.find(key);
        if (it == object.end()) fail(join(parent, key), "missing field");
        return *it;
    }
    const json& array(const json& value, const std::string& field, size_t size = std::numeric_limits<size_t>::max()) const
    {
        if (!value.is_array()) fail(field, "expected a list");
        if (size != std::numeric_limits<size_t>::max() && value.size() != size)
            fail(field, "expected " + std::to_string(size) + " entries, found " + std::to_string(value.size()));
        return value;
    }
    double number(const json& value, const std::string& field) const
    {
        if (!value.is_number() || !std::isfinite(value.get<double>())) fail(field, "expected a finite number");
        return value.get<double>();
    }
    double positive(const json& value, const std::string& field) const
    {
        const double v = number(value, field);
        if (!(v > 0.0)) fail(field, "must be positive");
        return v;
    }
    long long integer(const json& value, const std::string& field, long long lo, long long hi) const
    {
        if (!value.is_number_integer()) fail(field, "expected an integer");
        const long long v = value.get<long long>();
        if (v < lo || v > hi) fail(field, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
        return v;
    }
    std::vector<double> numbers(const json& value, const std::string& field, size_t size = std::numeric_limits<size_t>::max()) const
    {
        array(value, field, size);
        std::vector<double> v;
        for (size_t i = 0; i < value.size(); ++i) v.push_back(number(value[i], index(field, i)));
        return v;
    }
    std::vector<double> ascending(const json& value, const std::string& field) const
    {
        std::vector<double> v = numbers(value, field);
        for (size_t i = 1; i < v.size(); ++i)
            if (v[i] < v[i - 1]) fail(index(field, i), "the cut points must ascend");
        return v;
    }
    Primitive primitive(const json& value, const std::string& field) const
    {
        if (!value.is_string()) fail(field, "expected a primitive's name");
        const auto p = primitiveFromName(value.get<std::string>());
        if (!p) fail(field, "unknown primitive '" + value.get<std::string>() + "'");
        return *p;
    }
    int variable(const json& value, const std::string& field) const
    {
        return int(integer(value, field, 0, kMotionVariableCount - 1));
    }

    ExponentialDensity density(const json& value, const std::string& field) const
    {
        ExponentialDensity d;
        d.rate = positive(member(value, field, "rate"), join(field, "rate"));
        d.samples = size_t(integer(member(value, field, "samples"), join(field, "samples"), 0, std::numeric_limits<int>::max()));
        d.looMeanLogLikelihood = number(member(value, field, "loo_mean_log_likelihood"), join(field, "loo_mean_log_likelihood"));
        d.looRateSpread = number(member(value, field, "loo_rate_spread"), join(field, "loo_rate_spread"));
        return d;
    }
    std::vector<ExponentialDensity> densities(const json& value, const std::string& field, size_t size) const
    {
        array(value, field, size);
        std::vector<ExponentialDensity> ds;
        for (size_t i = 0; i < value.size(); ++i) ds.push_back(density(value[i], index(field, i)));
        return ds;
    }

    PrimitiveNetwork network(const json& value, const std::string& field) const
    {
        PrimitiveNetwork n;
        n.primitive = primitive(member(value, field, "primitive"), join(field, "primitive"));
        n.frames = size_t(integer(member(value, field, "frames"), join(field, "frames"), 0, std::numeric_limits<int>::max()));
        const std::string marginals = join(field, "marginals");
        const auto ms = densities(member(value, field, "marginals"), marginals, kMotionVariableCount);
        std::copy(ms.begin(), ms.end(), n.marginals.begin());
        const std::string pairsField = join(field, "pairs");
        const json& pairs = array(member(value, field, "pairs"), pairsField);
        for (size_t i = 0; i < pairs.size(); ++i) {
            const std::string f = index(pairsField, i);
            const int parent = variable(member(pairs[i], f, "parent"), join(f, "parent"));
            const int child = variable(member(pairs[i], f, "child"), join(f, "child"));
            std::vector<double> edges = ascending(member(pairs[i], f, "edges"), join(f, "edges"));
            const json& bins = member(pairs[i], f, "bins");
            std::vector<ExponentialDensity> ds = densities(bins, join(f, "bins"), array(bins, join(f, "bins")).empty() ? 0 : edges.size() + 1);
            n.pairs[{parent, child}] = BinnedConditional::fromParts(std::move(edges), std::move(ds));
        }
        const std::string triplesField = join(field, "triples");
        const json& triples = array(member(value, field, "triples"), triplesField);
        for (size_t i = 0; i < triples.size(); ++i) {
            const std::string f = index(triplesField, i);
            const json& key = array(member(triples[i], f, "key"), join(f, "key"), 3);
            const std::array<int, 3> k{variable(key[0], index(join(f, "key"), 0)), variable(key[1], index(join(f, "key"), 1)),
                                       variable(key[2], index(join(f, "key"), 2))};
            const int binCount = int(integer(member(triples[i], f, "bins"), join(f, "bins"), 1, 1000));
            std::vector<double> xEdges = ascending(member(triples[i], f, "x_edges"), join(f, "x_edges"));
            std::vector<double> yEdges = ascending(member(triples[i], f, "y_edges"), join(f, "y_edges"));
            const json& cells = member(triples[i], f, "cells");
            const size_t expected = array(cells, join(f, "cells")).empty() ? 0 : (xEdges.size() + 1) * (yEdges.size() + 1);
            std::vector<ExponentialDensity> ds = densities(cells, join(f, "cells"), expected);
            n.triples[k] = BinnedConditional2::fromParts(binCount, std::move(xEdges), std::move(yEdges), std::move(ds));
        }
        return n;
    }

    DecisionModel decision(const json& value, const std::string& field, bool pooled) const
    {
        DecisionModel::Parts p;
        const json& pooledValue = member(value, field, "pooled");
        if (!pooledValue.is_boolean()) fail(join(field, "pooled"), "expected true or false");
        p.pooled = pooledValue.get<bool>();
        if (p.pooled != pooled) fail(join(field, "pooled"), pooled ? "CMMP's decision model is pooled" : "IHMP's decision model has levels");
        const json& reading = member(value, field, "reading");
        if (reading == "level_priors") p.reading = DecisionOptions::Reading::LevelPriors;
        else if (reading == "primitive_only") p.reading = DecisionOptions::Reading::PrimitiveOnly;
        else fail(join(field, "reading"), "expected level_priors or primitive_only");
        const auto scale = numbers(member(value, field, "scale"), join(field, "scale"), kMotionVariableCount);
        for (size_t v = 0; v < scale.size(); ++v) {
            if (!(scale[v] > 0.0)) fail(index(join(field, "scale"), v), "must be positive");
            p.scale[v] = scale[v];
        }
        const json& fallback = array(member(value, field, "fallback"), join(field, "fallback"), kLevelCount);
        const json& priors = array(member(value, field, "priors"), join(field, "priors"), kLevelCount);
        const json& levels = array(member(value, field, "levels"), join(field, "levels"), kLevelCount);
        for (size_t g = 0; g < size_t(kLevelCount); ++g) {
            p.fallback[g] = primitive(fallback[g], index(join(field, "fallback"), g));
            p.priors[g] = network(priors[g], index(join(field, "priors"), g));
            const std::string levelField = index(join(field, "levels"), g);
            array(levels[g], levelField);
            for (size_t i = 0; i < levels[g].size(); ++i) p.levels[g].push_back(network(levels[g][i], index(levelField, i)));
        }
        return DecisionModel::fromParts(std::move(p));
    }

    void checkArm(const json& value, const ArmModel& arm) const
    {
        const json& joints = array(member(value, "arm", "joints"), "arm.joints", kArmDof);
        for (size_t i = 0; i < size_t(kArmDof); ++i) {
            const std::string f = index("arm.joints", i);
            const ArmJoint& j = arm.joints()[i];
            const json& name = member(joints[i], f, "name");
            if (!name.is_string() || name.get<std::string>() != j.name)
                fail(join(f, "name"), "the model was trained for joint " + name.dump() + ", the arm has '" + j.name + "'");
            if (std::abs(number(member(joints[i], f, "lower"), join(f, "lower")) - j.lower) > 1e-9 ||
                std::abs(number(member(joints[i], f, "upper"), join(f, "upper")) - j.upper) > 1e-9)
                fail(f, "the model was trained for other limits of " + j.name);
        }
        const json& dh = array(member(value, "arm", "dh"), "arm.dh", kArmDof);
        for (size_t i = 0; i < size_t(kArmDof); ++i) {
            const auto row = numbers(dh[i], index("arm.dh", i), 4);
            const DhRow& r = arm.rows()[i];
            const double mine[4] = {r.alpha, r.a, r.d, r.offset};
            for (size_t k = 0; k < 4; ++k)
                if (std::abs(row[k] - mine[k]) > 1e-9) fail(index("arm.dh", i), "the model was trained for another DH table");
        }
        const auto tool = numbers(member(value, "arm", "tool"), "arm.tool", 4);
        const DhRow& t = arm.toolRow();
        const double mine[4] = {t.alpha, t.a, t.d, t.offset};
        for (size_t k = 0; k < 4; ++k)
            if (std::abs(tool[k] - mine[k]) > 1e-9) fail("arm.tool", "the model was trained for another tool row");
    }

private:
    std::string m_path;
};

}  // namespace

json ihmpModelToJson(const ArmModel& arm, const IhmpModel& model, const json& provenance)
{
    const HpsParameters& h = model.hps;
    const CouplingTrainReport& t = model.training;
    const CouplingNetwork& network = *model.network;
    return {{"format", kFormat},
            {"version", kFormatVersion},
            {"arm", armJson(arm)},
            {"provenance", provenance},
            {"hps", {{"fitts_a", h.fittsA}, {"fitts_b", h.fittsB}, {"wrist_time", h.wristTime}, {"target_width", h.targetWidth},
                     {"orientation_weight", h.orientationWeight}, {"orientation_difference", h.orientationDifference}}},
            {"ihmp", {{"decision", decisionJson(model.decision)},
                      {"network", {{"layout", "standard"}, {"coupling", network.layout().coupling},
                                   {"parameters", std::vector<double>(network.parameters().data(),
                                                                      network.parameters().data() + network.parameters().size())},
                                   {"input_mean", std::vector<double>(network.inputMean().data(), network.inputMean().data() + 6)},
                                   {"input_scale", std::vector<double>(network.inputScale().data(), network.inputScale().data() + 6)}}}}},
            {"cmmp", {{"decision", decisionJson(model.pooledDecision)}}},
            {"sets_per_model", model.setsPerModel},
            {"frames_per_model", model.framesPerModel},
            {"labelled_frames", model.labelledFrames},
            {"training", {{"epochs", t.epochs}, {"best_epoch", t.bestEpoch}, {"train_samples", t.trainSamples},
                          {"validation_samples", t.validationSamples}, {"test_samples", t.testSamples},
                          {"first_loss", t.trainLoss.empty() ? 0.0 : t.trainLoss.front()},
                          {"last_loss", t.trainLoss.empty() ? 0.0 : t.trainLoss.back()}, {"test_loss", t.testLoss},
                          {"test_hand_error_m", t.testPoseError}, {"seconds", t.seconds}, {"cpu_seconds", t.cpuSeconds},
                          {"stopped", t.stopped}}}};
}

void writeIhmpModel(const std::string& path, const ArmModel& arm, const IhmpModel& model, const json& provenance)
{
    writeFileAtomically(path, ihmpModelToJson(arm, model, provenance).dump(1) + "\n");
}

IhmpModelFile ihmpModelFromJson(const json& document, const std::string& path, const ArmModel& arm)
{
    const Reader r(path);
    if (!document.is_object()) r.fail("", "a model file is a JSON object");
    const auto& format = r.member(document, "", "format");
    if (format != kFormat) r.fail("format", "expected \"" + std::string(kFormat) + "\" (written by sinergia-cli arm train)");
    r.integer(r.member(document, "", "version"), "version", kFormatVersion, kFormatVersion);
    r.checkArm(r.member(document, "", "arm"), arm);

    IhmpModelFile file;
    IhmpModel& m = file.model;
    if (document.contains("provenance") && document["provenance"].is_object()) file.provenance = document["provenance"];
    const auto& hps = r.member(document, "", "hps");
    m.hps.fittsA = r.positive(r.member(hps, "hps", "fitts_a"), "hps.fitts_a");
    m.hps.fittsB = r.positive(r.member(hps, "hps", "fitts_b"), "hps.fitts_b");
    m.hps.wristTime = r.positive(r.member(hps, "hps", "wrist_time"), "hps.wrist_time");
    m.hps.targetWidth = r.positive(r.member(hps, "hps", "target_width"), "hps.target_width");
    m.hps.orientationWeight = r.positive(r.member(hps, "hps", "orientation_weight"), "hps.orientation_weight");
    m.hps.orientationDifference = r.positive(r.member(hps, "hps", "orientation_difference"), "hps.orientation_difference");

    const auto& ihmp = r.member(document, "", "ihmp");
    m.decision = r.decision(r.member(ihmp, "ihmp", "decision"), "ihmp.decision", false);
    m.pooledDecision = r.decision(r.member(r.member(document, "", "cmmp"), "cmmp", "decision"), "cmmp.decision", true);

    const auto& net = r.member(ihmp, "ihmp", "network");
    if (r.member(net, "ihmp.network", "layout") != "standard") r.fail("ihmp.network.layout", "expected \"standard\"");
    const CouplingLayout layout = CouplingLayout::standard();
    r.integer(r.member(net, "ihmp.network", "coupling"), "ihmp.network.coupling", layout.coupling, layout.coupling);
    auto network = std::make_shared<CouplingNetwork>(arm, layout, 0u);
    const auto parameters = r.numbers(r.member(net, "ihmp.network", "parameters"), "ihmp.network.parameters",
                                      size_t(network->parameters().size()));
    const auto mean = r.numbers(r.member(net, "ihmp.network", "input_mean"), "ihmp.network.input_mean", 6);
    const auto scale = r.numbers(r.member(net, "ihmp.network", "input_scale"), "ihmp.network.input_scale", 6);
    for (size_t i = 0; i < 6; ++i)
        if (!(scale[i] > 0.0)) r.fail(Reader::index("ihmp.network.input_scale", i), "must be positive");
    network->setWeights(Eigen::Map<const Eigen::VectorXd>(parameters.data(), Eigen::Index(parameters.size())),
                        Eigen::Map<const Eigen::Matrix<double, 6, 1>>(mean.data()),
                        Eigen::Map<const Eigen::Matrix<double, 6, 1>>(scale.data()));
    m.network = network;

    const auto sets = r.numbers(r.member(document, "", "sets_per_model"), "sets_per_model", kModelCount);
    const auto frames = r.numbers(r.member(document, "", "frames_per_model"), "frames_per_model", kModelCount);
    for (size_t i = 0; i < size_t(kModelCount); ++i) {
        m.setsPerModel[i] = int(sets[i]);
        m.framesPerModel[i] = int(frames[i]);
    }
    m.labelledFrames = size_t(r.integer(r.member(document, "", "labelled_frames"), "labelled_frames", 0, std::numeric_limits<int>::max()));
    // what training reported (informative; a model without it still solves)
    if (document.contains("training") && document["training"].is_object()) try {
        const auto& t = document["training"];
        m.training.epochs = t.value("epochs", 0);
        m.training.bestEpoch = t.value("best_epoch", 0);
        m.training.trainSamples = t.value("train_samples", size_t(0));
        m.training.validationSamples = t.value("validation_samples", size_t(0));
        m.training.testSamples = t.value("test_samples", size_t(0));
        m.training.testLoss = t.value("test_loss", 0.0);
        m.training.testPoseError = t.value("test_hand_error_m", 0.0);
        m.training.seconds = t.value("seconds", 0.0);
        m.training.cpuSeconds = t.value("cpu_seconds", 0.0);
        m.training.stopped = t.value("stopped", false);
        m.training.trainLoss = {t.value("first_loss", 0.0), t.value("last_loss", 0.0)};
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path, 0, "training", std::string("a field of the wrong type: ") + e.what());
    }
    return file;
}

IhmpModelFile readIhmpModel(const std::string& path, const ArmModel& arm)
{
    return ihmpModelFromJson(readJsonFile(path), path, arm);
}

}  // namespace sinergia::motion
