#pragma once

#include "core/motion/demonstration_labels.h"
#include "core/motion/exponential_density.h"

#include <array>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace sinergia::motion {

/// Settings of the decision model ([C] of SEED_SPECS S6.5).
struct DecisionOptions {
    /// Where the marginals of eqs. (5)-(6) come from. `LevelPriors`: P(x), P(y), P(x, y) of the
    /// denominators from all frames of the level (the priors of S3.1), the joint of the numerator
    /// and the weight from the primitive's own frames, so that log(P(x, y) / (P(x) P(y))) compares
    /// the primitive with its level. `PrimitiveOnly`: every density from the primitive's frames.
    enum class Reading { LevelPriors, PrimitiveOnly };
    Reading reading = Reading::LevelPriors;
    int bins = 5;          ///< quantile bins of a parent for P(y | x)
    int tripleBins = 3;    ///< bins of each of the two parents for P(z | x, y)
    int minFrames = 50;    ///< a primitive with fewer labelled frames is not a candidate (half the smallest set count)
};

/// The densities of one primitive's Bayesian network, fitted on the frames labelled with it:
/// a marginal per motion variable and the conditionals its g needs (SEED_SPECS S6.5's table).
/// Features are divided by their means over all frames of the fit, so densities are unitless.
struct PrimitiveNetwork {
    Primitive primitive = Primitive::SREPWP;
    size_t frames = 0;
    std::array<ExponentialDensity, kMotionVariableCount> marginals{};
    std::map<std::pair<int, int>, BinnedConditional> pairs;              ///< (parent, child) -> P(child | parent)
    std::map<std::array<int, 3>, BinnedConditional2> triples;            ///< (x, y, z) -> P(z | x, y)
};

/// The decision model of seed 002 S3: one Bayesian network per planning level (or one pooled
/// network without levels, CMMP's), each primitive scored by its accumulated mutual information g
/// (eqs. 5-9) at the current motion variables, the decision the arg-max G = max g (eq. 10).
class DecisionModel {
public:
    /// Fits on labelled frames; `pooled`: one network over all eight primitives (labels
    /// `pooledPrimitive`), else one per level (labels `level`, `primitive`).
    static DecisionModel fit(const std::vector<LabelledFrame>& frames, bool pooled, const DecisionOptions& options = {});

    /// Everything a fitted model holds, as a model file stores it.
    struct Parts {
        bool pooled = false;
        DecisionOptions::Reading reading = DecisionOptions::Reading::LevelPriors;
        MotionFeatures scale{};                                  ///< the features' means over the fit
        std::array<PrimitiveNetwork, kLevelCount> priors{};      ///< per level (pooled: index 0)
        std::array<std::vector<PrimitiveNetwork>, kLevelCount> levels;  ///< the candidates' networks
        std::array<Primitive, kLevelCount> fallback{};          ///< when a level has no candidate
    };
    Parts parts() const;
    static DecisionModel fromParts(Parts parts);

    bool pooled() const { return m_pooled; }
    /// g of eq. (9) for `p` at features x under the network of `level` (ignored when pooled).
    /// nullopt when p is not a candidate there (too few frames).
    std::optional<double> score(PlanningLevel level, Primitive p, const MotionFeatures& x) const;
    /// The decision of eq. (10): the candidate with the largest g; the level's (or, pooled, all
    /// eight) primitive with the most frames when none is a candidate.
    Primitive decide(PlanningLevel level, const MotionFeatures& x) const;
    /// The networks of a level (pooled: the one network at index 0).
    const std::vector<PrimitiveNetwork>& networks(PlanningLevel level) const;
    const MotionFeatures& featureScale() const { return m_scale; }

    /// Transient mutual information Î(X, Y) = P(x, y) log(P(x, y) / (P(x) P(y))) (eq. 5),
    /// P(x, y) = P(x) P(y | x), X the parent.
    /// `prior` gives the denominators (the primitive's own network for PrimitiveOnly).
    static double transientMutualInformation(const PrimitiveNetwork& n, const PrimitiveNetwork& prior, int x, int y,
                                             const MotionFeatures& v);
    /// Transient conditional mutual information Î(X, Z | Y) (eq. 6), with
    /// P(x, y, z) = P(y) P(x | y) P(z | x, y), P(x, y) = P(y) P(x | y), P(z, y) = P(y) P(z | y).
    static double transientConditionalMutualInformation(const PrimitiveNetwork& n, const PrimitiveNetwork& prior, int x,
                                                        int z, int y, const MotionFeatures& v);

private:
    bool m_pooled = false;
    DecisionOptions::Reading m_reading = DecisionOptions::Reading::LevelPriors;
    MotionFeatures m_scale{};
    std::array<PrimitiveNetwork, kLevelCount> m_priors{};  ///< every frame of the level, every term
    std::array<std::vector<PrimitiveNetwork>, kLevelCount> m_levels;
    std::array<Primitive, kLevelCount> m_fallback{};
};

}  // namespace sinergia::motion
