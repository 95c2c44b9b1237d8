#pragma once

#include "core/hands/allegro_hand.h"
#include "core/hands/glove_recording.h"

#include <array>

namespace sinergia::hands {

/// A glove sensor's calibration model: angle = c0 + c1 r + c2 r^2 for a raw reading r [rad]
/// ("a specific model is selected and adjusted for each sensor", seed 000). Monotone over the
/// readings a glove gives (c1 + 2 c2 r > 0).
struct SensorCalibration {
    double c0 = 0.0, c1 = 1.0, c2 = 0.0;
    double angle(double raw) const { return c0 + (c1 + c2 * raw) * raw; }
    /// The raw reading of an angle (the model's inverse on its increasing branch).
    double raw(double angle) const;
};
using GloveCalibration = std::array<SensorCalibration, kGloveSensors>;

/// [C] The calibration of the virtual glove's sensors: flexion sensors slightly nonlinear
/// (angle = 0.02 + 0.95 r + 0.08 r^2), abductions a gain of 1.1, the rest the identity.
GloveCalibration defaultGloveCalibration();
/// Every sensor's angle [rad] from raw readings.
GloveSensors calibratedAngles(const GloveSensors& raw, const GloveCalibration& calibration);

/// [C] The human hand whose fingertips the mapping follows (SEED_SPECS S4.3 step 1), in the
/// Allegro palm frame (z along the fingers, x the palm normal towards which they flex, y to the
/// index side), at 1/s of the Allegro's size (s = kHandScale): the Allegro's finger bases and
/// phalanx lengths divided by s. A finger abducts about the palm normal at its base (what the
/// Allegro cannot do: its j0 turns the finger about its own axis), then flexes MCP, PIP, DIP.
/// The index abducts by half the index-middle sensor, the ring by half the middle-ring one, the
/// middle by a quarter of their difference; the little finger is dropped. The thumb is the
/// Allegro thumb's chain at 1/s, its base turned by the rotation sensor (opposition) and the
/// thumb-index abduction, then MCP and IP flexion.
constexpr double kHandScale = 1.2;

class HumanHandModel {
public:
    /// Built on the Allegro model (its bases, lengths and thumb chain).
    explicit HumanHandModel(const AllegroHand& allegro);
    /// Fingertip positions [m] of index, middle, ring and thumb in the palm frame for
    /// calibrated glove angles [rad].
    std::array<Eigen::Vector3d, kDigits> fingertips(const GloveSensors& angles) const;
    /// The finger abductions [rad] of index, middle, ring about the palm normal.
    std::array<double, 3> fingerAbductions(const GloveSensors& angles) const;

private:
    const AllegroHand& m_allegro;
    std::array<Eigen::Vector3d, 3> m_bases;     ///< finger MCP positions [m] (human size)
    std::array<Eigen::Matrix3d, 3> m_baseFrames;  ///< palm <- finger base orientation
    std::array<double, 3> m_lengths;            ///< proximal, middle, distal incl. tip [m] (human size)
};

}  // namespace sinergia::hands
