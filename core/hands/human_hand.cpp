#include "core/hands/human_hand.h"

#include <cmath>

namespace sinergia::hands {

double SensorCalibration::raw(double a) const
{
    if (std::abs(c2) < 1e-12) return (a - c0) / c1;
    // c2 r^2 + c1 r + (c0 - a) = 0, the root where the model increases
    const double disc = std::max(0.0, c1 * c1 - 4.0 * c2 * (c0 - a));
    return (-c1 + std::sqrt(disc)) / (2.0 * c2);
}

GloveCalibration defaultGloveCalibration()
{
    GloveCalibration c;
    for (int k = ThumbRotation; k <= LittleDip; ++k) c[size_t(k)] = {0.02, 0.95, 0.08};
    for (int k = ThumbIndexAbduction; k <= RingLittleAbduction; ++k) c[size_t(k)] = {0.0, 1.1, 0.0};
    return c;
}

GloveSensors calibratedAngles(const GloveSensors& raw, const GloveCalibration& calibration)
{
    GloveSensors angles;
    for (int k = 0; k < kGloveSensors; ++k) angles[size_t(k)] = calibration[size_t(k)].angle(raw[size_t(k)]);
    return angles;
}

HumanHandModel::HumanHandModel(const AllegroHand& allegro) : m_allegro(allegro)
{
    // the Allegro fingers straight: their MCP (joint 1) frames and lengths, at 1/s
    HandVector h = allegro.clamp(HandVector::Zero());
    h.setZero();
    const auto tips = allegro.fingertipFrames(h);
    for (int f = 0; f < 3; ++f) {
        // the tip frame of a straight finger is its base frame moved along z by the finger's length
        const double length = 0.054 + 0.0384 + 0.0267;
        m_baseFrames[size_t(f)] = tips[size_t(f)].linear();
        m_bases[size_t(f)] = (tips[size_t(f)].translation() - length * tips[size_t(f)].linear().col(2)) / kHandScale;
    }
    m_lengths = {0.054 / kHandScale, 0.0384 / kHandScale, 0.0267 / kHandScale};
}

std::array<double, 3> HumanHandModel::fingerAbductions(const GloveSensors& a) const
{
    return {0.5 * a[IndexMiddleAbduction], 0.25 * (a[IndexMiddleAbduction] - a[MiddleRingAbduction]),
            -0.5 * a[MiddleRingAbduction]};
}

std::array<Eigen::Vector3d, kDigits> HumanHandModel::fingertips(const GloveSensors& a) const
{
    std::array<Eigen::Vector3d, kDigits> tips;
    const auto abduction = fingerAbductions(a);
    const int flexion[3] = {IndexMcp, MiddleMcp, RingMcp};
    for (int f = 0; f < 3; ++f) {
        // abduction about the palm normal (x), towards +y for a positive angle, then the flexions about y
        Eigen::Matrix3d r = m_baseFrames[size_t(f)] * Eigen::AngleAxisd(-abduction[size_t(f)], Eigen::Vector3d::UnitX()).toRotationMatrix();
        Eigen::Vector3d p = m_bases[size_t(f)];
        for (int k = 0; k < 3; ++k) {
            r = r * Eigen::AngleAxisd(a[size_t(flexion[f] + k)], Eigen::Vector3d::UnitY()).toRotationMatrix();
            p += r.col(2) * m_lengths[size_t(k)];
        }
        tips[size_t(f)] = p;
    }
    // the thumb: the Allegro thumb's chain at 1/s, driven by the glove's thumb angles
    HandVector h = HandVector::Zero();
    h[12] = a[ThumbRotation];
    h[13] = a[ThumbIndexAbduction];
    h[14] = a[ThumbMcp];
    h[15] = a[ThumbIp];
    tips[3] = m_allegro.fingertips(h)[3] / kHandScale;
    return tips;
}

}  // namespace sinergia::hands
