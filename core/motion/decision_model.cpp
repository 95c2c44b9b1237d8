#include "core/motion/decision_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sinergia::motion {
namespace {

constexpr int SR = 0, EP = 1, ER = 2, WP = 3, WR = 4;
constexpr double kTiny = 1e-300;

// the terms of g for each primitive (SEED_SPECS S6.5): pairs (x, y) of Î(X, Y), triples (x, z, y) of Î(X, Z | Y)
struct GTerms {
    std::vector<std::pair<int, int>> pairs;
    std::vector<std::array<int, 3>> triples;
};

GTerms termsOf(Primitive p)
{
    switch (p) {
    case Primitive::SREPWP: return {{{SR, EP}, {EP, WP}}, {}};
    case Primitive::ERWP: return {{{ER, WP}}, {}};
    case Primitive::SRWP: return {{{SR, WP}}, {}};
    case Primitive::SREPRWP: return {{{ER, WP}}, {{ER, EP, SR}}};
    case Primitive::SREPWPR: return {{{SR, EP}}, {{WR, WP, EP}}};
    case Primitive::SRWPR: return {{}, {{WR, WP, SR}}};
    case Primitive::ERWPR: return {{}, {{WR, WP, ER}}};
    case Primitive::SREPRWPR: return {{}, {{ER, EP, SR}, {WR, WP, ER}}};
    }
    return {};
}

std::vector<double> column(const std::vector<MotionFeatures>& x, int v)
{
    std::vector<double> c;
    c.reserve(x.size());
    for (const auto& f : x) c.push_back(f[size_t(v)]);
    return c;
}

PrimitiveNetwork fitNetwork(Primitive p, const std::vector<Primitive>& termsFrom, const std::vector<MotionFeatures>& x,
                            const DecisionOptions& o)
{
    PrimitiveNetwork n;
    n.primitive = p;
    n.frames = x.size();
    for (int v = 0; v < kMotionVariableCount; ++v) n.marginals[size_t(v)] = fitExponential(column(x, v));
    GTerms terms;
    for (Primitive q : termsFrom) {
        const GTerms t = termsOf(q);
        terms.pairs.insert(terms.pairs.end(), t.pairs.begin(), t.pairs.end());
        terms.triples.insert(terms.triples.end(), t.triples.begin(), t.triples.end());
    }
    auto addPair = [&](int parent, int child) {
        if (!n.pairs.count({parent, child}))
            n.pairs.emplace(std::make_pair(parent, child), BinnedConditional(column(x, parent), column(x, child), o.bins));
    };
    for (const auto& [a, b] : terms.pairs) addPair(a, b);
    for (const auto& t : terms.triples) {
        // Î(X, Z | Y) with t = (x, z, y): P(x | y), P(z | y), P(z | x, y)
        addPair(t[2], t[0]);
        addPair(t[2], t[1]);
        if (n.triples.count({t[0], t[2], t[1]})) continue;
        n.triples.emplace(std::array<int, 3>{t[0], t[2], t[1]},
                          BinnedConditional2(column(x, t[0]), column(x, t[2]), column(x, t[1]), o.tripleBins));
    }
    return n;
}

}  // namespace

double DecisionModel::transientMutualInformation(const PrimitiveNetwork& n, const PrimitiveNetwork& prior, int x, int y,
                                                 const MotionFeatures& v)
{
    const double pxy = n.marginals[size_t(x)].density(v[size_t(x)]) * n.pairs.at({x, y}).density(v[size_t(y)], v[size_t(x)]);
    const double px = prior.marginals[size_t(x)].density(v[size_t(x)]);
    const double py = prior.marginals[size_t(y)].density(v[size_t(y)]);
    return pxy * std::log(std::max(pxy, kTiny) / std::max(px * py, kTiny));
}

double DecisionModel::transientConditionalMutualInformation(const PrimitiveNetwork& n, const PrimitiveNetwork& prior, int x,
                                                            int z, int y, const MotionFeatures& v)
{
    const double pxyz = n.marginals[size_t(y)].density(v[size_t(y)]) * n.pairs.at({y, x}).density(v[size_t(x)], v[size_t(y)]) *
                        n.triples.at({x, y, z}).density(v[size_t(z)], v[size_t(x)], v[size_t(y)]);
    const double py = prior.marginals[size_t(y)].density(v[size_t(y)]);
    const double pxy = py * prior.pairs.at({y, x}).density(v[size_t(x)], v[size_t(y)]);
    const double pzy = py * prior.pairs.at({y, z}).density(v[size_t(z)], v[size_t(y)]);
    return pxyz * std::log(std::max(pxyz * py, kTiny) / std::max(pxy * pzy, kTiny));
}

