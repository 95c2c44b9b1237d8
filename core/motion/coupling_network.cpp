#include "core/motion/coupling_network.h"

#include "core/motion/seeded_random.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <numeric>

namespace sinergia::motion {
namespace {

constexpr int kIn = CouplingLayout::kInputs;
constexpr int kRec = CouplingLayout::kRecognition;

double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

}  // namespace

struct CouplingNetwork::Forward {
    Eigen::Matrix<double, kIn, 1> x;
    Eigen::Matrix<double, kRec, 1> z1, a1, h1;
    std::vector<int> neurons;  // the model's coupling neurons
    std::vector<double> z2, a2;
    std::array<bool, kArmDof> active{};
    ArmVector theta;
};

Eigen::Matrix<double, 6, 1> networkInput(const Eigen::Isometry3d& target)
{
    Eigen::Matrix<double, 6, 1> x;
    x << target.translation(), rpyFromRotation(target.linear());
    return x;
}

CouplingNetwork::CouplingNetwork(const ArmModel& model, CouplingLayout layout, std::uint32_t seed)
    : m_arm(model), m_layout(std::move(layout))
{
    const int m = m_layout.coupling;
    m_w1 = 0;
    m_b1 = m_w1 + kRec * kIn;
    m_s1 = m_b1 + kRec;
    m_w2 = m_s1 + kRec;
    m_b2 = m_w2 + m * kRec;
    m_s2 = m_b2 + m;
    m_w3 = m_s2 + m;
    m_b3 = m_w3 + kArmDof * m;
    m_params = Eigen::VectorXd::Zero(m_b3 + kArmDof);
    // Glorot-uniform weights from the seed, unit slopes, zero biases
    SeededRandom rng(seed);
    const double r1 = std::sqrt(6.0 / (kIn + kRec)), r2 = std::sqrt(6.0 / (kRec + 6)), r3 = std::sqrt(6.0 / (6 + kArmDof));
    for (int i = 0; i < kRec * kIn; ++i) m_params[m_w1 + i] = rng.uniform(-r1, r1);
    for (int i = 0; i < m * kRec; ++i) m_params[m_w2 + i] = rng.uniform(-r2, r2);
    for (int i = 0; i < kArmDof * m; ++i) m_params[m_w3 + i] = rng.uniform(-r3, r3);
    m_params.segment(m_s1, kRec).setOnes();
    m_params.segment(m_s2, m).setOnes();
}

void CouplingNetwork::forward(int model, const Eigen::Isometry3d& target, const ArmVector& previous, Forward& f) const
{
    const int m = m_layout.coupling;
    const auto w1 = Eigen::Map<const Eigen::Matrix<double, kRec, kIn>>(m_params.data() + m_w1);
    const auto w2 = Eigen::Map<const Eigen::MatrixXd>(m_params.data() + m_w2, m, kRec);
    const auto w3 = Eigen::Map<const Eigen::MatrixXd>(m_params.data() + m_w3, kArmDof, m);
    const auto& code = m_layout.recognitionCode[size_t(model)];
    // recognition layer (eqs. 15-16), gated by X0
    f.x = (networkInput(target) - m_inputMean).cwiseQuotient(m_inputScale);
    f.z1 = w1 * f.x + m_params.segment<kRec>(m_b1);
    for (int j = 0; j < kRec; ++j) {
        f.a1[j] = sigmoid(m_params[m_s1 + j] * f.z1[j]);
        f.h1[j] = code[size_t(j)] * f.a1[j];
    }
    // coupling layer (eqs. 17-18): the model's own neurons only
    f.neurons = m_layout.neurons[size_t(model)];
    f.z2.resize(f.neurons.size());
    f.a2.resize(f.neurons.size());
    for (size_t n = 0; n < f.neurons.size(); ++n) {
        const int k = f.neurons[n];
        f.z2[n] = w2.row(k).dot(f.h1) + m_params[m_b2 + k];
        f.a2[n] = sigmoid(m_params[m_s2 + k] * f.z2[n]);
    }
    // output (eq. 19): the driven joints from their sub-area's neurons, the others theta(t-1)
    f.active = activeJoints(modelPrimitive(model));
    const ArmVector mid = 0.5 * (m_arm.lower() + m_arm.upper()), half = 0.5 * m_arm.ranges();
    for (int l = 0; l < kArmDof; ++l) {
        if (!f.active[size_t(l)]) {
            f.theta[l] = previous[l];
            continue;
        }
        double y = m_params[m_b3 + l];
        for (size_t n = 0; n < f.neurons.size(); ++n)
            if (m_layout.area[size_t(f.neurons[n])] == jointGroup(l)) y += w3(l, f.neurons[n]) * f.a2[n];
        f.theta[l] = mid[l] + half[l] * y;
    }
}

bool CouplingNetwork::setWeights(const Eigen::VectorXd& parameters, const Eigen::Matrix<double, 6, 1>& inputMean,
                                  const Eigen::Matrix<double, 6, 1>& inputScale)
{
    if (parameters.size() != m_params.size() || !(inputScale.array() > 0.0).all()) return false;
    m_params = parameters;
    m_inputMean = inputMean;
    m_inputScale = inputScale;
    return true;
}

ArmVector CouplingNetwork::predict(int model, const Eigen::Isometry3d& target, const ArmVector& previous) const
{
    Forward f;
    forward(model, target, previous, f);
    return m_arm.clamped(f.theta);
}

double CouplingNetwork::lossAndGradient(const CouplingSample& s, double jointWeight, Eigen::VectorXd* gradient) const
{
    Forward f;
    forward(s.model, s.target, s.previous, f);
    const ArmFrames frames = m_arm.frames(f.theta);
    const Eigen::Vector3d ep = s.target.translation() - frames.tool().translation();
    const Eigen::Vector3d eo = rotationError(frames.tool().linear(), s.target.linear());
    const double loss = 0.5 * (ep.squaredNorm() + eo.squaredNorm()) + jointWeight * (f.theta - s.human).squaredNorm();
    if (!gradient) return loss;

    // dE/dtheta through the FK (eq. 22), the driven joints only
    const ArmJacobian j = m_arm.jacobian(frames);
    const ArmVector dtheta = -j.topRows<3>().transpose() * ep - j.bottomRows<3>().transpose() * eo +
                             2.0 * jointWeight * (f.theta - s.human);
    const int m = m_layout.coupling;
    Eigen::VectorXd& g = *gradient;
    const auto w2 = Eigen::Map<const Eigen::MatrixXd>(m_params.data() + m_w2, m, kRec);
    const auto w3 = Eigen::Map<const Eigen::MatrixXd>(m_params.data() + m_w3, kArmDof, m);
    const ArmVector half = 0.5 * m_arm.ranges();
    std::vector<double> da2(f.neurons.size(), 0.0);
    for (int l = 0; l < kArmDof; ++l) {
        if (!f.active[size_t(l)]) continue;
        const double dy = half[l] * dtheta[l];
        g[m_b3 + l] += dy;
        for (size_t n = 0; n < f.neurons.size(); ++n) {
            const int k = f.neurons[n];
            if (m_layout.area[size_t(k)] != jointGroup(l)) continue;
            g[m_w3 + k * kArmDof + l] += dy * f.a2[n];
            da2[n] += w3(l, k) * dy;
        }
    }
    Eigen::Matrix<double, kRec, 1> dh1 = Eigen::Matrix<double, kRec, 1>::Zero();
    for (size_t n = 0; n < f.neurons.size(); ++n) {
        const int k = f.neurons[n];
        const double pre = da2[n] * f.a2[n] * (1.0 - f.a2[n]);
        const double slope = m_params[m_s2 + k];
        g[m_s2 + k] += pre * f.z2[n];
        const double dz = pre * slope;
        g[m_b2 + k] += dz;
        for (int jn = 0; jn < kRec; ++jn) g[m_w2 + jn * m + k] += dz * f.h1[jn];
        dh1 += dz * w2.row(k).transpose();
    }
    const auto& code = m_layout.recognitionCode[size_t(s.model)];
    for (int jn = 0; jn < kRec; ++jn) {
        if (code[size_t(jn)] == 0.0) continue;
        const double pre = dh1[jn] * code[size_t(jn)] * f.a1[jn] * (1.0 - f.a1[jn]);
        g[m_s1 + jn] += pre * f.z1[jn];
        const double dz = pre * m_params[m_s1 + jn];
        g[m_b1 + jn] += dz;
        for (int i = 0; i < kIn; ++i) g[m_w1 + i * kRec + jn] += dz * f.x[i];
    }
    return loss;
}

double CouplingNetwork::loss(const CouplingSample& sample, double jointWeight) const
{
    return lossAndGradient(sample, jointWeight, nullptr);
}

CouplingTrainReport CouplingNetwork::train(const std::vector<CouplingSample>& samples, const CouplingTrainOptions& o,
                                           const std::function<void(int, double)>& progress, const StopToken& stop)
{
    const auto begin = std::chrono::steady_clock::now();
    const std::clock_t cpuBegin = std::clock();
    CouplingTrainReport report;
    // the 70/15/15 split, shuffled by the seed
    std::vector<size_t> order(samples.size());
    std::iota(order.begin(), order.end(), size_t(0));
    SeededRandom rng(o.seed ^ 0x9e3779b9u);
    for (size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(std::uint32_t(i))]);
    const size_t nTrain = size_t(std::round(o.trainShare * double(samples.size())));
    const size_t nValidation = std::min(samples.size() - nTrain, size_t(std::round(o.validationShare * double(samples.size()))));
    std::vector<CouplingSample> train, validation, test;
    for (size_t i = 0; i < order.size(); ++i)
        (i < nTrain ? train : i < nTrain + nValidation ? validation : test).push_back(samples[order[i]]);
    report.trainSamples = train.size();
    report.validationSamples = validation.size();
    report.testSamples = test.size();
    if (train.empty()) return report;

