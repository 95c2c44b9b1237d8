#pragma once

// Summary statistics of a study's runs.

#include <algorithm>
#include <vector>

namespace sinergia {

/// The median (the mean of the two middle values for an even count); 0 for none.
inline double median(std::vector<double> values)
{
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// The arithmetic mean; 0 for none.
inline double mean(const std::vector<double>& values)
{
    double sum = 0.0;
    for (double x : values) sum += x;
    return values.empty() ? 0.0 : sum / double(values.size());
}

/// One figure of a case over its runs.
struct Spread {
    double mean = 0.0, median = 0.0;
};

inline Spread spreadOf(const std::vector<double>& values) { return {mean(values), median(values)}; }

}  // namespace sinergia
