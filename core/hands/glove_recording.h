#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace sinergia::hands {

/// A CyberGlove's 22 sensors (SEED_SPECS S4.3, seed 001 SV-A): three flexion sensors per finger
/// (thumb rotation, MCP, IP; MCP, PIP, DIP for the others), four abductions between
/// neighbouring fingers, the palm arch, and the wrist's flexion and abduction.
constexpr int kGloveSensors = 22;
using GloveSensors = std::array<double, kGloveSensors>;

/// Sensor indices, in file order.
enum GloveSensor : int {
    ThumbRotation, ThumbMcp, ThumbIp,
    IndexMcp, IndexPip, IndexDip,
    MiddleMcp, MiddlePip, MiddleDip,
    RingMcp, RingPip, RingDip,
    LittleMcp, LittlePip, LittleDip,
    ThumbIndexAbduction, IndexMiddleAbduction, MiddleRingAbduction, RingLittleAbduction,
    PalmArch, WristFlexion, WristAbduction,
};

/// The sensors' column names ("thumb_rotation", ..., "wrist_abduction").
const std::vector<std::string>& gloveSensorNames();

/// One sample of a grasp demonstration: the tracker's pose of the wrist sensor in the world,
/// the glove's 22 readings (raw: the glove's own angle estimate [rad], before the per-sensor
/// calibration of the mapping), the grasp type and the object.
struct GloveSample {
    long long id = 0;
    double time = 0.0;      ///< [s] from the demonstration's start
    int operatorId = 0;
    int repetition = 0;
    int graspType = 0;      ///< index into graspTypes()
    int object = 0;         ///< index into graspObjects()
    Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< tracker [m], world frame
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< tracker, unit
    GloveSensors sensors{};
};

/// Grasp demonstrations of one hand (the right): samples in time order per demonstration, a
/// demonstration being one (operator, grasp type, repetition).
struct GloveRecording {
    double rate = 50.0;  ///< [Hz]
    std::vector<GloveSample> samples;
};

/// Limits on what a glove file may hold (a file controls them).
constexpr long long kMaxGloveSamples = 5'000'000;
constexpr int kMaxGloveIndex = 100'000;  ///< operator and repetition numbers are below this

/// CSV: sample, time, operator, repetition, grasp_type, object (names), x, y, z, qw, qx, qy, qz,
/// then the 22 sensors by name; units m, rad, s. Written atomically, full precision.
void writeGloveCsv(const std::string& path, const GloveRecording& recording);

/// @throws InputError naming the file, line and field: a missing sensor or other column, an
///         unknown grasp type or object, a value that is not a finite number, a quaternion whose
///         norm differs from 1 by more than 1e-3, an operator or repetition out of
///         [0, kMaxGloveIndex), a time that goes backwards within a demonstration, more than
///         kMaxGloveSamples rows, or no rows.
GloveRecording readGloveCsv(const std::string& path);

}  // namespace sinergia::hands