    // inputs standardised on the training split; output biases at its mean normalised joints
    Eigen::Matrix<double, 6, 1> sum = Eigen::Matrix<double, 6, 1>::Zero(), sq = Eigen::Matrix<double, 6, 1>::Zero();
    ArmVector meanJoints = ArmVector::Zero();
    for (const auto& s : train) {
        const auto x = networkInput(s.target);
        sum += x;
        sq += x.cwiseProduct(x);
        meanJoints += s.human;
    }
    const double n = double(train.size());
    m_inputMean = sum / n;
    m_inputScale = (sq / n - m_inputMean.cwiseProduct(m_inputMean)).cwiseMax(1e-12).cwiseSqrt();
    const ArmVector mid = 0.5 * (m_arm.lower() + m_arm.upper()), half = 0.5 * m_arm.ranges();
    m_params.segment<kArmDof>(m_b3) = ((meanJoints / n) - mid).cwiseQuotient(half);

    auto meanLoss = [&](const std::vector<CouplingSample>& set) {
        double total = 0.0;
        for (const auto& s : set) total += loss(s, o.jointWeight);
        return set.empty() ? 0.0 : total / double(set.size());
    };
    // Adam, full batch
    Eigen::VectorXd first = Eigen::VectorXd::Zero(m_params.size()), second = first, gradient = first;
    Eigen::VectorXd best = m_params;
    double bestValidation = validation.empty() ? 0.0 : meanLoss(validation);
    const double beta1 = 0.9, beta2 = 0.999, epsilon = 1e-8;
    int sinceBest = 0;
    for (int epoch = 1; epoch <= o.maxEpochs; ++epoch) {
        if (stop.stopRequested()) {
            report.stopped = true;
            break;
        }
        gradient.setZero();
        double total = 0.0;
        for (const auto& s : train) total += lossAndGradient(s, o.jointWeight, &gradient);
        gradient /= n;
        report.trainLoss.push_back(total / n);
        first = beta1 * first + (1.0 - beta1) * gradient;
        second = beta2 * second + (1.0 - beta2) * gradient.cwiseProduct(gradient);
        const double c1 = 1.0 - std::pow(beta1, epoch), c2 = 1.0 - std::pow(beta2, epoch);
        m_params -= o.learningRate * (first / c1).cwiseQuotient(((second / c2).cwiseSqrt().array() + epsilon).matrix());
        report.epochs = epoch;
        if (progress) progress(epoch, total / n);
        if (validation.empty()) {
            best = m_params;
            report.bestEpoch = epoch;
            continue;
        }
        const double v = meanLoss(validation);
        report.validationLoss.push_back(v);
        if (v < bestValidation) {
            bestValidation = v;
            best = m_params;
            report.bestEpoch = epoch;
            sinceBest = 0;
        } else if (++sinceBest >= o.patience) {
            break;
        }
    }
    m_params = best;
    report.testLoss = meanLoss(test);
    for (const auto& s : test) report.testPoseError += (m_arm.toolPose(predict(s.model, s.target, s.previous)).translation() - s.target.translation()).norm();
    if (!test.empty()) report.testPoseError /= double(test.size());
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    report.cpuSeconds = double(std::clock() - cpuBegin) / CLOCKS_PER_SEC;
    return report;
}

}  // namespace sinergia::motion
