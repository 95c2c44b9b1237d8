#pragma once

// Internal to the corpus: the builder its case files share.

#include "tests/corpus/corpus_cases.h"

#include <string>
#include <utility>
#include <vector>

namespace sinergia::corpus {

/// Collects cases; every helper adds one.
class Corpus {
public:
    explicit Corpus(std::string source) : m_source(std::move(source)) {}

    const std::string& source() const { return m_source; }
    std::string singleArm() const { return m_source + "/scenes/single_arm/scene.yaml"; }
    std::string dualArm() const { return m_source + "/scenes/dual_arm/scene.yaml"; }
    std::string urdf() const { return m_source + "/scenes/robots/ur5_hand.urdf"; }

    void add(const std::string& name, const std::string& file, const std::string& contents, std::vector<std::string> args,
             std::string mustName = {})
    {
        Case c;
        c.name = name;
        c.file = file;
        c.contents = contents;
        c.args = std::move(args);
        c.mustName = std::move(mustName);
        m_cases.push_back(std::move(c));
    }
    /// The same malformed file fed to each special kind (folder, FIFO, device).
    void addSpecials(const std::string& reader, const std::string& extension, const std::vector<std::string>& args)
    {
        Case folder;
        folder.name = reader + "/folder";
        folder.file = reader + "-folder" + extension;
        folder.kind = Case::Kind::Folder;
        folder.args = args;
        m_cases.push_back(folder);
        Case fifo = folder;
        fifo.name = reader + "/fifo";
        fifo.file = reader + "-fifo" + extension;
        fifo.kind = Case::Kind::Fifo;
        m_cases.push_back(fifo);
        Case device = folder;
        device.name = reader + "/dev-zero";
        device.file = "/dev/zero";
        device.kind = Case::Kind::Existing;
        m_cases.push_back(device);
    }
    Case& last() { return m_cases.back(); }
    Case& at(size_t i) { return m_cases[i]; }
    size_t count() const { return m_cases.size(); }
    std::vector<Case> take() { return std::move(m_cases); }

private:
    std::string m_source;
    std::vector<Case> m_cases;
};

inline std::string repeat(const std::string& text, int times)
{
    std::string out;
    out.reserve(text.size() * size_t(times));
    for (int i = 0; i < times; ++i) out += text;
    return out;
}

/// A valid scene around `extra` (more top-level fields) and `obstacles` (list items).
inline std::string sceneWith(const Corpus& c, const std::string& extra, const std::string& obstacles = "",
                             const std::string& head = "scene: corpus\nmotion_resolution: 0.02\n")
{
    return head + "robots:\n  - {name: arm, urdf: " + c.urdf() + ", base: {position: [0, 0, 0.5]}}\n" +
           (obstacles.empty() ? "" : "obstacles:\n" + obstacles) + extra;
}

/// Scenes, URDFs, meshes, recordings, joint and time tables, BVH and experiments.
void textFormatCases(Corpus& c);
/// Bases, likeness matrices, paths, partitions, trajectories and command-line arguments.
void jsonFormatCases(Corpus& c);
/// The 5-DOF arm's scene, arm model, targets, trained model and OpenSim motion files.
void armFormatCases(Corpus& c);
/// Seed 000's glove recordings, grasp families, walker markers and annular sectors.
void handsAndBaseCases(Corpus& c);
/// Kautham's problem files, control files, synergy trees and Inventor/VRML models.
void kauthamCases(Corpus& c);

}  // namespace sinergia::corpus
