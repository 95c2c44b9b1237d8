#include "core/hands/virtual_glove.h"

#include "core/common/error.h"
#include "core/hands/grasp_taxonomy.h"
#include "core/hands/human_hand.h"
#include "core/model/kinematics.h"
#include "core/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace sinergia::hands {
namespace {

/// Platform-independent draws (the std distributions are not).
class Draw {
public:
    explicit Draw(std::uint32_t seed) : m_engine(seed) {}
    double uniform() { return (double(m_engine()) + 0.5) / 4294967296.0; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    double normal()
    {
        const double u = uniform(), v = uniform();
        return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * v);
    }

private:
    std::mt19937 m_engine;
};

double minimumJerk(double s)
{
    s = std::clamp(s, 0.0, 1.0);
    return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

/// Sets the flexions (MCP, PIP, DIP) of a finger (0 index ... 3 little).
void finger(GloveSensors& g, int f, double mcp, double pip, double dip)
{
    const int base = IndexMcp + 3 * f;
    g[size_t(base)] = mcp;
    g[size_t(base + 1)] = pip;
    g[size_t(base + 2)] = dip;
}

void thumb(GloveSensors& g, double rotation, double abduction, double mcp, double ip)
{
    g[ThumbRotation] = rotation;
    g[ThumbIndexAbduction] = abduction;
    g[ThumbMcp] = mcp;
    g[ThumbIp] = ip;
}

void spread(GloveSensors& g, double a)
{
    g[IndexMiddleAbduction] = g[MiddleRingAbduction] = g[RingLittleAbduction] = a;
}

}  // namespace

GloveSensors restPosture()
{
    GloveSensors g{};
    for (int f = 0; f < 3; ++f) finger(g, f, 0.35, 0.40, 0.25);
    finger(g, 3, 0.45, 0.50, 0.30);
    thumb(g, 0.50, 0.30, 0.20, 0.20);
    spread(g, 0.08);
    g[PalmArch] = 0.10;
    return g;
}

GloveSensors aperturePosture(double width)
{
    const double o = std::clamp(0.35 + 6.0 * width, 0.4, 1.0);  // how far the hand opens
    GloveSensors g{};
    for (int f = 0; f < 4; ++f) finger(g, f, 0.35 - 0.45 * o, 0.40 - 0.38 * o, 0.25 - 0.22 * o);
    thumb(g, 0.50 + 0.55 * o, 0.30 + 0.60 * o, 0.20 - 0.15 * o, 0.20 - 0.15 * o);
    spread(g, 0.08 + 0.22 * o);
    g[PalmArch] = 0.10 + 0.1 * o;
    return g;
}

GloveSensors graspPosture(int type, double width)
{
    GloveSensors g{};
    const double w = std::clamp(width, 0.0, 0.12);
    auto curled = [&](int f) { finger(g, f, 1.25, 1.35, 0.85); };
    const std::string& name = graspTypes().at(size_t(type)).name;
    if (graspTypes()[size_t(type)].family == 0) {
        // power prismatic: every finger wraps, the tighter the thinner the object
        const double wrap = (0.08 - std::min(w, 0.08)) * 6.0;
        for (int f = 0; f < 4; ++f) finger(g, f, 0.70 + wrap, 0.90 + wrap, 0.50 + 0.6 * wrap);
        thumb(g, 0.95, 0.75, 0.30 + wrap, 0.30 + wrap);
        spread(g, 0.06);
        g[PalmArch] = 0.35;
        if (name == "adducted_thumb") thumb(g, 0.30, 0.10, 0.20, 0.10);
        if (name == "light_tool") finger(g, 0, 0.80, 0.60, 0.30), thumb(g, 0.70, 0.50, 0.50, 0.40);
    } else if (graspTypes()[size_t(type)].family == 1) {
        // precision prismatic: fingertips against the thumb, the others curled out of the way
        const int fingers = name == "thumb_4_finger" ? 4 : name == "thumb_3_finger" ? 3 : name == "thumb_2_finger" ? 2 : 1;
        const double close = (0.05 - std::min(w, 0.05)) * 4.0;
        for (int f = 0; f < 4; ++f) {
            if (f < fingers) finger(g, f, 0.65 + close, 0.45 + close, 0.20);
            else curled(f);
        }
        thumb(g, 1.15, 0.95, 0.40 + close, 0.20);
        spread(g, 0.04);
        g[PalmArch] = 0.25;
    } else if (graspTypes()[size_t(type)].family == 2) {
        // circular: fingers spread around the object
        const bool power = name.rfind("power", 0) == 0;
        const double wrap = (0.10 - std::min(w, 0.10)) * 4.0;
        if (name == "tripod") {
            finger(g, 0, 0.70, 0.60, 0.30), finger(g, 1, 0.75, 0.60, 0.30), curled(2), curled(3);
            thumb(g, 1.10, 0.90, 0.50, 0.30);
            spread(g, 0.15);
        } else {
            for (int f = 0; f < 4; ++f)
                finger(g, f, (power ? 0.55 : 0.40) + wrap, (power ? 0.70 : 0.30) + wrap, (power ? 0.45 : 0.20) + 0.5 * wrap);
            thumb(g, 1.25, 1.05, power ? 0.40 : 0.20, power ? 0.30 : 0.10);
            spread(g, 0.35 - wrap * 0.5);
        }
        g[PalmArch] = power ? 0.45 : 0.30;
    } else {
        // lateral pinch: fingers curled, the thumb pressing on the side of the index
        curled(1), curled(2), curled(3);
        finger(g, 0, 1.00, 1.20, 0.60);
        thumb(g, 0.25, 0.08, 0.30, 0.60);
        spread(g, 0.03);
        g[PalmArch] = 0.20;
    }
    return g;
}

Eigen::Matrix3d graspOrientation()
{
    Eigen::Matrix3d grasp;
    grasp.col(0) = Eigen::Vector3d::UnitY();
    grasp.col(2) = -Eigen::Vector3d::UnitX();
    grasp.col(1) = grasp.col(2).cross(grasp.col(0));  // -z: the thumb (-y of the tcp) points up
    return grasp;
}

double graspStandoff(int type, double width)
{
    // the grasp frame is 5 cm in front of the palm: power grasps close the palm on the object,
    // precision ones hold it at the fingertips
    const int family = graspTypes().at(size_t(type)).family;
    const double extra = family == 0 ? 0.0 : family == 1 ? 0.035 : family == 2 ? 0.015 : 0.03;
    return std::max(0.0, width / 2.0 - 0.045) + extra;
}

GloveRecording recordGraspDemonstrations(const scene::Scene& scene, const std::string& robotName, const Eigen::VectorXd& reference,
                                         const VirtualGloveOptions& options)
{
    if (options.operators < 1 || options.operators > 100) throw InputError("", 0, "operators", "must be in [1, 100]");
    if (options.repetitions < 1 || options.repetitions > 1000) throw InputError("", 0, "repetitions", "must be in [1, 1000]");
    if (!(options.duration > 0.2) || !(options.rate > 1.0)) throw InputError("", 0, "duration", "must be over 0.2 s at over 1 Hz");
    const int r = scene.robotIndex(robotName);
    if (r < 0) throw InputError(scene.sourcePath(), 0, "robot", "the scene has no robot '" + robotName + "'");
    const auto& robot = scene.robots()[size_t(r)];
    const scene::SceneBody* spot = nullptr;
    for (const auto& o : scene.objects())
        if (o.name == options.spot) spot = &o;
    if (!spot) throw InputError(scene.sourcePath(), 0, "spot", "the scene has no object '" + options.spot + "'");
    const int tool0 = robot.model->linkIndex("tool0"), tcp = robot.model->linkIndex("tcp");
    if (tool0 < 0 || tcp < 0) throw InputError(scene.sourcePath(), 0, "robot", robotName + " has no tool0 and tcp links");
    const Eigen::VectorXd q = reference.segment(robot.dofOffset, robot.model->dofCount());
    const Eigen::Isometry3d startTool = model::linkPose(*robot.model, robot.base, q, tool0);
    const Eigen::Isometry3d tcpInTool = startTool.inverse() * model::linkPose(*robot.model, robot.base, q, tcp);
    const Eigen::Matrix3d grasp = graspOrientation();

    std::vector<int> types = options.types;
    if (types.empty())
        for (size_t t = 0; t < graspTypes().size(); ++t) types.push_back(int(t));
    const GloveCalibration calibration = defaultGloveCalibration();
    Draw draw(options.seed);
    // three latent directions of the finger angles, unit, fixed for the session
    const int fingerAngles = PalmArch + 1;
    std::vector<Eigen::VectorXd> latent;
    for (size_t k = 0; k < options.latentSigma.size(); ++k) {
        Eigen::VectorXd d(fingerAngles);
        for (int i = 0; i < fingerAngles; ++i) d[i] = draw.normal();
        latent.push_back(d.normalized());
    }
    GloveRecording recording;
    recording.rate = options.rate;
    long long id = 0;
    for (int op = 0; op < options.operators; ++op) {
        // the operator's style: rest offsets, aperture scale, timing of the largest aperture, path bulge
        Eigen::VectorXd style(fingerAngles);
        for (int i = 0; i < fingerAngles; ++i) style[i] = options.operatorSpread * draw.normal();
        const double apertureScale = draw.uniform(0.9, 1.1);
        const double apertureTime = std::clamp(options.apertureTime + draw.uniform(-0.05, 0.05), 0.3, 0.8);
        const double bulge = draw.uniform(0.03, 0.08);
        const Eigen::Vector3d startOffset(draw.uniform(-0.03, 0.03), draw.uniform(-0.03, 0.03), draw.uniform(-0.02, 0.02));
        for (int type : types) {
            const GraspObject& object = graspObjects()[size_t(graspObjectIndex(graspTypes()[size_t(type)].object))];
            for (int rep = 0; rep < options.repetitions; ++rep) {
                const double duration = options.duration * (1.0 + draw.uniform(-options.durationSpread, options.durationSpread));
                const double width = object.width * draw.uniform(0.95, 1.05);  // the object as this hand meets it
                const GloveSensors rest = restPosture(), open = aperturePosture(width * apertureScale);
                GloveSensors final = graspPosture(type, width);
                const double closure = 1.0 + draw.uniform(-options.closureSpread, options.closureSpread);
                for (int k = 0; k < fingerAngles; ++k)
                    final[size_t(k)] = open[size_t(k)] + closure * (final[size_t(k)] - open[size_t(k)]) + options.finalSpread * draw.normal();
                std::vector<double> latentStart, latentEnd, latentMid;
                for (double sigma : options.latentSigma) {
                    latentStart.push_back(sigma * draw.normal());
                    latentMid.push_back(sigma * draw.normal());
                    latentEnd.push_back(sigma * draw.normal());
                }
                Eigen::VectorXd phase(fingerAngles), frequency(fingerAngles);
                for (int i = 0; i < fingerAngles; ++i) phase[i] = draw.uniform(0, 6.283185307179586), frequency[i] = draw.uniform(0.5, 1.5);
                // the wrist: from the start (with the operator's offset) to the grasp
                Eigen::Isometry3d startPose = startTool;
                startPose.translation() += startOffset;
                Eigen::Vector3d centre = spot->shape.origin.translation() + Eigen::Vector3d(0.0, 0.0, kGraspHeight);
                centre += Eigen::Vector3d(draw.uniform(-1, 1), draw.uniform(-1, 1), draw.uniform(-1, 1)) * options.positionSpread;
                Eigen::Isometry3d tcpGoal = Eigen::Isometry3d::Identity();
                tcpGoal.linear() = grasp;
                tcpGoal.translation() = centre - grasp.col(2) * graspStandoff(type, width);
                const Eigen::Isometry3d goalPose = tcpGoal * tcpInTool.inverse();
                const Eigen::Quaterniond q0(startPose.linear()), q1(goalPose.linear());
                const double flex0 = draw.uniform(-0.1, 0.1), abd0 = draw.uniform(-0.08, 0.08);
                const int count = std::max(2, int(std::lround(duration * options.rate)) + 1);
                for (int i = 0; i < count; ++i) {
                    const double t = double(i) / options.rate, u = std::min(1.0, t / duration);
                    GloveSample s;
                    s.id = id++;
                    s.time = t;
                    s.operatorId = op;
                    s.repetition = rep;
                    s.graspType = type;
                    s.object = graspObjectIndex(object.name);
                    // hand: rest -> aperture -> final posture
                    GloveSensors angles{};
                    const double a = minimumJerk(u / apertureTime), b = minimumJerk((u - apertureTime) / (1.0 - apertureTime));
                    for (int k = 0; k < fingerAngles; ++k) {
                        const double value = u < apertureTime ? rest[size_t(k)] + a * (open[size_t(k)] - rest[size_t(k)])
                                                              : open[size_t(k)] + b * (final[size_t(k)] - open[size_t(k)]);
                        double noise = style[k] * (1.0 - 0.5 * u) +
                                       options.isotropicNoise * std::sin(6.283185307179586 * frequency[k] * t + phase[k]);
                        for (size_t l = 0; l < latent.size(); ++l) {
                            const double c = latentStart[l] * (1.0 - u) * (1.0 - u) + latentMid[l] * 2.0 * u * (1.0 - u) + latentEnd[l] * u * u;
                            noise += c * latent[l][k];
                        }
                        angles[size_t(k)] = value + noise;
                    }
                    angles[WristFlexion] = flex0 * std::sin(3.141592653589793 * u);
                    angles[WristAbduction] = abd0 * std::sin(3.141592653589793 * u);
                    // wrist: minimum-jerk along a bulging line, orientation by slerp; the tracker is the
                    // hand frame without the glove's wrist angles
                    const double sPos = minimumJerk(u / 0.9);
                    Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
                    tool.translation() = startPose.translation() + sPos * (goalPose.translation() - startPose.translation()) +
                                         Eigen::Vector3d::UnitZ() * bulge * std::sin(3.141592653589793 * sPos);
                    tool.linear() = q0.slerp(sPos, q1).toRotationMatrix();
                    const Eigen::Matrix3d wristAngles = (Eigen::AngleAxisd(angles[WristFlexion], Eigen::Vector3d::UnitY()) *
                                                         Eigen::AngleAxisd(angles[WristAbduction], Eigen::Vector3d::UnitX()))
                                                            .toRotationMatrix();
                    s.position = tool.translation();
                    s.orientation = Eigen::Quaterniond(tool.linear() * wristAngles.transpose()).normalized();
                    for (int k = 0; k < kGloveSensors; ++k) s.sensors[size_t(k)] = calibration[size_t(k)].raw(angles[size_t(k)]);
                    recording.samples.push_back(s);
                }
            }
        }
    }
    return recording;
}

}  // namespace sinergia::hands
