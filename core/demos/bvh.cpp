#include "core/demos/bvh.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/scene/hand_chains.h"
#include "core/model/kinematics.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>

namespace sinergia::demos {
namespace {

/// Whitespace tokens with their line numbers, as spans of the file's text (12 bytes a token).
class Tokens {
public:
    explicit Tokens(const std::string& path) : m_path(path), m_text(readTextFile(path, limits::kMaxBvhBytes))
    {
        int line = 1;
        const size_t n = m_text.size();
        for (size_t i = 0; i < n;) {
            const char c = m_text[i];
            if (c == '\n') {
                ++line;
                ++i;
            } else if (std::isspace(static_cast<unsigned char>(c))) {
                ++i;
            } else {
                const size_t begin = i;
                while (i < n && !std::isspace(static_cast<unsigned char>(m_text[i]))) ++i;
                m_tokens.push_back({std::uint32_t(begin), std::uint32_t(i - begin), line});
            }
        }
    }
    bool done() const { return m_next >= m_tokens.size(); }
    size_t remaining() const { return m_tokens.size() - m_next; }
    int line() const { return m_next < m_tokens.size() ? m_tokens[m_next].line : (m_tokens.empty() ? 0 : m_tokens.back().line); }
    std::string peek() const
    {
        if (done()) throw InputError(m_path, line(), "", "unexpected end of file");
        const Span& t = m_tokens[m_next];
        return m_text.substr(t.begin, t.length);
    }
    std::string next()
    {
        std::string t = peek();
        ++m_next;
        return t;
    }
    void expect(const std::string& word)
    {
        const int at = line();
        if (next() != word) throw InputError(m_path, at, word, "expected '" + word + "'");
    }
    /// A finite number within +-limit.
    double number(double limit = limits::kMaxCoordinate)
    {
        const int at = line();
        const std::string t = next();
        char* end = nullptr;
        const double v = std::strtod(t.c_str(), &end);
        if (t.empty() || *end != '\0' || !std::isfinite(v))
            throw InputError(m_path, at, "", "'" + t.substr(0, 40) + "' is not a number");
        if (std::abs(v) > limit) throw InputError(m_path, at, "", "'" + t.substr(0, 40) + "' is outside +-" + std::to_string(limit));
        return v;
    }
    const std::string& path() const { return m_path; }

private:
    struct Span {
        std::uint32_t begin, length;
        int line;
    };
    std::string m_path;
    std::string m_text;
    std::vector<Span> m_tokens;
    size_t m_next = 0;
};

/// The joint after ROOT or JOINT: its name, offset and channels (the opening brace read).
void readJointHeader(Tokens& tokens, BvhMotion& motion, int parent, int& channelCount)
{
    if (motion.joints.size() >= size_t(limits::kMaxBvhJoints))
        throw InputError(tokens.path(), tokens.line(), "HIERARCHY", "more than " + std::to_string(limits::kMaxBvhJoints) +
                                                                        " joints (the limit)");
    BvhJoint joint;
    const int nameLine = tokens.line();
    joint.name = tokens.next();
    requireUtf8(joint.name, tokens.path(), nameLine, "JOINT");
    joint.parent = parent;
    tokens.expect("{");
    tokens.expect("OFFSET");
    for (int k = 0; k < 3; ++k) joint.offset[k] = tokens.number();
    if (tokens.peek() == "CHANNELS") {
        tokens.next();
        const int at = tokens.line();
        const double n = tokens.number();
        if (n < 0 || n > 6 || n != std::floor(n)) throw InputError(tokens.path(), at, "CHANNELS", "expected 0 to 6 channels");
        for (int k = 0; k < int(n); ++k) {
            const int channelLine = tokens.line();
            std::string channel = tokens.next();
            static const char* known[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
            if (std::find(std::begin(known), std::end(known), channel) == std::end(known))
                throw InputError(tokens.path(), channelLine, "CHANNELS", "unknown channel '" + channel.substr(0, 40) + "'");
            joint.channels.push_back(channel);
        }
    }
    joint.firstChannel = channelCount;
    channelCount += int(joint.channels.size());
    motion.joints.push_back(joint);
}

/// The hierarchy below ROOT, with an explicit stack of open joints (a skeleton nested
/// thousands deep must not exhaust the call stack).
void readHierarchy(Tokens& tokens, BvhMotion& motion, int& channelCount)
{
    readJointHeader(tokens, motion, -1, channelCount);
    std::vector<int> open{0};
    while (!open.empty()) {
        const int index = open.back();
        const int at = tokens.line();
        const std::string word = tokens.next();
        if (word == "}") {
            open.pop_back();
        } else if (word == "JOINT") {
            readJointHeader(tokens, motion, index, channelCount);
            open.push_back(int(motion.joints.size()) - 1);
        } else if (word == "End") {
            tokens.expect("Site");
            tokens.expect("{");
            tokens.expect("OFFSET");
            Eigen::Vector3d end;
            for (int k = 0; k < 3; ++k) end[k] = tokens.number();
            tokens.expect("}");
            motion.joints[size_t(index)].endSite = end;
            motion.joints[size_t(index)].hasEndSite = true;
        } else {
            throw InputError(tokens.path(), at, word.substr(0, 40), "expected JOINT, End Site or '}'");
        }
    }
}

int findJoint(const BvhMotion& motion, const std::vector<std::string>& candidates)
{
    for (size_t j = 0; j < motion.joints.size(); ++j) {
        std::string name = motion.joints[j].name;
        std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        for (const auto& candidate : candidates)
            if (name == candidate) return int(j);
    }
    return -1;
}

int findChild(const BvhMotion& motion, int parent, const std::vector<std::string>& fragments)
{
    for (size_t j = 0; j < motion.joints.size(); ++j) {
        if (motion.joints[j].parent != parent) continue;
        std::string name = motion.joints[j].name;
        std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        for (const auto& f : fragments)
            if (name.find(f) != std::string::npos) return int(j);
    }
    return -1;
}

}  // namespace

int BvhMotion::jointIndex(const std::string& name) const
{
    for (size_t j = 0; j < joints.size(); ++j)
        if (joints[j].name == name) return int(j);
    return -1;
}

std::vector<Eigen::Isometry3d> BvhMotion::globalPoses(int frame) const
{
    std::vector<Eigen::Isometry3d> poses(joints.size());
    for (size_t j = 0; j < joints.size(); ++j) {
        const BvhJoint& joint = joints[j];
        Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
        Eigen::Vector3d translation = joint.offset;
        Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
        for (size_t c = 0; c < joint.channels.size(); ++c) {
            const double v = frames(frame, joint.firstChannel + Eigen::Index(c));
            const std::string& ch = joint.channels[c];
            const int axis = ch[0] - 'X';
            if (ch.find("position") != std::string::npos) translation[axis] += v;
            else rotation = rotation * Eigen::AngleAxisd(v * M_PI / 180.0, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
        }
        local.translation() = translation;
        local.linear() = rotation;
        poses[j] = joint.parent < 0 ? local : poses[size_t(joint.parent)] * local;
    }
    return poses;
}

BvhMotion readBvh(const std::string& path)
{
    Tokens tokens(path);
    BvhMotion motion;
    tokens.expect("HIERARCHY");
    tokens.expect("ROOT");
    int channels = 0;
    readHierarchy(tokens, motion, channels);
    tokens.expect("MOTION");
    tokens.expect("Frames:");
    const int framesLine = tokens.line();
    const double frames = tokens.number(1e300);
    if (frames < 1 || frames != std::floor(frames)) throw InputError(path, framesLine, "Frames", "expected a positive count");
    if (frames > double(limits::kMaxBvhFrames))
        throw InputError(path, framesLine, "Frames", "more than " + std::to_string(limits::kMaxBvhFrames) + " frames (the limit)");
    tokens.expect("Frame");
    tokens.expect("Time:");
    const int frameTimeLine = tokens.line();
    motion.frameTime = tokens.number(1e300);
    if (!(motion.frameTime > 0)) throw InputError(path, frameTimeLine, "Frame Time", "must be positive");
    if (motion.frameTime > limits::kMaxBvhFrameTime || motion.frameTime < 1e-6)
        throw InputError(path, frameTimeLine, "Frame Time", "must be in [1e-06, " + std::to_string(limits::kMaxBvhFrameTime) + "] s");
    if (frames * motion.frameTime > limits::kMaxRecordingSeconds)
        throw InputError(path, frameTimeLine, "Frame Time", "the motion would last longer than " +
                                                                std::to_string(limits::kMaxRecordingSeconds) + " s (the limit)");
    // every value must be in the file before room is made for it
    if (frames * double(channels) > double(tokens.remaining()))
        throw InputError(path, framesLine, "Frames", "the file holds " + std::to_string(tokens.remaining()) + " values, " +
                                                         std::to_string(static_cast<long long>(frames)) + " frames of " +
                                                         std::to_string(channels) + " channels need more");
    motion.frames.resize(Eigen::Index(frames), channels);
    for (Eigen::Index f = 0; f < Eigen::Index(frames); ++f)
        for (int c = 0; c < channels; ++c) {
            if (tokens.done())
                throw InputError(path, tokens.line(), "MOTION", "frame " + std::to_string(f + 1) + " of " +
                                                                    std::to_string(int(frames)) + " is incomplete");
            motion.frames(f, c) = tokens.number();
        }
    return motion;
}

Recording importBvh(const scene::Scene& scene, const std::string& path, const BvhImportOptions& options)
{
    if (!(options.rate > 0.0 && options.rate <= 1e5)) throw InputError("", 0, "rate", "must be in (0, 100000] Hz");
    const BvhMotion motion = readBvh(path);
    const scene::HandChains chains(scene);
    // BVH (x left, y up, z forward) -> scene (x right, y forward, z up)
    Eigen::Matrix3d axes;
    axes << -1, 0, 0, 0, 0, 1, 0, 1, 0;

    struct Arm {
        int shoulder = -1, elbow = -1, wrist = -1, knuckle = -1, thumb = -1;
        double scale = 1.0;
        Eigen::Vector3d robotShoulder;
    };
    std::array<Arm, 2> arms;
    const std::vector<std::string> names[2] = {{"lhand", "lefthand", "leftwrist", "l_wrist", "lwrist", "left_wrist"},
                                               {"rhand", "righthand", "rightwrist", "r_wrist", "rwrist", "right_wrist"}};
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(scene.dofCount());
    for (int h = 0; h < 2; ++h) {
        Arm& arm = arms[size_t(h)];
        arm.wrist = findJoint(motion, names[h]);
        if (arm.wrist < 0) throw InputError(path, 0, "HIERARCHY", std::string("no ") + (h == 0 ? "left" : "right") + " hand joint (e.g. lHand, LeftHand)");
        arm.elbow = motion.joints[size_t(arm.wrist)].parent;
        arm.shoulder = arm.elbow >= 0 ? motion.joints[size_t(arm.elbow)].parent : -1;
        if (arm.shoulder < 0) throw InputError(path, 0, motion.joints[size_t(arm.wrist)].name, "the hand needs an elbow and a shoulder above it");
        arm.knuckle = findChild(motion, arm.wrist, {"mid", "middle"});
        arm.thumb = findChild(motion, arm.wrist, {"thumb"});
        const double human = motion.joints[size_t(arm.elbow)].offset.norm() + motion.joints[size_t(arm.wrist)].offset.norm();
        if (!(human > 1e-9))
            throw InputError(path, 0, motion.joints[size_t(arm.wrist)].name,
                             "the upper arm and forearm have zero length (OFFSET 0 0 0): the arm cannot be scaled");
        const Eigen::Vector3d forward = arm.knuckle >= 0 ? motion.joints[size_t(arm.knuckle)].offset
                                                         : motion.joints[size_t(arm.wrist)].endSite;
        if (!(forward.norm() > 1e-9))
            throw InputError(path, 0, motion.joints[size_t(arm.wrist)].name,
                             "the hand has no direction: give a middle-finger joint or an End Site with a non-zero OFFSET");
        const model::Ur5Dh dh;
        arm.scale = (std::abs(dh.a2) + std::abs(dh.a3)) / human;
        // the robot shoulder: the arm's shoulder-pan frame
        const auto& robot = scene.robots()[size_t(chains.robot(h))];
        const Eigen::VectorXd robotZero = zero.segment(robot.dofOffset, robot.model->dofCount());
        const int panLink = robot.model->joints()[size_t(robot.model->dofJoint(chains.arm(h).dofIndices()[0]))].childLink;
        arm.robotShoulder = model::linkPose(*robot.model, robot.base, robotZero, panLink).translation();
    }

    // hand poses per BVH frame
    const Eigen::Index frames = motion.frames.rows();
    std::vector<std::array<Eigen::Isometry3d, 2>> hands(static_cast<size_t>(frames));
    for (Eigen::Index f = 0; f < frames; ++f) {
        const auto poses = motion.globalPoses(int(f));
        for (int h = 0; h < 2; ++h) {
            const Arm& arm = arms[size_t(h)];
            const Eigen::Isometry3d& wrist = poses[size_t(arm.wrist)];
            const Eigen::Vector3d forwardLocal = arm.knuckle >= 0 ? motion.joints[size_t(arm.knuckle)].offset
                                                                  : motion.joints[size_t(arm.wrist)].endSite;
            Eigen::Vector3d z = axes * (wrist.linear() * forwardLocal).normalized();
            Eigen::Vector3d thumbWorld = Eigen::Vector3d::UnitZ();
            if (arm.thumb >= 0) thumbWorld = axes * (wrist.linear() * motion.joints[size_t(arm.thumb)].offset);
            Eigen::Vector3d y = (thumbWorld - thumbWorld.dot(z) * z);
            if (y.norm() < 1e-9) y = z.unitOrthogonal();
            y.normalize();
            Eigen::Isometry3d hand = Eigen::Isometry3d::Identity();
            hand.linear().col(0) = y.cross(z);
            hand.linear().col(1) = y;
            hand.linear().col(2) = z;
            hand.translation() =
                arm.robotShoulder + arm.scale * (axes * (wrist.translation() - poses[size_t(arm.shoulder)].translation()));
            hands[size_t(f)][size_t(h)] = hand;
        }
    }

    // resample to the rig's rate
    Recording recording;
    recording.task = "bvh:" + path.substr(path.find_last_of('/') + 1);
    const double duration = double(frames - 1) * motion.frameTime;
    if (duration * options.rate > double(limits::kMaxTrajectorySamples))
        throw InputError(path, 0, "Frames", "the recording would have more than " + std::to_string(limits::kMaxTrajectorySamples) +
                                                " samples at " + std::to_string(options.rate) + " Hz (the limit)");
    long long id = 0;
    for (double t = 0.0; t <= duration + 1e-9; t += 1.0 / options.rate) {
        const double position = t / motion.frameTime;
        const auto a = std::min<Eigen::Index>(frames - 1, Eigen::Index(std::floor(position)));
        const auto b = std::min<Eigen::Index>(frames - 1, a + 1);
        const double s = position - double(a);
        RecordingSample sample;
        sample.id = id++;
        sample.time = t;
        for (int h = 0; h < 2; ++h) {
            const Eigen::Isometry3d& pa = hands[size_t(a)][size_t(h)];
            const Eigen::Isometry3d& pb = hands[size_t(b)][size_t(h)];
            WristSample& w = sample.wrists[size_t(h)];
            w.position = (1.0 - s) * pa.translation() + s * pb.translation();
            w.orientation = Eigen::Quaterniond(pa.linear()).slerp(s, Eigen::Quaterniond(pb.linear())).normalized();
        }
        recording.samples.push_back(sample);
    }
    return recording;
}

}  // namespace sinergia::demos