DecisionModel DecisionModel::fit(const std::vector<LabelledFrame>& frames, bool pooled, const DecisionOptions& o)
{
    DecisionModel m;
    m.m_pooled = pooled;
    m.m_reading = o.reading;
    // unitless features: each divided by its mean over all frames
    for (int v = 0; v < kMotionVariableCount; ++v) {
        double sum = 0.0;
        for (const auto& f : frames) sum += f.features[size_t(v)];
        m.m_scale[size_t(v)] = frames.empty() ? 1.0 : std::max(sum / double(frames.size()), 1e-9);
    }
    auto scaled = [&](const MotionFeatures& x) {
        MotionFeatures s;
        for (size_t v = 0; v < s.size(); ++v) s[v] = x[v] / m.m_scale[v];
        return s;
    };
    const int groups = pooled ? 1 : kLevelCount;
    for (int g = 0; g < groups; ++g) {
        std::vector<Primitive> candidates;
        if (pooled) candidates.assign(kPrimitives.begin(), kPrimitives.end());
        else {
            const auto ps = levelPrimitives(PlanningLevel(g + 1));
            candidates.assign(ps.begin(), ps.end());
        }
        size_t most = 0;
        m.m_fallback[size_t(g)] = candidates.front();
        // the level's priors: all its frames, every term any candidate needs
        std::vector<MotionFeatures> all;
        for (const auto& f : frames)
            if (pooled || int(f.level) == g + 1) all.push_back(scaled(f.features));
        m.m_priors[size_t(g)] = fitNetwork(candidates.front(), candidates, all, o);
        for (Primitive p : candidates) {
            std::vector<MotionFeatures> x;
            for (const auto& f : frames) {
                const bool inGroup = pooled ? f.pooledPrimitive == p : (int(f.level) == g + 1 && f.primitive == p);
                if (inGroup) x.push_back(scaled(f.features));
            }
            if (x.size() > most) {
                most = x.size();
                m.m_fallback[size_t(g)] = p;
            }
            if (int(x.size()) < o.minFrames) continue;
            m.m_levels[size_t(g)].push_back(fitNetwork(p, {p}, x, o));
        }
    }
    return m;
}

DecisionModel::Parts DecisionModel::parts() const
{
    return {m_pooled, m_reading, m_scale, m_priors, m_levels, m_fallback};
}

DecisionModel DecisionModel::fromParts(Parts parts)
{
    DecisionModel m;
    m.m_pooled = parts.pooled;
    m.m_reading = parts.reading;
    m.m_scale = parts.scale;
    m.m_priors = std::move(parts.priors);
    m.m_levels = std::move(parts.levels);
    m.m_fallback = parts.fallback;
    return m;
}

const std::vector<PrimitiveNetwork>& DecisionModel::networks(PlanningLevel level) const
{
    return m_levels[m_pooled ? 0 : size_t(int(level) - 1)];
}

std::optional<double> DecisionModel::score(PlanningLevel level, Primitive p, const MotionFeatures& x) const
{
    for (const auto& n : networks(level)) {
        if (n.primitive != p) continue;
        MotionFeatures v;
        for (size_t i = 0; i < v.size(); ++i) v[i] = x[i] / m_scale[i];
        const GTerms terms = termsOf(p);
        const PrimitiveNetwork& prior =
            m_reading == DecisionOptions::Reading::LevelPriors ? m_priors[m_pooled ? 0 : size_t(int(level) - 1)] : n;
        double g = 0.0;
        for (const auto& [a, b] : terms.pairs) g += transientMutualInformation(n, prior, a, b, v);
        for (const auto& t : terms.triples) g += transientConditionalMutualInformation(n, prior, t[0], t[1], t[2], v);
        return g;
    }
    return std::nullopt;
}

Primitive DecisionModel::decide(PlanningLevel level, const MotionFeatures& x) const
{
    std::optional<Primitive> best;
    double bestScore = -std::numeric_limits<double>::infinity();
    for (const auto& n : networks(level)) {
        const double g = *score(level, n.primitive, x);
        if (g > bestScore) {
            bestScore = g;
            best = n.primitive;
        }
    }
    return best ? *best : m_fallback[m_pooled ? 0 : size_t(int(level) - 1)];
}

}  // namespace sinergia::motion
