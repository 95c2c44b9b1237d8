// Seed 002's decision model and coupling network.

#include "core/common/error.h"
#include "core/common/stop_token.h"
#include "core/motion/coupling_layout.h"
#include "core/motion/decision_model.h"
#include "core/motion/ihmp.h"
#include "core/motion/ihmp_model_file.h"
#include "core/motion/seeded_random.h"
#include "core/motion/virtual_human.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>
#include <fstream>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sinergia::motion {
namespace {

// Maximum likelihood: lambda = 1 / mean; leave-one-out rates close to it for a large sample.
TEST(MotionDecision, ExponentialFitIsMaximumLikelihoodWithLeaveOneOutCheck)
{
    SeededRandom rng(4);
    std::vector<double> x;
    for (int i = 0; i < 2000; ++i) x.push_back(-std::log(rng.uniform()) / 4.0);  // rate 4
    const ExponentialDensity d = fitExponential(x);
    double mean = 0.0;
    for (double v : x) mean += v / double(x.size());
    EXPECT_DOUBLE_EQ(d.rate, 1.0 / mean);
    EXPECT_NEAR(d.rate, 4.0, 0.3);
    EXPECT_LT(d.looRateSpread, 0.01);
    EXPECT_NEAR(d.looMeanLogLikelihood, std::log(4.0) - 1.0, 0.1);  // E[log p] of Exp(4)
    EXPECT_NEAR(d.density(0.5), 4.0 * std::exp(-2.0), 0.1);
}

double exponential(SeededRandom& rng, double mean) { return -std::log(rng.uniform()) * mean; }

// Frames of level 1 where two primitives are planted: SREPWP, with EP following SR and WP
// following EP; ERWP, with WP following ER. Fresh frames of each are recognised as their own in
// more than 70% of the draws (chance: 50%; the planted densities overlap), and on average they
// score higher g under their own primitive.
TEST(MotionDecision, RecoversThePrimitivePlantedInConstructedData)
{
    SeededRandom rng(11);
    auto planted = [&](Primitive p) {
        LabelledFrame f;
        f.level = PlanningLevel::Reaching;
        f.primitive = p;
        f.pooledPrimitive = p;
        auto& x = f.features;
        if (p == Primitive::SREPWP) {
            x[0] = exponential(rng, 1.0);
            x[1] = exponential(rng, 0.05 + 0.5 * x[0]);
            x[3] = exponential(rng, 0.05 + 0.5 * x[1]);
            x[2] = exponential(rng, 3.0);
            x[4] = exponential(rng, 1.0);
        } else {
            x[2] = exponential(rng, 1.0);
            x[3] = exponential(rng, 0.05 + 0.5 * x[2]);
            x[0] = exponential(rng, 3.0);
            x[1] = exponential(rng, 3.0);
            x[4] = exponential(rng, 1.0);
        }
        return f;
    };
    std::vector<LabelledFrame> frames;
    for (int i = 0; i < 3000; ++i) frames.push_back(planted(i % 2 ? Primitive::SREPWP : Primitive::ERWP));
    for (bool pooled : {false, true}) {
        const DecisionModel model = DecisionModel::fit(frames, pooled);
        ASSERT_EQ(model.networks(PlanningLevel::Reaching).size(), 2u);
        for (Primitive p : {Primitive::SREPWP, Primitive::ERWP}) {
            const Primitive other = p == Primitive::SREPWP ? Primitive::ERWP : Primitive::SREPWP;
            int right = 0;
            double own = 0.0, others = 0.0;
            for (int i = 0; i < 500; ++i) {
                const MotionFeatures x = planted(p).features;
                right += model.decide(PlanningLevel::Reaching, x) == p;
                own += *model.score(PlanningLevel::Reaching, p, x);
                others += *model.score(PlanningLevel::Reaching, other, x);
            }
            EXPECT_GT(right, 350) << primitiveName(p) << (pooled ? " pooled" : " per level");
            EXPECT_GT(own, others) << primitiveName(p) << (pooled ? " pooled" : " per level");
        }
    }
}

// The layout of S6.6: 12 models, M_i = ceil(sqrt(6 o)), 54 neurons of which 14 shared between
// L2 and L3, 40 in the coupling layer; X0 activates the primitive's variables and its level.
TEST(MotionNetwork, LayoutHasTheCouplingNeuronsOfTheSpec)
{
    const CouplingLayout layout = CouplingLayout::standard();
    EXPECT_EQ(layout.coupling, 40);
    EXPECT_EQ(layout.sharedCount(), 14);
    int total = 0;
    for (int m = 0; m < kModelCount; ++m) {
        const int o = activeJointCount(modelPrimitive(m));
        EXPECT_EQ(int(layout.neurons[size_t(m)].size()), modelNeuronCount(o));
        total += modelNeuronCount(o);
        // every driven physiological joint has a neuron of its sub-area
        for (int j = 0; j < kArmDof; ++j) {
            if (!activeJoints(modelPrimitive(m))[size_t(j)]) continue;
            bool found = false;
            for (int k : layout.neurons[size_t(m)]) found = found || layout.area[size_t(k)] == jointGroup(j);
            EXPECT_TRUE(found) << "model " << m << " joint " << j;
        }
        const auto& code = layout.recognitionCode[size_t(m)];
        EXPECT_EQ(code[size_t(kMotionVariableCount + int(modelLevel(m)) - 1)], 1.0);
    }
    EXPECT_EQ(total, 54);
    EXPECT_EQ(modelNeuronCount(1), 3);
    EXPECT_EQ(modelNeuronCount(2), 4);
    EXPECT_EQ(modelNeuronCount(4), 5);
    EXPECT_EQ(modelNeuronCount(5), 6);
}

std::vector<Demonstration> smallDemonstrations()
{
    const ArmScene scene = pepperArmScene();
    VirtualHumanOptions human;
    human.subjects = 1;
    human.trials = 2;
    std::vector<Demonstration> d;
    for (const auto& t : recordCircleStudy(scene, makeVirtualSubjects(human), human)) d.push_back({t.joints, t.targets});
    return d;
}

// Training through the FK: the loss falls, the same seed gives the same network, another seed another.
TEST(MotionNetwork, TrainsDeterministicallyAndItsLossFalls)
{
    const ArmModel arm = pepperRightArm();
    const auto demonstrations = smallDemonstrations();
    IhmpTrainOptions options;
    options.network.maxEpochs = 300;
    const IhmpModel a = trainIhmp(arm, demonstrations, options);
    const IhmpModel b = trainIhmp(arm, demonstrations, options);
    ASSERT_EQ(a.training.epochs, 300);
    EXPECT_LT(a.training.trainLoss.back(), 0.2 * a.training.trainLoss.front());
    EXPECT_EQ(a.network->parameters(), b.network->parameters());
    EXPECT_EQ(a.training.trainLoss, b.training.trainLoss);
    EXPECT_EQ(a.training.trainSamples + a.training.validationSamples + a.training.testSamples,
              size_t(std::accumulate(a.setsPerModel.begin(), a.setsPerModel.end(), 0)));
    EXPECT_NEAR(double(a.training.trainSamples) / double(a.training.trainSamples + a.training.validationSamples + a.training.testSamples), 0.70, 0.01);
    options.network.seed = 2;
    const IhmpModel c = trainIhmp(arm, demonstrations, options);
    EXPECT_NE(a.network->parameters(), c.network->parameters());
}

// The network's gradient (through the FK) is the derivative of its loss.
TEST(MotionNetwork, GradientStepLowersTheLossOfASample)
{
    const ArmModel arm = pepperRightArm();
    CouplingNetwork net(arm, CouplingLayout::standard(), 5);
    ArmVector q;
    q << 0.7, -0.4, 1.1, 1.1, 0.1;
    const CouplingSample s{modelIndex(PlanningLevel::Reaching, Primitive::SREPRWP), arm.toolPose(q), q, q};
    CouplingTrainOptions o;
    o.maxEpochs = 50;
    o.trainShare = 1.0;
    o.validationShare = 0.0;
    const double before = net.loss(s, 1.0);
    const CouplingTrainReport r = net.train({s}, o);
    EXPECT_LT(net.loss(s, 1.0), 0.5 * before);
    EXPECT_EQ(r.trainSamples, 1u);
    // the joints the model does not drive are theta(t - 1)
    ArmVector previous = q;
    previous[4] = 0.33;
    EXPECT_DOUBLE_EQ(net.predict(s.model, s.target, previous)[4], 0.33);
}

// IHMP end to end on a trial it was not trained on: close to the subject, every frame within
// the limits, a level and a primitive of that level per frame.
TEST(MotionIhmp, FollowsAnUnseenTrialWithLevelsAndPrimitives)
{
    const ArmScene scene = pepperArmScene();
    VirtualHumanOptions human;
    human.subjects = 1;
    human.trials = 3;
    const auto trials = recordCircleStudy(scene, makeVirtualSubjects(human), human);
    std::vector<Demonstration> train = {{trials[1].joints, trials[1].targets}, {trials[2].joints, trials[2].targets}};
    IhmpTrainOptions options;
    options.network.maxEpochs = 1500;
    const IhmpModel model = trainIhmp(scene.model, train, options);
    const ArmIkResult r = solveIhmp(scene.model, model, trials[0].targets, trials[0].joints[0], 5e-3);
    ASSERT_EQ(r.frames.size(), trials[0].targets.size());
    double similarity = 0.0;
    for (size_t k = 0; k < r.frames.size(); ++k) {
        const ArmIkFrame& f = r.frames[k];
        EXPECT_TRUE(scene.model.withinLimits(f.q));
        ASSERT_GE(f.level, 1);
        ASSERT_LE(f.level, 3);
        const auto candidates = levelPrimitives(PlanningLevel(f.level));
        EXPECT_NE(std::find(candidates.begin(), candidates.end(), Primitive(f.primitive)), candidates.end());
        similarity += 1.0 / (1.0 + (f.q - trials[0].joints[k]).cwiseQuotient(scene.model.ranges()).norm()) / double(r.frames.size());
    }
    EXPECT_GT(similarity, 0.9);

    // the same hand positions without their orientations (arm ik's x, y, z targets): the hand
    // keeps its present orientation as the network's input, and goes about as near the targets as
    // with the poses (with an identity rotation, a pose no subject held, it missed by ~0.2 m)
    std::vector<ArmTarget> positions = trials[0].targets;
    for (auto& t : positions) t.hasOrientation = false, t.pose.linear().setIdentity();
    const auto meanError = [](const ArmIkResult& result) {
        double sum = 0.0;
        for (const auto& f : result.frames) sum += f.positionError;
        return sum / double(result.frames.size());
    };
    const ArmIkResult withPoses = r;
    const ArmIkResult withPositions = solveIhmp(scene.model, model, positions, trials[0].joints[0], 5e-3);
    std::vector<ArmTarget> identity = positions;
    for (auto& t : identity) t.hasOrientation = true;
    const ArmIkResult withIdentity = solveIhmp(scene.model, model, identity, trials[0].joints[0], 5e-3);
    EXPECT_LT(meanError(withPositions), 2.5 * meanError(withPoses));
    EXPECT_LT(meanError(withPositions), 0.5 * meanError(withIdentity))
        << meanError(withPoses) << " " << meanError(withPositions) << " " << meanError(withIdentity);
}

// A stop request ends training after the epoch under way; the report says so.
TEST(MotionNetwork, StopsWhenAskedTo)
{
    const ArmModel arm = pepperRightArm();
    const auto demonstrations = smallDemonstrations();
    IhmpTrainOptions options;
    options.network.maxEpochs = 100000;
    StopSource source;
    const IhmpModel model = trainIhmp(arm, demonstrations, options, [&](int epoch, double) {
        if (epoch == 7) source.requestStop();
    }, source.token());
    EXPECT_TRUE(model.training.stopped);
    EXPECT_EQ(model.training.epochs, 7);
    options.network.maxEpochs = 20;
    EXPECT_FALSE(trainIhmp(arm, demonstrations, options).training.stopped);
}

// A model file reads back to models that decide and solve as the trained ones, to the last digit.
TEST(MotionModelFile, ReadsBackTheSameModels)
{
    const ArmScene scene = pepperArmScene();
    VirtualHumanOptions human;
    human.subjects = 1;
    human.trials = 3;
    const auto trials = recordCircleStudy(scene, makeVirtualSubjects(human), human);
    const std::vector<Demonstration> train = {{trials[1].joints, trials[1].targets}, {trials[2].joints, trials[2].targets}};
    IhmpTrainOptions options;
    options.network.maxEpochs = 200;
    const IhmpModel trained = trainIhmp(scene.model, train, options);
    test::TempDir dir;
    const std::string path = dir.path("model.json");
    writeIhmpModel(path, scene.model, trained, {{"seed", 1}});
    const IhmpModelFile file = readIhmpModel(path, scene.model);
    EXPECT_EQ(file.provenance["seed"], 1);
    EXPECT_EQ(file.model.network->parameters(), trained.network->parameters());
    EXPECT_EQ(file.model.labelledFrames, trained.labelledFrames);
    EXPECT_EQ(file.model.setsPerModel, trained.setsPerModel);
    const auto a = solveIhmp(scene.model, trained, trials[0].targets, trials[0].joints[0]);
    const auto b = solveIhmp(scene.model, file.model, trials[0].targets, trials[0].joints[0]);
    PotentialEnergyOptions energy;
    energy.rest = scene.hanging;
    const auto c = solveCmmp(scene.model, trained.pooledDecision, trials[0].targets, trials[0].joints[0], energy);
    const auto d = solveCmmp(scene.model, file.model.pooledDecision, trials[0].targets, trials[0].joints[0], energy);
    ASSERT_EQ(a.frames.size(), b.frames.size());
    for (size_t k = 0; k < a.frames.size(); ++k) {
        EXPECT_EQ(a.frames[k].q, b.frames[k].q) << k;
        EXPECT_EQ(a.frames[k].level, b.frames[k].level);
        EXPECT_EQ(a.frames[k].primitive, b.frames[k].primitive);
        EXPECT_EQ(c.frames[k].q, d.frames[k].q) << k;
        EXPECT_EQ(c.frames[k].primitive, d.frames[k].primitive);
    }
}

// Bad model files: the error names the file and the field at fault.
TEST(MotionModelFile, BadFilesNameTheFileAndField)
{
    const ArmScene scene = pepperArmScene();
    IhmpTrainOptions options;
    options.network.maxEpochs = 5;
    const nlohmann::json good = ihmpModelToJson(scene.model, trainIhmp(scene.model, smallDemonstrations(), options), {});
    test::TempDir dir;
    auto expectError = [&](const std::string& name, const nlohmann::json& document, const std::string& field) {
        const std::string path = dir.write(name, document.dump());
        try {
            readIhmpModel(path, scene.model);
            ADD_FAILURE() << "no error for " << name;
        } catch (const InputError& e) {
            EXPECT_EQ(e.file(), path) << e.what();
            EXPECT_EQ(e.field(), field) << e.what();
        }
    };
    nlohmann::json j = good;
    j["format"] = "sinergia-basis";
    expectError("format.json", j, "format");
    j = good;
    j["ihmp"]["decision"]["priors"][1]["marginals"][2]["rate"] = -1.0;
    expectError("rate.json", j, "ihmp.decision.priors[1].marginals[2].rate");
    j = good;
    ASSERT_FALSE(j["ihmp"]["decision"]["levels"][0].empty());
    j["ihmp"]["decision"]["levels"][0][0]["pairs"][0].erase("edges");
    expectError("edges.json", j, "ihmp.decision.levels[0][0].pairs[0].edges");
    j = good;
    j["ihmp"]["network"]["parameters"].erase(j["ihmp"]["network"]["parameters"].begin());
    expectError("parameters.json", j, "ihmp.network.parameters");
    j = good;
    j["cmmp"]["decision"]["priors"][0]["primitive"] = "WAVE";
    expectError("primitive.json", j, "cmmp.decision.priors[0].primitive");
    j = good;
    j["arm"]["joints"][3]["upper"] = 2.0;
    expectError("arm.json", j, "arm.joints[3]");
    j = good;
    j["hps"].erase("fitts_b");
    expectError("hps.json", j, "hps.fitts_b");
    // not JSON at all
    const std::string broken = dir.write("broken.json", "{\"format\": ");
    EXPECT_THROW(readIhmpModel(broken, scene.model), InputError);
}

}  // namespace
}  // namespace sinergia::motion
