#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace sinergia::motion {

/// A seeded generator whose draws are the same on every platform: std::mt19937's sequence is
/// fixed by the standard, the conversions to doubles are done here (the std distributions are not).
class SeededRandom {
public:
    explicit SeededRandom(std::uint32_t seed) : m_engine(seed) {}
    /// Uniform in (0, 1).
    double uniform() { return (double(m_engine()) + 0.5) / 4294967296.0; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// Standard normal (Box-Muller).
    double normal()
    {
        const double u = uniform(), v = uniform();
        return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * v);
    }
    /// Uniform integer in [0, n).
    std::uint32_t below(std::uint32_t n) { return std::uint32_t(uniform() * n) % n; }

private:
    std::mt19937 m_engine;
};

}  // namespace sinergia::motion
